// Text drawn into an image on the CPU (stb_easy_font's segment font, as the viewer's on-screen
// display uses it): the captions of the contact sheet.
#pragma once

#include <cstdint>
#include <string>

#include "core/image.h"

namespace paprsek {

// Draws `text` with its top-left at (x, y), each font unit `scale` pixels; clipped to the image.
void drawText(Rgba8Image& image, int x, int y, const std::string& text, int scale, std::uint8_t r,
              std::uint8_t g, std::uint8_t b);
int textWidth(const std::string& text, int scale);
int textHeight(int scale);

}  // namespace paprsek
