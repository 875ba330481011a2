#include "scene/textures.h"
namespace easel {
bool make_texture(const std::string&, int, Texture&) { return false; }  // PLACEHOLDER, being written
std::vector<float> height_from_luminance(const Texture&) { return {}; }
}
