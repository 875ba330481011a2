// A small JSON writer, for the inspector's answer. Numbers are written with 17
// significant digits, so that a float or a double reads back as the very value
// the pipeline held; a NaN or an infinity, which JSON cannot hold, as null.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace easel {

class Json {
 public:
  Json& object() { return open('{'); }
  Json& array() { return open('['); }
  Json& end() {
    s_ += closers_.back();
    closers_.pop_back();
    first_.pop_back();
    return *this;
  }
  // The name of the next value of an object.
  Json& key(const char* name) {
    separate();
    quoted(name);
    s_ += ':';
    keyed_ = true;
    return *this;
  }
  Json& number(double v) {
    separate();
    if (!std::isfinite(v)) {
      s_ += "null";
      return *this;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    s_ += text;
    return *this;
  }
  Json& integer(int64_t v) {
    separate();
    s_ += std::to_string(v);
    return *this;
  }
  Json& text(const char* v) {
    separate();
    quoted(v);
    return *this;
  }
  Json& boolean(bool v) {
    separate();
    s_ += v ? "true" : "false";
    return *this;
  }
  Json& null() {
    separate();
    s_ += "null";
    return *this;
  }
  template <class V>
  Json& numbers(const V& v, int n) {
    array();
    for (int i = 0; i < n; ++i) number(double(v[i]));
    return end();
  }
  const std::string& str() const { return s_; }

 private:
  Json& open(char c) {
    separate();
    s_ += c;
    closers_ += c == '{' ? '}' : ']';
    first_.push_back(true);
    return *this;
  }
  // A comma before every value of an array or key of an object but the first.
  void separate() {
    if (keyed_) {
      keyed_ = false;
      return;
    }
    if (first_.empty()) return;
    if (!first_.back()) s_ += ',';
    first_.back() = false;
  }
  void quoted(const char* v) {  // the names and texts here hold no quote or backslash
    s_ += '"';
    s_ += v;
    s_ += '"';
  }
  std::string s_, closers_;
  std::vector<bool> first_;
  bool keyed_ = false;
};

}  // namespace easel
