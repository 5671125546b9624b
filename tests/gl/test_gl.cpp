// The GL ID pass on a real GL (llvmpipe here and in CI; a GPU through EGL where there is one):
// the buffer against the exact first-hit IDs, EGL against OSMesa, and id-exact against the
// reference on every shipped scene, every tessellation level and random scenes. Skips only where
// no context can be created, and says so.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <cstdio>
#include <cstdlib>

#include <fstream>
#include <map>
#include <sstream>

#include "core/image_compare.h"
#include "core/rng.h"
#include "frame/cpu_id_source.h"
#include "frame/frame_renderer.h"
#include "frame_test_util.h"
#include "gl/gl_id_source.h"
#include "gl/overlay.h"
#include "gl/presenter.h"
#include "platform/gl_context.h"
#include "precision_oracle.h"
#include "test_util.h"

namespace paprsek {
namespace {

// A headless context of `backend`, or null with the reason in `why`.
std::unique_ptr<GlContext> contextOrSkip(GlBackend backend, std::string& why) {
    try {
        return createHeadlessContext(backend);
    } catch (const Error& e) {
        why = e.what();
        return nullptr;
    }
}

// In CI (CI set) a GL test that cannot make its context fails, so that the GL suite cannot
// vanish as skips; elsewhere it is skipped with the reason.
bool inCi() {
    const char* ci = std::getenv("CI");
    return ci && *ci;
}

#define REQUIRE_GL(ctx, backend)                                       \
    std::string ctx##Why;                                              \
    auto ctx = contextOrSkip(backend, ctx##Why);                       \
    if (!ctx && inCi()) FAIL() << "no GL context in CI: " << ctx##Why; \
    if (!ctx) GTEST_SKIP() << "no GL context can be created here: " << ctx##Why

std::string shipped(const std::string& name) {
    if (name.rfind("spheres", 0) == 0)
        return std::string(PAPRSEK_BUILD_DIR) + "/scenes/" + name + ".json";
    return test::sourcePath("assets/scenes/" + name + ".json");
}

// A shipped-scene test's parameter: a scene's name, through the default backend (EGL where it
// can be made), or "osmesa_" and the name: the same test through OSMesa, so that the properties
// are checked on both backends' renderers (the same llvmpipe here; a GPU's EGL elsewhere).
GlBackend backendOf(const std::string& param) {
    return param.rfind("osmesa_", 0) == 0 ? GlBackend::OsMesa : GlBackend::Auto;
}
std::string sceneOf(const std::string& param) {
    return param.rfind("osmesa_", 0) == 0 ? param.substr(7) : param;
}

struct Pass {
    IdBuffer ids;
    ProxyPlan plan;
};

// smallTraced: the plan of id-exact frames, which leaves small objects out of the pass.
Pass glPass(const Scene& scene, const Camera& cam, const TessOptions& tess,
            bool smallTraced = false) {
    Pass p;
    planProxies(scene, cam, tess, p.plan, smallTraced);
    GlIdSource source;
    source.render(cam, p.plan, p.ids);
    return p;
}

TessOptions ico(int level, ProxyFit fit = ProxyFit::Inscribed) {
    TessOptions t;
    t.sphere.level = level;
    t.fit = fit;
    return t;
}

// Pixels whose buffered ID differs from the exact first hit, and those of them that lie outside
// the band that id-exact re-traces.
struct Mismatch {
    size_t total = 0, outsideBand = 0;
};

Mismatch mismatches(const std::shared_ptr<const Scene>& scene, const TessOptions& tess) {
    Camera cam = scene->camera();
    Pass p = glPass(*scene, cam, tess);
    IdBuffer exact = test::exactIds(*scene, cam);
    FrameOptions opt;
    opt.primary = PrimaryMode::IdExact;
    opt.fit = tess.fit;
    FrameRenderer r(scene, opt);
    r.render(&p.ids, &p.plan);
    Mismatch m;
    for (size_t i = 0; i < exact.ids.size(); ++i)
        if (exact.ids[i] != p.ids.ids[i]) {
            ++m.total;
            m.outsideBand += r.band()[i] == 0;
        }
    return m;
}

class GlBackends : public ::testing::TestWithParam<GlBackend> {};

TEST_P(GlBackends, BufferEqualsExactIdsOutsideTheSilhouetteBandAndImprovesWithLevel) {
    REQUIRE_GL(ctx, GetParam());
    // Scenes without CSG cuts: there a proxy covers the hole by design.
    for (const char* name : {"scene1", "scene2", "scene3", "glass", "spheres1000"}) {
        auto scene = test::cachedScene(shipped(name));
        size_t previous = SIZE_MAX;
        for (int level = 0; level <= 5; ++level) {
            Mismatch m = mismatches(scene, ico(level));
            EXPECT_EQ(m.outsideBand, 0u) << name << " level " << level;
            if (level <= 3) {
                EXPECT_LE(m.total, previous) << name << " level " << level;
            }
            previous = m.total;
        }
    }
    // On the 120 spheres of scene1 the coarsest level is far worse than the finest.
    auto scene1 = test::cachedScene(shipped("scene1"));
    EXPECT_GT(mismatches(scene1, ico(0)).total, 10 * mismatches(scene1, ico(5)).total + 1);
}

TEST_P(GlBackends, ImpostorSpheresAreExactOutsideOnePixelOfIdEdges) {
    REQUIRE_GL(ctx, GetParam());
    TessOptions impostors;
    impostors.errorPx = 1.0f;
    impostors.impostors = true;
    for (const char* name : {"scene1", "scene2", "scene3", "glass", "spheres1000"}) {
        auto scene = test::cachedScene(shipped(name));
        Camera cam = scene->camera();
        Pass p = glPass(*scene, cam, impostors);
        // Every untransformed sphere is an impostor: two triangles, no silhouette error.
        size_t spheres = 0, transformed = 0;
        for (const SceneObject& o : scene->objects)
            if (std::holds_alternative<Sphere>(o.prim.shape))
                ++(o.prim.worldFromObject.isIdentity() ? spheres : transformed);
        size_t quads = 0;
        for (const ProxyPart& part : p.plan.parts) quads += part.kind == ProxyPart::Kind::Impostor;
        EXPECT_EQ(quads, spheres) << name;
        if (transformed == 0) {
            EXPECT_EQ(p.plan.maxErrorPx, 0.0f) << name;
        }
        Mismatch m = mismatches(scene, impostors);
        EXPECT_EQ(m.outsideBand, 0u) << name;
        // Fewer wrong IDs than the icospheres within a pixel that they replace.
        TessOptions meshes = impostors;
        meshes.impostors = false;
        EXPECT_LT(m.total, mismatches(scene, meshes).total) << name;
    }
}

// The precision oracle's hard scenes (long lenses, tiny and far spheres, far from the origin)
// through the GL ID pass: id-exact shows the oracle's object at every decidable pixel with
// impostors and with icospheres, and so do id-raw and id-fallback with impostors away from ID
// edges (the one-pixel rasterization band, where they trust the buffer by design).
TEST_P(GlBackends, HardScenesShowTheOraclesObjectThroughTheIdPass) {
    REQUIRE_GL(ctx, GetParam());
    const int w = 160, h = 120;
    TessOptions impostors;
    impostors.errorPx = 1.0f;
    impostors.impostors = true;
    for (int k = 0; k < 8; ++k) {
        auto scene =
            test::sceneFromText(test::randomScene(0x9e3779b97f4a7c15ull * std::uint64_t(k + 1)));
        const Camera cam = scene->camera(w, h);
        for (const TessOptions& tess : {impostors, ico(1), ico(3)}) {
            const Pass p = glPass(*scene, cam, tess);
            for (PrimaryMode mode :
                 {PrimaryMode::IdExact, PrimaryMode::IdRaw, PrimaryMode::IdFallback}) {
                if (mode != PrimaryMode::IdExact && !tess.impostors) continue;
                FrameOptions opt;
                opt.width = w;
                opt.height = h;
                opt.primary = mode;
                FrameRenderer r(scene, opt);
                const FrameBuffers& b = r.render(&p.ids, &p.plan);
                // id-raw and id-fallback: judged one pixel away from any ID edge of the buffer.
                FrameBuffers judged = b;
                if (mode != PrimaryMode::IdExact)
                    for (int y = 0; y < h; ++y)
                        for (int x = 0; x < w; ++x) {
                            bool edge = false;
                            for (int dy = -1; dy <= 1; ++dy)
                                for (int dx = -1; dx <= 1; ++dx) {
                                    const int u = std::clamp(x + dx, 0, w - 1),
                                              v = std::clamp(y + dy, 0, h - 1);
                                    edge = edge || p.ids.at(u, v) != p.ids.at(x, y);
                                }
                            // An edge pixel is given the oracle's answer (not judged).
                            if (edge) {
                                const int want = test::expectedObject(
                                    *scene, test::oracleRay(scene->cameraDesc, w, h, x, y));
                                judged.ids[size_t(y) * w + size_t(x)] =
                                    want >= 0 ? objectIdFromIndex(std::uint32_t(want)) : kNoObject;
                            }
                        }
                test::Tally t;
                test::tallyFrame(*scene, judged, w, h, t);
                EXPECT_EQ(t.wrong, 0u)
                    << "scene " << k << ", " << primaryModeName(mode) << ", "
                    << (tess.impostors ? "impostors" : tess.sphere.name()) << ": " << t.wrong
                    << " of " << t.decided << ", first " << t.first;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EglAndOsMesa, GlBackends,
                         ::testing::Values(GlBackend::Egl, GlBackend::OsMesa),
                         [](const auto& info) {
                             return std::string(info.param == GlBackend::Egl ? "egl" : "osmesa");
                         });

TEST(GlContexts, HeadlessContextsLoadGlAndHaveNoDefaultFramebuffer) {
    // Each backend on its own: one missing does not drop the other's checks.
    std::string missing;
    for (GlBackend backend : {GlBackend::Egl, GlBackend::OsMesa}) {
        std::string why;
        auto ctx = contextOrSkip(backend, why);
        if (!ctx) {
            missing += (missing.empty() ? "" : "; ") + why;
            continue;
        }
        EXPECT_NE(ctx->procAddress("glReadPixels"), nullptr) << ctx->name();
        int w = -1, h = -1;
        ctx->size(w, h);
        EXPECT_EQ(w, 0);
        EXPECT_EQ(h, 0);
        // At least the 4.5 core profile paprsek asks for (a driver may give 4.6).
        GlInfo info = currentGlInfo();
        int major = 0, minor = 0;
        EXPECT_EQ(std::sscanf(info.version.c_str(), "%d.%d", &major, &minor), 2) << info.version;
        EXPECT_GE(major * 10 + minor, 45) << info.version;
    }
    if (!missing.empty() && inCi()) FAIL() << "no GL context in CI: " << missing;
    if (!missing.empty()) GTEST_SKIP() << "no GL context can be created here: " << missing;
}

// Two backends on the same renderer rasterize the same buffers; EGL on a GPU is another
// renderer (its rounding rules its own), whose buffers the property tests check instead.
TEST(GlIdPass, EglAndOsMesaGiveIdenticalBuffersOnTheSameRenderer) {
    for (const char* name : {"default", "scene1", "csg"}) {
        auto scene = test::cachedScene(shipped(name));
        Camera cam = scene->camera();
        IdBuffer egl, osmesa;
        std::string eglRenderer, osmesaRenderer;
        {
            REQUIRE_GL(ctx, GlBackend::Egl);
            eglRenderer = currentGlInfo().renderer;
            egl = glPass(*scene, cam, ico(2)).ids;
        }
        {
            REQUIRE_GL(ctx, GlBackend::OsMesa);
            osmesaRenderer = currentGlInfo().renderer;
            osmesa = glPass(*scene, cam, ico(2)).ids;
        }
        if (eglRenderer != osmesaRenderer)
            GTEST_SKIP() << "EGL runs " << eglRenderer << ", OSMesa " << osmesaRenderer
                         << ": different rasterizers need not agree bit for bit";
        EXPECT_EQ(egl.ids, osmesa.ids) << name << " on " << eglRenderer;
    }
}

// The ID pass's GL errors and sync statuses are named and written in hexadecimal (they were
// decimal numbers after "0x").
TEST(GlIdPass, ErrorCodesAreNamedInHexadecimal) {
    EXPECT_EQ(glCodeText(0x0502), "GL_INVALID_OPERATION (0x0502)");
    EXPECT_EQ(glCodeText(0x0505), "GL_OUT_OF_MEMORY (0x0505)");
    EXPECT_EQ(glCodeText(0x911B), "GL_TIMEOUT_EXPIRED (0x911B)");
    EXPECT_EQ(glCodeText(0x911D), "GL_WAIT_FAILED (0x911D)");
    EXPECT_EQ(glCodeText(0x1234), "0x1234");
}

TEST(GlIdPass, RowsComeBackTopFirst) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    // One sphere in the upper half of the view: its IDs must be in the upper rows.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 40, "resolution": [64, 48]},
      "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 1}]})");
    Pass p = glPass(*scene, scene->camera(), ico(3));
    size_t top = 0, bottom = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) (y < 24 ? top : bottom) += p.ids.at(x, y) != kNoObject;
    EXPECT_GT(top, 50u);
    EXPECT_EQ(bottom, 0u);
}

// Frames in flight: a pass is submitted, other GL work (the presenter composing a frame of
// another size) and the plan's reuse come between, then it is collected: the IDs are those of
// the camera it was submitted for, as a pass drawn at once gives them, with the copy of the IDs
// queued in submit (a GPU) or made in collect (software GL). One pass is in flight at a time.
TEST(GlIdPass, APassCollectedAfterOtherWorkIsThePassOfItsOwnCamera) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    auto scene = test::cachedScene(shipped("scene1"));
    const Camera a = scene->camera(160, 120);
    Camera b = a;
    b.position += 0.8f * b.right + 0.3f * b.up;
    for (bool readInSubmit : {true, false}) {
        SCOPED_TRACE(readInSubmit ? "read in submit" : "read in collect");
        GlIdSource source("", readInSubmit);
        EXPECT_TRUE(source.overlaps());
        ProxyPlan plan;
        IdBuffer atOnceA, atOnceB, got;
        planProxies(*scene, a, ico(2), plan);
        source.render(a, plan, atOnceA);
        planProxies(*scene, b, ico(2), plan);
        source.render(b, plan, atOnceB);
        ASSERT_NE(atOnceA.ids, atOnceB.ids) << "the cameras must see different buffers";

        source.submit(b, plan);
        EXPECT_THROW(source.submit(b, plan), Error) << "a second pass while one is in flight";
        planProxies(*scene, a, ico(2), plan);  // the plan is the caller's again
        GlPresenter presenter;
        Image cpu(64, 48, Rgb(0.25f)), composed;
        presenter.compose(cpu, GridMesh{}, composed);
        source.collect(got);
        EXPECT_EQ(got.width, 160);
        EXPECT_EQ(got.height, 120);
        EXPECT_EQ(got.ids, atOnceB.ids);
        EXPECT_THROW(source.collect(got), Error) << "nothing is in flight";

        source.submit(a, plan);
        source.collect(got);
        EXPECT_EQ(got.ids, atOnceA.ids);
    }
}

// The viewer's display blended on the CPU (Overlay::composite, where GL draws nothing over the
// frame's bytes) is GL's own blend of it: the same pixels covered, each channel within one step.
TEST(GlOverlay, TheDisplayBlendedOnTheCpuIsGlsBlend) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    const int w = 96, h = 64;
    std::vector<std::uint32_t> base(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            base[size_t(y) * size_t(w) + size_t(x)] =
                0xff000000u | std::uint32_t(x * 2) | std::uint32_t(y * 3) << 8 | 0x400000u;
    Overlay overlay;
    overlay.rect(0.0f, 0.0f, 60.0f, 30.0f, Rgb(0.1f, 0.1f, 0.12f), 0.55f);
    overlay.text(4.0f, 4.0f, "fps 123.4\nid-exact", Rgb(1.0f, 0.3f, 0.3f), 2.0f);
    overlay.rect(50.0f, 20.0f, 1.0f, 40.0f, Rgb(0.0f, 1.0f, 1.0f), 0.8f);
    // GL: the bytes in an RGBA8 target, the overlay drawn over them, read back.
    GLuint tex = 0, fbo = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, w, h);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    overlay.draw(w, h);
    std::vector<std::uint32_t> gl(base.size());
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, gl.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    std::vector<std::uint32_t> cpu = base;
    overlay.composite(cpu.data(), w, h);
    size_t changed = 0, far = 0;
    for (size_t i = 0; i < cpu.size(); ++i) {
        changed += cpu[i] != base[i];
        for (int c = 0; c < 3; ++c) {
            const int a = int(cpu[i] >> (8 * c) & 0xffu), b = int(gl[i] >> (8 * c) & 0xffu);
            far += std::abs(a - b) > 1;
        }
    }
    EXPECT_GT(changed, 1000u) << "the display covers the panel";
    EXPECT_EQ(far, 0u) << "channels more than one step from GL's blend";
}

// id-exact against the reference, on every shipped scene and tessellation.
class IdExactShipped : public ::testing::TestWithParam<std::string> {};

TEST_P(IdExactShipped, EqualsTheReferenceAtEveryTessellation) {
    REQUIRE_GL(ctx, backendOf(GetParam()));
    auto scene = test::cachedScene(shipped(sceneOf(GetParam())));
    FrameOptions refOpt;
    FrameRenderer reference(scene, refOpt);
    const std::vector<Rgb> ref = reference.render().color.pixels();
    // Every level up to 20,480 triangles per sphere; the two largest scenes stop at 320, since
    // 100,000 spheres of 20,480 triangles are 2 billion triangles, minutes per frame on llvmpipe.
    const bool large = scene->objects.size() > 5000;
    std::vector<TessOptions> levels;
    for (int l = 0; l <= (large ? 2 : 5); ++l) levels.push_back(ico(l));
    for (const char* uv : {"uv:8x6", "uv:30x22"}) {  // the thesis's 80 and 1260 triangles
        TessOptions t;
        t.sphere = parseSphereTessellation(uv);
        levels.push_back(t);
    }
    levels.push_back(ico(0, ProxyFit::Circumscribed));
    levels.push_back(ico(3, ProxyFit::Circumscribed));
    TessOptions automatic;
    automatic.errorPx = 1.0f;
    levels.push_back(automatic);
    TessOptions impostors = automatic;  // render's default
    impostors.impostors = true;
    levels.push_back(impostors);
    for (const TessOptions& t : levels) {
        // render's default plans without the small objects (they are traced): that plan too.
        for (bool smallTraced : {false, true}) {
            if (smallTraced && !t.impostors) continue;
            Camera cam = scene->camera();
            Pass p = glPass(*scene, cam, t, smallTraced);
            FrameOptions opt;
            opt.primary = PrimaryMode::IdExact;
            opt.fit = t.fit;
            FrameRenderer r(scene, opt);
            const std::vector<Rgb>& img = r.render(&p.ids, &p.plan).color.pixels();
            size_t differing = 0;
            for (size_t i = 0; i < img.size(); ++i) differing += !(img[i] == ref[i]);
            EXPECT_EQ(differing, 0u)
                << t.sphere.name() << (t.fit == ProxyFit::Circumscribed ? " circumscribed" : "")
                << (t.errorPx > 0 ? " auto" : "") << (t.impostors ? " impostors" : "")
                << (smallTraced ? " without the small objects" : "");
        }
    }
}

INSTANTIATE_TEST_SUITE_P(All, IdExactShipped,
                         ::testing::Values("default", "scene1", "scene2", "scene3", "csg", "glass",
                                           "spheres1000", "spheres10000", "spheres100000"));
// Through OSMesa too, on the scenes of every kind but the largest (seconds, not minutes).
INSTANTIATE_TEST_SUITE_P(OsMesa, IdExactShipped,
                         ::testing::Values("osmesa_scene1", "osmesa_scene2", "osmesa_csg",
                                           "osmesa_glass", "osmesa_spheres1000"));

// Random scenes: overlapping and touching spheres, boxes and planes, random cameras.
std::string randomScene(Rng& rng) {
    // Built with a stream: GCC 12 warns falsely (-Wrestrict) on chains of std::string +.
    std::ostringstream o;
    auto vec = [&](float lo, float hi) {
        std::ostringstream v;
        v << "[" << rng.uniform(lo, hi) << ", " << rng.uniform(lo, hi) << ", "
          << rng.uniform(lo, hi) << "]";
        return v.str();
    };
    o << "{\"objects\": [{\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": 0}";
    int n = 3 + int(rng.next() % 12);
    for (int i = 0; i < n; ++i) {
        o << ",\n";
        switch (rng.next() % 4) {
            case 0:
            case 1: {
                float r = rng.uniform(0.2f, 1.2f);
                // Half of them rest exactly on the ground: touching.
                float y = rng.next() % 2 ? r : rng.uniform(-0.5f, 2.5f);
                o << "{\"type\": \"sphere\", \"center\": [" << rng.uniform(-3, 3) << ", " << y
                  << ", " << rng.uniform(-3, 3) << "], \"radius\": " << r
                  << ", \"material\": \"m\"}";
                break;
            }
            case 2:
                o << "{\"type\": \"box\", \"center\": " << vec(-2.5f, 2.5f)
                  << ", \"size\": " << vec(0.3f, 2.0f)
                  << ", \"transform\": {\"rotate\": " << vec(-40, 40) << "}}";
                break;
            default:
                o << "{\"type\": \"sphere\", \"center\": " << vec(-2, 2)
                  << ", \"radius\": " << rng.uniform(0.3f, 1.0f)
                  << ", \"transform\": {\"scale\": " << vec(0.5f, 1.6f)
                  << ", \"rotate\": " << vec(-60, 60) << "}}";
        }
    }
    if (rng.next() % 3 == 0)
        o << ",\n{\"type\": \"plane\", \"normal\": [0.2, 0, -1], \"offset\": -4}";
    float az = rng.uniform(0, 2 * kPi), dist = rng.uniform(5, 12);
    o << "],\n\"camera\": {\"position\": [" << dist * std::cos(az) << ", " << rng.uniform(0.5f, 6)
      << ", " << dist * std::sin(az) << "], \"look_at\": " << vec(-1, 1)
      << ", \"fov\": " << rng.uniform(30, 70) << ", \"resolution\": [96, 72]},\n"
      << "\"lights\": [{\"position\": [3, 8, -4]}, {\"position\": [-5, 5, 2], \"intensity\": "
         "0.5}],\n"
      << "\"materials\": {\"m\": {\"reflect\": 0.3, \"specular\": 0.5}}}";
    return o.str();
}

