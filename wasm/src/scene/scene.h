// The scene: meshes, the objects that place them, lights, material and texture;
// and the triangle list assembled from it once per change (the paper's
// PipeLineTriangleList).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"
#include "core/texture.h"
#include "pipeline/frame.h"
#include "pipeline/lighting.h"

namespace easel {

// Object space: scale, then rotate about x, then y, then z (degrees), then translate.
struct ObjectTransform {
  glm::vec3 scale{1.0f}, rotate{0.0f}, translate{0.0f};
  glm::mat4 matrix() const;
};

// World space: rotate about the world's x, y, z axes (degrees), then translate.
// Rotating here turns an object about the scene's origin, not about its own centre.
struct WorldTransform {
  glm::vec3 rotate{0.0f}, translate{0.0f};
  glm::mat4 matrix() const;
};

struct SceneObject {
  uint32_t mesh = 0;
  ObjectTransform object;
  WorldTransform world;
};

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<SceneObject> objects;
  Lights lights;  // world space
  Material material;
  Texture texture;
  std::vector<float> heightMap;  // texture-sized, for bump mapping
  uint32_t version = 0;          // bumped on every change that alters the triangle list
  uint32_t textureVersion = 0;   // bumped on every new texture

  // Replaces everything with one object showing `mesh`, centred at the origin.
  void setSingle(Mesh&& mesh);
  // The box around every object's vertices as placed in the world. A frame with the
  // near and far planes fitted asks for it; it is worked out again only when the
  // scene or a placement changed (the camera orbits a still scene).
  Bounds worldBounds() const;
  bool hasColors() const;  // every object's mesh carries vertex colours
  void touch() { ++version; }

 private:
  mutable Bounds bounds_;
  mutable uint32_t boundsVersion_ = ~0u;
  mutable std::vector<SceneObject> boundsPlaced_;  // the objects bounds_ is of
};

Lights default_lights();

// One range of the list per scene object, with its transforms for this frame.
struct ObjectRange {
  uint32_t firstVertex = 0, vertexCount = 0;
  glm::mat4 object{1.0f}, world{1.0f};
};

struct TriangleList {
  Stream<float> positions;  // object space
  Stream<float> normals;    // filled only when a stage needs kNormal
  Stream<float> colors;     // model colours, when the meshes have them
  Stream<float> uvs;        // filled only when a stage needs kUV
  Stream<float> tangents;   // filled only when a stage needs kTangent
  Stream<uint32_t> indices;
  std::vector<ObjectRange> objects;

  // Rebuilds what changed since the last call: everything when the scene's
  // version moved, otherwise only streams newly asked for. Transforms are
  // refreshed every call (they are a few matrices).
  void assemble(const Scene& scene, uint32_t streams);

  uint32_t vertexCount() const { return uint32_t(positions.size() / 3); }
  uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
  bool hasColors() const { return !colors.empty(); }

 private:
  uint32_t builtVersion_ = ~0u;
  uint32_t builtStreams_ = 0;
};

// Vertex normals averaged from the faces around each vertex, weighted by area.
// Zero-area faces add nothing; a vertex with no area around it gets (0, 0, 1).
void average_normals(const std::vector<float>& positions, const std::vector<uint32_t>& indices,
                     std::vector<float>& normals);

}  // namespace easel
