// `paprsek render`: renders a scene headless and writes a PNG; optionally compares it with a
// reference image, so any render can become a test.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

#include "apps/app_util.h"
#include "pipeline/cli_range.h"

#include "apps/commands.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "core/image_file.h"
#include "frame/cpu_id_source.h"
#include "frame/views.h"
#include "pipeline/frame_pipeline.h"
#include "scene/scene_loader.h"

namespace paprsek {

namespace {

struct RenderArgs {
    std::string scene;
    std::string output = "render.png";
    FrameSettings frame;
    std::string view = "shaded";
    std::string idsOutput;
    bool check = false;
    int frames = 1;
    std::string progress = "auto";
    std::string compare;
    double threshold = 0.0;
    bool quiet = false;
    bool verbose = false;
    std::string up = "y";
};

// Wall-clock stages of a render, for the report.
struct Stages {
    double loadMs = 0, parseMs = 0, bvhMs = 0, setupMs = 0, firstMs = 0, writeMs = 0;
    double listsMs = 0;  // the occluder lists' build, within the setup
    double importMs = 0, meshBvhMs = 0;
};
using StageClock = std::chrono::steady_clock;

std::string gridSummary(const FrameOptions& opt, const GridStats& g, bool idsTested,
                        double presentMs) {
    const GridOptions& grid = opt.grid;
    std::ostringstream s;
    s << ", grid " << grid.square << " px";
    if (opt.width % grid.square == 0 && opt.height % grid.square == 0)
        s << " (" << opt.width / grid.square << "x" << opt.height / grid.square << ")";
    s << " min " << grid.minSquare << ", test " << (idsTested ? "ids" : "corners") << ", fill "
      << gridFillName(grid.fill) << ": " << g.samples << " corner rays, squares";
    const double pixels = double(opt.width) * double(opt.height);
    for (int k = 0; k < kSquareFills; ++k)
        s << (k ? " / " : " ") << g.squares[k] << " " << squareFillName(SquareFill(k)) << " ("
          << std::fixed << std::setprecision(1) << 100.0 * double(g.pixels[k]) / pixels << "%)";
    if (grid.fill == GridFill::Gl) s << ", present " << std::setprecision(1) << presentMs << " ms";
    s << "; ms of a core:";
    for (int k = 0; k < kGridPhases; ++k)
        s << (k ? ", " : " ") << gridPhaseName(GridPhase(k)) << " " << std::setprecision(2)
          << g.phaseMs[k];
    return s.str();
}

// The medians of several frames' phases (the first frame also compiles shaders and uploads
// meshes).
struct MedianTimes {
    std::vector<double> id, read, trace, present;
    void add(const FrameTimes& t) {
        id.push_back(t.idMs);
        read.push_back(t.readbackMs);
        trace.push_back(t.traceMs);
        present.push_back(t.presentMs);
    }
    FrameTimes medians() const {
        return FrameTimes{median(id), median(read), median(trace), median(present)};
    }
};

// What --adaptive-spp did, for both summaries; empty without it.
std::string adaptiveSummary(const FrameOptions& opt, const FrameStats& st) {
    if (opt.spp == 1 || !opt.adaptiveSpp) return "";
    return ", " + std::to_string(opt.spp) + " samples at " + std::to_string(st.supersampled) +
           " edge pixels";
}

// The default report: one line a person reads (size, mode, time a frame, fps, Mrays/s), then
// where the process's time went. -v gives the full counters instead of the first line.
void printShortSummary(const RenderArgs& args, const FramePipeline& pipeline, const FrameStats& st,
                       const FrameTimes& t) {
    const FrameOptions& opt = pipeline.setup().frame;
    std::string mode = primaryModeName(opt.primary);
    if (pipeline.setup().primaryAuto) mode += " (auto)";
    if (opt.primary != PrimaryMode::Trace && (opt.spp == 1 || opt.adaptiveSpp))
        mode += " via " + pipeline.idSourceName();
    if (opt.spp > 1 && !opt.adaptiveSpp)
        mode = "trace, " + std::to_string(opt.spp) + " samples a pixel";
    mode += adaptiveSummary(opt, st);
    if (opt.grid.enabled()) mode += ", subsampled";
    const double mrays = t.traceMs > 0 ? double(st.rays.total()) / (t.traceMs * 1000.0) : 0.0;
    const double ms = t.total();
    std::printf("render: %dx%d, %s, %.1f ms a frame (%.1f fps%s), %.1f Mrays/s -> %s\n", st.width,
                st.height, mode.c_str(), ms, ms > 0 ? 1000.0 / ms : 0.0,
                args.frames > 1 ? (", median of " + std::to_string(args.frames)).c_str() : "",
                mrays, args.output.c_str());
}

void printStages(const RenderArgs& args, const Stages& s) {
    char models[64] = "", meshes[64] = "", lists[64] = "";
    if (s.importMs > 0)
        std::snprintf(models, sizeof models, " of which model files %.1f", s.importMs);
    if (s.meshBvhMs > 0)
        std::snprintf(meshes, sizeof meshes, " and the meshes' BVHs %.1f", s.meshBvhMs);
    if (s.listsMs > 0)
        std::snprintf(lists, sizeof lists, " (of which occluder lists %.1f)", s.listsMs);
    std::printf(
        "time: load %.1f ms (read and parse %.1f%s, build %.1f of which the BVH %.1f%s), setup "
        "%.1f ms%s, first frame %.1f ms (warm-up included%s), write %.1f ms\n",
        s.loadMs, s.parseMs, models, s.loadMs - s.parseMs, s.bvhMs, meshes, s.setupMs, lists,
        s.firstMs, args.frames > 1 ? "; --frames takes the median" : "", s.writeMs);
}

void printSummary(const RenderArgs& args, const FramePipeline& pipeline, const FrameStats& st,
                  const FrameTimes& t) {
    const FrameOptions& opt = pipeline.setup().frame;
    std::string primary = primaryModeName(opt.primary);
    if (pipeline.setup().primaryAuto) primary += std::string(" (") + kAutoPrimaryReason + ")";
    if (opt.spp > 1 && !opt.adaptiveSpp) {
        primary = "trace (" + std::to_string(opt.spp) + " samples a pixel, every one traced)";
    } else if (opt.primary != PrimaryMode::Trace) {
        char buf[320], walk[64] = "";
        if (pipeline.plan().walkedNodes > 0)
            std::snprintf(walk, sizeof walk, " planned over %zu BVH nodes",
                          pipeline.plan().walkedNodes);
        std::snprintf(
            buf, sizeof buf,
            " via %s (id pass %.1f ms%s, readback %.2f ms, %zu triangles%s; %llu "
            "trusted, %llu fallen back, %llu re-traced)",
            pipeline.idSourceName().c_str(), t.idMs, pipeline.times().inFlight ? " in flight" : "",
            t.readbackMs, pipeline.plan().triangles, walk, (unsigned long long)st.primary.trusted,
            (unsigned long long)st.primary.fallback, (unsigned long long)st.primary.retraced);
        primary += buf;
    }
    if (opt.grid.enabled())
        primary += gridSummary(opt, st.grid, pipeline.hasIds() && opt.grid.idTest, t.presentMs);
    if (opt.pixelSize > 1) primary += ", pixel size " + std::to_string(opt.pixelSize);
    primary += adaptiveSummary(opt, st);
    const double mrays = t.traceMs > 0 ? double(st.rays.total()) / (t.traceMs * 1000.0) : 0.0;
    std::printf(
        "render: %dx%d, %u threads, %s%.1f ms (trace %.1f ms), primary %s, rays: %llu primary, "
        "%llu shadow, %llu reflection, %llu refraction, %.2f Mrays/s, %llu tests -> %s\n",
        st.width, st.height, st.threads,
        args.frames > 1 ? ("median of " + std::to_string(args.frames) + " frames ").c_str() : "",
        t.total(), t.traceMs, primary.c_str(), (unsigned long long)st.rays.primary,
        (unsigned long long)st.rays.shadow, (unsigned long long)st.rays.reflection,
        (unsigned long long)st.rays.refraction, mrays, (unsigned long long)st.rays.tests,
        args.output.c_str());
}

// -v: the camera the frame used, where it came from, and the scene's bounds.
void printCamera(const Scene& scene, const FrameSetup& setup) {
    const CameraDesc& c = scene.cameraDesc;
    const char* source = setup.camera.frame   ? "framed from the bounds (--camera auto)"
                         : setup.camera.any() ? "the file's, as the command line changes it"
                         : c.given            ? "the file's"
                                              : "framed from the bounds (the file has none)";
    // In the file's coordinates: the scene's are the file's less its origin.
    const glm::dvec3 o = scene.origin, at = glm::dvec3(c.position) + o,
                     look = glm::dvec3(c.lookAt) + o;
    std::printf("camera: %s: position %g,%g,%g, look-at %g,%g,%g, up %g,%g,%g, fov %g\n", source,
                at.x, at.y, at.z, look.x, look.y, look.z, double(c.up.x), double(c.up.y),
                double(c.up.z), double(c.fovY));
    if (o != glm::dvec3(0.0))
        std::printf("origin: %g,%g,%g (the scene is traced relative to it)\n", o.x, o.y, o.z);
    if (scene.bounds.empty()) {
        std::printf("bounds: none (nothing bounded)\n");
        return;
    }
    const glm::dvec3 lo = glm::dvec3(scene.bounds.lo) + o, hi = glm::dvec3(scene.bounds.hi) + o;
    std::printf("bounds: %g,%g,%g to %g,%g,%g\n", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
}

// --check: exact first-hit IDs and the reference image, against the buffer and this render.
void printCheck(FramePipeline& pipeline, const std::shared_ptr<const Scene>& scene, View view,
                const Rgba8Image& out) {
    IdBuffer exact;
    CpuIdSource cpu(*scene, pipeline.renderer().pool());
    cpu.render(pipeline.camera(), pipeline.plan(), exact);
    const FrameBuffers& frame = pipeline.buffers();
    std::size_t wrongBuffered = 0, wrongImage = 0;
    for (size_t i = 0; i < exact.ids.size(); ++i) {
        wrongBuffered += exact.ids[i] != pipeline.ids().ids[i];
        wrongImage += exact.ids[i] != frame.ids[i];
    }
    const FrameBuffers reference =
        referenceFrame(scene, pipeline.setup().frame, &pipeline.camera());
    ImageDiff d = compareImages(toRgba8(makeViewImage(reference, view)), out);
    std::printf(
        "check: %zu pixels with a wrong buffered ID, %zu with a wrong object in the image; "
        "%zu pixels differ from the reference (mean %.4f, max %d, PSNR %.2f dB)\n",
        wrongBuffered, wrongImage, d.differingPixels, d.meanAbs, d.maxAbs, d.psnr);
}

int compareWith(const RenderArgs& args, const Rgba8Image& out) {
    ImageDiff d = compareImages(out, readImageAs8(args.compare));
    bool pass = d.meanAbs <= args.threshold;
    std::printf(
        "compare: %s, mean %.4f, max %d, %zu of %zu pixels differ, PSNR %.2f dB, threshold "
        "%.4f\n",
        pass ? "pass" : "FAIL", d.meanAbs, d.maxAbs, d.differingPixels, d.pixels, d.psnr,
        args.threshold);
    return pass ? kExitOk : kExitCompareFailed;
}

// A frame that shows no object of a scene that has some says so (a warning, not an error).
void warnIfNothingInView(const Scene& scene, const FrameBuffers& frame) {
    if (scene.objects.empty()) return;
    for (ObjectId id : frame.ids)
        if (id != kNoObject) return;
    const CameraDesc& c = scene.cameraDesc;
    std::fprintf(stderr,
                 "paprsek: render: warning: nothing in view (the camera at %g, %g, %g looks at %g, "
                 "%g, %g; --camera, --eye and --look-at move it)\n",
                 double(c.position.x), double(c.position.y), double(c.position.z),
                 double(c.lookAt.x), double(c.lookAt.y), double(c.lookAt.z));
}

int run(const RenderArgs& args) {
    Stages stages;
    auto t0 = StageClock::now();
    SceneOpenTimes load;
    std::shared_ptr<const Scene> scene =
        openScene(args.scene, modelOptions(args.up, args.frame.noTextures), &load);
    stages.parseMs = load.parseMs;
    stages.importMs = load.importMs;
    stages.loadMs = msSince(t0);
    stages.bvhMs = scene->bvhMs;
    stages.meshBvhMs = scene->meshBvhMs;
    const View view = parseView(args.view);
    FrameSetup setup =
        resolve(args.frame, "render", scene->cameraDesc.width, scene->cameraDesc.height);
    setup.frame.viewData = needsViewData(view);
    if (view == View::Grid && !setup.frame.grid.enabled())
        throw Error("render: --view grid shows the adaptive grid's squares: it needs --subsample");
    // The output names are checked before anything is rendered.
    imageFormatOf(args.output);
    const bool showProgress = !args.quiet && progressWanted(args.progress);
    if (!args.idsOutput.empty() && imageFormatOf(args.idsOutput, "--ids") != ImageFormat::Png)
        throw Error("--ids: " + args.idsOutput + ": the raw IDs are written as .png");
    t0 = StageClock::now();
    scene = withCamera(scene, setup, "render");
    auto context = openHeadlessContext(setup, args.check);
    FramePipeline pipeline(scene, setup, context != nullptr, context ? context->name() : "",
                           Present::Compose, args.check);
    stages.setupMs = msSince(t0);
    stages.listsMs = pipeline.renderer().tracer().occluderLists().buildMs();
    MedianTimes times;
    {
        // Frames done, and the share of the tiles (or grid rows) taken in the frame under way.
        std::atomic<int> done{0};
        std::atomic<bool> inFrame{false};
        const ThreadPool& pool = pipeline.renderer().pool();
        ProgressLine progress("render", showProgress, [&] {
            const double part = inFrame.load() ? pool.progress() : 0.0;
            return (double(done.load()) + part) / double(args.frames);
        });
        for (int f = 0; f < args.frames; ++f) {
            t0 = StageClock::now();
            inFrame.store(true);
            // The frames share one camera: the next one's ID pass is queued behind this trace.
            const bool another = setup.framesInFlight != FramesInFlight::Off && f + 1 < args.frames;
            pipeline.render(another ? &pipeline.camera() : nullptr);
            inFrame.store(false);
            done.store(f + 1);
            if (f == 0) stages.firstMs = msSince(t0);
            times.add(pipeline.times());
        }
    }
    FrameStats st = pipeline.stats();
    const FrameTimes t = times.medians();
    st.traceMs = t.traceMs;

    const Image* composed = pipeline.glFill() ? &pipeline.image() : nullptr;
    const std::vector<std::uint8_t> bounded = boundedObjects(*scene);
    std::string legend;
    const Image shown = makeViewImage(pipeline.buffers(), view, composed, &bounded, &legend);
    const Rgba8Image out = toRgba8(shown);
    // Written before any comparison, so that a failing comparison leaves the image to look at.
    t0 = StageClock::now();
    writeImage(args.output, shown);
    stages.writeMs = msSince(t0);
    warnIfNothingInView(*scene, pipeline.buffers());
    if (!args.idsOutput.empty()) writePng(args.idsOutput, rawIdImage(pipeline.buffers()));
    if (!args.quiet) {
        if (args.verbose) {
            printSummary(args, pipeline, st, t);
            printCamera(*scene, setup);
        } else
            printShortSummary(args, pipeline, st, t);
        printStages(args, stages);
    }
    if (!args.quiet && !legend.empty()) std::printf("view: %s\n", legend.c_str());
    if (args.check) printCheck(pipeline, scene, view, out);
    return args.compare.empty() ? kExitOk : compareWith(args, out);
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless to a PNG file");
    cmd->add_option("scene", args->scene,
                    "Scene file (JSON) or model file (.gltf, .glb, .obj, .ply, .stl, ...); the "
                    "built-in default scene if omitted");
    addUpOption(cmd, args->up);
    cmd->add_option("-o,--output", args->output,
                    "Output image: .png (8-bit) or .exr (32-bit float, linear); folders are "
                    "created")
        ->capture_default_str();
    cmd->add_option("--view", args->view, "shaded, id, normal, depth, cost or grid")
        ->capture_default_str();
    cmd->add_option("--ids", args->idsOutput,
                    "Also write the raw object IDs as an RGBA PNG (ID bytes, red lowest)");
    bindFrameSettings(*cmd, args->frame);
    cmd->add_flag(
        "--check", args->check,
        "Also count the pixels with a wrong buffered ID and those that differ from the reference");
    cmd->add_option("--compare", args->compare, "Reference PNG to compare the result with");
    cmd->add_option("--threshold", args->threshold,
                    "Largest mean absolute channel difference (0-255) that passes --compare")
        ->capture_default_str()
        ->check(cliRange(0.0, 255.0));
    cmd->add_option("--frames", args->frames, "Render this many frames and report the median")
        ->capture_default_str()
        ->check(cliRange(1, 100000));
    cmd->add_option("--progress", args->progress,
                    "A progress line on stderr for renders longer than a second: auto (when "
                    "stderr is a terminal), always or never")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
    cmd->add_flag("-v,--verbose", args->verbose,
                  "Report every counter: rays by kind, intersection tests, the ID pass's trusted "
                  "and re-traced pixels, the grid's corners and fills");
    return [args] { return run(*args); };
}

}  // namespace paprsek
