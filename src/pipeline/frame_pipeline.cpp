#include "pipeline/frame_pipeline.h"

#include <chrono>
#include <cstdio>

#include "core/clock.h"
#include "core/error.h"
#include "frame/cpu_id_source.h"
#include "gl/gl_id_source.h"
#include "gl/presenter.h"
#include "lanes/simd.h"
#include "platform/gl_context.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include "peer/embree_queries.h"
#endif

namespace paprsek {

std::shared_ptr<const Scene> withCamera(std::shared_ptr<const Scene> scene, const FrameSetup& setup,
                                        const std::string& command) {
    if (!setup.camera.any()) return scene;
    auto edited = std::make_shared<Scene>(*scene);
    applyCamera(setup.camera, edited->cameraDesc, command, edited->bounds, edited->origin);
    return edited;
}

bool needsIdPass(const FrameSetup& setup, bool check) {
    const FrameOptions& f = setup.frame;
    if (check) return true;
    if (f.spp > 1 && !f.adaptiveSpp) return false;  // every sample is traced
    return f.primary != PrimaryMode::Trace || (f.grid.enabled() && f.grid.idTest);
}

std::unique_ptr<GlContext> makeHeadlessContext(const std::string& name,
                                               const std::string& required) {
    GlBackend backend = parseGlBackend(name);
    try {
        return createHeadlessContext(backend);
    } catch (const Error& e) {
        if (backend != GlBackend::Auto) throw;
        if (!required.empty()) throw Error(std::string(e.what()) + " (" + required + ")");
        std::fprintf(stderr, "paprsek: %s; using the CPU ID source and fill\n", e.what());
        return nullptr;
    }
}

std::unique_ptr<GlContext> openHeadlessContext(const FrameSetup& setup, bool check) {
    const GridOptions& grid = setup.frame.grid;
    const bool explicitGlFill = grid.enabled() && !setup.fillAuto && grid.fill == GridFill::Gl;
    const bool wantGlFill = grid.enabled() && (setup.fillAuto || grid.fill == GridFill::Gl);
    if (!needsIdPass(setup, check) && !wantGlFill) return nullptr;
    return makeHeadlessContext(setup.gl, explicitGlFill ? "--fill gl needs an OpenGL context" : "");
}

namespace {

// The setup with the grid's auto fill decided: gl where a context is current and draws on a GPU;
// cpu without one, and on a software renderer, whose drawing takes the tracer's own cores (on
// llvmpipe the lane fill is faster, docs/performance.md).
FrameSetup withFill(FrameSetup setup, bool gl) {
    if (setup.fillAuto)
        setup.frame.grid.fill =
            gl && !softwareRenderer(currentGlInfo().renderer) ? GridFill::Gl : GridFill::Cpu;
    setup.fillAuto = false;
    return setup;
}

}  // namespace

FramePipeline::FramePipeline(std::shared_ptr<const Scene> scene, const FrameSetup& setup, bool gl,
                             std::string glName, Present present, bool check)
    : scene_(std::move(scene)),
      setup_(withFill(setup, gl)),
      gl_(gl),
      glName_(std::move(glName)),
      present_(present),
      check_(check) {
    selectSimd(setup_.simd);
    camera_ = scene_->camera(setup_.frame.width, setup_.frame.height);
    buildRenderer();
    buildGl();
}

FramePipeline::~FramePipeline() = default;

void FramePipeline::buildRenderer() {
    if (!gl_) idSource_.reset();  // the CPU ID source runs on the renderer's pool
    renderer_ = std::make_unique<FrameRenderer>(scene_, setup_.frame);
    renderer_->setCamera(camera_);
    if (setup_.embree) {
#ifdef PAPRSEK_HAVE_EMBREE
        if (!queries_) queries_ = std::make_unique<EmbreeQueries>(*scene_);
        renderer_->setQueries(queries_.get());
#else
        throw Error("--embree: this build has no Embree (libembree-dev)");
#endif
    }
}

// The ID source and the presenter that the setup needs and that are not there yet.
void FramePipeline::buildGl() {
    const GridOptions& grid = setup_.frame.grid;
    if (grid.enabled() && grid.fill == GridFill::Gl && !gl_)
        throw Error("--fill gl needs an OpenGL context");
    if (needsIdPass(setup_, check_) && !idSource_) {
        // With a context, a shader or GL failure is an error, not a reason to fall back.
        if (gl_) {
            idSource_ = std::make_unique<GlIdSource>(setup_.shaderDir,
                                                     !softwareRenderer(currentGlInfo().renderer));
            idSourceName_ = glName_.empty() ? "gl" : glName_;
        } else {
            idSource_ = std::make_unique<CpuIdSource>(*scene_, renderer_->pool());
            idSourceName_ = "cpu";
        }
    }
    const bool needPresenter =
        present_ == Present::Window || (grid.enabled() && grid.fill == GridFill::Gl);
    if (needPresenter && !presenter_) {
        presenter_ = std::make_unique<GlPresenter>(setup_.shaderDir);
        presenter_->setScene(*scene_);
    }
}

void FramePipeline::setCamera(const Camera& camera) {
    camera_ = camera;
    renderer_->setCamera(camera);
}

bool FramePipeline::glFill() const {
    const GridOptions& grid = setup_.frame.grid;
    return grid.enabled() && grid.fill == GridFill::Gl;
}

void FramePipeline::dropQueued() {
    if (!queued_) return;
    queued_ = false;
    idSource_->collect(dropped_);
}

void FramePipeline::render(const Camera* next) {
    times_ = FrameTimes{};
    idPassRan_ = needsIdPass(setup_, check_);
    // id-exact traces small objects over their screen rectangles (its band), so they are not
    // drawn; the grid over id-exact splits every square the band touches, so it may leave them
    // out too. The other modes trust the buffer: there every object is drawn.
    const bool smallTraced = setup_.frame.primary == PrimaryMode::IdExact;
    if (queued_ && (!idPassRan_ || !(queuedCamera_ == camera_))) dropQueued();
    if (queued_) {
        queued_ = false;
        idSource_->collect(ids_);
        std::swap(plan_, queuedPlan_);
        const IdPassStats& st = idSource_->stats();
        times_.idMs = st.renderMs - st.submitMs;  // the wait; the submission was the last frame's
        times_.readbackMs = st.readbackMs;
        times_.inFlight = true;
    } else if (idPassRan_) {
        const auto planStart = std::chrono::steady_clock::now();
        planProxies(*scene_, camera_, setup_.tess, plan_, smallTraced, &renderer_->pool());
        const double planMs = msSince(planStart);
        idSource_->render(camera_, plan_, ids_);
        times_.idMs = planMs + idSource_->stats().renderMs;
        times_.readbackMs = idSource_->stats().readbackMs;
    }
    if (next && idPassRan_ && idSource_->overlaps()) {
        const auto planStart = std::chrono::steady_clock::now();
        planProxies(*scene_, *next, setup_.tess, queuedPlan_, smallTraced, &renderer_->pool());
        idSource_->submit(*next, queuedPlan_);
        queued_ = true;
        queuedCamera_ = *next;
        times_.idMs += msSince(planStart);
    }
    renderer_->render(idPassRan_ ? &ids_ : nullptr, &plan_);
    times_.traceMs = renderer_->stats().traceMs;
    if (present_ == Present::Compose && glFill()) {
        presenter_->compose(renderer_->buffers().color, renderer_->gridMesh(), composed_);
        const PresentStats& ps = presenter_->stats();
        times_.presentMs = ps.uploadMs + ps.drawMs + ps.readbackMs;
    }
}

const Image& FramePipeline::image() const {
    return present_ == Present::Compose && glFill() ? composed_ : renderer_->buffers().color;
}

void FramePipeline::reconfigure(const FrameSetup& setup) {
    const FrameSetup next = withFill(setup, gl_);
    if (!(next.frame == setup_.frame) || !(next.tess == setup_.tess)) dropQueued();
    selectSimd(next.simd);
    FrameOptions withOldGrid = next.frame;
    withOldGrid.grid = setup_.frame.grid;
    const bool rebuild = !(withOldGrid == setup_.frame) || next.embree != setup_.embree;
    const bool gridChanged = !(next.frame.grid == setup_.frame.grid);
    setup_ = next;
    if (rebuild) {
        buildRenderer();
    } else if (gridChanged) {
        renderer_->setGrid(setup_.frame.grid);
    }
    buildGl();
}

void FramePipeline::setScene(std::shared_ptr<const Scene> scene) {
    dropQueued();
    scene_ = std::move(scene);
    queries_.reset();
    idSource_.reset();
    if (presenter_) presenter_->setScene(*scene_);
    buildRenderer();
    buildGl();
}

}  // namespace paprsek
