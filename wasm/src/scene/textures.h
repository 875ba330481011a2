// Procedural textures, so texture labs need no files.
#pragma once
#include <string>

#include "core/texture.h"

namespace easel {

// Names: checker, bricks, noise. Returns false for an unknown name.
bool make_texture(const std::string& name, int size, Texture& out);

// A height map in [0, 1] per texel (for bump mapping), from a texture's luminance.
std::vector<float> height_from_luminance(const Texture& t);

}  // namespace easel