// The property tests, through EGL (or what the default backend gives) and through OSMesa.
class IdExactProperty : public ::testing::TestWithParam<GlBackend> {};

TEST_P(IdExactProperty, RandomScenesAndCamerasDifferFromTheReferenceInNoPixel) {
    REQUIRE_GL(ctx, GetParam());
    Rng rng(20261212);
    size_t rawDiffering = 0, fallbackDiffering = 0, trusted = 0, pixels = 0, culledParts = 0;
    for (int s = 0; s < 200; ++s) {
        std::string json = randomScene(rng);
        auto scene = test::sceneFromText(json);
        Camera cam = scene->camera();
        TessOptions t = ico(int(rng.next() % 4),
                            rng.next() % 4 ? ProxyFit::Inscribed : ProxyFit::Circumscribed);
        Pass p = glPass(*scene, cam, t);
        FrameOptions opt;
        opt.width = cam.width;
        opt.height = cam.height;
        FrameRenderer reference(scene, opt);
        const std::vector<Rgb> ref = reference.render().color.pixels();
        for (PrimaryMode mode :
             {PrimaryMode::IdExact, PrimaryMode::IdFallback, PrimaryMode::IdRaw}) {
            opt.primary = mode;
            opt.fit = t.fit;
            FrameRenderer r(scene, opt);
            const std::vector<Rgb>& img = r.render(&p.ids, &p.plan).color.pixels();
            size_t differing = 0;
            for (size_t i = 0; i < img.size(); ++i) differing += !(img[i] == ref[i]);
            if (mode == PrimaryMode::IdExact) {
                ASSERT_EQ(differing, 0u) << "scene " << s << " " << t.sphere.name() << "\n" << json;
                trusted += r.stats().primary.trusted;
                pixels += img.size();
                // The plan that leaves the small objects out of the pass: exact as well.
                Pass culled = glPass(*scene, cam, t, true);
                culledParts += p.plan.parts.size() - culled.plan.parts.size();
                FrameRenderer rc(scene, opt);
                const std::vector<Rgb>& imgc = rc.render(&culled.ids, &culled.plan).color.pixels();
                size_t differingCulled = 0;
                for (size_t i = 0; i < imgc.size(); ++i) differingCulled += !(imgc[i] == ref[i]);
                ASSERT_EQ(differingCulled, 0u)
                    << "scene " << s << " " << t.sphere.name() << " culled\n"
                    << json;
            } else
                (mode == PrimaryMode::IdRaw ? rawDiffering : fallbackDiffering) += differing;
        }
    }
    // The thesis's modes do differ, or the property above would prove nothing.
    EXPECT_GT(rawDiffering, 0u);
    EXPECT_GT(fallbackDiffering, 0u);
    // ... and id-exact must owe its exactness to the ID buffer, not to re-tracing everything.
    EXPECT_GT(trusted, pixels / 2);
    // ... and the culled plans did leave objects out.
    EXPECT_GT(culledParts, 0u);
    std::printf(
        "random scenes: id-raw differs in %zu pixels, id-fallback in %zu, id-exact in 0 "
        "(%zu of %zu pixels trusted)\n",
        rawDiffering, fallbackDiffering, trusted, pixels);
}

