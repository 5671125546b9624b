// Exact beyond the shipped scenes: every pixel centre's first hit recomputed in double precision
// (the oracle) against what the renderer shows, on long lenses, tiny and far spheres, grazing
// rays and scenes far from the origin. docs/architecture.md ("How exact a hit is") gives the
// margin and where it comes from.
//
// PAPRSEK_PRECISION_SCENES=N runs N random scenes instead of the suite's bounded number (the
// long run: docs/testing.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/rng.h"
#include "frame/frame_renderer.h"
#include "frame_test_util.h"
#include "precision_oracle.h"
#include "test_util.h"

namespace paprsek {
namespace {

using namespace test;

// The frame of `scene` in `mode` (the CPU ID source for the hybrid modes).
FrameBuffers renderMode(const std::shared_ptr<const Scene>& scene, PrimaryMode mode, int width,
                        int height) {
    FrameOptions opt;
    opt.width = width;
    opt.height = height;
    opt.threads = 2;
    opt.primary = mode;
    FrameRenderer r(scene, opt);
    if (mode == PrimaryMode::Trace) return test::finite(r.render());
    const Camera cam = scene->camera(width, height);
    const IdBuffer ids = test::exactIds(*scene, cam);
    ProxyPlan plan;
    TessOptions tess;
    tess.impostors = true;
    tess.errorPx = 1.0f;
    planProxies(*scene, cam, tess, plan);
    return test::finite(r.render(&ids, &plan));
}

// The issue's scene: a long lens on a sphere of radius 0.5 at 2,000 units.
TEST(Precision, FarSphereThroughALongLensShowsItsWholeDisc) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, 0], "look_at": [0, 0, 3000], "fov": 0.3},
      "lights": [{"position": [0, 500, -100]}],
      "objects": [{"type": "sphere", "center": [-1.2, 1.2, 2000], "radius": 0.5}]})");
    const int w = 640, h = 480;
    for (PrimaryMode mode : {PrimaryMode::Trace, PrimaryMode::IdExact, PrimaryMode::IdFallback}) {
        SCOPED_TRACE(primaryModeName(mode));
        const FrameBuffers b = renderMode(scene, mode, w, h);
        std::size_t oracle = 0, shown = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const DRay ray = oracleRay(scene->cameraDesc, w, h, x, y);
                const DVec3 oc = ray.o - DVec3(-1.2f, 1.2f, 2000.0f);
                const double b2 = glm::dot(oc, ray.d);
                if (glm::length(oc - b2 * ray.d) >= 0.5) continue;  // the oracle: no hit
                ++oracle;
                shown += b.ids[size_t(y) * size_t(w) + size_t(x)] == objectIdFromIndex(0);
            }
        EXPECT_GT(oracle, 1500u);
        EXPECT_GE(double(shown), 0.999 * double(oracle)) << shown << " of " << oracle;
    }
}

TEST(Precision, RandomHardScenesShowTheOraclesObjectAtEveryDecidablePixel) {
    int scenes = 12;
    if (const char* env = std::getenv("PAPRSEK_PRECISION_SCENES")) scenes = std::atoi(env);
    const int w = 160, h = 120;
    std::size_t decided = 0;
    std::array<std::size_t, 5> byKind{};
    for (int k = 0; k < scenes; ++k) {
        const std::string text = randomScene(0x9e3779b97f4a7c15ull * std::uint64_t(k + 1));
        auto scene = test::sceneFromText(text);
        for (PrimaryMode mode : {PrimaryMode::Trace, PrimaryMode::IdExact}) {
            Tally t;
            tallyFrame(*scene, renderMode(scene, mode, w, h), w, h, t);
            decided += t.decided;
            for (std::size_t i = 0; i < byKind.size(); ++i) byKind[i] += t.byKind[i];
            EXPECT_EQ(t.wrong, 0u)
                << "scene " << k << " in " << primaryModeName(mode) << ": " << t.wrong << " of "
                << t.decided << " pixels, first " << t.first << "\n"
                << text;
        }
    }
    EXPECT_GT(decided, std::size_t(scenes) * w * h);  // most pixels are decidable
    // Every kind the oracle knows is judged somewhere, not only skipped.
    for (ShapeKind k : {ShapeKind::Sphere, ShapeKind::Plane, ShapeKind::Box, ShapeKind::Mesh})
        EXPECT_GT(byKind[std::size_t(k)], std::size_t(scenes) * 2) << int(k);
}

