// `paprsek render`: renders a scene headless and writes a PNG; optionally compares it with a
// reference image, so any render can become a test.
#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "frame/cpu_id_source.h"
#include "frame/views.h"
#include "gl/gl_id_source.h"
#include "gl/presenter.h"
#include "platform/gl_context.h"
#include "scene/scene_loader.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include "peer/embree_queries.h"
#endif

namespace paprsek {

namespace {

struct RenderArgs {
    std::string scene;
    std::string output = "render.png";
    std::string size;
    unsigned threads = 0;
    int depth = -1;
    float minWeight = TraceOptions{}.minWeight;
    std::string view = "shaded";
    std::string idsOutput;
    bool noPrecompute = false, noCameraSpace = false, noAnyHit = false, noShadowCache = false;
    bool noBvh = false;
    std::string primary = "id-exact";
    std::string gl = "auto";
    std::string tess = "impostor";  // or auto (per-object levels from tessError), N, uv:SxT
    float tessError = 1.0f;
    std::string proxy = "inscribed";
    std::string shaderDir;
    bool check = false;
    int frames = 1;
    std::string compare;
    double threshold = 0.0;
    bool quiet = false;
    std::string subsample;
    int minSquare = 1;
    std::string gridTest = "ids";
    std::string fill = "auto";
    int pixelSize = 1;
    bool embree = false;
};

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
    return s.str();
}

int run(const RenderArgs& args) {
    SceneDesc desc = loadSceneOrDefault(args.scene);
    auto scene = std::make_shared<const Scene>(buildRenderableScene(desc));

    FrameOptions opt;
    opt.width = scene->cameraDesc.width;
    opt.height = scene->cameraDesc.height;
    if (!args.size.empty()) parseSize("render", args.size, opt.width, opt.height);
    opt.threads = args.threads;
    opt.trace.maxDepth = args.depth;
    opt.trace.minWeight = args.minWeight;
    opt.trace.precompute = !args.noPrecompute;
    opt.trace.cameraSpace = !args.noCameraSpace;
    opt.trace.anyHitShadows = !args.noAnyHit;
    opt.trace.shadowCache = !args.noShadowCache;
    opt.trace.useBvh = !args.noBvh;
    opt.primary = parsePrimaryMode(args.primary);
    if (args.proxy != "inscribed" && args.proxy != "circumscribed")
        throw Error("render: --proxy must be inscribed or circumscribed");
    opt.fit = args.proxy == "inscribed" ? ProxyFit::Inscribed : ProxyFit::Circumscribed;
    TessOptions tess;
    if (args.tess == "impostor" || args.tess == "auto") {
        tess.impostors = args.tess == "impostor";
        tess.errorPx = args.tessError;  // auto, and spheres that cannot be impostors
    } else {
        tess.sphere = parseSphereTessellation(args.tess);
        tess.errorPx = 0.0f;
    }
    tess.fit = opt.fit;
    View view = parseView(args.view);

    const bool grid = !args.subsample.empty();
    if (grid) {
        opt.grid.square = parseGridSquare(args.subsample, opt.width, opt.height);
        checkMinSquare(args.minSquare, opt.grid.square);
        opt.grid.minSquare = args.minSquare;
        if (args.gridTest != "ids" && args.gridTest != "corners")
            throw Error("render: --grid-test must be ids or corners");
        opt.grid.idTest = args.gridTest == "ids";
        if (args.pixelSize != 1)
            throw Error("render: --pixel-size and --subsample cannot be combined");
    }
    if (args.fill != "auto") opt.grid.fill = parseGridFill(args.fill);
    if (args.pixelSize != 1 && args.pixelSize != 2 && args.pixelSize != 4 && args.pixelSize != 8 &&
        args.pixelSize != 16)
        throw Error("render: --pixel-size must be 1, 2, 4, 8 or 16");
    opt.pixelSize = args.pixelSize;

    // What needs GL: the ID pass (hybrid primaries, the grid's ID test, --check) and the gl
    // fill, which is also the default fill where a context can be made.
    const bool needIds =
        opt.primary != PrimaryMode::Trace || args.check || (grid && opt.grid.idTest);
    const bool wantGlFill = grid && (args.fill == "auto" || args.fill == "gl");
    std::unique_ptr<GlContext> context;
    if (needIds || wantGlFill)
        context = makeHeadlessContext(
            args.gl, args.fill == "gl" && grid ? "--fill gl needs an OpenGL context" : "");
    if (args.fill == "auto") opt.grid.fill = context ? GridFill::Gl : GridFill::Cpu;
    const bool glFill = grid && opt.grid.fill == GridFill::Gl;

    FrameRenderer renderer(scene, opt);
    Camera camera = scene->camera(opt.width, opt.height);
#ifdef PAPRSEK_HAVE_EMBREE
    std::unique_ptr<EmbreeQueries> embree;
    if (args.embree) {
        embree = std::make_unique<EmbreeQueries>(*scene);
        renderer.setQueries(embree.get());
    }
#else
    if (args.embree) throw Error("render: --embree: this build has no Embree (libembree-dev)");
#endif
    std::unique_ptr<IdSource> source;
    std::string sourceName;
    if (needIds) {
        // With a context, a shader or GL failure is an error, not a reason to fall back.
        if (context) {
            source = std::make_unique<GlIdSource>(args.shaderDir);
            sourceName = context->name();
        } else {
            source = std::make_unique<CpuIdSource>(renderer.pool());
            sourceName = "cpu";
        }
    }
    std::unique_ptr<GlPresenter> presenter;
    if (glFill) {
        presenter = std::make_unique<GlPresenter>(args.shaderDir);
        presenter->setScene(*scene);
    }
    IdBuffer ids;
    ProxyPlan plan;
    Image composed;
    // Several frames give steady-state times (the first one also compiles shaders and uploads
    // meshes); the summary reports the median frame.
    std::vector<double> idTimes, readTimes, traceTimes, presentTimes;
    for (int f = 0; f < args.frames; ++f) {
        if (source) {
            planProxies(*scene, camera, tess, plan);
            source->render(*scene, camera, plan, ids);
            idTimes.push_back(source->stats().renderMs);
            readTimes.push_back(source->stats().readbackMs);
        }
        renderer.render(source ? &ids : nullptr, &plan);
        traceTimes.push_back(renderer.stats().traceMs);
        if (presenter) {
            presenter->compose(renderer.buffers().color, renderer.gridMesh(), composed);
            const PresentStats& ps = presenter->stats();
            presentTimes.push_back(ps.uploadMs + ps.drawMs + ps.readbackMs);
        }
    }
    const FrameBuffers& frame = renderer.buffers();
    FrameStats st = renderer.stats();
    st.traceMs = median(traceTimes);
    const double idPassMs = median(idTimes), readbackMs = median(readTimes);
    const double presentMs = median(presentTimes);

    Rgba8Image out = toRgba8(makeViewImage(frame, view, glFill ? &composed : nullptr));
    // Written before any comparison, so that a failing comparison leaves the image to look at.
    writePng(args.output, out);
    if (!args.idsOutput.empty()) writePng(args.idsOutput, rawIdImage(frame));

    double totalMs = st.traceMs + idPassMs + readbackMs + presentMs;
    double mrays = st.traceMs > 0 ? double(st.rays.total()) / (st.traceMs * 1000.0) : 0.0;
    if (!args.quiet) {
        std::string primary = primaryModeName(opt.primary);
        if (opt.primary != PrimaryMode::Trace) {
            char buf[256];
            std::snprintf(buf, sizeof buf,
                          " via %s (id pass %.1f ms, readback %.2f ms, %zu triangles; %llu "
                          "trusted, %llu fallen back, %llu re-traced)",
                          sourceName.c_str(), idPassMs, readbackMs, plan.triangles,
                          (unsigned long long)st.primary.trusted,
                          (unsigned long long)st.primary.fallback,
                          (unsigned long long)st.primary.retraced);
            primary += buf;
        }
        if (grid)
            primary += gridSummary(opt, st.grid, source != nullptr && opt.grid.idTest, presentMs);
        if (opt.pixelSize > 1) primary += ", pixel size " + std::to_string(opt.pixelSize);
        std::printf(
            "render: %dx%d, %u threads, %s%.1f ms (trace %.1f ms), primary %s, rays: %llu primary, "
            "%llu shadow, %llu reflection, %llu refraction, %.2f Mrays/s, %llu tests -> %s\n",
            st.width, st.height, st.threads,
            args.frames > 1 ? ("median of " + std::to_string(args.frames) + " frames ").c_str()
                            : "",
            totalMs, st.traceMs, primary.c_str(), (unsigned long long)st.rays.primary,
            (unsigned long long)st.rays.shadow, (unsigned long long)st.rays.reflection,
            (unsigned long long)st.rays.refraction, mrays, (unsigned long long)st.rays.tests,
            args.output.c_str());
    }

    if (args.check) {
        // Exact first-hit IDs and the reference image, against the buffer and this render.
        IdBuffer exact;
        CpuIdSource cpu(renderer.pool());
        cpu.render(*scene, camera, plan, exact);
        std::size_t wrongBuffered = 0, wrongImage = 0;
        for (size_t i = 0; i < exact.ids.size(); ++i) {
            wrongBuffered += exact.ids[i] != ids.ids[i];
            wrongImage += exact.ids[i] != frame.ids[i];
        }
        FrameOptions refOpt = opt;
        refOpt.primary = PrimaryMode::Trace;
        refOpt.grid = GridOptions{};
        refOpt.pixelSize = 1;
        FrameRenderer reference(scene, refOpt);
        ImageDiff d = compareImages(toRgba8(makeViewImage(reference.render(), view)), out);
        std::printf(
            "check: %zu pixels with a wrong buffered ID, %zu with a wrong object in the image; "
            "%zu pixels differ from the reference (mean %.4f, max %d, PSNR %.2f dB)\n",
            wrongBuffered, wrongImage, d.differingPixels, d.meanAbs, d.maxAbs, d.psnr);
    }

    if (!args.compare.empty()) {
        ImageDiff d = compareImages(out, readImage8(args.compare));
        bool pass = d.meanAbs <= args.threshold;
        std::printf(
            "compare: %s, mean %.4f, max %d, %zu of %zu pixels differ, PSNR %.2f dB, threshold "
            "%.4f\n",
            pass ? "pass" : "FAIL", d.meanAbs, d.maxAbs, d.differingPixels, d.pixels, d.psnr,
            args.threshold);
        if (!pass) return kExitCompareFailed;
    }
    return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless to a PNG file");
    cmd->add_option("scene", args->scene,
                    "Scene file (JSON); the built-in default scene if omitted");
    cmd->add_option("-o,--output", args->output, "Output PNG (folders are created)")
        ->capture_default_str();
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT (default: the scene's)");
    cmd->add_option("--threads", args->threads, "Threads (0: all cores)")->capture_default_str();
    cmd->add_option("--depth", args->depth, "Reflection/refraction depth (default: the scene's)")
        ->check(CLI::Range(0, 64));
    cmd->add_option("--min-weight", args->minWeight,
                    "Skip reflected and refracted rays weighing less than this in their pixel "
                    "(0: the whole ray tree)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1.0f));
    cmd->add_option("--view", args->view, "shaded, id, normal, depth or cost")
        ->capture_default_str();
    cmd->add_option("--ids", args->idsOutput,
                    "Also write the raw object IDs as an RGBA PNG (ID bytes, red lowest)");
    cmd->add_flag("--no-precompute", args->noPrecompute,
                  "Do not precompute per-frame primary-ray constants (thesis 3.1.1)");
    cmd->add_flag("--no-camera-space", args->noCameraSpace,
                  "Do not trace primary rays relative to the camera origin (3.1.2.1)");
    cmd->add_flag("--no-any-hit", args->noAnyHit,
                  "Shadow rays search the closest hit instead of stopping at the first (3.1.2.2)");
    cmd->add_flag("--no-shadow-cache", args->noShadowCache,
                  "Do not test each light's last occluder first (3.1.5.1)");
    cmd->add_flag("--no-bvh", args->noBvh, "Test every object for every ray (no BVH)");
    cmd->add_option("--primary", args->primary,
                    "Primary rays: trace, id-raw, id-fallback or id-exact (equals trace)")
        ->capture_default_str();
    cmd->add_option("--gl", args->gl,
                    "ID pass backend: auto (EGL, then OSMesa, then CPU), egl, osmesa")
        ->capture_default_str();
    cmd->add_option("--tess", args->tess,
                    "Sphere proxies of the ID pass: impostor (a quad whose fragments intersect "
                    "the true sphere), auto (per object, the coarsest icosphere within "
                    "--tess-error), icosphere level N (0: 20 triangles, 5: 20,480) or uv:SxT")
        ->capture_default_str();
    cmd->add_option("--tess-error", args->tessError,
                    "Silhouette error in pixels of auto's icospheres (and of spheres that "
                    "cannot be impostors: transformed, or around the camera)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--proxy", args->proxy,
                    "Proxies inscribed (vertices on the surface) or circumscribed")
        ->capture_default_str();
    cmd->add_option("--shader-dir", args->shaderDir,
                    "Read the GLSL from this folder instead of the embedded copies (development)");
    cmd->add_flag(
        "--check", args->check,
        "Also count the pixels with a wrong buffered ID and those that differ from the reference");
    cmd->add_option("--compare", args->compare, "Reference PNG to compare the result with");
    cmd->add_option("--threshold", args->threshold,
                    "Largest mean absolute channel difference (0-255) that passes --compare")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--frames", args->frames, "Render this many frames and report the median")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--subsample", args->subsample,
                    "Adaptive subsampling on a grid of COLUMNSxROWS squares (e.g. 80x60) or of "
                    "N-pixel squares (thesis 3.2.1)");
    cmd->add_option("--min-square", args->minSquare,
                    "Smallest square of the grid's subdivision, in pixels (1, 2, 4, ...)")
        ->capture_default_str();
    cmd->add_option("--grid-test", args->gridTest,
                    "A square is uniform when its corner keys agree (corners) and also every "
                    "ID-buffer pixel inside names the same object (ids)")
        ->capture_default_str();
    cmd->add_option("--fill", args->fill,
                    "Uniform squares: exact (traced against their one object), cpu or gl "
                    "(interpolated; auto: gl where a context can be made)")
        ->capture_default_str();
    cmd->add_option("--pixel-size", args->pixelSize,
                    "One ray per NxN block of pixels (thesis table 4.2)")
        ->capture_default_str();
    cmd->add_flag("--embree", args->embree,
                  "Trace closest hits and shadow rays with Embree (the peer), same shading");
    cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
    return [args] { return run(*args); };
}

}  // namespace paprsek
