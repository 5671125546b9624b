// The presenter (thesis 3.2.2.1): composes a frame in GL from the CPU's traced pixels and the
// adaptive grid's interpolated squares, which GL draws as Gouraud-shaded, textured triangles
// (the reflected surface's texture on a second unit). The window draws into its default
// framebuffer; headless rendering composes into a float framebuffer and reads it back, so
// both outputs come from the same draw. Assumes a current GL 4.5 context for its whole life.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "frame/adaptive_grid.h"
#include "scene/scene.h"

namespace paprsek {

class Overlay;
class ThreadPool;

struct PresentStats {
    double uploadMs = 0.0;    // the CPU image and the grid's vertices
    double drawMs = 0.0;      // until GL has finished
    double readbackMs = 0.0;  // compose() only
    std::size_t quads = 0;
};

class GlPresenter {
  public:
    explicit GlPresenter(const std::string& shaderDir = "");
    ~GlPresenter();
    GlPresenter(const GlPresenter&) = delete;
    GlPresenter& operator=(const GlPresenter&) = delete;

    // Uploads the scene's uv textures (bitmaps with their filtering and wrapping; a checker
    // as a 2x2 texture read with nearest filtering). Call again when the scene changes.
    void setScene(const Scene& scene);
    // Draws into the bound framebuffer (viewport at 0, 0, image size): the CPU image, then the
    // grid's squares over it.
    void draw(const Image& cpu, const GridMesh& mesh);
    // The same into a window's 8-bit framebuffer (bound): the CPU image rounded to bytes on the
    // CPU as a PNG of it is (lanes/image_lanes.h), uploaded as bytes and copied, not drawn, to
    // the framebuffer; then the grid's squares. With no squares to draw, `overlay` (if given) is
    // blended into the bytes on the CPU before they go (Overlay::composite), and true says so;
    // else the caller draws it. The caller waits for GL.
    // With a pool, the rows are converted on its threads (the tracer's, idle between frames).
    bool present(const Image& cpu, const GridMesh& mesh, const Overlay* overlay = nullptr,
                 ThreadPool* pool = nullptr);
    // Draws into the presenter's own RGBA32F framebuffer and reads it back, row 0 at the top.
    void compose(const Image& cpu, const GridMesh& mesh, Image& out);
    const PresentStats& stats() const { return stats_; }

  private:
    struct Tex {
        unsigned name = 0;
        float uvScale = 1.0f;
    };
    const Tex& textureFor(int index) const;
    void resizeTargets(int width, int height);
    void resizeBytes(int width, int height);
    void uploadMesh(const GridMesh& mesh);
    void drawSquares(const GridMesh& mesh, int width, int height);
    void releaseTextures();

    unsigned blit_ = 0, grid_ = 0;
    int blitHeightLoc_ = -1, viewportLoc_ = -1, uvScaleLoc_ = -1, reflUvScaleLoc_ = -1;
    unsigned emptyVao_ = 0, vao_ = 0, vbo_ = 0;
    std::size_t vboCapacity_ = 0;
    unsigned image_ = 0;  // the CPU image
    unsigned fbo_ = 0, colour_ = 0;
    int width_ = 0, height_ = 0;
    Tex white_;
    std::vector<Tex> textures_;  // per scene texture; name 0 where it is not a uv texture
    std::vector<float> readback_;
    // present(): the image as RGBA bytes, bottom row first, its texture and a read framebuffer.
    std::vector<std::uint32_t> bytes_;
    unsigned byteImage_ = 0, byteFbo_ = 0;
    int byteWidth_ = 0, byteHeight_ = 0;
    PresentStats stats_;
};

}  // namespace paprsek
