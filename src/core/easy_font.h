// stb_easy_font (the segment font of the viewer's on-screen display and of the sweep's contact
// sheet) behind the pragmas it needs: it is header-only and not written for -Wall -Wextra.
// It writes 4 vertices of 16 bytes (x, y, z, rgba8) a quad, up to 11 quads (704 bytes) a
// character ("X"); given less room it drops the end of the text.
#pragma once

#include <cstddef>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wconversion"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace paprsek {
constexpr std::size_t kEasyFontBytesPerChar = 704;
}  // namespace paprsek
