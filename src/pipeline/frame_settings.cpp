#include "pipeline/frame_settings.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/image.h"
#include "lanes/simd.h"
#include "pipeline/cli_range.h"
#include "platform/gl_context.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace paprsek {

void parseSize(const std::string& s, int& w, int& h) {
    // WIDTHxHEIGHT, digits only: no sign, no spaces, no overflow (from_chars reports it).
    long long a = 0, b = 0;
    const char* end = s.data() + s.size();
    auto [p, e1] = std::from_chars(s.data(), end, a);
    bool ok = e1 == std::errc() && p != s.data() && p < end && (*p == 'x' || *p == 'X');
    if (ok) {
        const char* q = p + 1;
        auto [r, e2] = std::from_chars(q, end, b);
        ok = e2 == std::errc() && r == end && r != q && std::isdigit((unsigned char)*q) &&
             std::isdigit((unsigned char)s[0]);
    }
    if (!ok || a <= 0 || b <= 0)
        throw Error("--size must be WIDTHxHEIGHT, e.g. 640x480 (got \"" + s + "\")");
    if (std::string why = frameSizeProblem(a, b); !why.empty()) throw Error("--size " + why);
    w = int(a);
    h = int(b);
}

namespace {

// The tracer's options: size, threads, depth, the thesis's switches.
void bindTraceSettings(CLI::App& cmd, FrameSettings& s, const std::string& group) {
    auto opt = [&](const std::string& name, auto& value, const std::string& help) {
        return cmd.add_option(name, value, help)->group(group);
    };
    auto flag = [&](const std::string& name, bool& value, const std::string& help) {
        return cmd.add_flag(name, value, help)->group(group);
    };
    opt("--size", s.size, "Image size WIDTHxHEIGHT (default: the scene's)")->capture_default_str();
    opt("--threads", s.threads, "Threads (0: all cores)")
        ->capture_default_str()
        ->check(cliRange(0u, 1024u));
    opt("--depth", s.depth, "Reflection/refraction depth (default: the scene's)")
        ->check(cliRange(0, 64));
    opt("--min-weight", s.minWeight,
        "Skip reflected and refracted rays weighing less than this in their pixel (0: the whole "
        "ray tree)")
        ->default_str("1/1024")
        ->check(cliRange(0.0f, 1.0f));
    flag("--no-precompute", s.noPrecompute,
         "Do not precompute per-frame primary-ray constants: each test computes its own (thesis "
         "3.1.1); the tile walk, which reads them per BVH leaf, gives way to single packets");
    flag("--no-primary-packets", s.noPrimaryPackets,
         "Trace primary rays one by one, not as 4x4 packets and 16x16 tiles over SIMD lanes "
         "(3.1.6)");
    flag("--no-camera-space", s.noCameraSpace,
         "Do not trace primary rays relative to the camera origin (3.1.2.1)");
    flag("--no-any-hit", s.noAnyHit,
         "Shadow rays search the closest hit instead of stopping at the first (3.1.2.2)");
    flag("--no-shadow-cache", s.noShadowCache,
         "Do not test each light's last occluder first (3.1.5.1)");
    flag("--no-shadow-packets", s.noShadowPackets,
         "Trace the shadow rays of primary hits one by one, not as packets over SIMD lanes");
    flag("--no-occluder-lists", s.noOccluderLists,
         "Shadow rays walk the BVH, not each object's list of what can lie between it and the "
         "light");
    flag("--no-bvh", s.noBvh, "Test every object for every ray (no BVH)");
    std::string targets;
    for (const std::string& n : simdNames()) {
        if (!targets.empty()) targets += ", ";
        targets += n;
    }
    opt("--simd", s.simd,
        "SIMD target of the lane kernels: " + targets + " (auto: the best this CPU runs)")
        ->capture_default_str();
    flag("--no-textures", s.noTextures, "Shade with the materials' plain colours");
    flag("--embree", s.embree,
         "Trace closest hits and shadow rays with Embree (the peer), same shading");
}

// The hybrid's options: primary modes, the ID pass, the adaptive grid.
void bindHybridSettings(CLI::App& cmd, FrameSettings& s, const std::string& group) {
    auto opt = [&](const std::string& name, auto& value, const std::string& help) {
        return cmd.add_option(name, value, help)->group(group);
    };
    opt("--primary", s.primary,
        "Primary rays: auto (the fastest exact mode: trace, as measured; the viewer measures "
        "each scene), trace, id-raw, id-fallback or id-exact (equals trace, through the ID "
        "pass)")
        ->capture_default_str();
    opt("--gl", s.gl, "GL backend of the ID pass: auto (EGL, then OSMesa, then CPU), egl, osmesa")
        ->capture_default_str();
    opt("--tess", s.tess,
        "Sphere proxies of the ID pass: impostor (a quad whose fragments intersect the true "
        "sphere), auto (per object, the coarsest icosphere within --tess-error), Npx (auto "
        "within N pixels), an icosphere by level or triangles (0 or 20, 5 or 20480), or uv:SxT")
        ->capture_default_str();
    opt("--tess-error", s.tessError,
        "Silhouette error in pixels of auto's icospheres (and of spheres that cannot be "
        "impostors: transformed, or around the camera)")
        ->capture_default_str()
        ->check(cliRange(0.01f, 1000.0f));
    opt("--proxy", s.proxy, "Proxies inscribed (vertices on the surface) or circumscribed")
        ->capture_default_str();
    opt("--subsample", s.subsample,
        "Adaptive subsampling on a grid of COLUMNSxROWS squares (e.g. 80x60) or of N-pixel "
        "squares (thesis 3.2.1); off: none")
        ->capture_default_str();
    opt("--min-square", s.minSquare,
        "Smallest square of the grid's subdivision, in pixels (1, 2, 4, ...); default 4 (or the "
        "square size if smaller), where a square that is not uniform is traced as one 4x4 "
        "packet")
        ->check(cliRange(1, 1024));
    opt("--grid-test", s.gridTest,
        "A square is uniform when its corner keys agree (corners) and also every ID-buffer "
        "pixel inside names the same object (ids)")
        ->capture_default_str();
    opt("--fill", s.fill,
        "Uniform squares: exact (traced against their one object), cpu or gl (interpolated; "
        "auto: gl on a GPU, cpu without one or on a software renderer such as llvmpipe)")
        ->capture_default_str();
    opt("--pixel-size", s.pixelSize, "One ray per NxN block of pixels (thesis table 4.2)")
        ->capture_default_str()
        ->check(cliRange(1, 16));
    opt("--spp", s.spp,
        "Anti-aliasing: samples a pixel, a square (4: 2x2 strata, jittered; the same image at "
        "any thread count); above 1 every sample is traced")
        ->capture_default_str()
        ->check(cliRange(1, 1024));
    cmd.add_flag(
           "--adaptive-spp", s.adaptiveSpp,
           "With --spp: supersample only the pixels at an edge of the one-ray frame (an object, "
           "shadow, highlight or texture step to a neighbour); the rest keep one ray, through "
           "--primary")
        ->group(group);
    opt("--frames-in-flight", s.framesInFlight,
        "Of several frames (render --frames, view): on queues each frame's ID pass while the "
        "frame before traces, off draws it in its own frame; auto: on, but in the viewer only on "
        "a GPU (a frame of latency, which on a software GL buys nothing)")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "on", "off"}));
    opt("--camera", s.camera,
        "The camera as JSON, e.g. the line the viewer's C key prints: {\"position\": [0, 1, -6], "
        "\"look_at\": [0, 0, 0], \"up\": [0, 1, 0], \"fov\": 45}; or auto: framed from the "
        "scene's bounds even where the file has a camera");
    opt("--eye", s.eye, "Camera position X,Y,Z (after --camera)");
    opt("--look-at", s.lookAt, "Point the camera looks at, X,Y,Z (after --camera)");
    opt("--up", s.up, "Camera up direction X,Y,Z (after --camera)");
    opt("--fov", s.fov, "Vertical field of view in degrees (after --camera)")
        ->check(cliRange(0.1f, 179.9f));
    opt("--shader-dir", s.shaderDir,
        "Read the GLSL from this folder instead of the embedded copies (development)");
}

}  // namespace

