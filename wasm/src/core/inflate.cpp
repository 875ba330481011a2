// DEFLATE and gzip decoding from RFC 1951 and RFC 1952. Huffman codes are decoded
// with lookup tables, as zlib and libdeflate do: the next few bits of the stream
// index a table that gives the symbol and its code length at once, instead of
// walking a code tree one bit at a time.
#include "core/inflate.h"

#include <array>
#include <cstring>

namespace easel {
namespace {

// "1204" -> "1,204": byte counts in messages are read, not searched for.
std::string grouped(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string size_text(uint64_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return grouped(bytes >> 20) + " MiB";
  return grouped(bytes) + " bytes";
}

// ---- Bits -------------------------------------------------------------------

// DEFLATE fills each byte from its least significant bit (RFC 1951 3.1.1), so a
// 64-bit buffer that takes bytes in at the top and hands bits out at the bottom
// reads the stream in order. Past the end of the input it feeds zero bytes and
// counts them, so that a truncated stream is told apart from a finished one.
class BitReader {
 public:
  BitReader(const uint8_t* data, size_t size, size_t start) : begin_(data), p_(data + start), end_(data + size) {}

  // Afterwards at least 56 bits are buffered: enough for a length code, its extra
  // bits, a distance code and its extra bits (15 + 5 + 15 + 13 = 48).
  void refill() {
    if (count_ > 56) return;
    if (end_ - p_ >= 8) {
      // One unaligned little-endian load (WebAssembly is little-endian). It may
      // put bits above count_ too; they are the stream's next bits, so the next
      // refill ORs the same values over them.
      uint64_t word;
      std::memcpy(&word, p_, 8);
      bits_ |= word << count_;
      p_ += (63 - count_) >> 3;
      count_ |= 56;
      return;
    }
    while (count_ <= 56) {
      uint64_t byte = 0;
      if (p_ < end_) byte = *p_++;
      else ++padding_;
      bits_ |= byte << count_;
      count_ += 8;
    }
  }

  uint32_t peek(unsigned n) const { return uint32_t(bits_ & ((uint64_t(1) << n) - 1)); }
  void drop(unsigned n) {
    bits_ >>= n;
    count_ -= n;
  }
  uint32_t take(unsigned n) {
    uint32_t v = peek(n);
    drop(n);
    return v;
  }

  // True once a bit past the end of the input has been consumed.
  bool overrun() const { return padding_ * 8 > count_; }

  // Skips to the next byte boundary (stored blocks and the end of the stream
  // start on one) and returns the offset of that byte in the input.
  size_t align() {
    drop(count_ & 7);
    return size_t(p_ - begin_) + padding_ - count_ / 8;
  }

  // Restarts reading at a byte offset, dropping what is buffered.
  void seek(size_t offset) {
    p_ = begin_ + offset;
    bits_ = 0;
    count_ = 0;
    padding_ = 0;
  }

  // The byte being read, for messages.
  size_t position() const { return size_t(p_ - begin_) + padding_ - count_ / 8; }

 private:
  const uint8_t* begin_;
  const uint8_t* p_;
  const uint8_t* end_;
  uint64_t bits_ = 0;
  unsigned count_ = 0;
  size_t padding_ = 0;
};

// ---- Huffman tables ---------------------------------------------------------

constexpr unsigned kMaxCodeBits = 15;
constexpr uint32_t kNoSymbol = 0xffff;

// An entry is (value << 8) | link flag | length. For a leaf, value is the symbol
// and length the whole code's length; length 0 marks bits that start no code. A
// link sends codes longer than the root to a subtable: value is its offset and
// the low bits how many more bits index it.
constexpr uint32_t kLink = 0x80;
constexpr uint32_t kLengthMask = 0x0f;

enum class CodeCheck { ok, oversubscribed, incomplete };

class HuffmanTable {
 public:
  // Builds the canonical code of RFC 1951 3.2.2 from code lengths (0 = unused).
  CodeCheck build(const uint8_t* lengths, unsigned n, unsigned root_bits) {
    root_bits_ = root_bits;
    unsigned count[kMaxCodeBits + 1] = {};
    for (unsigned s = 0; s < n; ++s) ++count[lengths[s]];
    count[0] = 0;
    CodeCheck check = kraft(count);
    if (check == CodeCheck::oversubscribed) return check;

    uint32_t next[kMaxCodeBits + 2] = {};
    for (unsigned len = 1; len <= kMaxCodeBits; ++len) next[len + 1] = (next[len] + count[len]) << 1;
    uint32_t reversed[288];
    for (unsigned s = 0; s < n; ++s)
      if (lengths[s]) reversed[s] = reverse(next[lengths[s]]++, lengths[s]);

    layout_subtables(lengths, n, reversed);
    for (unsigned s = 0; s < n; ++s)
      if (lengths[s]) place(s, lengths[s], reversed[s]);
    return check;
  }

  // Decodes one symbol; needs kMaxCodeBits buffered. kNoSymbol for unused bits.
  uint32_t decode(BitReader& in) const {
    uint32_t e = entries_[in.peek(root_bits_)];
    if (e & kLink) e = entries_[(e >> 8) + ((in.peek(kMaxCodeBits) >> root_bits_) & ((1u << (e & kLengthMask)) - 1))];
    unsigned length = e & kLengthMask;
    in.drop(length);
    return length ? e >> 8 : kNoSymbol;
  }

 private:
  // Kraft's inequality: the codes must not claim more than all bit patterns.
  static CodeCheck kraft(const unsigned* count) {
    int left = 1;
    for (unsigned len = 1; len <= kMaxCodeBits; ++len) {
      left = (left << 1) - int(count[len]);
      if (left < 0) return CodeCheck::oversubscribed;
    }
    return left ? CodeCheck::incomplete : CodeCheck::ok;
  }

  // Codes are sent most significant bit first, but the table is indexed by the
  // bits as they arrive, least significant first: so each code is bit-reversed.
  static uint32_t reverse(uint32_t code, unsigned length) {
    uint32_t r = 0;
    for (unsigned i = 0; i < length; ++i, code >>= 1) r = (r << 1) | (code & 1);
    return r;
  }

  // Sizes each subtable for the longest code that shares its root bits, and sets
  // the links; every other entry starts as "no code".
  void layout_subtables(const uint8_t* lengths, unsigned n, const uint32_t* reversed) {
    const uint32_t root_size = 1u << root_bits_;
    uint8_t sub_bits[1u << 10] = {};
    for (unsigned s = 0; s < n; ++s) {
      if (lengths[s] <= root_bits_) continue;
      uint8_t& b = sub_bits[reversed[s] & (root_size - 1)];
      if (lengths[s] - root_bits_ > b) b = uint8_t(lengths[s] - root_bits_);
    }
    uint32_t size = root_size;
    for (uint32_t r = 0; r < root_size; ++r) size += sub_bits[r] ? 1u << sub_bits[r] : 0;
    entries_.assign(size, 0);
    uint32_t offset = root_size;
    for (uint32_t r = 0; r < root_size; ++r) {
      if (!sub_bits[r]) continue;
      entries_[r] = offset << 8 | kLink | sub_bits[r];
      offset += 1u << sub_bits[r];
    }
  }

  // A code of length L fills every entry whose low L index bits are that code.
  void place(uint32_t symbol, unsigned length, uint32_t reversed) {
    const uint32_t leaf = symbol << 8 | length;
    const uint32_t root_size = 1u << root_bits_;
    if (length <= root_bits_) {
      for (uint32_t i = reversed; i < root_size; i += 1u << length) entries_[i] = leaf;
      return;
    }
    const uint32_t link = entries_[reversed & (root_size - 1)];
    const uint32_t base = link >> 8, size = 1u << (link & kLengthMask);
    for (uint32_t i = reversed >> root_bits_; i < size; i += 1u << (length - root_bits_)) entries_[base + i] = leaf;
  }

  std::vector<uint32_t> entries_;
  unsigned root_bits_ = 0;
};

// Root table sizes: 10 bits cover nearly every literal/length code of real data
// in one lookup; distance codes are fewer, 8 bits; code-length codes are at most
// 7 bits long, so their table never needs a subtable.
constexpr unsigned kLitLenRootBits = 10, kDistRootBits = 8, kCodeLengthRootBits = 7;

// RFC 1951 3.2.5: lengths 3..258 and distances 1..32768, as a base plus extra bits.
constexpr uint16_t kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr uint16_t kDistBase[30] = {1,    2,    3,    4,    5,    7,    9,    13,    17,    25,
                                    33,   49,   65,   97,   129,  193,  257,  385,   513,   769,
                                    1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                    6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which a dynamic block sends the code-length code's lengths.
constexpr uint8_t kCodeLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// ---- Output -----------------------------------------------------------------

// The bytes written so far, grown by doubling up to a limit. Matches copy from
// the bytes already written, so the window is the output itself.
class Output {
 public:
  Output(std::vector<uint8_t>& v, size_t max_output)
      : v_(v), start_(v.size()), size_(v.size()), limit_(v.size() + max_output) {}
  ~Output() { v_.resize(size_); }

  // Makes room for n more bytes; false if that would pass the limit.
  bool room(size_t n) {
    if (v_.size() - size_ >= n) return true;
    if (n > limit_ - size_) return false;
    size_t grown = v_.size() < (size_t(1) << 16) ? size_t(1) << 16 : v_.size() * 2;
    // Fill what was reserved before reallocating past it.
    if (grown > v_.capacity() && v_.capacity() >= size_ + n) grown = v_.capacity();
    if (grown > limit_) grown = limit_;
    v_.resize(grown < size_ + n ? size_ + n : grown);
    return true;
  }

  void literal(uint8_t byte) { v_[size_++] = byte; }
  void bytes(const uint8_t* p, size_t n) {
    if (n) std::memcpy(v_.data() + size_, p, n);  // an empty stored block may meet an empty buffer
    size_ += n;
  }

  // Copies len bytes from dist back. When dist < len the regions overlap and
  // the copy repeats the last dist bytes, as RFC 1951 3.2.3 intends.
  void match(size_t dist, size_t len) {
    uint8_t* dst = v_.data() + size_;
    const uint8_t* src = dst - dist;
    size_ += len;
    if (dist == 1) {  // a run of one byte
      std::memset(dst, src[0], len);
      return;
    }
    if (dist >= 8) {  // each 8-byte step reads only bytes already written
      for (; len >= 8; len -= 8, dst += 8, src += 8) std::memcpy(dst, src, 8);
    }
    while (len--) *dst++ = *src++;
  }

  size_t written() const { return size_ - start_; }
  size_t limit() const { return limit_ - start_; }

 private:
  std::vector<uint8_t>& v_;
  size_t start_, size_, limit_;
};

// ---- DEFLATE ----------------------------------------------------------------

class Inflater {
 public:
  Inflater(const uint8_t* data, size_t size, size_t start, Output& out, std::string& error)
      : in_(data, size, start), data_(data), size_(size), out_(out), error_(error) {}

  // Decodes blocks until the final one, and sets `end` to the offset of the byte after it.
  bool run(size_t& end) {
    for (bool last = false; !last;) {
      in_.refill();
      last = in_.take(1);
      const uint32_t type = in_.take(2);
      if (in_.overrun()) return truncated();
      bool ok = type == 0   ? stored_block()
                : type == 1 ? fixed_tables() && codes()
                : type == 2 ? dynamic_tables() && codes()
                            : fail("invalid block type 3");
      if (!ok) return false;
    }
    if (in_.overrun()) return truncated();
    end = in_.align();
    return true;
  }

 private:
  // Anything found wrong after reading past the end is the truncation's fault.
  bool fail(const std::string& why) {
    if (in_.overrun()) return truncated();
    error_ = "byte " + grouped(in_.position()) + ": " + why;
    return false;
  }
  bool truncated() {
    error_ = "stream truncated after " + grouped(size_) + " bytes (it ends inside a compressed block)";
    return false;
  }
  bool too_long() {
    error_ = "the data inflates to more than " + size_text(out_.limit()) + ", the limit (a zip bomb?)";
    return false;
  }

  // RFC 1951 3.2.4: LEN, its one's complement NLEN, then LEN raw bytes.
  bool stored_block() {
    if (in_.overrun()) return truncated();
    const size_t at = in_.align();
    if (size_ - at < 4) return truncated();
    const uint8_t* p = data_ + at;
    const uint32_t len = p[0] | p[1] << 8, nlen = p[2] | p[3] << 8;
    if ((len ^ 0xffff) != nlen)
      return fail("stored block length " + std::to_string(len) + " does not match its complement");
    if (size_ - at - 4 < len) return truncated();
    if (!out_.room(len)) return too_long();
    out_.bytes(p + 4, len);
    in_.seek(at + 4 + len);
    return true;
  }
  // RFC 1951 3.2.6: fixed codes, the same for every block that uses them.
  bool fixed_tables() {
    if (have_fixed_) return true;
    uint8_t lengths[288 + 32];
    for (unsigned s = 0; s < 288; ++s) lengths[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
    for (unsigned s = 0; s < 32; ++s) lengths[288 + s] = 5;
    litlen_.build(lengths, 288, kLitLenRootBits);
    dist_.build(lengths + 288, 32, kDistRootBits);
    have_fixed_ = true;
    return true;
  }

  // RFC 1951 3.2.7: the block's own codes, themselves sent with a code.
  bool dynamic_tables() {
    have_fixed_ = false;
    in_.refill();
    const unsigned nlit = in_.take(5) + 257, ndist = in_.take(5) + 1, nclen = in_.take(4) + 4;
    if (nlit > 286 || ndist > 30)
      return fail("too many length or distance codes (" + std::to_string(nlit) + ", " + std::to_string(ndist) + ")");
    uint8_t clen[19] = {};
    for (unsigned i = 0; i < nclen; ++i) {
      if (i % 8 == 0) in_.refill();
      clen[kCodeLengthOrder[i]] = uint8_t(in_.take(3));
    }
    if (clen_.build(clen, 19, kCodeLengthRootBits) != CodeCheck::ok) return fail("invalid code-length code");

    uint8_t lengths[286 + 30];
    if (!read_code_lengths(lengths, nlit + ndist)) return false;
    if (lengths[256] == 0) return fail("the block has no end-of-block code");
    // An incomplete code is allowed only as a single one-bit code (zlib's rule):
    // e.g. a block that uses just one distance.
    if (!acceptable(litlen_.build(lengths, nlit, kLitLenRootBits), lengths, nlit))
      return fail("invalid literal/length code lengths");
    if (!acceptable(dist_.build(lengths + nlit, ndist, kDistRootBits), lengths + nlit, ndist))
      return fail("invalid distance code lengths");
    return true;
  }

  static bool acceptable(CodeCheck check, const uint8_t* lengths, unsigned n) {
    if (check == CodeCheck::ok) return true;
    if (check == CodeCheck::oversubscribed) return false;
    unsigned used = 0, longest = 0;
    for (unsigned s = 0; s < n; ++s) {
      used += lengths[s] != 0;
      if (lengths[s] > longest) longest = lengths[s];
    }
    return used == 0 || (used == 1 && longest == 1);
  }

  // Code lengths 0..15, 16 = repeat the previous 3..6 times, 17 = 3..10 zeros,
  // 18 = 11..138 zeros.
  bool read_code_lengths(uint8_t* lengths, unsigned n) {
    for (unsigned i = 0; i < n;) {
      in_.refill();
      if (in_.overrun()) return truncated();
      const uint32_t sym = clen_.decode(in_);
      if (sym < 16) {
        lengths[i++] = uint8_t(sym);
        continue;
      }
      if (sym == 16 && i == 0) return fail("a repeat code has no previous length to repeat");
      const uint8_t value = sym == 16 ? lengths[i - 1] : 0;
      const unsigned repeat = sym == 16 ? 3 + in_.take(2) : sym == 17 ? 3 + in_.take(3) : 11 + in_.take(7);
      if (repeat > n - i) return fail("code lengths repeat past the end of the list");
      for (unsigned k = 0; k < repeat; ++k) lengths[i++] = value;
    }
    return true;
  }

  // The inner loop: literals and (length, distance) pairs until end-of-block.
  bool codes() {
    for (;;) {
      in_.refill();
      if (in_.overrun()) return truncated();
      const uint32_t sym = litlen_.decode(in_);
      if (sym < 256) {
        if (!out_.room(1)) return too_long();
        out_.literal(uint8_t(sym));
        continue;
      }
      if (sym == 256) return true;
      if (sym > 285) return fail("invalid literal/length code");
      const size_t len = kLengthBase[sym - 257] + in_.take(kLengthExtra[sym - 257]);
      const uint32_t dsym = dist_.decode(in_);
      if (dsym > 29) return fail("invalid distance code");
      const size_t dist = kDistBase[dsym] + in_.take(kDistExtra[dsym]);
      if (in_.overrun()) return truncated();
      if (dist > out_.written())
        return fail("distance " + std::to_string(dist) + " reaches before the start of the data (" +
                    grouped(out_.written()) + " bytes written)");
      if (!out_.room(len)) return too_long();
      out_.match(dist, len);
    }
  }

  BitReader in_;
  const uint8_t* data_;
  size_t size_;
  Output& out_;
  std::string& error_;
  HuffmanTable litlen_, dist_, clen_;
  bool have_fixed_ = false;
};

// Inflates the DEFLATE stream that starts at data[start]; messages give offsets
// into data as a whole.
bool inflate_from(const uint8_t* data, size_t size, size_t start, size_t max_output, std::vector<uint8_t>& out,
                  size_t& end, std::string& error) {
  Output output(out, max_output);
  return Inflater(data, size, start, output, error).run(end);
}

// ---- gzip -------------------------------------------------------------------

// The CRC of each byte value, built by the compiler: one table lookup then
// advances the CRC by a whole byte (RFC 1952 8).
constexpr std::array<uint32_t, 256> crc_table() {
  std::array<uint32_t, 256> table{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr std::array<uint32_t, 256> kCrcTable = crc_table();

uint32_t le32(const uint8_t* p) { return p[0] | p[1] << 8 | p[2] << 16 | uint32_t(p[3]) << 24; }

std::string hex(uint32_t v, int digits) {
  static const char hex_digits[] = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4) s += hex_digits[(v >> shift) & 15];
  return s;
}

// RFC 1952 2.3: a 10-byte header, then optional fields that the flags announce.
// Returns the offset of the DEFLATE data, or 0 with `error` set.
size_t read_gzip_header(const uint8_t* data, size_t size, size_t at, std::string& error) {
  enum : uint8_t { FHCRC = 2, FEXTRA = 4, FNAME = 8, FCOMMENT = 16 };  // FTEXT (1) is only a hint
  auto truncated = [&] {
    error = "stream truncated after " + grouped(size) + " bytes (it ends inside a member header)";
    return size_t(0);
  };
  const size_t header_start = at;
  if (size - at < 10) return truncated();
  const uint8_t* h = data + at;
  if (h[2] != 8) {
    error = "compression method " + std::to_string(h[2]) + " is not DEFLATE (8)";
    return 0;
  }
  const uint8_t flags = h[3];
  if (flags & 0xe0) {
    error = "reserved header flags " + hex(flags & 0xe0, 2) + " are set";
    return 0;
  }
  at += 10;
  if (flags & FEXTRA) {
    if (size - at < 2) return truncated();
    const size_t xlen = data[at] | data[at + 1] << 8;
    if (size - at - 2 < xlen) return truncated();
    at += 2 + xlen;
  }
  for (uint8_t field : {FNAME, FCOMMENT}) {  // zero-terminated strings
    if (!(flags & field)) continue;
    const void* nul = std::memchr(data + at, 0, size - at);
    if (!nul) return truncated();
    at = size_t(static_cast<const uint8_t*>(nul) - data) + 1;
  }
  if (flags & FHCRC) {  // the low 16 bits of the header's CRC-32
    if (size - at < 2) return truncated();
    const uint32_t expected = data[at] | data[at + 1] << 8;
    if ((crc32(0, data + header_start, at - header_start) & 0xffff) != expected) {
      error = "the header's CRC does not match (corrupt header)";
      return 0;
    }
    at += 2;
  }
  return at;
}

// The trailer's length is a good first size for the output. It is only a hint:
// it is the length modulo 2^32, and a truncated file ends in other bytes. So it
// is used only when DEFLATE could produce it (at most 1032 bytes per byte in).
size_t size_hint(const uint8_t* data, size_t size, size_t max_output) {
  size_t guess = size * 4;  // text usually compresses 3 to 5 times
  if (size >= 18) {
    const uint64_t isize = le32(data + size - 4);
    if (isize <= uint64_t(size) * 1032) guess = size_t(isize);
  }
  return guess < max_output ? guess : max_output;
}

}  // namespace

uint32_t crc32(uint32_t crc, const uint8_t* data, size_t size) {
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = kCrcTable[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

bool inflate(const uint8_t* data, size_t size, size_t max_output, std::vector<uint8_t>& out, size_t& consumed,
             std::string& error) {
  return inflate_from(data, size, 0, max_output, out, consumed, error);
}

bool gunzip(const uint8_t* data, size_t size, size_t max_output, std::vector<uint8_t>& out, std::string& error) {
  out.clear();
  out.reserve(size_hint(data, size, max_output));
  std::string why;
  auto fail = [&](const std::string& message) {
    error = "gzip: " + message;
    return false;
  };
  size_t at = 0;
  do {
    if (!is_gzip(data + at, size - at))
      return fail(grouped(size - at) + " bytes after the end of the compressed data are not a gzip member");
    const size_t member_start = out.size();
    const size_t body = read_gzip_header(data, size, at, why);
    if (!body) return fail(why);
    if (!inflate_from(data, size, body, max_output - member_start, out, at, why)) return fail(why);
    if (size - at < 8)
      return fail("stream truncated after " + grouped(size) + " bytes (it ends before the 8-byte trailer)");
    const uint32_t crc = crc32(0, out.data() + member_start, out.size() - member_start);
    if (crc != le32(data + at))
      return fail("CRC-32 mismatch: the data gives " + hex(crc, 8) + ", the trailer says " + hex(le32(data + at), 8) +
                  " (corrupt data)");
    const uint32_t length = uint32_t(out.size() - member_start);  // ISIZE is the length modulo 2^32
    if (length != le32(data + at + 4))
      return fail("length mismatch: the data is " + grouped(length) + " bytes, the trailer says " +
                  grouped(le32(data + at + 4)));
    at += 8;
  } while (at < size);
  return true;
}

}  // namespace easel