// A scene of thousands of objects, whose id-exact plan walks the BVH (subtrees off the screen
// or a few dozen pixels wide traced, not drawn): spheres from specks to large ones, transformed
// spheres and boxes, a floor; cameras outside the cloud, inside it, at a sphere's surface and
// with a tessellation whose proxies fall short of their silhouettes (the walk then widens its
// margin). Every pixel is the reference's, and the walk visits far fewer nodes than the
// scene has objects.
TEST_P(IdExactProperty, LargeScenesPlannedThroughTheBvhDifferFromTheReferenceInNoPixel) {
    REQUIRE_GL(ctx, GetParam());
    Rng rng(20261218);
    std::ostringstream o;
    o << "{\"objects\": [{\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": 0}";
    const int n = 6000;
    for (int i = 0; i < n; ++i) {
        const float x = rng.uniform(-20, 20), y = rng.uniform(0, 12), z = rng.uniform(-20, 20);
        o << ",\n";
        switch (i % 10) {
            case 0:
                o << "{\"type\": \"box\", \"center\": [" << x << ", " << y << ", " << z
                  << "], \"size\": [0.6, 0.3, 0.9], \"transform\": {\"rotate\": [20, " << i
                  << ", 10]}}";
                break;
            case 1:
                o << "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 0.4, "
                     "\"transform\": {\"translate\": ["
                  << x << ", " << y << ", " << z << "], \"scale\": [1.5, 0.7, 1]}}";
                break;
            case 2:
                o << "{\"type\": \"sphere\", \"center\": [" << x << ", " << y << ", " << z
                  << "], \"radius\": " << rng.uniform(0.8f, 2.0f) << ", \"material\": \"m\"}";
                break;
            default:
                o << "{\"type\": \"sphere\", \"center\": [" << x << ", " << y << ", " << z
                  << "], \"radius\": " << rng.uniform(0.01f, 0.3f) << "}";
        }
    }
    o << "],\n\"camera\": {\"position\": [0, 30, 60], \"look_at\": [0, 4, 0], \"fov\": 50, "
         "\"resolution\": [128, 96]},\n"
      << "\"lights\": [{\"position\": [10, 40, 20]}],\n"
      << "\"materials\": {\"m\": {\"reflect\": 0.3, \"specular\": 0.5}}}";
    auto scene = test::sceneFromText(o.str());
    ASSERT_GT(scene->bounded.size(), 4096u);
    const Vec3 someSphere = shapeAs<Sphere>(scene->objects[4].prim.shape).center;
    struct View {
        Vec3 eye, at;
    };
    const View views[] = {{Vec3(0, 30, 60), Vec3(0, 4, 0)},                     // the whole cloud
                          {Vec3(0, 6, 0), Vec3(10, 4, 3)},                      // inside it
                          {Vec3(-30, 2, 0), Vec3(0, 6, 0)},                     // low, across it
                          {someSphere + Vec3(0.0f, 0.0f, 0.35f), someSphere}};  // at a speck
    size_t walked = 0, trusted = 0, pixels = 0;
    for (const View& v : views)
        for (bool impostors : {true, false}) {
            SCOPED_TRACE(testing::Message() << v.eye.x << " " << v.eye.y << " " << v.eye.z
                                            << (impostors ? " impostors" : " ico 1"));
            CameraDesc d;
            d.position = v.eye;
            d.lookAt = v.at;
            d.fovY = 50.0f;
            const Camera cam = Camera::fromDesc(d, 128, 96);
            TessOptions t = ico(1);
            t.impostors = impostors;
            Pass p = glPass(*scene, cam, t, true);
            EXPECT_GT(p.plan.walkedNodes, 0u);
            EXPECT_LT(p.plan.walkedNodes, size_t(n) / 2);
            walked += p.plan.walkedNodes;
            FrameOptions opt;
            opt.width = cam.width;
            opt.height = cam.height;
            FrameRenderer reference(scene, opt);
            reference.setCamera(cam);
            const std::vector<Rgb> ref = reference.render().color.pixels();
            opt.primary = PrimaryMode::IdExact;
            opt.fit = t.fit;
            FrameRenderer r(scene, opt);
            r.setCamera(cam);
            const std::vector<Rgb>& img = r.render(&p.ids, &p.plan).color.pixels();
            size_t differing = 0;
            for (size_t i = 0; i < img.size(); ++i) differing += !(img[i] == ref[i]);
            EXPECT_EQ(differing, 0u);
            trusted += r.stats().primary.trusted;
            pixels += img.size();
        }
    // The buffer still serves: the large objects and the floor are drawn and trusted.
    EXPECT_GT(trusted, pixels / 10);
    std::printf(
        "large scene: %zu nodes walked over 8 plans of %d objects, %zu of %zu pixels "
        "trusted\n",
        walked, n, trusted, pixels);
}

