#include "report/raster_text.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/easy_font.h"

namespace paprsek {

void drawText(Rgba8Image& image, int x, int y, const std::string& text, int scale, std::uint8_t r,
              std::uint8_t g, std::uint8_t b) {
    std::vector<char> quads(text.size() * kEasyFontBytesPerChar + 64);
    std::string copy = text;
    const int n =
        stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, quads.data(), int(quads.size()));
    for (int q = 0; q < n; ++q) {
        const float* v = reinterpret_cast<const float*>(quads.data() + std::size_t(q) * 64);
        // The quad's corners 0 and 2 are opposite: its rectangle, in font units.
        const int x0 = x + int(std::lround(v[0] * float(scale))),
                  y0 = y + int(std::lround(v[1] * float(scale)));
        const int x1 = x + int(std::lround(v[8] * float(scale))),
                  y1 = y + int(std::lround(v[9] * float(scale)));
        for (int py = std::max(0, y0); py < std::min(image.height, y1); ++py)
            for (int px = std::max(0, x0); px < std::min(image.width, x1); ++px) {
                std::uint8_t* p =
                    &image
                         .bytes[(std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 4];
                p[0] = r;
                p[1] = g;
                p[2] = b;
                p[3] = 255;
            }
    }
}

int textWidth(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

int textHeight(int scale) {
    return 12 * scale;
}

}  // namespace paprsek
