// The error of a picture against the reference (error.h).
//
// Which triangle won a pixel is read from the frame drawn in the debug view
// 'triangles', where each triangle has the colour raster::hash_color(its number):
// every variant that draws the debug views can be measured so, and the pipeline
// needs no extra buffer. The colour keeps 18 bits of the number, so two different
// triangles look alike with odds of 1 in 2^18, and a pixel may then be miscounted.
#include "reference/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "pipeline/raster/fragment.h"
#include "reference/coverage.h"

namespace easel {
namespace reference {

namespace {

void colour_figures(const Picture& ref, const uint32_t* picture, ErrorFigures& out) {
  double sum = 0, sumSquares = 0;
  int worst = 0;
  for (size_t p = 0; p < ref.color.size(); ++p)
    for (int shift = 0; shift < 24; shift += 8) {
      const int d = std::abs(int((picture[p] >> shift) & 0xff) - int((ref.color[p] >> shift) & 0xff));
      worst = std::max(worst, d);
      sum += d;
      sumSquares += double(d) * d;
    }
  const double samples = 3.0 * double(ref.color.size());
  out.maxDiff = worst;
  out.meanDiff = sum / samples;
  out.psnr = sumSquares == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / (sumSquares / samples));
}

// Of the pixels where the winners differ, those where the picture's winner also
// covers the pixel in the reference: there both triangles were in the running and
// the picture put the wrong one in front. The others are coverage moved by an
// edge (a vertex snapped one subpixel apart), not an ordering.
double depth_order_mistakes(const Picture& ref, const uint32_t* ids, const std::vector<uint8_t>& differs) {
  std::vector<uint32_t> colours;
  for (size_t p = 0; p < differs.size(); ++p)
    if (differs[p]) colours.push_back(ids[p]);
  std::sort(colours.begin(), colours.end());
  colours.erase(std::unique(colours.begin(), colours.end()), colours.end());
  std::vector<uint8_t> mistake(differs.size(), 0);
  const Frame& f = ref.frame;
  for (size_t i = 0; i < f.drawIds.size() && !colours.empty(); ++i) {
    const uint32_t c = raster::hash_color(f.drawIds[i]);
    if (!std::binary_search(colours.begin(), colours.end(), c)) continue;
    const uint32_t* v = &f.drawTris[3 * i];
    const int64_t X[3] = {f.vertices[v[0]].x, f.vertices[v[1]].x, f.vertices[v[2]].x};
    const int64_t Y[3] = {f.vertices[v[0]].y, f.vertices[v[1]].y, f.vertices[v[2]].y};
    Edges g;
    if (!setup_edges(X, Y, f.width, f.height, g)) continue;
    for_each_covered(g, [&](int x, int y, const Wide*) {
      const size_t p = size_t(y) * f.width + x;
      if (differs[p] && ids[p] == c) mistake[p] = 1;
    });
  }
  return double(std::count(mistake.begin(), mistake.end(), 1));
}

}  // namespace

void picture_error(const Picture& ref, const uint32_t* picture, const uint32_t* ids, uint32_t background,
                   ErrorFigures& out) {
  out = ErrorFigures{};
  const size_t n = ref.color.size();
  out.pixels = double(n);
  colour_figures(ref, picture, out);
  const uint32_t* covered = ids ? ids : picture;
  std::vector<uint8_t> differs(ids ? n : 0, 0);
  double coverageDiffers = 0, winnerDiffers = 0;
  for (size_t p = 0; p < n; ++p) {
    const bool mine = covered[p] != background, theirs = ref.ids[p] != kNoTriangle;
    if (mine != theirs) ++coverageDiffers;
    else if (ids && mine && ids[p] != raster::hash_color(ref.ids[p])) differs[p] = 1, ++winnerDiffers;
  }
  out.coverageDiffers = coverageDiffers;
  out.coverage = n ? coverageDiffers / double(n) : 0;
  if (!ids) return;
  out.winnerDiffers = winnerDiffers;
  out.depthOrder = winnerDiffers ? depth_order_mistakes(ref, ids, differs) : 0;
}

}  // namespace reference
}  // namespace easel