// Faces that lie in one plane: axis-aligned boxes standing on the floor and on each other,
// seen from above, from the side and from below the floor, where the floor and a box's bottom
// face are hit at one distance up to rounding. Their interiors are disjoint, so no neighbour
// list names them; only the box case of id-exact's proof (the objects whose boxes hold the hit
// point) sends those pixels to the reference (with that case dropped this test fails).
TEST_P(IdExactProperty, CoplanarFacesOfTouchingBoxesAndTheFloorDifferInNoPixel) {
    REQUIRE_GL(ctx, GetParam());
    const std::string boxes = R"({"type": "plane", "normal": [0, 1, 0], "offset": 0},
        {"type": "box", "min": [-1, 0, -1], "max": [1, 1, 1]},
        {"type": "box", "min": [-1, 1, -1], "max": [1, 2, 1]},
        {"type": "box", "min": [1, 0, -1], "max": [2.5, 1.5, 1]},
        {"type": "box", "min": [-0.5, 2, -0.5], "max": [0.5, 2.5, 0.5]})";
    const char* cameras[] = {
        R"({"position": [0, -3, -6], "look_at": [0, 0, 0]})",         // below the floor
        R"({"position": [0.3, -0.001, -7], "look_at": [0, 0, 0]})",   // grazing, just below
        R"({"position": [4, 6, -7], "look_at": [0, 1, 0]})",          // above
        R"({"position": [-7, 1.0, 0.2], "look_at": [0, 1, 0]})",      // level with a shared face
        R"({"position": [1.0, 1.5, -8], "look_at": [1.0, 1.5, 0]})",  // along the step
    };
    size_t pixels = 0, trusted = 0;
    for (const char* camera : cameras) {
        auto scene = test::sceneFromText(
            std::string(R"({"camera": )") + camera +
            R"(, "lights": [{"position": [3, 8, -4]}, {"position": [-2, -5, -3]}],
            "objects": [)" +
            boxes + "]}");
        const Camera cam = scene->camera(160, 120);
        const Pass p = glPass(*scene, cam, ico(0));
        FrameOptions opt;
        opt.width = cam.width;
        opt.height = cam.height;
        FrameRenderer reference(scene, opt);
        reference.setCamera(cam);
        const FrameBuffers ref = reference.render();
        opt.primary = PrimaryMode::IdExact;
        FrameRenderer r(scene, opt);
        r.setCamera(cam);
        const FrameBuffers& img = r.render(&p.ids, &p.plan);
        size_t differing = 0;
        for (size_t i = 0; i < img.ids.size(); ++i)
            differing +=
                !(img.color.pixels()[i] == ref.color.pixels()[i]) || img.ids[i] != ref.ids[i];
        EXPECT_EQ(differing, 0u) << camera;
        EXPECT_EQ(test::nonFinitePixels(img.color), 0u);
        pixels += img.ids.size();
        trusted += r.stats().primary.trusted;
    }
    EXPECT_GT(trusted, pixels / 2);
}

