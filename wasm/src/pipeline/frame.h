// The frame: every stream one flat array, passed whole from stage to stage.
//
// Vertex streams hold V entries (the assembled triangle list's vertices), then the
// screen stage appends the vertices that clipping creates, so every vertex stream
// that the raster stage reads is indexed by the same vertex number. Triangle
// streams are indexed by triangle number in the assembled list.
//
// Streams a frame does not need stay empty: a std::vector keeps its capacity when
// it shrinks, so a steady scene allocates nothing per frame (house rule 1).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/framebuffer.h"
#include "core/texture.h"
#include "pipeline/lighting.h"
#include "pipeline/options.h"

namespace easel {

template <class T>
using Stream = std::vector<T>;

struct TriangleList;

// A copy of `from` when a stage needs it, kept in `to`'s capacity; freed otherwise.
template <class T>
void copy_stream(Stream<T>& to, const Stream<T>& from, bool needed) {
  if (needed && !from.empty()) to.assign(from.begin(), from.end());
  else Stream<T>().swap(to);
}

// A stream's first entry, or null when it has none.
template <class T>
const T* data_or_null(const std::vector<T>& s) {
  return s.empty() ? nullptr : s.data();
}

// Sizes a stream to n entries when a stage needs it, keeping its capacity; frees it
// when none does, so the heap holds only the streams the scene needs.
template <class T>
T* fit_stream(Stream<T>& s, size_t n, bool needed) {
  if (!needed) {
    Stream<T>().swap(s);
    return nullptr;
  }
  s.resize(n);
  return s.data();
}

struct Frame {
  const TriangleList* list = nullptr;  // the scene's triangles, in object space
  const Options* options = nullptr;
  uint32_t streams = 0;  // StreamBit set the active stages need

  // Vertex streams (3 floats per vertex unless noted), from the list: the object
  // stage (or the one model-view pass) transforms the list's into them, world and
  // view transform them in place, screen appends clip vertices. A page's stage that
  // reads them first finds the list's copied in (Pipeline::frame).
  Stream<float> position;  // object, then world, then view space
  Stream<float> normal;    // unit normals, same spaces     (kNormal)
  Stream<float> color;     // lit r g b per vertex           (kColor, Gouraud/textured)
  Stream<float> uv;        // 2 floats per vertex            (kUV)
  Stream<float> tangent;   // unit tangents, view space      (kTangent)

  // Triangle streams.
  Stream<float> faceColor;    // lit r g b per triangle (flat shading, 3 per triangle)
  Stream<uint32_t> visible;   // triangles kept by culling, in draw order (view stage)
  Stream<uint64_t> sortKeys;  // painter's algorithm: depth key and triangle, per visible triangle

  // Screen stage output, per screen vertex (V plus clip vertices).
  Stream<int32_t> screenXY;   // x y in 24.8 fixed point pixels: snapped to 1/256
  Stream<float> screenZ;      // window depth in [0, 1]
  Stream<float> screenInvW;   // 1/w_clip, for perspective-correct interpolation
  Stream<uint32_t> drawTris;  // 3 screen vertex numbers per triangle to raster, in order
  Stream<uint32_t> drawIds;   // the list triangle each drawn triangle came from
  Stream<float> lines;        // wireframe: x0 y0 z0 x1 y1 z1 per segment, clipped to the viewport (raster)
  Stream<uint16_t> outcodes;  // the screen stage's own: clip outcodes per list vertex

  // Per-frame constants, set before the first stage (pipeline/camera.h).
  glm::mat4 viewMatrix{1.0f};
  glm::mat4 projMatrix{1.0f};
  // Reversed depth under perspective, scale / w - offset (camera.cpp: why not from
  // projMatrix).
  float reversedScale = 0, reversedOffset = 0;
  Lights lights;  // in view space
  Material material;
  const Texture* texture = nullptr;  // null when the scene has none
  const float* heightMap = nullptr;  // texture-sized heights in [0, 1], for bump

  Framebuffer target;

  // Frame statistics.
  uint32_t trianglesIn = 0, trianglesDrawn = 0;
  uint64_t pixelsWritten = 0;
  int threads = 1;  // how many the raster stage drew on

  uint32_t vertexCount() const { return uint32_t(position.size() / 3); }
};

}  // namespace easel
