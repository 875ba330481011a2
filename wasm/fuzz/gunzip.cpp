// Fuzz target: core/inflate.cpp against zlib, differentially. Every input is read
// twice by each side: as a gzip file (easel::gunzip, and zlib member by member
// under the same rules, zlib_gzip.h) and as a raw DEFLATE stream (easel::inflate,
// and zlib with no wrapper). Where both accept, the bytes out, and for the raw
// stream the bytes read, must be the same; where one refuses, so must the other.
// A refusal must say why.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/inflate.h"
#include "fuzz.h"
#include "zlib_gzip.h"

namespace {

// Less than the loaders' limit, so that inputs of a few kilobytes reach it (DEFLATE
// expands at most 1032 times) and the refusal of a longer output is compared too.
constexpr size_t kCap = size_t(1) << 20;

std::string verdict(bool ok, const std::string& error) { return ok ? "accepts" : "refuses (" + error + ")"; }

void same_outcome(const char* what, bool ours, const std::string& error, bool zlib) {
  FUZZ_REQUIRE(ours == zlib, std::string(what) + ": ours " + verdict(ours, error) + ", zlib " + verdict(zlib, ""));
  FUZZ_REQUIRE(ours || !error.empty(), std::string(what) + ": refused with no message");
}

void same_bytes(const char* what, const std::vector<uint8_t>& ours, const std::vector<uint8_t>& zlib) {
  FUZZ_REQUIRE(ours == zlib, std::string(what) + ": ours inflates to " + std::to_string(ours.size()) +
                                 " bytes, zlib to " + std::to_string(zlib.size()) + ", and they differ");
}

void compare_gunzip(const uint8_t* data, size_t size) {
  std::vector<uint8_t> ours, zlib;
  std::string error;
  const bool ok = easel::gunzip(data, size, kCap, ours, error);
  same_outcome("gzip", ok, error, fuzz::zlib_gunzip(data, size, kCap, zlib));
  if (ok) same_bytes("gzip", ours, zlib);
}

void compare_inflate(const uint8_t* data, size_t size) {
  std::vector<uint8_t> ours, zlib;
  std::string error;
  size_t ours_read = 0, zlib_read = 0;
  const bool ok = easel::inflate(data, size, kCap, ours, ours_read, error);
  same_outcome("raw DEFLATE", ok, error, fuzz::zlib_inflate(data, size, fuzz::kRawDeflate, kCap, zlib, zlib_read));
  if (!ok) return;
  same_bytes("raw DEFLATE", ours, zlib);
  FUZZ_REQUIRE(ours_read == zlib_read,
               "raw DEFLATE: ours reads " + std::to_string(ours_read) + " bytes, zlib " + std::to_string(zlib_read));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  compare_gunzip(data, size);
  compare_inflate(data, size);
  return 0;
}
