// The viewer's display: a frame rendered through the pipeline and presented, with the grid's
// outline and the on-screen display; screenshots.
#include "apps/viewer/viewer.h"
#include "core/clock.h"

namespace paprsek::viewer {

void Viewer::frame(double dt) {
    int w = 0, h = 0;
    window_->size(w, h);
    if (w <= 0 || h <= 0) return;  // minimised
    width_ = w;
    height_ = h;
    if (!pipeline_)
        pipeline_ = std::make_unique<FramePipeline>(scene_, frameSetup(w, h), true, glRenderer_,
                                                    Present::Window);
    else
        pipeline_->reconfigure(frameSetup(w, h));
    if (animate_) {
        time_ += dt;
        animation_->apply(time_, *scene_);
        pipeline_->sceneChanged();
    }
    // Frames in flight: a frame shows the camera of the loop before, whose ID pass was queued
    // then, and queues the pass of the camera now (one frame of latency); the last frame of
    // --frames shows its own camera, and an animated scene draws each frame's pass in the frame
    // (the scene moves in place between frames). At rest the two cameras are one.
    const Camera now = Camera::fromDesc(camera_, w, h);
    const bool inFlight = framesInFlight() && !animate_ && !finalFrame_;
    if (chooseMode_) {
        chooseMode(now, w, h);
        queuedValid_ = false;
    }
    const bool delayed = inFlight && queuedValid_ && queued_.width == w && queued_.height == h;
    pipeline_->setCamera(delayed ? queued_ : now);
    const bool refined = refineAtRest();
    if (!refined) {
        pipeline_->render(inFlight ? &now : nullptr);
        queued_ = now;
        queuedValid_ = inFlight;
        stats_ = pipeline_->stats();
        idMs_ = pipeline_->times().idMs + pipeline_->times().readbackMs;
        traceMs_ = pipeline_->times().traceMs;
    }
    const FrameBuffers& b = pipeline_->buffers();
    const GridOptions& grid = pipeline_->setup().frame.grid;

    auto start = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const View view = kViews[view_];
    GlPresenter& presenter = *pipeline_->presenter();
    overlay_->clear();
    if (showGrid_ && grid.enabled())
        for (const GridSquare& sq : pipeline_->renderer().gridSquares()) {
            if (sq.size < 4) continue;
            const Rgb c(0.0f, 1.0f, 1.0f);
            overlay_->rect(float(sq.x), float(sq.y), float(sq.size), 1.0f, c, 0.8f);
            overlay_->rect(float(sq.x), float(sq.y), 1.0f, float(sq.size), c, 0.8f);
        }
    if (osd_) drawOsd();
    // The display goes with the frame's bytes where GL draws nothing over them (no gl fill).
    bool shown = false;
    ThreadPool* pool = &pipeline_->renderer().pool();
    if (refined)
        shown = presenter.present(refine_.mean(), noMesh_, overlay_.get(), pool);
    else if (view == View::Shaded)
        shown = presenter.present(b.color,
                                  pipeline_->glFill() ? pipeline_->renderer().gridMesh() : noMesh_,
                                  overlay_.get(), pool);
    else
        shown = presenter.present(makeViewImage(b, view, nullptr, &bounded_), noMesh_,
                                  overlay_.get(), pool);
    if (!shown) overlay_->draw(w, h);
    glFinish();
    presentMs_ = msSince(start);
}

void Viewer::drawOsd() {
    const float s = width_ >= 1000 ? 2.0f : width_ >= 600 ? 1.5f : 1.0f;
    const float lh = overlay_->lineHeight(s), pad = 6.0f;
    const Rgb text(1.0f, 1.0f, 0.25f), dim(0.0f);

    std::vector<std::string> lines;
    const GridOptions& g = pipeline_->setup().frame.grid;
    lines.push_back(std::filesystem::path(path_).filename().string() + ": " +
                    std::to_string(scene_->objects.size()) + " objects, " +
                    std::to_string(scene_->lights.size()) + " lights");
    if (g.enabled())
        lines.push_back("grid " + std::to_string(g.square) + " px squares, subdivision to " +
                        std::to_string(g.minSquare) + " px, fill " + gridFillName(g.fill));
    else
        lines.push_back("subsampling off");
    lines.push_back("frame " + fixedNumber(idMs_ + traceMs_ + presentMs_, 1) + " ms: id pass " +
                    fixedNumber(idMs_, 1) + (pipeline_->times().inFlight ? " in flight" : "") +
                    ", trace " + fixedNumber(traceMs_, 1) + ", present " +
                    fixedNumber(presentMs_, 1));
    const double mrays = traceMs_ > 0 ? double(stats_.rays.total()) / (traceMs_ * 1000.0) : 0.0;
    lines.push_back(fixedNumber(mrays, 2) + " Mrays/s, " + std::to_string(stats_.rays.total()) +
                    " rays, " + std::to_string(stats_.rays.tests) + " tests");
    if (!modeSummary_.empty())
        lines.push_back("fastest within " + fixedNumber(kModeMinPsnrDb, 0) +
                        " dB: " + modeSummary_);
    lines.push_back(std::string("primary ") + primaryModeName(pipeline_->setup().frame.primary) +
                    ", tessellation " + tessName(pipeline_->setup().tess) + ", " +
                    std::to_string(pipeline_->plan().triangles) + " triangles");
    lines.push_back(std::string("view ") + kViewNames[view_] + ", textures " +
                    (setup_.frame.trace.textures ? "on" : "off") + ", animation " +
                    (animate_ ? "on" : "off"));
    if (refineMax_ == 0)
        lines.push_back("refine at rest: off (B)");
    else if (refine_.count() == 0)
        lines.push_back("refine at rest: up to " + std::to_string(refineMax_) +
                        " samples a pixel once nothing moves (B)");
    else
        lines.push_back("refine at rest: " + std::to_string(refine_.count()) + " of " +
                        std::to_string(refineMax_) + " samples a pixel" +
                        (refine_.count() >= refineMax_ ? ", done" : "") + " (B)");
    lines.push_back("GL: " + glRenderer_);
    lines.push_back("H: help, O: hide this");
    if (help_)
        for (const char* l : helpLines()) lines.push_back(std::string("  ") + l);
    float wmax = 0.0f;
    for (const std::string& l : lines) wmax = std::max(wmax, overlay_->textWidth(l, s));
    const float panelH = float(lines.size()) * lh + 2 * pad + (error_.empty() ? 0.0f : lh);
    overlay_->rect(0.0f, 0.0f, wmax + 2 * pad, panelH, dim, 0.55f);
    float y = pad;
    for (const std::string& l : lines) {
        overlay_->text(pad, y, l, text, s);
        y += lh;
    }
    if (!error_.empty()) {
        const float ew = overlay_->textWidth(error_, s);
        overlay_->rect(0.0f, y - 2.0f, ew + 2 * pad, lh + 2.0f, dim, 0.8f);
        overlay_->text(pad, y, error_, Rgb(1.0f, 0.3f, 0.3f), s);
    }
    // Top right, over everything: the average fps.
    const std::string fps = fixedNumber(fps_, 1) + " fps";
    const float fw = overlay_->textWidth(fps, s);
    overlay_->rect(float(width_) - fw - 2 * pad, 0.0f, fw + 2 * pad, lh + pad, dim, 0.8f);
    overlay_->text(float(width_) - fw - pad, pad, fps, text, s);
}

void Viewer::screenshot(const std::string& path) {
    int w = 0, h = 0;
    window_->size(w, h);
    std::vector<std::uint8_t> rows(size_t(w) * size_t(h) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    Rgba8Image img{w, h, std::vector<std::uint8_t>(rows.size())};
    const size_t stride = size_t(w) * 4;
    for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom one
        std::copy_n(&rows[size_t(h - 1 - y) * stride], stride, &img.bytes[size_t(y) * stride]);
    for (size_t i = 3; i < img.bytes.size(); i += 4) img.bytes[i] = 255;
    writePng(path, img);
}

}  // namespace paprsek::viewer
