#include "scene/shapes.h"
namespace easel {
bool make_shape(const std::string&, int, Mesh&) { return false; }  // PLACEHOLDER, being written
Mesh make_teapot(int) { return {}; }
}
