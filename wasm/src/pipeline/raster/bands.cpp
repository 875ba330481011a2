#include "pipeline/raster/bands.h"

#include <algorithm>
#include <cmath>

namespace easel {
namespace raster {

void BandCuts::begin(int height, int n) {
  if (height == height_ && n == n_) return;
  height_ = height, n_ = n;
  for (int i = 0; i <= n; ++i) cut_[i] = double(height) * i / n;
  round_cuts();
}

// Whole rows, each band at least one (there are at least n rows: draw_triangles).
void BandCuts::round_cuts() {
  rows_[0] = 0, rows_[n_] = height_;
  for (int i = 1; i < n_; ++i) rows_[i] = std::clamp(int(std::lround(cut_[i])), rows_[i - 1] + 1, height_ - (n_ - i));
}

// The work is taken as spread evenly over each band's rows, at ms / rows; the new
// cut k is where that density sums to k / n of the frame's. Half the step is taken,
// so that a frame that differs from the last (a model turning) does not make the
// cuts swing.
void BandCuts::learn(const double* ms) {
  double total = 0;
  for (int i = 0; i < n_; ++i) total += ms[i];
  if (!(total > 0)) return;
  double next[kMaxThreads + 1];
  next[0] = 0, next[n_] = height_;
  int band = 0;
  double before = 0;  // the time of the bands above `band`
  for (int k = 1; k < n_; ++k) {
    const double goal = total * k / n_;
    while (band < n_ - 1 && before + ms[band] < goal) before += ms[band++];
    const int top = rows_[band], rows = rows_[band + 1] - top;
    const double share = ms[band] > 0 ? (goal - before) / ms[band] : 0.5;
    next[k] = top + std::clamp(share, 0.0, 1.0) * rows;
  }
  for (int k = 1; k < n_; ++k) cut_[k] = 0.5 * (cut_[k] + next[k]);
  round_cuts();
}

}  // namespace raster
}  // namespace easel