// The generated family's 1,000 spheres over a ground plane, where the float reject lost hits.
TEST(Precision, SphereFamilyShowsTheOraclesObjectAtEveryDecidablePixel) {
    auto scene = test::cachedScene(std::string(PAPRSEK_BUILD_DIR) + "/scenes/spheres1000.json");
    const int w = 320, h = 240;
    for (PrimaryMode mode : {PrimaryMode::Trace, PrimaryMode::IdExact}) {
        Tally t;
        tallyFrame(*scene, renderMode(scene, mode, w, h), w, h, t);
        EXPECT_GT(t.decided, std::size_t(w * h * 9 / 10));
        EXPECT_EQ(t.wrong, 0u) << primaryModeName(mode) << ": " << t.wrong << " of " << t.decided
                               << ", first " << t.first;
    }
}

// Shadow rays between random points of the random scenes and their lights: where double
// precision finds the segment passing inside a sphere by the margin, the tracer finds it
// occluded; where every sphere is missed by the margin, it does not.
TEST(Precision, ShadowRaysFindTheOraclesOccluders) {
    int scenes = 12;
    if (const char* env = std::getenv("PAPRSEK_PRECISION_SCENES")) scenes = std::atoi(env);
    std::size_t decided = 0, blocked = 0;
    for (int k = 0; k < scenes; ++k) {
        auto scene = test::sceneFromText(randomScene(0x9e3779b97f4a7c15ull * std::uint64_t(k + 1)));
        Tracer tracer(*scene, TraceOptions{});
        Tracer::State st = tracer.makeState();
        Rng rng(std::uint64_t(k) + 7);
        // From near each sphere towards another sphere's far side: segments that graze and
        // cross spheres at every distance.
        const std::size_t n = scene->objects.size();
        for (int q = 0; q < 400; ++q) {
            const Primitive& a = scene->objects[rng.next() % n].prim;
            const Primitive& b = scene->objects[rng.next() % n].prim;
            const Sphere* sa = std::get_if<Sphere>(&a.shape);
            const Sphere* sb = std::get_if<Sphere>(&b.shape);
            if (!sa || !sb || sa == sb) continue;
            auto around = [&](const Sphere& s, float reach) {
                return s.center + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) *
                                      (reach * s.radius);
            };
            const Vec3 from = around(*sa, 3.0f), to = around(*sb, 1.5f);
            const DVec3 o(from), e(to);
            const double len = glm::length(e - o);
            const DVec3 d = (e - o) / len;
            int verdict = 0;  // 1 blocked, -1 clear, 0 undecidable
            bool unsure = false;
            for (const SceneObject& obj : scene->objects) {
                const Sphere* s = std::get_if<Sphere>(&obj.prim.shape);
                if (!s) {
                    unsure = true;  // the plane: not judged here
                    break;
                }
                const DVec3 oc = o - DVec3(s->center);
                const double bb = glm::dot(oc, d), f = glm::length(oc - bb * d);
                const double m = margin(s->radius, std::max(0.0, -bb) + glm::length(o));
                const double h = std::sqrt(std::max(0.0, double(s->radius) * s->radius - f * f));
                const double t0 = -bb - h, t1 = -bb + h;
                if (glm::length(oc) <= s->radius + m) {
                    unsure = true;  // starts inside or on it
                    break;
                }
                if (f > s->radius + m || t1 < -m || t0 > len + m) continue;  // clear of it
                if (f < s->radius - m && t0 > m && t0 < len - m) {
                    verdict = 1;
                    continue;
                }
                unsure = true;
            }
            if (unsure && verdict != 1) continue;
            if (verdict == 0) verdict = -1;
            ++decided;
            blocked += verdict == 1;
            const Vec3 dir = glm::normalize(to - from);
            const bool occ = tracer.occluded(Ray{from, dir}, glm::length(to - from), -1, st);
            EXPECT_EQ(occ, verdict == 1) << "scene " << k << " segment " << q;
        }
    }
    EXPECT_GT(decided, std::size_t(scenes) * 100);
    EXPECT_GT(blocked, decided / 20);  // both kinds are tested
}

}  // namespace
}  // namespace paprsek
