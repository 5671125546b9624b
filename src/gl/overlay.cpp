#include "gl/overlay.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "gl/shader.h"

#include "core/easy_font.h"

namespace paprsek {

Overlay::Overlay(const std::string& shaderDir) {
    program_ = compileProgram("overlay.vert", "overlay.frag", shaderDir);
    viewportLoc_ = glGetUniformLocation(program_, "viewport");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, x)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, r)));
    glBindVertexArray(0);
}

Overlay::~Overlay() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void Overlay::rect(float x, float y, float w, float h, Rgb c, float alpha) {
    const Vertex tl{x, y, c.r, c.g, c.b, alpha}, tr{x + w, y, c.r, c.g, c.b, alpha},
        br{x + w, y + h, c.r, c.g, c.b, alpha}, bl{x, y + h, c.r, c.g, c.b, alpha};
    vertices_.insert(vertices_.end(), {tl, tr, br, tl, br, bl});
}

void Overlay::text(float x, float y, const std::string& s, Rgb c, float scale) {
    scratch_.resize(s.size() * kEasyFontBytesPerChar + 64);
    std::string copy = s;
    const int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, scratch_.data(),
                                          int(scratch_.size()));
    for (int q = 0; q < quads; ++q) {
        const float* v = reinterpret_cast<const float*>(scratch_.data() + size_t(q) * 64);
        // Vertices 0..3 of the quad, 4 floats apart.
        const float x0 = x + v[0] * scale, y0 = y + v[1] * scale;
        const float x1 = x + v[8] * scale, y1 = y + v[9] * scale;
        rect(x0, y0, x1 - x0, y1 - y0, c, 1.0f);
    }
}

float Overlay::textWidth(const std::string& s, float scale) const {
    std::string copy = s;
    return float(stb_easy_font_width(copy.data())) * scale;
}

void Overlay::draw(int width, int height) {
    if (vertices_.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const std::size_t bytes = vertices_.size() * sizeof(Vertex);
    if (bytes > capacity_) {
        capacity_ = std::max(bytes, 2 * capacity_);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), vertices_.data());
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(program_);
    glUniform2f(viewportLoc_, float(width), float(height));
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_.size()));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

void Overlay::composite(std::uint32_t* rgba, int width, int height) const {
    // rect() collects six vertices a rectangle: top left first, bottom right third.
    for (std::size_t q = 0; q + 6 <= vertices_.size(); q += 6) {
        const Vertex& tl = vertices_[q];
        const Vertex& br = vertices_[q + 2];
        // The pixels whose centres lie in [x0, x1) x [y0, y1) (window pixels, y down).
        const int x0 = std::max(0, int(std::ceil(tl.x - 0.5f)));
        const int x1 = std::min(width, int(std::ceil(br.x - 0.5f)));
        const int y0 = std::max(0, int(std::ceil(tl.y - 0.5f)));
        const int y1 = std::min(height, int(std::ceil(br.y - 0.5f)));
        if (x0 >= x1 || y0 >= y1) continue;
        // In 8.8 fixed point, per channel: out = src * a + dst * (1 - a), rounded; alpha stays
        // 255. R and B (the even bytes) and G go through one multiply each, two channels a
        // word; an opaque rectangle (the text) is a fill.
        const float a = std::clamp(tl.a, 0.0f, 1.0f);
        // Each term rounded, within one step of the exact blend; a channel's sum is held below
        // 2^16 (dst * keep + add <= 255 * keep + add), so that it never carries into its
        // neighbour.
        const std::uint32_t keep = std::uint32_t((1.0f - a) * 256.0f + 0.5f);
        auto scaled = [&](float c, float by) {
            const std::uint32_t t =
                std::uint32_t(std::clamp(c, 0.0f, 1.0f) * by * 255.0f * 256.0f + 0.5f) + 128u;
            return std::min(t, 65535u - 255u * keep);
        };
        const std::uint32_t opaque = 0xff000000u | std::uint32_t(scaled(tl.r, 1.0f) >> 8) |
                                     std::uint32_t(scaled(tl.g, 1.0f) >> 8) << 8 |
                                     std::uint32_t(scaled(tl.b, 1.0f) >> 8) << 16;
        const std::uint32_t addRB = scaled(tl.r, a) | scaled(tl.b, a) << 16;
        const std::uint32_t addG = scaled(tl.g, a);
        for (int y = y0; y < y1; ++y) {
            std::uint32_t* row =
                rgba + std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x0);
            const int n = x1 - x0;
            if (a >= 1.0f) {
                std::fill(row, row + n, opaque);
                continue;
            }
            for (int i = 0; i < n; ++i) {
                const std::uint32_t d = row[i];
                const std::uint32_t rb = ((d & 0x00ff00ffu) * keep + addRB) >> 8 & 0x00ff00ffu;
                const std::uint32_t g = (((d >> 8) & 0xffu) * keep + addG) >> 8 & 0xffu;
                row[i] = 0xff000000u | rb | g << 8;
            }
        }
    }
}

}  // namespace paprsek
