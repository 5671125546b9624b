// The viewer's on-screen display: text (stb_easy_font's segment font, drawn as quads) and
// rectangles (panels, grid lines), collected per frame and drawn blended in one call over
// whatever the bound framebuffer holds. Assumes a current GL 4.5 context for its whole life.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/rgb.h"

namespace paprsek {

class Overlay {
  public:
    explicit Overlay(const std::string& shaderDir = "");
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    void clear() { vertices_.clear(); }
    // Text with its top left at (x, y) window pixels; '\n' starts a new line. `scale` multiplies
    // the font's 7-pixel capitals.
    void text(float x, float y, const std::string& s, Rgb color, float scale = 2.0f);
    // Width and height of text in window pixels.
    float textWidth(const std::string& s, float scale = 2.0f) const;
    float lineHeight(float scale = 2.0f) const { return 12.0f * scale; }
    void rect(float x, float y, float w, float h, Rgb color, float alpha = 1.0f);
    // Draws everything collected over the bound framebuffer (viewport 0, 0, width, height).
    void draw(int width, int height);
    // The same blended on the CPU into an image's RGBA bytes (GL's rows: bottom first), each
    // rectangle over the pixels whose centres it holds, in the order collected, as GL's
    // src-alpha blend does (to 8-bit rounding): the window's frame made on the CPU anyway is
    // then uploaded with its display, and GL draws nothing more.
    void composite(std::uint32_t* rgba, int width, int height) const;

  private:
    struct Vertex {
        float x, y;
        float r, g, b, a;
    };
    unsigned program_ = 0, vao_ = 0, vbo_ = 0;
    int viewportLoc_ = -1;
    std::size_t capacity_ = 0;
    std::vector<Vertex> vertices_;
    std::vector<char> scratch_;  // stb_easy_font's quads
};

}  // namespace paprsek
