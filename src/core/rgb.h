// Linear RGB colour. Output images are converted to 8-bit sRGB-free (gamma 1) values, as the
// thesis's renderer did: the scene's colours are what the PNG shows.
#pragma once

#include "core/math.h"

namespace paprsek {

using Rgb = glm::vec3;

inline bool finiteRgb(const Rgb& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

}  // namespace paprsek
