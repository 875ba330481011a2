// The raster stage: screen-space triangles and lines to pixels.
//
// Input (see pipeline/frame.h): drawTris/drawIds in draw order, screenXY in 24.8
// fixed point (y down, row 0 at the top, pixel centres at half-integers), screenZ
// (window depth, affine in screen space), screenInvW, and the vertex streams the
// shading mode needs, indexed by screen vertex number. All coordinates lie inside
// the guard band (|x|, |y| < kGuardBandPixels), so 64-bit edge functions cannot
// overflow. Output: target.color, target.depth (when the z-buffer is on),
// target.overdraw (overdraw view), and pixelsWritten.
#pragma once
#include "pipeline/frame.h"

namespace easel {

constexpr int kSubpixelBits = 8;  // vertices snap to 1/256 pixel
constexpr int kSubpixel = 1 << kSubpixelBits;
constexpr int kGuardBandPixels = 1 << 14;

void raster_wire(Frame& f);       // f.lines, DDA line drawing
void raster_dda(Frame& f);        // scanline DDA triangles (the paper's A6)
void raster_halfspace(Frame& f);  // edge functions with the top-left rule

// After an overdraw frame: counts to a heat-map colour in target.color.
void resolve_overdraw(Frame& f);

}  // namespace easel
