// Image textures read over SIMD lanes: for up to kTextureLanes texture coordinates, the bilinear
// lookup of Texture::eval (repeat or clamp wrapping, the four texels gathered per channel), lane
// for lane its operations in its order: the same texel values bit for bit at every target. A
// coordinate outside the image's range under repeat wrapping is wrapped by wrapCoord itself, one
// lane at a time (its exact remainder in double precision).
#pragma once

#include <cstdint>

namespace paprsek {

class Texture;

constexpr int kTextureLanes = 16;

// Texel colours of the lanes in `lanes` of an image texture at (u[k], v[k]); the other lanes of
// r, g and b are left as they are.
void imageTexelLanes(const Texture& texture, const float u[], const float v[], std::uint32_t lanes,
                     float r[], float g[], float b[]);

}  // namespace paprsek
