// Pixel colours against the double-precision shading oracle (tests/shading_oracle.h): random
// scenes of every shape kind, transformed shapes, closed meshes and CSG over a floor, and the
// ellipsoid whose shadow rays once found their own surface. PAPRSEK_SHADING_SCENES=N runs N random
// scenes instead of the suite's 12 (docs/testing.md: the long run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "core/rng.h"
#include "frame_test_util.h"
#include "shading_oracle.h"
#include "test_util.h"

namespace paprsek {
namespace {

using test::shading::ShadingTally;

// Within 2/255 of the oracle in every channel: a step of the 8-bit image and one more.
constexpr double kTolerance = 2.0 / 255.0;

FrameBuffers renderTrace(const std::shared_ptr<const Scene>& scene, int width, int height,
                         bool packets) {
    FrameOptions opt;
    opt.width = width;
    opt.height = height;
    opt.threads = 2;
    opt.trace.textures = false;
    opt.trace.shadowPackets = packets;
    FrameRenderer r(scene, opt);
    return test::finite(r.render());
}

std::string vec(double x, double y, double z) {
    std::ostringstream s;
    s.precision(9);
    s << "[" << x << ", " << y << ", " << z << "]";
    return s.str();
}

// A random scene over a floor: spheres, ellipsoids, boxes upright and turned, closed octahedra
// (some turned), and CSG nodes (a sphere less a box, a lens of two spheres, a box and a sphere
// united, each sometimes turned), in random Phong materials under two lights.
std::string randomShadingScene(std::uint64_t seed, const glm::dvec3& move = glm::dvec3(0.0)) {
    Rng rng(seed);
    auto pick = [&](float lo, float hi) { return double(rng.uniform(lo, hi)); };
    // A position, moved (every digit of the double: the file says exactly where it is).
    auto pos = [&](double x, double y, double z) {
        std::ostringstream p;
        p.precision(17);
        p << "[" << x + move.x << ", " << y + move.y << ", " << z + move.z << "]";
        return p.str();
    };
    std::ostringstream s;
    s.precision(9);
    const double az = pick(0.0f, 6.2831853f), el = pick(0.25f, 0.9f), dist = pick(9.0f, 16.0f);
    s << "{\"camera\": {\"position\": "
      << pos(dist * std::cos(el) * std::cos(az), dist * std::sin(el),
             dist * std::cos(el) * std::sin(az))
      << ", \"look_at\": " << pos(pick(-1, 1), pick(0.3f, 1.2f), pick(-1, 1))
      << ", \"fov\": " << pick(35, 55)
      << "},\n \"ambient\": 0.1, \"background\": [0.1, 0.1, 0.15],\n"
      << " \"lights\": [{\"position\": " << pos(pick(-8, 8), pick(6, 12), pick(-8, 8))
      << ", \"intensity\": 0.8}, {\"position\": " << pos(pick(-8, 8), pick(3, 8), pick(-8, 8))
      << ", \"intensity\": 0.5}],\n \"materials\": {";
    const int materials = 5;
    for (int m = 0; m < materials; ++m)
        s << (m ? ", " : "") << "\"m" << m
          << "\": {\"diffuse\": " << vec(pick(0.2f, 0.9f), pick(0.2f, 0.9f), pick(0.2f, 0.9f))
          << ", \"specular\": " << pick(0.0f, 0.6f)
          << ", \"shininess\": " << std::array<int, 3>{8, 20, 50}[rng.next() % 3] << "}";
    {
        std::ostringstream floor;
        floor.precision(17);
        floor << move.y;
        s << "},\n \"objects\": [{\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": "
          << floor.str() << ", \"material\": \"m0\"}";
    }
    auto material = [&] { return "\"m" + std::to_string(1 + rng.next() % (materials - 1)) + "\""; };
    auto turn = [&] {
        return "\"transform\": {\"rotate\": " + vec(pick(-90, 90), pick(-90, 90), pick(-90, 90)) +
               ", \"scale\": " + vec(pick(0.5f, 1.6f), pick(0.5f, 1.6f), pick(0.5f, 1.6f)) + "}";
    };
    const int objects = 6 + int(rng.next() % 6);
    for (int i = 0; i < objects; ++i) {
        const double x = pick(-4, 4), y = pick(0.4f, 2.0f), z = pick(-4, 4), r = pick(0.3f, 1.0f);
        s << ",\n  ";
        switch (rng.next() % 6) {
            case 0:
                s << "{\"type\": \"sphere\", \"center\": " << pos(x, y, z) << ", \"radius\": " << r
                  << ", \"material\": " << material() << "}";
                break;
            case 1:
                s << "{\"type\": \"sphere\", \"center\": " << pos(x, y, z) << ", \"radius\": " << r
                  << ", \"material\": " << material() << ", " << turn() << "}";
                break;
            case 2:
                s << "{\"type\": \"box\", \"center\": " << pos(x, y, z)
                  << ", \"size\": " << vec(2 * r, pick(0.4f, 2.0f), pick(0.4f, 2.0f))
                  << ", \"material\": " << material()
                  << (rng.next() % 2 ? ", " + turn() : std::string()) << "}";
                break;
            case 3: {
                s << "{\"type\": \"mesh\", \"vertices\": [";
                const double c[6][3] = {{r, 0, 0},  {-r, 0, 0}, {0, r, 0},
                                        {0, -r, 0}, {0, 0, r},  {0, 0, -r}};
                for (int k = 0; k < 6; ++k)
                    s << (k ? ", " : "") << pos(x + c[k][0], y + c[k][1], z + c[k][2]);
                s << "], \"triangles\": [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], "
                     "[1, 2, 5], [3, 1, 5], [0, 3, 5]], \"material\": "
                  << material() << "}";
                break;
            }
            default: {
                const int op = int(rng.next() % 3);
                s << "{\"type\": \"csg\", \"op\": \""
                  << std::array<const char*, 3>{"difference", "intersection", "union"}[op]
                  << "\", \"material\": " << material()
                  << ", \"transform\": {\"translate\": " << pos(x, y, z)
                  << ", \"rotate\": " << vec(pick(-60, 60), pick(-60, 60), pick(-60, 60))
                  << "}, \"children\": [";
                if (op == 0)
                    s << "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": " << r
                      << "}, {\"type\": \"box\", \"center\": " << vec(0, 0.5 * r, 0)
                      << ", \"size\": " << vec(0.8 * r, 1.2 * r, 3 * r)
                      << ", \"material\": " << material() << "}";
                else if (op == 1)
                    s << "{\"type\": \"sphere\", \"center\": " << vec(0, 0, -0.6 * r)
                      << ", \"radius\": " << r
                      << "}, {\"type\": \"sphere\", \"center\": " << vec(0, 0, 0.6 * r)
                      << ", \"radius\": " << r << "}";
                else
                    s << "{\"type\": \"box\", \"center\": [0, 0, 0], \"size\": "
                      << vec(1.4 * r, 1.4 * r, 1.4 * r)
                      << "}, {\"type\": \"sphere\", \"center\": " << vec(0.7 * r, 0.7 * r, 0)
                      << ", \"radius\": " << 0.6 * r << ", \"material\": " << material() << "}";
                s << "]}";
                break;
            }
        }
    }
    s << "]}";
    return s.str();
}

// The issue's ellipsoid (a sphere under a non-uniform scale and a rotation, far from the
// origin in its own frame): half its lit pixels were black where its shadow rays met its own
// surface. Now every lit pixel the oracle judges agrees with it, all but 0.1% within 2/255.
TEST(Shading, TheTransformedEllipsoidShowsNoSpeckle) {
    auto scene = test::sceneFromText(
        R"({"camera": {"position": [3.0, 4.5, -11.0], "look_at": [4.7665, 2.9024, 5.7392], "fov": 8},
            "lights": [{"position": [-6, 10, -8]}], "objects": [{"type": "sphere",
            "center": [4.7665, 2.9024, 5.7392], "radius": 0.2631, "transform": {"scale":
            [0.6731, 1.9421, 1.884], "rotate": [89.7159, -74.2319, -92.2622]}}]})");
    for (bool packets : {true, false}) {
        const FrameBuffers b = renderTrace(scene, 320, 240, packets);
        ShadingTally t;
        test::shading::tallyShading(*scene, b.color, kTolerance, t, &b.ids);
        EXPECT_GT(t.lit, 5000u);
        EXPECT_GE(double(t.litAgree), 0.999 * double(t.lit))
            << t.litAgree << " of " << t.lit << " lit pixels, first " << t.first;
    }
}

// Random scenes of every kind: every pixel the oracle judges (most of each image) shows the
// oracle's object and has its colour within 2/255, in the tracer's lanes and in its single rays;
// transformed shapes, meshes and CSG are judged, not skipped.
TEST(Shading, RandomScenesOfEveryKindMatchTheOracleAtEveryJudgedPixel) {
    int scenes = 12;
    if (const char* env = std::getenv("PAPRSEK_SHADING_SCENES")) scenes = std::atoi(env);
    const int w = 160, h = 120;
    std::size_t judged = 0, transformed = 0, byKind[5] = {};
    for (int k = 0; k < scenes; ++k) {
        const std::string text = randomShadingScene(0xc0ffee00ull + std::uint64_t(k) * 7919u);
        auto scene = test::sceneFromText(text);
        for (bool packets : {true, false}) {
            const FrameBuffers b = renderTrace(scene, w, h, packets);
            ShadingTally t;
            test::shading::tallyShading(*scene, b.color, kTolerance, t, &b.ids);
            EXPECT_EQ(t.agree, t.judged)
                << "scene " << k << (packets ? " (lanes)" : " (single rays)") << ": "
                << t.judged - t.agree << " of " << t.judged << " judged pixels differ, first "
                << t.first << "\n"
                << text;
            EXPECT_GT(t.judged, std::size_t(w * h) / 2) << "scene " << k;
            EXPECT_EQ(t.wrongObject, 0u) << "scene " << k;
            judged += t.judged;
            transformed += t.transformed;
            for (int i = 0; i < 5; ++i) byKind[i] += t.byKind[i];
        }
    }
    for (ShapeKind kind : {ShapeKind::Sphere, ShapeKind::Plane, ShapeKind::Box, ShapeKind::Mesh})
        EXPECT_GT(byKind[std::size_t(kind)], std::size_t(scenes) * 20) << "kind " << int(kind);
    // CSG hits name their leaves (spheres and boxes); the transformed ones are CSG leaves,
    // ellipsoids and turned boxes.
    EXPECT_GT(transformed, judged / 40);
    std::printf("shading oracle: %zu judged pixels over %d scenes, %zu on transformed leaves\n",
                judged, scenes, transformed);
}

// Translation invariance: the random scenes moved with their camera and lights by 1e3, 1e4 and
// 1e5 render the images they render at the origin, every pixel but 0.5% within 2/255 (measured:
// all but a few pixels are the same bytes). The loader takes a far scene's coordinates less its
// origin, in double (SceneDesc::origin), so the far scene's floats are the near one's up to the
// rounding of one subtraction.
TEST(Shading, ScenesMovedFarFromTheOriginRenderTheImageTheyRenderThere) {
    int scenes = 6;
    if (const char* env = std::getenv("PAPRSEK_SHADING_SCENES")) scenes = std::atoi(env);
    const int w = 160, h = 120;
    std::size_t pixels = 0, close = 0, identical = 0;
    for (int k = 0; k < scenes; ++k) {
        const std::uint64_t seed = 0xfa4ull + std::uint64_t(k) * 104729u;
        const FrameBuffers atOrigin =
            renderTrace(test::sceneFromText(randomShadingScene(seed)), w, h, true);
        for (const glm::dvec3 move : {glm::dvec3(1e3, -7e2, 4e2), glm::dvec3(2e4, -1.5e4, 3e4),
                                      glm::dvec3(-6e4, 3e4, 1e5)}) {
            auto far = test::sceneFromText(randomShadingScene(seed, move));
            EXPECT_NE(far->origin, glm::dvec3(0.0));
            const FrameBuffers moved = renderTrace(far, w, h, true);
            std::size_t sceneClose = 0;
            for (std::size_t i = 0; i < moved.color.pixels().size(); ++i) {
                const Rgb a = glm::clamp(atOrigin.color.pixels()[i], Rgb(0.0f), Rgb(1.0f)),
                          b = glm::clamp(moved.color.pixels()[i], Rgb(0.0f), Rgb(1.0f));
                const Rgb d = glm::abs(a - b);
                sceneClose += std::max({d.r, d.g, d.b}) <= float(kTolerance);
                identical += a == b;
            }
            EXPECT_GE(double(sceneClose), 0.995 * double(w * h))
                << "scene " << k << " moved by " << move.x << "," << move.y << "," << move.z;
            close += sceneClose;
            pixels += std::size_t(w * h);
        }
    }
    std::printf("moved scenes: %zu of %zu pixels within 2/255, %zu the same\n", close, pixels,
                identical);
}

}  // namespace
}  // namespace paprsek
