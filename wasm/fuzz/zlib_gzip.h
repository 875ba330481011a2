// zlib as the fuzz targets use it: the reference that the gzip target compares
// core/inflate.cpp against, and the compressor with which the model target
// mutates what is inside a gzip file rather than its compressed bytes.
#pragma once
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fuzz {

// zlib's windowBits: a raw DEFLATE stream, or one gzip member with its header,
// CRC-32 and ISIZE checked. 15 is the 32 KiB window that DEFLATE's distances span.
constexpr int kRawDeflate = -15, kGzipMember = 16 + 15;

// Appends one stream's output to `out` and sets `consumed` to the input bytes it
// took. False when zlib refuses the stream, the input ends inside it, or it
// inflates to more than `cap` bytes (it is stopped soon after).
inline bool zlib_inflate(const uint8_t* data, size_t size, int window_bits, size_t cap, std::vector<uint8_t>& out,
                         size_t& consumed) {
  z_stream s{};
  if (inflateInit2(&s, window_bits) != Z_OK) return false;
  s.next_in = const_cast<Bytef*>(data);
  s.avail_in = uInt(size);
  const size_t start = out.size();
  constexpr size_t kChunk = 1 << 16;
  int status = Z_OK;
  while (status == Z_OK && out.size() - start <= cap) {
    const size_t at = out.size();
    out.resize(at + kChunk);
    s.next_out = out.data() + at;
    s.avail_out = uInt(kChunk);
    status = inflate(&s, Z_NO_FLUSH);
    out.resize(out.size() - s.avail_out);
  }
  consumed = size - s.avail_in;
  inflateEnd(&s);
  return status == Z_STREAM_END && out.size() - start <= cap;
}

// easel::gunzip as zlib reads it: gzip members one after another up to the end of
// the input. gzip(1) ignores bytes after the last member with a warning; ours
// refuses them, on purpose (a model file has none), and so does this model.
inline bool zlib_gunzip(const uint8_t* data, size_t size, size_t cap, std::vector<uint8_t>& out) {
  out.clear();
  size_t at = 0;
  do {
    if (size - at < 2 || data[at] != 0x1f || data[at + 1] != 0x8b) return false;
    size_t used = 0;
    if (!zlib_inflate(data + at, size - at, kGzipMember, cap - out.size(), out, used)) return false;
    at += used;
  } while (at < size);
  return true;
}

// One gzip member holding `data`, at zlib's default level.
inline std::vector<uint8_t> zlib_gzip(const uint8_t* data, size_t size) {
  z_stream s{};
  std::vector<uint8_t> out;
  if (deflateInit2(&s, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipMember, 8, Z_DEFAULT_STRATEGY) != Z_OK) return out;
  out.resize(deflateBound(&s, uLong(size)));
  s.next_in = const_cast<Bytef*>(data);
  s.avail_in = uInt(size);
  s.next_out = out.data();
  s.avail_out = uInt(out.size());
  const bool done = deflate(&s, Z_FINISH) == Z_STREAM_END;
  out.resize(done ? out.size() - s.avail_out : 0);
  deflateEnd(&s);
  return out;
}

}  // namespace fuzz
