// What the fuzz targets share: sanitizer settings that make every report a
// finding, and FUZZ_REQUIRE, which stops the run with a message when a property a
// target asserts does not hold. Each target is one .cpp that includes this header
// (built by `make -C wasm fuzz`, run by scripts/fuzz.mjs), so the definitions
// below are in each program once.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" {
// UndefinedBehaviorSanitizer goes on after a report by default, and libFuzzer would
// never see it: halt at the first, so that the input is saved as a crash.
__attribute__((used)) const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
}

namespace fuzz {

// A violated property: the message on stderr, then abort(), which libFuzzer
// records as a crash and saves the input for.
[[noreturn]] inline void violated(const char* file, int line, const char* condition, const std::string& what) {
  std::fprintf(stderr, "\n%s:%d: fuzz property violated: %s\n  (%s)\n", file, line, what.c_str(), condition);
  std::abort();
}

}  // namespace fuzz

// The message is built only when the property fails.
#define FUZZ_REQUIRE(condition, message)                                         \
  do {                                                                           \
    if (!(condition)) fuzz::violated(__FILE__, __LINE__, #condition, (message)); \
  } while (0)