// Spheres resting on the floor, seen from straight below through the centre pixel of an image
// of odd size, so that the pixel's ray meets the floor and the sphere at the one contact point:
// one distance up to rounding, and the reference shows the sphere wherever its distance rounds
// to no more than the floor's. The two touch without overlapping, so no neighbour list names
// them, and the sphere's proxy, inside it, lost the depth test to the floor: only the box case
// of id-exact's proof (the objects whose boxes hold A's hit point) sends that pixel to the
// reference, in the packets' doubtLanes and, with --pixel-size 2 (one ray a block, through
// resolve), in the scalar doubt(). With either case dropped this test fails.
TEST_P(IdExactProperty, ASphereTouchingTheFloorAtAPixelCentreDiffersInNoPixel) {
    REQUIRE_GL(ctx, GetParam());
    for (int pixelSize : {1, 2}) {
        Rng rng(31337);
        int sphereAtContact = 0, differing = 0;
        for (int s = 0; s < 40; ++s) {
            const float r = rng.uniform(0.2f, 3.0f), d = rng.uniform(2.0f, 30.0f);
            const float cx = rng.uniform(-5.0f, 5.0f), cz = rng.uniform(-5.0f, 5.0f);
            std::ostringstream o;
            o << R"({"camera": {"position": [)" << cx << ", " << -d << ", " << cz
              << R"(], "look_at": [)" << cx << ", 0, " << cz << R"(], "up": [0, 0, 1], "fov": 20},
                "lights": [{"position": [3, 8, -4]}, {"position": [-2, -5, -3]}],
                "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0},
                            {"type": "sphere", "center": [)"
              << cx << ", " << r << ", " << cz << R"(], "radius": )" << r << "}]}";
            auto scene = test::sceneFromText(o.str());
            // The centre pixel (20, 16) starts a block of two.
            const Camera cam = scene->camera(41, 33);
            const Pass p = glPass(*scene, cam, ico(0));
            FrameOptions opt;
            opt.width = cam.width;
            opt.height = cam.height;
            opt.pixelSize = pixelSize;
            FrameRenderer reference(scene, opt);
            reference.setCamera(cam);
            const FrameBuffers ref = reference.render();
            const std::size_t centre =
                std::size_t(cam.height / 2) * std::size_t(cam.width) + std::size_t(cam.width / 2);
            sphereAtContact += ref.ids[centre] == objectIdFromIndex(1);
            opt.primary = PrimaryMode::IdExact;
            FrameRenderer r2(scene, opt);
            r2.setCamera(cam);
            const FrameBuffers& img = r2.render(&p.ids, &p.plan);
            for (size_t i = 0; i < img.ids.size(); ++i)
                differing +=
                    !(img.color.pixels()[i] == ref.color.pixels()[i]) || img.ids[i] != ref.ids[i];
        }
        EXPECT_EQ(differing, 0) << "pixel size " << pixelSize;
        EXPECT_GT(sphereAtContact, 3) << "pixel size " << pixelSize;  // the case happened
    }
}

// Random meshes beside spheres and a floor: triangle soups (non-manifold, self-intersecting,
// some triangles facing away) and concave star prisms read from OBJ files through the model
// importer (ear-clipped caps, file normals against the winding on some faces), crossing the
// spheres and each other, from random cameras: id-exact is the reference in every pixel.
TEST_P(IdExactProperty, RandomMeshScenesDifferFromTheReferenceInNoPixel) {
    REQUIRE_GL(ctx, GetParam());
    const auto dir = test::tempDir("random-meshes");
    Rng rng(20261217);
    size_t trusted = 0, pixels = 0, meshPixels = 0;
    for (int s = 0; s < 60; ++s) {
        std::ostringstream o;
        o << "{\"objects\": [{\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": 0}";
        const int meshes = 1 + int(rng.next() % 3);
        for (int m = 0; m < meshes; ++m) {
            const float cx = rng.uniform(-2, 2), cy = rng.uniform(0, 2), cz = rng.uniform(-2, 2);
            if (rng.next() % 2) {
                const int tris = 3 + int(rng.next() % 25);
                o << ",\n{\"type\": \"mesh\", \"vertices\": [";
                for (int v = 0; v < 3 * tris; ++v)
                    o << (v ? ", [" : "[") << cx + rng.uniform(-1.2f, 1.2f) << ", "
                      << cy + rng.uniform(-1.2f, 1.2f) << ", " << cz + rng.uniform(-1.2f, 1.2f)
                      << "]";
                o << "], \"triangles\": [";
                for (int t = 0; t < tris; ++t)
                    o << (t ? ", [" : "[") << 3 * t << ", " << 3 * t + 1 << ", " << 3 * t + 2
                      << "]";
                o << "], \"material\": \"m\"}";
            } else {
                // A star prism: a concave polygon top and bottom, quads around.
                const int points = 5 + int(rng.next() % 4);
                const float r0 = rng.uniform(0.8f, 1.5f), r1 = r0 * rng.uniform(0.25f, 0.6f);
                const float h = rng.uniform(0.3f, 1.5f);
                std::ostringstream obj;
                const int k = 2 * points;
                for (int side = 0; side < 2; ++side)
                    for (int i = 0; i < k; ++i) {
                        const float a = 2.0f * kPi * float(i) / float(k);
                        const float r = i % 2 ? r1 : r0;
                        obj << "v " << cx + r * std::cos(a) << " " << cy + side * h << " "
                            << cz + r * std::sin(a) << "\n";
                    }
                obj << "vn 0 1 0\nvn 0 -1 0\n";
                obj << "f";  // the top, its normal up whatever the winding written
                for (int i = k; i >= 1; --i) obj << " " << k + i << "//1";
                obj << "\nf";
                for (int i = 1; i <= k; ++i) obj << " " << i << "//2";
                obj << "\n";
                for (int i = 0; i < k; ++i) {
                    const int a = i + 1, b = (i + 1) % k + 1;
                    obj << "f " << a << " " << b << " " << k + b << " " << k + a << "\n";
                }
                const std::string file =
                    (dir / ("star" + std::to_string(s) + "-" + std::to_string(m) + ".obj"))
                        .string();
                std::ofstream(file) << obj.str();
                o << ",\n{\"type\": \"mesh\", \"file\": \"" << file << "\"}";
            }
        }
        for (int i = 0; i < 3; ++i)
            o << ",\n{\"type\": \"sphere\", \"center\": [" << rng.uniform(-2.5f, 2.5f) << ", "
              << rng.uniform(0, 2) << ", " << rng.uniform(-2.5f, 2.5f)
              << "], \"radius\": " << rng.uniform(0.3f, 1.0f) << ", \"material\": \"m\"}";
        const float az = rng.uniform(0, 2 * kPi), dist = rng.uniform(5, 10);
        o << "],\n\"camera\": {\"position\": [" << dist * std::cos(az) << ", "
          << rng.uniform(0.5f, 6) << ", " << dist * std::sin(az)
          << "], \"look_at\": [0, 0.8, 0], \"fov\": " << rng.uniform(35, 65)
          << ", \"resolution\": [96, 72]},\n"
          << "\"lights\": [{\"position\": [3, 8, -4]}, {\"position\": [-5, 5, 2], "
             "\"intensity\": 0.5}],\n"
          << "\"materials\": {\"m\": {\"reflect\": 0.3, \"specular\": 0.5}}}";
        const std::string json = o.str();
        auto scene = test::sceneFromText(json);
        const Camera cam = scene->camera();
        Pass p = glPass(*scene, cam, ico(int(rng.next() % 3), ProxyFit::Inscribed));
        FrameOptions opt;
        opt.width = cam.width;
        opt.height = cam.height;
        FrameRenderer reference(scene, opt);
        const FrameBuffers& refFrame = reference.render();
        const std::vector<Rgb> ref = refFrame.color.pixels();
        for (size_t i = 0; i < refFrame.ids.size(); ++i) {
            const ObjectId id = refFrame.ids[i];
            meshPixels += id != kNoObject && std::holds_alternative<Mesh>(
                                                 scene->objects[indexFromObjectId(id)].prim.shape);
        }
        opt.primary = PrimaryMode::IdExact;
        FrameRenderer r(scene, opt);
        const std::vector<Rgb>& img = r.render(&p.ids, &p.plan).color.pixels();
        size_t differing = 0;
        for (size_t i = 0; i < img.size(); ++i) differing += !(img[i] == ref[i]);
        ASSERT_EQ(differing, 0u) << "scene " << s << "\n" << json;
        trusted += r.stats().primary.trusted;
        pixels += img.size();
    }
    EXPECT_GT(meshPixels, pixels / 20) << "the meshes are in view";
    EXPECT_GT(trusted, pixels / 2) << "id-exact trusts the buffer";
    std::printf(
        "random mesh scenes: id-exact in 0 pixels off (%zu of %zu trusted, %zu on meshes)\n",
        trusted, pixels, meshPixels);
}