void bindFrameSettings(CLI::App& cmd, FrameSettings& s) {
    const std::string group = "Frame options (render, view, sweep, bench)";
    bindTraceSettings(cmd, s, group);
    bindHybridSettings(cmd, s, group);
}

void applyCamera(const CameraEdit& e, CameraDesc& c, const std::string& command, const Aabb& bounds,
                 const glm::dvec3& origin) {
    if (!e.any()) return;
    // A point of the file's coordinates in the scene's (SceneDesc::origin).
    auto local = [&](const Vec3& p) { return Vec3(glm::dvec3(p) - origin); };
    if (e.frame && !bounds.empty()) frameCamera(c, bounds);
    if (e.replace) {
        const int w = c.width, h = c.height;
        c = e.whole;
        c.position = local(c.position);
        c.lookAt = local(c.lookAt);
        c.width = w;
        c.height = h;
    }
    if (e.eye) c.position = local(e.eyeAt);
    if (e.lookAt) c.lookAt = local(e.lookAtPoint);
    if (e.up) c.up = e.upDir;
    if (e.fov > 0.0f) c.fovY = e.fov;
    if (!(glm::length(c.lookAt - c.position) > 0.0f))
        throw Error(command + ": the camera's position and look-at point must differ");
    if (!(glm::length(glm::cross(glm::normalize(c.lookAt - c.position), c.up)) >= 1e-6f))
        throw Error(command + ": the camera's up direction must not be parallel to its view");
}

