// A frame's float colours as 8-bit RGBA over SIMD lanes, rounded exactly as toRgba8
// (core/image.h) rounds them: a channel above 0 and below 1 becomes v * 255 + 0.5 truncated, 0
// at or below 0 (NaN too), 255 from 1 up; a pixel with a channel that is not finite is magenta.
// The window's presentation (gl/presenter.h) uploads these bytes, so that the window shows the
// bytes a PNG of the frame holds.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/rgb.h"

namespace paprsek {

// count pixels of `rgb` into `out`, one 32-bit word each, R in the low byte (bytes R, G, B, A in
// memory: GL_RGBA with GL_UNSIGNED_BYTE), alpha 255. The same words at every target.
void rgba8Lanes(const Rgb* rgb, std::size_t count, std::uint32_t* out);

}  // namespace paprsek