INSTANTIATE_TEST_SUITE_P(Backends, IdExactProperty,
                         ::testing::Values(GlBackend::Auto, GlBackend::OsMesa),
                         [](const auto& info) {
                             return std::string(info.param == GlBackend::Auto ? "auto" : "osmesa");
                         });

// The adaptive grid's GL presentation: the composed frame matches the CPU interpolation, a
// textured square shows its texture, and the exact fill over the GL ID pass loses nothing but
// what the light keys explain.
// One frame subsampled over the GL ID pass (id-exact), filled on the CPU or composed by GL.
Image subsampled(const std::shared_ptr<const Scene>& scene, const Pass& p, int square,
                 int minSquare, GridFill fill, GridStats* stats = nullptr) {
    FrameOptions opt = test::gridOptions(*scene, square, minSquare, fill);
    opt.primary = PrimaryMode::IdExact;
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render(&p.ids, &p.plan);
    if (stats) *stats = r.stats().grid;
    if (fill != GridFill::Gl) return b.color;
    GlPresenter presenter;
    presenter.setScene(*scene);
    Image out;
    presenter.compose(b.color, r.gridMesh(), out);
    EXPECT_GT(presenter.stats().quads, 0u);
    return out;
}

class GridGlShipped : public ::testing::TestWithParam<std::string> {};

