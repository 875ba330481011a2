// Text scanning shared by the OBJ and PLY readers: numbered lines, blank-separated
// tokens, and numbers parsed straight from the bytes (no streams, no locale, no
// copies on the common path).
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace easel::text {

// '\r' counts as a blank, so "\r\n" line ends need no special case.
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_digit(char c) { return unsigned(c - '0') < 10; }

// The lines of a text, numbered from `first`. The last line need not end in '\n'.
class Lines {
 public:
  Lines(const char* begin, const char* end, size_t first = 1) : p_(begin), end_(end), number_(first - 1) {}

  bool next(std::string_view& line) {
    if (p_ == end_) return false;
    const char* nl = static_cast<const char*>(std::memchr(p_, '\n', size_t(end_ - p_)));
    const char* stop = nl ? nl : end_;
    line = std::string_view(p_, size_t(stop - p_));
    p_ = nl ? nl + 1 : end_;
    ++number_;
    return true;
  }
  size_t number() const { return number_; }  // of the line last returned
  const char* rest() const { return p_; }    // the first byte after that line

 private:
  const char* p_;
  const char* end_;
  size_t number_;
};

// The blank-separated tokens of one line.
class Tokens {
 public:
  Tokens() = default;
  explicit Tokens(std::string_view line) : p_(line.data()), end_(line.data() + line.size()) {}

  // The next token, or an empty one at the end of the line.
  std::string_view next() {
    skip_blanks();
    const char* start = p_;
    while (p_ != end_ && !is_blank(*p_)) ++p_;
    return std::string_view(start, size_t(p_ - start));
  }
  bool done() {
    skip_blanks();
    return p_ == end_;
  }
  std::string_view rest() {  // what is left of the line, for messages
    skip_blanks();
    return std::string_view(p_, size_t(end_ - p_));
  }

 private:
  void skip_blanks() {
    while (p_ != end_ && is_blank(*p_)) ++p_;
  }
  const char* p_ = nullptr;
  const char* end_ = nullptr;
};

enum class Number { ok, missing, not_a_number, not_integer, not_finite, out_of_range };

namespace detail {

// The powers of ten a double holds exactly: 5^22 < 2^53 < 5^23.
constexpr double kExactPowersOf10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                         1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Words that writers print for NaN and infinity, C's and MSVC's ("1.#INF").
inline bool names_non_finite(std::string_view token) {
  std::string t;
  for (char c : token) t += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
  return t.rfind("nan", 0) == 0 || t.rfind("inf", 0) == 0 || t.find("#inf") != std::string::npos ||
         t.find("#ind") != std::string::npos || t.find("#qnan") != std::string::npos ||
         t.find("#snan") != std::string::npos;
}

}  // namespace detail

// Reads a decimal number ("-12", "3.5", ".5e-3") at p, advancing p past it.
// Number::not_a_number if p does not start one.
//
// Precision: the digits are gathered into an integer m and a power of ten e.
// When m < 2^53 and |e| <= 22, both m and 10^|e| are exact doubles, and one
// IEEE multiply or divide rounds m * 10^e correctly (Clinger's fast path). That
// covers the numbers model files print (up to 15 or 16 significant digits);
// anything else goes to strtod, which rounds correctly too, only slower.
inline Number scan_real(const char*& p, const char* end, double& value) {
  const char* start = p;
  const char* q = p;
  const bool negative = q != end && *q == '-';
  if (q != end && (*q == '-' || *q == '+')) ++q;
  uint64_t m = 0;
  int kept = 0, e = 0;  // significant digits in m; the value is m * 10^e
  bool any = false, lost = false;
  // 19 digits always fit in 64 bits; digits past them are dropped, and strtod
  // is asked instead.
  auto digit = [&](char c, bool fraction) {
    any = true;
    if (kept == 19) {
      lost = true;
      e += !fraction;
      return;
    }
    m = m * 10 + uint64_t(c - '0');
    kept += m != 0;  // leading zeros are not significant
    e -= fraction;
  };
  for (; q != end && is_digit(*q); ++q) digit(*q, false);
  if (q != end && *q == '.')
    for (++q; q != end && is_digit(*q); ++q) digit(*q, true);
  if (!any) return Number::not_a_number;
  if (q != end && (*q == 'e' || *q == 'E')) {  // an exponent only if digits follow
    const char* r = q + 1;
    const bool minus = r != end && *r == '-';
    if (r != end && (*r == '-' || *r == '+')) ++r;
    if (r != end && is_digit(*r)) {
      int x = 0;
      for (; r != end && is_digit(*r); ++r) x = x < 100000 ? x * 10 + (*r - '0') : x;
      e += minus ? -x : x;
      q = r;
    }
  }
  p = q;
  if (m == 0) {
    value = negative ? -0.0 : 0.0;
  } else if (!lost && m <= (uint64_t(1) << 53) && e >= -22 && e <= 22) {
    const double v = double(m);
    value = e < 0 ? v / detail::kExactPowersOf10[-e] : v * detail::kExactPowersOf10[e];
    if (negative) value = -value;
  } else {
    char buffer[64];
    std::string long_text;
    const size_t n = size_t(q - start);
    const char* text = buffer;
    if (n < sizeof buffer) {
      std::memcpy(buffer, start, n);
      buffer[n] = 0;
    } else {
      long_text.assign(start, n);
      text = long_text.c_str();
    }
    value = std::strtod(text, nullptr);
  }
  return std::isfinite(value) ? Number::ok : Number::out_of_range;
}

// Reads a decimal integer at p, advancing p past it.
inline Number scan_integer(const char*& p, const char* end, int64_t& value) {
  const char* q = p;
  const bool negative = q != end && *q == '-';
  if (q != end && (*q == '-' || *q == '+')) ++q;
  if (q == end || !is_digit(*q)) return Number::not_a_number;
  uint64_t v = 0;
  bool overflow = false;
  for (; q != end && is_digit(*q); ++q) {
    overflow |= v > (uint64_t(1) << 62) / 10;  // far beyond any count or index
    v = v * 10 + uint64_t(*q - '0');
  }
  p = q;
  if (overflow) return Number::out_of_range;
  value = negative ? -int64_t(v) : int64_t(v);
  return Number::ok;
}

// A whole token as a real number.
inline Number parse_real(std::string_view token, double& value) {
  if (token.empty()) return Number::missing;
  const char* p = token.data();
  const char* end = p + token.size();
  const Number n = scan_real(p, end, value);
  if (n == Number::ok && p == end) return n;
  if (detail::names_non_finite(token)) return Number::not_finite;
  return p == end ? n : Number::not_a_number;
}

// A whole token as an integer; "2.5" is told apart from "abc".
inline Number parse_integer(std::string_view token, int64_t& value) {
  if (token.empty()) return Number::missing;
  const char* p = token.data();
  const char* end = p + token.size();
  const Number n = scan_integer(p, end, value);
  if (n == Number::ok && p == end) return n;
  if (n == Number::out_of_range && p == end) return n;
  double real;
  const Number as_real = parse_real(token, real);
  return as_real == Number::ok ? Number::not_integer : as_real;
}

// A token as it appears in a message: quoted, shortened, control bytes escaped.
inline std::string quoted(std::string_view token) {
  std::string s = "'";
  const size_t shown = token.size() > 40 ? 37 : token.size();
  for (size_t i = 0; i < shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      s += char(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  if (shown < token.size()) s += "...";
  return s + "'";
}

// A value as a message shows it: "0.5", "1e+39", "nan".
inline std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// Why a token was refused, e.g. "not a number ('abc')".
inline std::string describe(Number n, std::string_view token) {
  switch (n) {
    case Number::ok: return "ok";
    case Number::missing: return "a number is missing";
    case Number::not_a_number: return "not a number (" + quoted(token) + ")";
    case Number::not_integer: return "not an integer (" + quoted(token) + ")";
    case Number::not_finite: return "not a finite number (" + quoted(token) + ")";
    case Number::out_of_range: return "out of range (" + quoted(token) + ")";
  }
  return "";
}

}  // namespace easel::text