TessOptions parseTess(const std::string& text, float errorPx, ProxyFit fit) {
    TessOptions tess;
    const bool pixels = text.size() > 2 && text.compare(text.size() - 2, 2, "px") == 0;
    if (text == "impostor" || text == "auto") {
        tess.impostors = text == "impostor";
        tess.errorPx = errorPx;  // auto, and spheres that cannot be impostors
    } else if (pixels) {
        // "1px": auto within that silhouette error (what --tess auto --tess-error 1 says).
        char* end = nullptr;
        const float px = std::strtof(text.c_str(), &end);
        if (end != text.c_str() + text.size() - 2 || !(px > 0.0f) || !std::isfinite(px))
            throw Error("tess: \"" + text + "\" must be a positive pixel error, e.g. 0.5px");
        tess.errorPx = px;
    } else {
        try {
            tess.sphere = parseSphereTessellation(text);
        } catch (const Error& e) {
            throw Error(std::string(e.what()) +
                        ", impostor, auto, or a pixel error such as 1px (auto within it)");
        }
        tess.errorPx = 0.0f;
    }
    tess.fit = fit;
    return tess;
}

std::string tessName(const TessOptions& tess) {
    if (tess.impostors) return "impostor spheres";
    if (tess.errorPx > 0.0f) return "auto (" + std::to_string(tess.errorPx) + " px)";
    return tess.sphere.name();
}

namespace {

Vec3 parseVec3(const std::string& option, const std::string& text) {
    Vec3 v(0.0f);
    const char* p = text.c_str();
    for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        v[i] = std::strtof(p, &end);
        const bool last = i == 2;
        if (end == p || !std::isfinite(v[i]) || (last ? *end != '\0' : *end != ','))
            throw Error(option + " must be three numbers X,Y,Z (got \"" + text + "\")");
        p = end + 1;
    }
    return v;
}

// A point of the camera: three numbers, none farther from the origin than single-precision rays
// can aim from (a coordinate of 1e30 squares past float's range, and the view turns to NaN).
Vec3 parsePoint(const std::string& option, const std::string& text) {
    const Vec3 p = parseVec3(option, text);
    constexpr float kFar = 1e7f;
    for (int i = 0; i < 3; ++i)
        if (std::abs(p[i]) > kFar)
            throw Error(option + " " + text + " is too far from the origin: each coordinate at " +
                        "most 1e7 (paprsek's rays are single precision)");
    return p;
}

CameraEdit parseCameraEdit(const FrameSettings& s) {
    CameraEdit e;
    if (s.camera == "auto") {
        e.frame = true;
    } else if (!s.camera.empty()) {
        // The viewer prints `"camera": {...}`; a bare object is taken too.
        std::string text = s.camera;
        const auto brace = text.find('{');
        if (brace == std::string::npos)
            throw Error("--camera must be a JSON object, e.g. {\"position\": [0, 1, -6]}");
        text = text.substr(brace);
        const SceneDesc d =
            parseSceneDesc("{\"camera\": " + text + ", \"objects\": []}", "--camera", "");
        e.replace = true;
        e.whole = d.camera;
    }
    if ((e.eye = !s.eye.empty())) e.eyeAt = parsePoint("--eye", s.eye);
    if ((e.lookAt = !s.lookAt.empty())) e.lookAtPoint = parsePoint("--look-at", s.lookAt);
    if ((e.up = !s.up.empty())) e.upDir = parseVec3("--up", s.up);
    e.fov = s.fov;
    return e;
}

