// The vertex and triangle loops of the reference stages, split over the frame's
// threads (core/threads.h): items [first, first + count) in runs, one a thread.
//
// Every run but the last holds a multiple of four items and so begins a multiple of
// four after `first`: each item falls in the lane of four (for_vertices, core/simd.h)
// it falls in on one thread and gets the same operations, so the stage's output has
// the bits it has on one thread. A loop too short to pay for waking a thread runs
// on the calling one.
#pragma once
#include <algorithm>
#include <cstdint>

#include "core/simd.h"
#include "core/threads.h"
#include "pipeline/frame.h"

namespace easel {

struct Run {
  uint32_t first, count;
  int index;  // 0 to runs - 1, in order
};

class Runs {
 public:
  static constexpr uint32_t kLeast = 8192;  // items a run must have, at least: ~20 µs of work

  Runs(const Frame& f, uint32_t first, uint32_t count) : first_(first), count_(count) {
    const int threads = std::min(f.options->threads, available_threads());
    parts_ = std::clamp(int(count / kLeast), 1, std::max(threads, 1));
    step_ = (count / parts_ + 3) & ~3u;
  }
  int size() const { return parts_; }
  Run operator[](int i) const {
    const uint32_t begin = std::min(count_, step_ * uint32_t(i));
    const uint32_t end = i == parts_ - 1 ? count_ : std::min(count_, step_ * uint32_t(i + 1));
    return {first_ + begin, end - begin, i};
  }
  // fn(run) for every run at once; returns when all are done.
  template <class Fn>
  void each(Fn&& fn) const {
    auto part = [&](int i) { fn((*this)[i]); };
    frame_team().run(parts_, part);
  }

 private:
  uint32_t first_, count_, step_ = 0;
  int parts_ = 1;
};

// for_vertices (core/simd.h) over [first, first + count), in runs.
template <class Body>
void for_vertices_in_runs(const Frame& f, uint32_t first, uint32_t count, Body body) {
  Runs(f, first, count).each([&](Run r) { for_vertices(r.first, r.count, body); });
}

}  // namespace easel
