#include "gl/overlay.h"

#include <glad/gl.h>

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

}  // namespace paprsek
