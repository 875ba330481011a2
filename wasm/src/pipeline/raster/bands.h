// The raster stage's bands of rows, one a thread, and where they are cut: moved from
// frame to frame so that the threads take about as long as each other. The picture
// does not depend on the cuts (fragment.h, draw_triangles), only the time does.
#pragma once
#include "core/threads.h"

namespace easel {
namespace raster {

// The rows [top, bottom) of the target that one thread draws.
struct Band {
  int top, bottom;
};

class BandCuts {
 public:
  // n bands over `height` rows: even at first, and again whenever n or the height
  // changes; as learnt from the frames before otherwise.
  void begin(int height, int n);
  Band band(int i) const { return {rows_[i], rows_[i + 1]}; }
  // The time each band took: the next frame's cuts put each band's share of the
  // work, as these times spread it over the rows, at about 1/n.
  void learn(const double* ms);

 private:
  int height_ = 0, n_ = 0;
  double cut_[kMaxThreads + 1] = {};  // where band i begins, in rows, before rounding
  int rows_[kMaxThreads + 1] = {};
  void round_cuts();
};

}  // namespace raster
}  // namespace easel
