// The error of a picture against the reference picture of the same frame.
#pragma once
#include <cstdint>

#include "reference/reference.h"

namespace easel {
namespace reference {

struct ErrorFigures {
  double coverage = 0;         // share of pixels covered in one picture and not in the other
  double maxDiff = 0;          // largest difference of one channel (r, g or b), 0..255
  double meanDiff = 0;         // mean absolute difference over every pixel's r, g and b
  double psnr = 0;             // 10 log10(255^2 / mean squared difference), dB; +inf when equal
  double depthOrder = -1;      // pixels both cover where the picture kept a triangle that
                               // also covers the pixel in the reference but lies behind
                               // (or ties later); -1 when no triangle picture was given
  double winnerDiffers = -1;   // pixels both cover, won by different triangles: the depth-
                               // order mistakes plus edges that snapped differently
  double coverageDiffers = 0;  // the pixel count behind `coverage`
  double pixels = 0;
};

// `picture`: the RGBA8 frame to measure (the reference's size). `ids`: the same frame
// drawn with debug 'triangles' (each triangle in raster::hash_color of its number),
// or null. A pixel is covered where `ids` (else `picture`) is not `background`.
void picture_error(const Picture& ref, const uint32_t* picture, const uint32_t* ids, uint32_t background,
                   ErrorFigures& out);

}  // namespace reference
}  // namespace easel