FrameSetup resolveUnprefixed(const FrameSettings& s, int sceneWidth, int sceneHeight) {
    FrameSetup setup;
    FrameOptions& opt = setup.frame;
    opt.width = sceneWidth;
    opt.height = sceneHeight;
    if (!s.size.empty()) parseSize(s.size, opt.width, opt.height);
    opt.threads = s.threads;
    opt.trace.maxDepth = s.depth;
    opt.trace.minWeight = s.minWeight;
    opt.trace.precompute = !s.noPrecompute;
    opt.trace.cameraSpace = !s.noCameraSpace;
    opt.trace.primaryPackets = !s.noPrimaryPackets;
    opt.trace.anyHitShadows = !s.noAnyHit;
    opt.trace.shadowCache = !s.noShadowCache;
    opt.trace.useBvh = !s.noBvh;
    opt.trace.shadowPackets = !s.noShadowPackets;
    opt.trace.occluderLists = !s.noOccluderLists;
    checkSimd(s.simd);
    setup.simd = s.simd;
    opt.trace.textures = !s.noTextures;
    setup.primaryAuto = s.primary == "auto";
    if (!setup.primaryAuto) {
        try {
            opt.primary = parsePrimaryMode(s.primary);
        } catch (const Error& e) {
            throw Error(std::string(e.what()) + " or auto");  // --primary's one more name
        }
    }
    if (s.proxy != "inscribed" && s.proxy != "circumscribed")
        throw Error("--proxy must be inscribed or circumscribed");
    opt.fit = s.proxy == "inscribed" ? ProxyFit::Inscribed : ProxyFit::Circumscribed;
    setup.tess = parseTess(s.tess, s.tessError, opt.fit);
    parseGlBackend(s.gl);  // checked here; opened by whoever needs a context
    setup.gl = s.gl;

    if (s.pixelSize != 1 && s.pixelSize != 2 && s.pixelSize != 4 && s.pixelSize != 8 &&
        s.pixelSize != 16)
        throw Error("--pixel-size must be 1, 2, 4, 8 or 16");
    // The grid's details are kept without a grid too: the bench's grid rows use them.
    opt.grid.minSquare = s.minSquare > 0 ? s.minSquare : kDefaultMinSquare;
    if (s.gridTest != "ids" && s.gridTest != "corners")
        throw Error("--grid-test must be ids or corners");
    opt.grid.idTest = s.gridTest == "ids";
    if (!s.subsample.empty() && s.subsample != "off") {
        opt.grid.square = parseGridSquare(s.subsample, opt.width, opt.height);
        if (s.minSquare > 0)
            checkMinSquare(s.minSquare, opt.grid.square);
        else
            opt.grid.minSquare = std::min(kDefaultMinSquare, opt.grid.square);
        if (s.pixelSize != 1) throw Error("--pixel-size and --subsample cannot be combined");
    }
    if (setup.primaryAuto) opt.primary = autoPrimaryMode(opt);
    setup.fillAuto = s.fill == "auto";
    if (!setup.fillAuto) opt.grid.fill = parseGridFill(s.fill);
    opt.pixelSize = s.pixelSize;
    if (s.spp > 1024 || sampleSide(s.spp) == 0)
        throw Error("--spp must be a square from 1 to 1024: 1, 4, 9, 16, ... (got " +
                    std::to_string(s.spp) + ")");
    if (s.spp > 1 && (opt.grid.enabled() || s.pixelSize != 1))
        throw Error("--spp traces every sample: it goes with neither --subsample nor --pixel-size");
    opt.spp = s.spp;
    if (s.adaptiveSpp && s.spp == 1)
        throw Error(
            "--adaptive-spp chooses the pixels that --spp supersamples: give --spp 4 or "
            "more");
    opt.adaptiveSpp = s.adaptiveSpp;
#ifndef PAPRSEK_HAVE_EMBREE
    if (s.embree) throw Error("--embree: this build has no Embree (libembree-dev)");
#endif
    setup.embree = s.embree;
    setup.framesInFlight = s.framesInFlight == "on"    ? FramesInFlight::On
                           : s.framesInFlight == "off" ? FramesInFlight::Off
                                                       : FramesInFlight::Auto;
    setup.shaderDir = s.shaderDir;
    setup.camera = parseCameraEdit(s);
    return setup;
}

}  // namespace

PrimaryMode autoPrimaryMode(const FrameOptions& frame) {
    // The rule and its measurements: frame_settings.h.
    const bool gridReadsIds = frame.grid.enabled() && frame.grid.idTest;
    return gridReadsIds ? PrimaryMode::IdExact : PrimaryMode::Trace;
}

FrameSetup resolve(const FrameSettings& s, const std::string& command, int sceneWidth,
                   int sceneHeight) {
    try {
        return resolveUnprefixed(s, sceneWidth, sceneHeight);
    } catch (const Error& e) {
        throw Error(command + ": " + e.what());
    }
}

}  // namespace paprsek
