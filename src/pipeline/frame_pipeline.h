// FramePipeline: one frame's sequence, the same for every subcommand that renders (render, view,
// sweep, bench): the proxy plan, the ID pass and its readback (GL, or the CPU where no context
// can be made), the trace (FrameRenderer: primary modes and the adaptive grid), the GL
// composition of the grid's interpolated squares, and the frame's timings. Each subcommand keeps
// only what is its own: output files, the window, rows, measurements.
#pragma once

#include <memory>
#include <string>

#include "frame/frame_renderer.h"
#include "frame/id_buffer.h"
#include "pipeline/frame_settings.h"
#include "platform/gl_context.h"

namespace paprsek {

class GlPresenter;
class RayQueries;

// The phases of the last frame, in milliseconds.
//
// With frames in flight (render(next)) the ID pass that a frame uses was drawn while the frame
// before it traced, and the frame queues the next one's: its idMs is then what the pass cost
// this frame's caller -- the next pass's plan and submission and the wait for this one's -- and
// the phases still add up to the frame's time.
struct FrameTimes {
    double idMs = 0.0;        // the ID pass: its proxy plan and its draw (or the CPU ID source)
    double readbackMs = 0.0;  // the ID buffer's readback
    double traceMs = 0.0;     // FrameRenderer: primary rays, shading, the grid
    double presentMs = 0.0;   // the gl fill's upload, draw and readback
    bool inFlight = false;    // this frame's ID pass was queued during the frame before
    double total() const { return idMs + readbackMs + traceMs + presentMs; }
};

// Where the frame goes: read back from GL (headless), or drawn by the caller into its window
// through presenter() (the viewer).
enum class Present : std::uint8_t { Compose, Window };

// The scene with the command line's camera (itself when the setup changes no camera).
std::shared_ptr<const Scene> withCamera(std::shared_ptr<const Scene> scene, const FrameSetup& setup,
                                        const std::string& command);

// Does a frame of this setup run the ID pass? `check` asks for the buffer whatever the mode.
bool needsIdPass(const FrameSetup& setup, bool check = false);
// A headless context where the setup needs GL (the ID pass or the gl fill), else nullptr. A
// forced backend that fails, or an explicit --fill gl without a context, is an error; auto
// falls back to the CPU, saying so on stderr.
std::unique_ptr<GlContext> openHeadlessContext(const FrameSetup& setup, bool check = false);
// The named headless backend; with `required` non-empty auto's failure is an error that names it.
std::unique_ptr<GlContext> makeHeadlessContext(const std::string& backend,
                                               const std::string& required = "");

class FramePipeline {
  public:
    // `gl`: a context is current for the pipeline's whole life (headless, or the viewer's
    // window). Without one the ID pass runs on the CPU and the grid fills on the CPU. `glName`
    // names the context in summaries. `check` runs the ID pass in every mode.
    FramePipeline(std::shared_ptr<const Scene> scene, const FrameSetup& setup, bool gl,
                  std::string glName = "", Present present = Present::Compose, bool check = false);
    ~FramePipeline();
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    // The camera of the next frames (the scene's at the frame's size until set).
    void setCamera(const Camera& camera);
    const Camera& camera() const { return camera_; }
    // Proxies, ID pass, trace and (headless) composition of one frame.
    //
    // Frames in flight: with `next` (the camera of the frame to come, and the scene as it is
    // now), the next frame's ID pass is planned and queued before this frame's trace, where the
    // ID source can run it meanwhile (GL: IdSource::overlaps); the next render() uses it if its
    // camera is still `next` and neither the scene nor the setup changed in between, and draws
    // its own pass otherwise. The frame is the same either way; on a GPU the pass then costs
    // the trace nothing, on llvmpipe its threads share the tracer's cores.
    void render(const Camera* next = nullptr);

    // Between frames: the setup changed (the viewer's keys, a resize). The grid alone changes in
    // place; anything else of the frame builds a new FrameRenderer; GL objects are kept.
    void reconfigure(const FrameSetup& setup);
    // The scene's objects moved (animation); a pass queued for the next frame drew them before.
    void sceneChanged() {
        dropQueued();
        renderer_->sceneChanged();
    }
    // Another scene (the viewer's reload): GL objects keyed by its meshes start afresh.
    void setScene(std::shared_ptr<const Scene> scene);

    const FrameSetup& setup() const { return setup_; }
    FrameRenderer& renderer() { return *renderer_; }
    const FrameRenderer& renderer() const { return *renderer_; }
    const FrameBuffers& buffers() const { return renderer_->buffers(); }
    const FrameStats& stats() const { return renderer_->stats(); }
    const FrameTimes& times() const { return times_; }
    // The shaded frame: GL's composition with the gl fill (headless), else the CPU's image.
    const Image& image() const;
    // The ID buffer and the plan it was drawn from; hasIds: the last frame ran the ID pass.
    bool hasIds() const { return idPassRan_; }
    const IdBuffer& ids() const { return ids_; }
    const ProxyPlan& plan() const { return plan_; }
    // "egl (device)", "osmesa", "cpu", or "" without an ID pass.
    const std::string& idSourceName() const { return idSourceName_; }
    // The gl fill is in use (its squares are GL's to draw).
    bool glFill() const;
    GlPresenter* presenter() { return presenter_.get(); }

  private:
    void buildRenderer();
    void buildGl();
    // Collects a queued pass and forgets it (the scene, the setup or the source changed).
    void dropQueued();

    std::shared_ptr<const Scene> scene_;
    FrameSetup setup_;
    bool gl_;
    std::string glName_;
    Present present_;
    bool check_;
    Camera camera_;
    std::unique_ptr<RayQueries> queries_;  // the Embree peer, where asked for
    std::unique_ptr<FrameRenderer> renderer_;
    std::unique_ptr<IdSource> idSource_;
    std::string idSourceName_;
    std::unique_ptr<GlPresenter> presenter_;
    IdBuffer ids_;
    ProxyPlan plan_;
    // The pass queued for the next frame: its camera, its plan and the plan's time.
    bool queued_ = false;
    Camera queuedCamera_;
    ProxyPlan queuedPlan_;
    IdBuffer dropped_;  // where a dropped pass is collected to (kept: no allocation a drop)
    Image composed_;
    FrameTimes times_;
    bool idPassRan_ = false;
};

}  // namespace paprsek
