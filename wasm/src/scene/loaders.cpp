#include "scene/loaders.h"
namespace easel {
bool load_model(const uint8_t*, size_t, Mesh&, LoadError& e) { e.message = "PLACEHOLDER"; return false; }
}
