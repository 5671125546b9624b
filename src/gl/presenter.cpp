#include "gl/presenter.h"

#include <glad/gl.h>

#include <chrono>
#include <cstddef>

#include "core/clock.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "gl/overlay.h"
#include "gl/shader.h"
#include "lanes/image_lanes.h"

namespace paprsek {

namespace {

using Clock = std::chrono::steady_clock;

GLuint makeTexture(int width, int height, const Rgb* texels, GLint filter, GLint wrap) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGB32F, width, height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // Row 0 of the image (its top) becomes t = 0, as the CPU's texture lookup reads it.
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGB, GL_FLOAT, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    return t;
}

}  // namespace

GlPresenter::GlPresenter(const std::string& shaderDir) {
    blit_ = compileProgram("blit.vert", "blit.frag", shaderDir);
    blitHeightLoc_ = glGetUniformLocation(blit_, "imageHeight");
    try {
        grid_ = compileProgram("grid.vert", "grid.frag", shaderDir);
    } catch (...) {
        glDeleteProgram(blit_);
        throw;
    }
    viewportLoc_ = glGetUniformLocation(grid_, "viewport");
    uvScaleLoc_ = glGetUniformLocation(grid_, "uvScale");
    reflUvScaleLoc_ = glGetUniformLocation(grid_, "reflUvScale");

    glGenVertexArrays(1, &emptyVao_);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const GLsizei stride = sizeof(GridVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(GridVertex, x)));
    // The terms: mod, add, reflMod, uvq, reflUvq (3 floats each).
    const int sizes[5] = {3, 3, 3, 3, 3};
    std::size_t offset = offsetof(GridVertex, terms);
    for (int a = 0; a < 5; ++a) {
        glEnableVertexAttribArray(GLuint(a + 1));
        glVertexAttribPointer(GLuint(a + 1), sizes[a], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(offset));
        offset += sizeof(float) * std::size_t(sizes[a]);
    }
    glBindVertexArray(0);

    const Rgb white(1.0f);
    white_.name = makeTexture(1, 1, &white, GL_NEAREST, GL_REPEAT);
    glGenFramebuffers(1, &fbo_);
}

GlPresenter::~GlPresenter() {
    releaseTextures();
    glDeleteTextures(1, &white_.name);
    if (image_) glDeleteTextures(1, &image_);
    if (byteImage_) glDeleteTextures(1, &byteImage_);
    if (byteFbo_) glDeleteFramebuffers(1, &byteFbo_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteVertexArrays(1, &emptyVao_);
    glDeleteProgram(grid_);
    glDeleteProgram(blit_);
}

void GlPresenter::releaseTextures() {
    for (Tex& t : textures_)
        if (t.name) glDeleteTextures(1, &t.name);
    textures_.clear();
}

void GlPresenter::setScene(const Scene& scene) {
    releaseTextures();
    textures_.resize(scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& t = scene.textures[i];
        if (t.kind() == TextureKind::Image) {
            textures_[i].name =
                makeTexture(t.image().width(), t.image().height(), t.image().pixels().data(),
                            GL_LINEAR, t.clamp() ? GL_CLAMP_TO_EDGE : GL_REPEAT);
        } else if (t.kind() == TextureKind::Checker) {
            // Texel (i, j) holds colour A where i + j is even: floor(2 * uv * scale / 2) is the
            // checker's square index.
            const Rgb texels[4] = {t.colorA(), t.colorB(), t.colorB(), t.colorA()};
            textures_[i].name = makeTexture(2, 2, texels, GL_NEAREST, GL_REPEAT);
            textures_[i].uvScale = 0.5f * t.scale();
        }
    }
}

const GlPresenter::Tex& GlPresenter::textureFor(int index) const {
    if (index < 0 || size_t(index) >= textures_.size() || textures_[size_t(index)].name == 0)
        return white_;
    return textures_[size_t(index)];
}

void GlPresenter::resizeTargets(int width, int height) {
    if (width == width_ && height == height_) return;
    if (image_) glDeleteTextures(1, &image_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    glGenTextures(1, &image_);
    glBindTexture(GL_TEXTURE_2D, image_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGB32F, width, height);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("GL: the presenter's framebuffer (RGBA32F) is incomplete");
    width_ = width;
    height_ = height;
    readback_.assign(size_t(width) * size_t(height) * 4, 0.0f);
}

void GlPresenter::draw(const Image& cpu, const GridMesh& mesh) {
    const int w = cpu.width(), h = cpu.height();
    auto start = Clock::now();
    resizeTargets(w, h);
    glBindTexture(GL_TEXTURE_2D, image_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGB, GL_FLOAT, cpu.pixels().data());
    uploadMesh(mesh);
    stats_.uploadMs = msSince(start);

    start = Clock::now();
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glUseProgram(blit_);
    glUniform1i(blitHeightLoc_, h);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, image_);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    drawSquares(mesh, w, h);
    glFinish();
    stats_.drawMs = msSince(start);
    stats_.quads = mesh.quads();
}

void GlPresenter::uploadMesh(const GridMesh& mesh) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const std::size_t bytes = mesh.vertices.size() * sizeof(GridVertex);
    if (bytes > vboCapacity_) {
        vboCapacity_ = std::max(bytes, vboCapacity_ * 2);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vboCapacity_), nullptr, GL_STREAM_DRAW);
    }
    if (bytes) glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), mesh.vertices.data());
}