TEST_P(GridGlShipped, ComposedFrameMatchesTheCpuInterpolation) {
    REQUIRE_GL(ctx, backendOf(GetParam()));
    auto scene = test::cachedScene(shipped(sceneOf(GetParam())));
    Pass p = glPass(*scene, scene->camera(), TessOptions{});
    for (auto [square, minSquare] : {std::pair{8, 1}, std::pair{32, 2}}) {
        ImageDiff d =
            compareImages(toRgba8(subsampled(scene, p, square, minSquare, GridFill::Gl)),
                          toRgba8(subsampled(scene, p, square, minSquare, GridFill::Cpu)));
        // Both evaluate the same planes; GL interpolates and filters in its own float order,
        // so a few pixels round to the next 8-bit step (checker edges can flip a texel).
        std::printf("[ measured ] %s grid %d px min %d: gl vs cpu %zu pixels differ, max %d\n",
                    GetParam().c_str(), square, minSquare, d.differingPixels, d.maxAbs);
        EXPECT_LT(double(d.differingPixels), 0.01 * double(d.pixels)) << GetParam();
        EXPECT_LT(d.meanAbs, 0.05) << GetParam();
    }
}

// The grid over id-exact takes id-exact's plan, which draws no small object (its rectangle is
// in the band that id-exact re-traces): every square that the band touches is split, so no
// small sphere between the corners is lost. Every pixel shows the reference's object, on the
// sphere families whose spheres are a few pixels across, in every fill.
TEST(GridGl, SmallObjectsLeftOutOfTheIdPassAreNotLostBetweenCorners) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    for (const char* name : {"spheres10000", "spheres100000"}) {
        auto scene = test::cachedScene(shipped(name));
        FrameRenderer reference(scene, FrameOptions{});
        const std::vector<ObjectId> exact = reference.render().ids;
        TessOptions tess;
        tess.impostors = true;
        Pass p = glPass(*scene, scene->camera(), tess, true);
        ASSERT_LT(p.plan.parts.size(), scene->objects.size() / 2)
            << name << ": the plan must leave most small objects out";
        ASSERT_FALSE(p.plan.tracedRects.empty()) << name;
        for (GridFill fill : {GridFill::Cpu, GridFill::Exact}) {
            FrameOptions opt = test::gridOptions(*scene, 8, 4, fill);
            opt.primary = PrimaryMode::IdExact;
            FrameRenderer r(scene, opt);
            const FrameBuffers& b = r.render(&p.ids, &p.plan);
            EXPECT_GT(r.stats().grid.pixels[int(SquareFill::Interpolated)] +
                          r.stats().grid.pixels[int(SquareFill::Exact)],
                      0u)
                << name << ": some squares are filled";
            size_t wrong = 0;
            for (size_t i = 0; i < exact.size(); ++i) wrong += b.ids[i] != exact[i];
            EXPECT_EQ(wrong, 0u) << name << " with the " << gridFillName(fill) << " fill";
        }
    }
}

