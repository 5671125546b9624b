// `paprsek render`: renders a scene headless and writes a PNG; optionally compares it with a
// reference image, so any render can become a test.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "frame/views.h"
#include "scene/scene_loader.h"

namespace paprsek::embedded {
extern const std::string_view default_scene;
}

namespace paprsek {

namespace {

struct RenderArgs {
    std::string scene;
    std::string output = "render.png";
    std::string size;
    unsigned threads = 0;
    int depth = -1;
    std::string view = "shaded";
    std::string idsOutput;
    bool noPrecompute = false, noCameraSpace = false, noAnyHit = false, noShadowCache = false;
    bool noBvh = false;
    std::string compare;
    double threshold = 0.0;
    bool quiet = false;
};

constexpr long long kMaxPixels = 1LL << 26;  // 64 Mpixels: ~2.4 GB of frame buffers

void parseSize(const std::string& s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') ||
        a <= 0 || b <= 0)
        throw Error("render: --size must be WIDTHxHEIGHT, e.g. 640x480 (got \"" + s + "\")");
    if ((long long)a * b > kMaxPixels || a > 65536 || b > 65536)
        throw Error("render: --size " + s + " is too large: it would need " +
                    std::to_string((long long)a * b * 36 / (1 << 20)) +
                    " MiB of frame buffers (at most 64 Mpixels)");
    w = a;
    h = b;
}

int run(const RenderArgs& args) {
    SceneDesc desc = args.scene.empty()
                         ? parseSceneDesc(std::string(embedded::default_scene), "<built-in>", "")
                         : loadSceneDesc(args.scene);
    auto scene = std::make_shared<const Scene>(buildScene(desc));

    FrameOptions opt;
    opt.width = scene->cameraDesc.width;
    opt.height = scene->cameraDesc.height;
    if (!args.size.empty()) parseSize(args.size, opt.width, opt.height);
    opt.threads = args.threads;
    opt.trace.maxDepth = args.depth;
    opt.trace.precompute = !args.noPrecompute;
    opt.trace.cameraSpace = !args.noCameraSpace;
    opt.trace.anyHitShadows = !args.noAnyHit;
    opt.trace.shadowCache = !args.noShadowCache;
    opt.trace.useBvh = !args.noBvh;
    View view = parseView(args.view);

    FrameRenderer renderer(scene, opt);
    const FrameBuffers& frame = renderer.render();
    const FrameStats& st = renderer.stats();

    Rgba8Image out = toRgba8(makeViewImage(frame, view));
    // Written before any comparison, so that a failing comparison leaves the image to look at.
    writePng(args.output, out);
    if (!args.idsOutput.empty()) writePng(args.idsOutput, rawIdImage(frame));

    double mrays = st.traceMs > 0 ? double(st.rays.total()) / (st.traceMs * 1000.0) : 0.0;
    if (!args.quiet)
        std::printf(
            "render: %dx%d, %u threads, %.1f ms, rays: %llu primary, %llu shadow, %llu "
            "reflection, %llu refraction, %.2f Mrays/s, %llu tests -> %s\n",
            st.width, st.height, st.threads, st.traceMs, (unsigned long long)st.rays.primary,
            (unsigned long long)st.rays.shadow, (unsigned long long)st.rays.reflection,
            (unsigned long long)st.rays.refraction, mrays, (unsigned long long)st.rays.tests,
            args.output.c_str());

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
    cmd->add_option("--compare", args->compare, "Reference PNG to compare the result with");
    cmd->add_option("--threshold", args->threshold,
                    "Largest mean absolute channel difference (0-255) that passes --compare")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
    return [args] { return run(*args); };
}

}  // namespace paprsek
