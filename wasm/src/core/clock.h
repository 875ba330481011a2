#pragma once

// Milliseconds on a steady clock: the page's performance.now() in the browser
// (the frame's other rows are timed by it too), steady_clock natively.
#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#else
#include <chrono>
#endif

namespace easel {

inline double now_ms() {
#ifdef __EMSCRIPTEN__
  return emscripten_get_now();
#else
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
#endif
}

}  // namespace easel