TEST_P(GridGlShipped, ExactFillOverTheGlIdPassDiffersOnlyWhereLightKeysDiffer) {
    REQUIRE_GL(ctx, backendOf(GetParam()));
    auto scene = test::cachedScene(shipped(sceneOf(GetParam())));
    FrameOptions refOpt;
    FrameRenderer reference(scene, refOpt);
    const FrameBuffers& ref = reference.render();
    Pass p = glPass(*scene, scene->camera(), TessOptions{});
    FrameOptions opt = test::gridOptions(*scene, 16, 1, GridFill::Exact);
    opt.primary = PrimaryMode::IdExact;
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render(&p.ids, &p.plan);
    const int w = opt.width;
    std::vector<std::uint64_t> squareLights(ref.ids.size(), 0);
    std::vector<SquareFill> squareFill(ref.ids.size(), SquareFill::Traced);
    for (const GridSquare& sq : r.gridSquares())
        for (int y = sq.y; y < std::min(sq.y + sq.size, opt.height); ++y)
            for (int x = sq.x; x < std::min(sq.x + sq.size, w); ++x) {
                squareLights[size_t(y) * size_t(w) + size_t(x)] =
                    r.gridSample(sq.x, sq.y).split.lights;
                squareFill[size_t(y) * size_t(w) + size_t(x)] = sq.fill;
            }
    Tracer::State st = reference.tracer().makeState();
    size_t differing = 0, unexplained = 0;
    for (size_t i = 0; i < ref.ids.size(); ++i) {
        ASSERT_EQ(b.ids[i], ref.ids[i]) << GetParam() << " pixel " << i;
        if (b.color.pixels()[i] == ref.color.pixels()[i]) continue;
        ++differing;
        ShadeSplit own;
        reference.tracer().tracePixel(int(i % size_t(w)), int(i / size_t(w)), st, kAllLights, &own);
        if (squareFill[i] != SquareFill::Exact || own.lights == squareLights[i]) ++unexplained;
    }
    EXPECT_EQ(unexplained, 0u) << GetParam();
    EXPECT_LT(double(differing), 0.02 * double(ref.ids.size())) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(All, GridGlShipped,
                         ::testing::Values("default", "scene1", "scene2", "scene3", "csg",
                                           "glass"));
INSTANTIATE_TEST_SUITE_P(OsMesa, GridGlShipped, ::testing::Values("osmesa_scene1", "osmesa_glass"));

TEST(GridGl, TexturedSquaresShowTheTextureNotOnlyTheirCornerColours) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    // A bitmap-textured wall, seen square on, lit evenly: 32-pixel squares, one texture
    // repeat per 64 pixels.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 40, "resolution": [192, 128]},
      "lights": [{"position": [0, 0, -1000]}],
      "textures": {"bricks": {"type": "image", "file": "../textures/bricks.png"}},
      "materials": {"wall": {"texture": "bricks"}},
      "objects": [{"type": "plane", "normal": [0, 0, -1], "offset": -1, "uv_scale": 2.6,
                   "material": "wall"}]})");
    FrameRenderer reference(scene, test::gridOptions(*scene, 0, 1, GridFill::Exact));
    const Image ref = reference.render().color;
    Pass p = glPass(*scene, scene->camera(), TessOptions{});
    GridStats stats;
    const Image gl = subsampled(scene, p, 32, 32, GridFill::Gl, &stats);
    EXPECT_GT(stats.pixels[int(SquareFill::Interpolated)], 192u * 128u * 9 / 10);

    // What Gouraud shading of the corner colours alone would show.
    FrameOptions cornerOpt = test::gridOptions(*scene, 32, 32, GridFill::Exact);
    FrameRenderer corners(scene, cornerOpt);
    corners.render(&p.ids, &p.plan);
    Image flat(ref.width(), ref.height());
    for (const GridSquare& sq : corners.gridSquares()) {
        const GridSample* c[4] = {&corners.gridSample(sq.x, sq.y),
                                  &corners.gridSample(sq.x + sq.size, sq.y),
                                  &corners.gridSample(sq.x, sq.y + sq.size),
                                  &corners.gridSample(sq.x + sq.size, sq.y + sq.size)};
        GridSample colour[4];
        for (int k = 0; k < 4; ++k) {
            colour[k].split.mod = Rgb(0.0f);
            colour[k].split.add = c[k]->pixel.color;
        }
        const GridSample* cc[4] = {&colour[0], &colour[1], &colour[2], &colour[3]};
        SquareRamp ramp(sq, cc, ref.width(), ref.height());
        for (int y = ramp.ys; y < ramp.ye; ++y)
            for (int x = ramp.xs; x < ramp.xe; ++x) {
                GridTerms t = ramp.at(x, y);
                flat.at(x, y) = Rgb(t[3], t[4], t[5]);
            }
    }
    ImageDiff textured = compareImages(toRgba8(gl), toRgba8(ref));
    ImageDiff gouraud = compareImages(toRgba8(flat), toRgba8(ref));
    std::printf("[ measured ] textured quads PSNR %.2f dB, corner colours only %.2f dB\n",
                textured.psnr, gouraud.psnr);
    EXPECT_GT(textured.psnr, 35.0);
    EXPECT_GT(textured.psnr, gouraud.psnr + 10.0);
}

TEST(GridGl, TextureCoordinatesArePerspectiveCorrectOnARecedingFloor) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    // A textured floor seen at a grazing angle: affine uv across 16-pixel squares would bend
    // the tiles; uv*q and q interpolated, then divided, are exact for a plane.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 1.5, -10], "look_at": [0, 0, 0], "fov": 40, "resolution": [192, 128]},
      "background": [0.5, 0.6, 0.8],
      "lights": [{"position": [0, 1000, 0]}],
      "textures": {"tiles": {"type": "image", "file": "../textures/tiles.png"}},
      "materials": {"floor": {"texture": "tiles"}},
      "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0, "uv_scale": 2,
                   "material": "floor"}]})");
    FrameRenderer reference(scene, test::gridOptions(*scene, 0, 1, GridFill::Exact));
    const Image ref = reference.render().color;
    Pass p = glPass(*scene, scene->camera(), TessOptions{});
    GridStats stats;
    const Image gl = subsampled(scene, p, 16, 16, GridFill::Gl, &stats);
    EXPECT_GT(stats.pixels[int(SquareFill::Interpolated)], 192u * 128u / 2);
    const double psnr = compareImages(toRgba8(gl), toRgba8(ref)).psnr;
    std::printf("[ measured ] receding floor, 16-pixel squares: PSNR %.2f dB\n", psnr);
    EXPECT_GT(psnr, 40.0);
}

TEST(GridGl, ReflectedTextureComesFromTheSecondUnit) {
    REQUIRE_GL(ctx, GlBackend::Auto);
    // A mirror-like floor reflecting a textured wall: the floor's squares read the wall's
    // texture at the reflected uv.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 1, -10], "look_at": [0, -1, 0], "fov": 40, "resolution": [160, 120]},
      "lights": [{"position": [0, 3, -20]}],
      "textures": {"bricks": {"type": "image", "file": "../textures/bricks.png"}},
      "materials": {"wall": {"texture": "bricks"},
                    "mirror": {"diffuse": 0.1, "reflect": 0.8}},
      "max_depth": 1,
      "objects": [{"type": "plane", "normal": [0, 0, -1], "offset": -2, "uv_scale": 3,
                   "material": "wall"},
                  {"type": "plane", "normal": [0, 1, 0], "offset": -2, "material": "mirror"}]})");
    FrameRenderer reference(scene, test::gridOptions(*scene, 0, 1, GridFill::Exact));
    const Image ref = reference.render().color;
    Pass p = glPass(*scene, scene->camera(), TessOptions{});
    FrameOptions opt = test::gridOptions(*scene, 16, 2, GridFill::Gl);
    opt.primary = PrimaryMode::IdExact;
    FrameRenderer r(scene, opt);
    r.render(&p.ids, &p.plan);
    size_t reflecting = 0;
    for (const GridBatch& b : r.gridMesh().batches)
        if (b.reflTexture >= 0) reflecting += b.count / 6;
    EXPECT_GT(reflecting, 10u) << "squares that read the reflected wall's texture";
    GlPresenter presenter;
    presenter.setScene(*scene);
    Image gl, withoutUnit1;
    presenter.compose(r.buffers().color, r.gridMesh(), gl);
    // The same quads with the second unit reading white instead of the wall.
    GridMesh single = r.gridMesh();
    for (GridBatch& b : single.batches) b.reflTexture = -1;
    presenter.compose(r.buffers().color, single, withoutUnit1);
    const double both = compareImages(toRgba8(gl), toRgba8(ref)).psnr;
    const double one = compareImages(toRgba8(withoutUnit1), toRgba8(ref)).psnr;
    std::printf("[ measured ] mirror floor PSNR %.2f dB with the reflected texture, %.2f without\n",
                both, one);
    EXPECT_GT(both, 40.0);
    EXPECT_GT(both, one + 20.0);
}

}  // namespace
}  // namespace paprsek