// The grid's interpolated squares over what the framebuffer holds (viewport at 0, 0, w x h).
void GlPresenter::drawSquares(const GridMesh& mesh, int w, int h) {
    if (mesh.batches.empty()) return;
    glUseProgram(grid_);
    glUniform2f(viewportLoc_, float(w), float(h));
    glBindVertexArray(vao_);
    for (const GridBatch& b : mesh.batches) {
        const Tex& t0 = textureFor(b.texture);
        const Tex& t1 = textureFor(b.reflTexture);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, t0.name);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, t1.name);
        glUniform1f(uvScaleLoc_, t0.uvScale);
        glUniform1f(reflUvScaleLoc_, t1.uvScale);
        glDrawArrays(GL_TRIANGLES, GLint(b.first), GLsizei(b.count));
    }
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(0);
}

void GlPresenter::resizeBytes(int width, int height) {
    if (width == byteWidth_ && height == byteHeight_) return;
    if (byteImage_) glDeleteTextures(1, &byteImage_);
    if (!byteFbo_) glGenFramebuffers(1, &byteFbo_);
    glGenTextures(1, &byteImage_);
    glBindTexture(GL_TEXTURE_2D, byteImage_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, height);
    GLint drawn = 0, read = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, byteFbo_);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, byteImage_, 0);
    const bool complete = glCheckFramebufferStatus(GL_READ_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawn));
    if (!complete) throw Error("GL: the presenter's byte framebuffer (RGBA8) is incomplete");
    byteWidth_ = width;
    byteHeight_ = height;
    bytes_.assign(size_t(width) * size_t(height), 0u);
}

bool GlPresenter::present(const Image& cpu, const GridMesh& mesh, const Overlay* overlay,
                          ThreadPool* pool) {
    const int w = cpu.width(), h = cpu.height();
    auto start = Clock::now();
    resizeBytes(w, h);
    // GL's row 0 is the bottom one.
    const Rgb* px = cpu.pixels().data();
    auto rows = [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            rgba8Lanes(px + size_t(h - 1 - y) * size_t(w), size_t(w),
                       &bytes_[size_t(y) * size_t(w)]);
    };
    constexpr int kBand = 32;  // rows a task
    if (pool && pool->size() > 1 && h > kBand)
        pool->run(size_t((h + kBand - 1) / kBand), [&](std::size_t band, unsigned) {
            rows(int(band) * kBand, std::min(h, int(band + 1) * kBand));
        });
    else
        rows(0, h);
    const bool composited = overlay && mesh.batches.empty();
    if (composited) overlay->composite(bytes_.data(), w, h);
    glBindTexture(GL_TEXTURE_2D, byteImage_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes_.data());
    uploadMesh(mesh);
    stats_.uploadMs = msSince(start);

    start = Clock::now();
    GLint read = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, byteFbo_);
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    drawSquares(mesh, w, h);
    stats_.drawMs = msSince(start);  // submitted; the caller waits for GL
    stats_.quads = mesh.quads();
    return composited;
}

void GlPresenter::compose(const Image& cpu, const GridMesh& mesh, Image& out) {
    const int w = cpu.width(), h = cpu.height();
    resizeTargets(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    draw(cpu, mesh);
    auto start = Clock::now();
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, readback_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (out.width() != w || out.height() != h) out = Image(w, h);
    // GL's row 0 is the bottom one.
    for (int y = 0; y < h; ++y) {
        const float* src = &readback_[size_t(h - 1 - y) * size_t(w) * 4];
        for (int x = 0; x < w; ++x) out.at(x, y) = Rgb(src[4 * x], src[4 * x + 1], src[4 * x + 2]);
    }
    stats_.readbackMs = msSince(start);
}

}  // namespace paprsek
