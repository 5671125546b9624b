// Render tests of the CPU pipeline: analytic scenes with known pixels, every shipped scene
// renders finite pixels, every thesis optimisation leaves every pixel unchanged, and the thread
// count changes nothing.
#include <gtest/gtest.h>

#include <bit>

#include <set>

#include "core/image_compare.h"

#include "core/rng.h"
#include "frame/frame_renderer.h"
#include "frame/neighbours.h"
#include "frame/primary_resolver.h"
#include "frame/proxy_plan.h"
#include "frame/sample_accumulator.h"
#include "frame/views.h"
#include "frame_test_util.h"
#include "scene/animation.h"
#include "test_util.h"

namespace paprsek {
namespace {

std::vector<std::string> shippedScenes() {
    std::vector<std::string> out;
    for (const char* n : {"default", "scene1", "scene2", "scene3", "csg", "glass"})
        out.push_back(test::sourcePath(std::string("assets/scenes/") + n + ".json"));
    for (const char* n : {"spheres1000", "spheres10000", "spheres100000"})
        out.push_back(std::string(PAPRSEK_BUILD_DIR) + "/scenes/" + n + ".json");
    return out;
}

std::string baseName(const std::string& path) {
    return std::filesystem::path(path).stem().string();
}

FrameBuffers renderWith(const std::shared_ptr<const Scene>& scene, FrameOptions opt) {
    opt.width = scene->cameraDesc.width;
    opt.height = scene->cameraDesc.height;
    FrameRenderer r(scene, opt);
    FrameBuffers b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u) << "every render test asserts finite pixels";
    return b;
}

// A sphere, a box, a triangle and a mirror floor at scale `s` (every coordinate times s), lit
// by a low light that grazes the floor and the sphere's terminator.
std::string scaledScene(double s) {
    auto v = [&](double x, double y, double z) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", x * s, y * s, z * s);
        return std::string(buf);
    };
    char r[64];
    std::snprintf(r, sizeof r, "%.9g", s);
    return R"({"camera": {"position": )" + v(0, 1.2, 6) + R"(, "look_at": )" + v(0, 0.6, 0) +
           R"(, "fov": 40, "resolution": [200, 150]},
      "lights": [{"position": )" +
           v(6, 0.4, 3) + R"(}],
      "materials": {"floor": {"reflect": 0.3, "specular": 0.5, "shininess": 20}},
      "objects": [
        {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"},
        {"type": "sphere", "center": )" +
           v(0, 1, 0) + R"(, "radius": )" + r + R"(},
        {"type": "box", "min": )" +
           v(-2.6, 0, -1.5) + R"(, "max": )" + v(-1.6, 0.9, -0.5) + R"(},
        {"type": "mesh", "vertices": [)" +
           v(1.5, 0, -1) + ", " + v(2.5, 0, -1) + ", " + v(2, 1.2, -1.2) +
           R"(], "triangles": [[0, 1, 2]]}]})";
}

// A closed box of mirrors with glass spheres inside: no ray escapes, and every glass hit spawns
// a refracted and a reflected ray, so the full ray tree grows geometrically with the depth.
// Adaptive depth control bounds it.
// id-exact's lists for a bounded object: a sphere whose interior overlaps it is a neighbour
// (tested on every lane), one that only touches it is boxed (tested on the lanes whose hit
// point its box holds), a far one is neither; planes, and an object boxed by more than
// kMostBoxed others, ask the BVH instead.
TEST(NeighbourLists, OverlappingSpheresAreNeighboursTouchingOnesAreBoxedPlanesQuery) {
    std::string objects = R"({"type": "plane", "normal": [0, 1, 0], "offset": -5},
        {"type": "sphere", "center": [0, 0, 0], "radius": 1},
        {"type": "sphere", "center": [1.5, 0, 0], "radius": 1},
        {"type": "sphere", "center": [0, 2, 0], "radius": 1},
        {"type": "sphere", "center": [40, 0, 0], "radius": 1})";
    // A crowd: 20 small spheres in a corner of one big sphere's box, none touching it.
    objects += R"(, {"type": "sphere", "center": [60, 0, 0], "radius": 2})";
    for (int k = 0; k < 20; ++k)
        objects += R"(, {"type": "sphere", "center": [)" + std::to_string(58.2 + 0.18 * k) +
                   R"(, 1.8, 1.8], "radius": 0.05})";
    auto scene = test::sceneFromText(R"({"camera": {"position": [0, 0, -30], "look_at": [0, 0, 0]},
        "objects": [)" + objects + "]}");
    const NeighbourLists lists = buildNeighbours(*scene, ProxyFit::Inscribed, 1e-4f);
    auto has = [](const std::uint32_t* b, const std::uint32_t* e, std::uint32_t i) {
        return std::find(b, e, i) != e;
    };
    ASSERT_EQ(scene->objects.size(), 26u);
    // 0: the plane, 1: the sphere at the origin, 2: overlapping it, 3: touching it, 4: far.
    EXPECT_TRUE(lists.boxQuery(0));
    EXPECT_FALSE(lists.boxQuery(1));
    EXPECT_TRUE(has(lists.begin(1), lists.end(1), 2));
    EXPECT_FALSE(has(lists.boxBegin(1), lists.boxEnd(1), 2));
    EXPECT_FALSE(has(lists.begin(1), lists.end(1), 3));
    EXPECT_TRUE(has(lists.boxBegin(1), lists.boxEnd(1), 3));
    EXPECT_TRUE(has(lists.boxBegin(3), lists.boxEnd(3), 1));
    EXPECT_FALSE(has(lists.begin(1), lists.end(1), 4) ||
                 has(lists.boxBegin(1), lists.boxEnd(1), 4));
    EXPECT_EQ(lists.boxEnd(4) - lists.boxBegin(4), 0);
    EXPECT_FALSE(lists.boxQuery(4));
    // 5: the big sphere's box holds all 20, more than kMostBoxed: a query, and no list.
    static_assert(NeighbourLists::kMostBoxed < 20);
    EXPECT_TRUE(lists.boxQuery(5));
    EXPECT_EQ(lists.boxEnd(5) - lists.boxBegin(5), 0);
    // Circumscribed proxies reach beyond the boxes: every overlap is a neighbour, none boxed.
    const NeighbourLists wide = buildNeighbours(*scene, ProxyFit::Circumscribed, 1e-4f);
    EXPECT_TRUE(has(wide.begin(1), wide.end(1), 3));
    EXPECT_EQ(wide.boxEnd(1) - wide.boxBegin(1), 0);
}

TEST(Robustness, GlassInAMirrorBoxFinishesAtDepth64) {
    auto scene = [](int depth) {
        return test::sceneFromText(R"({
          "camera": {"position": [0, 0.5, 2.5], "look_at": [0, 0, -1], "resolution": [32, 24]},
          "max_depth": )" + std::to_string(depth) +
                                   R"(,
          "lights": [{"position": [0, 4, 0]}],
          "materials": {"mirror": {"reflect": 0.97, "diffuse": 0.02},
                        "glass": {"transparency": 0.97, "ior": 1.5, "diffuse": 0.02}},
          "objects": [
            {"type": "plane", "normal": [0, 0, 1], "offset": -3, "material": "mirror"},
            {"type": "plane", "normal": [0, 0, -1], "offset": -3, "material": "mirror"},
            {"type": "plane", "normal": [1, 0, 0], "offset": -3, "material": "mirror"},
            {"type": "plane", "normal": [-1, 0, 0], "offset": -3, "material": "mirror"},
            {"type": "plane", "normal": [0, 1, 0], "offset": -3, "material": "mirror"},
            {"type": "plane", "normal": [0, -1, 0], "offset": -3, "material": "mirror"},
            {"type": "sphere", "center": [-1, 0, -1], "radius": 0.9, "material": "glass"},
            {"type": "sphere", "center": [1, 0.5, -1.5], "radius": 0.9, "material": "glass"},
            {"type": "sphere", "center": [0, -1, 0.5], "radius": 0.9, "material": "glass"}]})");
    };
    auto secondary = [](const std::shared_ptr<const Scene>& s, float minWeight) {
        FrameOptions opt;
        opt.width = 32;
        opt.height = 24;
        opt.trace.minWeight = minWeight;
        FrameRenderer r(s, opt);
        FrameBuffers b = r.render();
        EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
        return double(r.stats().rays.reflection + r.stats().rays.refraction) / (32.0 * 24.0);
    };
    const double full8 = secondary(scene(8), 0.0f), full12 = secondary(scene(12), 0.0f);
    // 49 -> 170 rays a pixel: x1.37 a level, so ~10^9 at depth 64 without the bound.
    EXPECT_GT(full12, 2.5 * full8) << "the whole tree grows geometrically with depth";
    const double pruned64 = secondary(scene(64), TraceOptions{}.minWeight);
    EXPECT_LT(pruned64, 1500.0) << "secondary rays per pixel at depth 64 (1,025 measured)";
    EXPECT_LT(secondary(scene(12), TraceOptions{}.minWeight), full12);
}

TEST(Robustness, NoAcneOrSelfShadowingAtScalesFromAThousandthToAHundredThousand) {
    const auto unit = test::sceneFromText(scaledScene(1.0));
    const Rgba8Image reference = toRgba8(renderWith(unit, FrameOptions{}).color);
    for (double s : {1e-3, 1e-1, 1.0, 1e3, 1e5}) {
        SCOPED_TRACE("scale " + std::to_string(s));
        auto scene = test::sceneFromText(scaledScene(s));
        FrameBuffers b = renderWith(scene, FrameOptions{});
        // Every sphere pixel that faces the light (n.l > 0.02) is lit: its colour exceeds the
        // ambient term (0.1 x 0.8), and nothing else stands between it and the light.
        const Sphere& ball = std::get<Sphere>(scene->objects[1].prim.shape);
        const Vec3 light = scene->lights[0].position;
        int facing = 0, dark = 0;
        for (size_t i = 0; i < b.ids.size(); ++i) {
            if (b.ids[i] != objectIdFromIndex(1)) continue;
            const Vec3 n = b.normals[i];
            const Vec3 p = ball.center + ball.radius * n;
            if (glm::dot(n, glm::normalize(light - p)) <= 0.02f) continue;
            ++facing;
            dark += b.color.pixels()[i].r < 0.085f;
        }
        EXPECT_GT(facing, 2000);
        EXPECT_EQ(dark, 0) << "shadow acne on the sphere";
        // The whole picture (grazing floor, its reflections, box and triangle) is the unit
        // scene's up to rounding: acne or a self-hit would change whole runs of pixels. (At
        // scale 1 the picture is the reference itself: only the acne count above applies.)
        if (s == 1.0) continue;
        const Rgba8Image img = toRgba8(b.color);
        int off = 0;
        for (size_t i = 0; i < img.bytes.size(); ++i)
            off += std::abs(int(img.bytes[i]) - int(reference.bytes[i])) > 2;
        EXPECT_LT(off, 60) << "of " << img.bytes.size() << " channel values";
    }
}

TEST(AnalyticRender, SphereCoversExactlyThePixelsWhoseRaysPassWithinItsRadius) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 20, "resolution": [120, 90]},
      "background": [0.25, 0.5, 0.75],
      "lights": [{"position": [0, 0, -10]}],
      "objects": [{"type": "sphere", "center": [0.3, -0.2, 0], "radius": 1.2}]})");
    FrameBuffers b = renderWith(scene, FrameOptions{});
    Camera cam = scene->camera();
    int inside = 0;
    for (int y = 0; y < 90; ++y)
        for (int x = 0; x < 120; ++x) {
            // In double precision: distance of the centre from the pixel's ray.
            glm::dvec3 d =
                glm::normalize(glm::dvec3(cam.rayDirection(float(x) + 0.5f, float(y) + 0.5f)));
            glm::dvec3 oc = glm::dvec3(0.3, -0.2, 0) - glm::dvec3(cam.position);
            double dist = glm::length(oc - glm::dot(oc, d) * d);
            if (std::abs(dist - 1.2) < 1e-4) continue;  // too close to call in float
            size_t i = size_t(y) * 120 + size_t(x);
            if (dist < 1.2) {
                ++inside;
                EXPECT_EQ(b.ids[i], objectIdFromIndex(0)) << x << "," << y;
            } else {
                EXPECT_EQ(b.ids[i], kNoObject) << x << "," << y;
                EXPECT_EQ(b.color.pixels()[i], Rgb(0.25f, 0.5f, 0.75f));
            }
        }
    EXPECT_GT(inside, 1000);
}

TEST(AnalyticRender, HeadOnLightGivesAmbientPlusDiffuseAtTheCentre) {
    // Light at the camera: the centre pixel sees n . l = 1, so colour = ambient + diffuse.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 20, "resolution": [41, 41]},
      "ambient": 0.1,
      "lights": [{"position": [0, 0, -10], "intensity": 0.5}],
      "materials": {"m": {"diffuse": [0.8, 0.4, 0.2]}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "m"}]})");
    FrameBuffers b = renderWith(scene, FrameOptions{});
    Rgb c = b.color.at(20, 20);
    EXPECT_NEAR(c.r, 0.1f * 0.8f + 0.5f * 0.8f, 1e-5f);
    EXPECT_NEAR(c.g, 0.1f * 0.4f + 0.5f * 0.4f, 1e-5f);
    EXPECT_NEAR(c.b, 0.1f * 0.2f + 0.5f * 0.2f, 1e-5f);
    EXPECT_NEAR(b.depth[20 * 41 + 20], 8.0f, 1e-5f);
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

// The thesis's primary-ray form cancels badly for a small sphere far away; its hits are refined
// onto the surface, or the shadow rays leaving them start inside and shadow their own sphere.
TEST(AnalyticRender, SmallFarSphereFacingTheLightIsLitEverywhere) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -40], "look_at": [0, 0, 0], "fov": 1.2, "resolution": [96, 96]},
      "ambient": 0.1,
      "lights": [{"position": [0, 0, -40]}],
      "materials": {"m": {"diffuse": 0.8, "ambient": 1}},
      "objects": [{"type": "sphere", "center": [0.05, -0.03, 0], "radius": 0.3, "material": "m"}]})");
    FrameOptions opt;
    opt.width = opt.height = 96;
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    int onSphere = 0, shadowed = 0;
    for (size_t i = 0; i < b.ids.size(); ++i) {
        if (b.ids[i] == kNoObject) continue;
        ++onSphere;
        // Lit: ambient 0.1 plus diffuse 0.8 * cos; only the silhouette's last pixels get dark.
        if (glm::dot(b.normals[i], Vec3(0, 0, -1)) > 0.2f && b.color.pixels()[i].r < 0.12f)
            ++shadowed;
    }
    EXPECT_GT(onSphere, 3000);
    EXPECT_EQ(shadowed, 0);
}

TEST_P(ShippedScene, RendersOnlyFinitePixelsAndSeesItsObjects) {
    auto scene = test::cachedScene(GetParam());
    FrameBuffers b = renderWith(scene, FrameOptions{});
    for (const Rgb& c : b.color.pixels()) ASSERT_TRUE(finiteRgb(c));
    size_t covered = 0;
    for (ObjectId id : b.ids) covered += id != kNoObject;
    EXPECT_GT(covered, b.ids.size() / 4);
}

TEST_P(ShippedScene, EveryOptimisationOffLeavesEveryPixelUnchanged) {
    auto scene = test::cachedScene(GetParam());
    FrameOptions base;
    FrameBuffers reference = renderWith(scene, base);
    struct Switch {
        const char* name;
        void (*apply)(TraceOptions&);
    };
    std::vector<Switch> switches = {
        {"precompute", [](TraceOptions& t) { t.precompute = false; }},
        {"primary-packets", [](TraceOptions& t) { t.primaryPackets = false; }},
        {"camera-space", [](TraceOptions& t) { t.cameraSpace = false; }},
        {"any-hit", [](TraceOptions& t) { t.anyHitShadows = false; }},
        {"shadow-cache", [](TraceOptions& t) { t.shadowCache = false; }},
        {"shadow-packets", [](TraceOptions& t) { t.shadowPackets = false; }},
        {"occluder-lists", [](TraceOptions& t) { t.occluderLists = false; }},
        {"all",
         [](TraceOptions& t) {
             t.precompute = t.cameraSpace = t.anyHitShadows = t.shadowCache = false;
             t.shadowPackets = t.occluderLists = t.primaryPackets = false;
         }},
    };
    if (scene->objects.size() <= 2000)  // brute force over 10,000+ objects takes minutes
        switches.push_back({"bvh", [](TraceOptions& t) { t.useBvh = false; }});
    for (const Switch& s : switches) {
        FrameOptions opt = base;
        s.apply(opt.trace);
        FrameBuffers b = renderWith(scene, opt);
        size_t differing = 0;
        for (size_t i = 0; i < b.color.pixels().size(); ++i)
            differing += !(b.color.pixels()[i] == reference.color.pixels()[i]) ||
                         b.ids[i] != reference.ids[i];
        EXPECT_EQ(differing, 0u) << "--no-" << s.name;
    }
}

TEST_P(ShippedScene, OneTwoAndThreeThreadsGiveTheSameBytes) {
    auto scene = test::cachedScene(GetParam());
    std::vector<std::uint8_t> first;
    for (unsigned threads : {1u, 2u, 3u}) {
        FrameOptions opt;
        opt.threads = threads;
        Rgba8Image img = toRgba8(renderWith(scene, opt).color);
        if (first.empty())
            first = img.bytes;
        else
            EXPECT_EQ(img.bytes, first) << threads << " threads";
    }
}

TEST_P(ShippedScene, PrimaryPacketsFindTheSingleRayHitsBitForBit) {
    auto scene = test::cachedScene(GetParam());
    // 642x481: partial tiles on the right and bottom edges.
    for (auto [w, h] : {std::pair{642, 481}, std::pair{160, 120}}) {
        Tracer tracer(*scene, TraceOptions{});
        tracer.setCamera(scene->camera(w, h));
        const Camera& cam = tracer.camera();
        TestCounter counter;
        size_t differing = 0, hits = 0;
        const int side = Tracer::kPacketSide;
        PrimaryClosest packet;
        const ObjectId* objects = packet.objects;
        const float* t = packet.t;
        for (int y0 = 0; y0 < h; y0 += side)
            for (int x0 = 0; x0 < w; x0 += side) {
                tracer.closestHitsPrimaryPacket(x0, y0, packet, counter);
                for (int k = 0; k < side * side; ++k) {
                    const int x = x0 + k % side, y = y0 + k / side;
                    if (x >= w || y >= h) {
                        EXPECT_EQ(objects[k], 0u) << "beyond the image";
                        continue;
                    }
                    Hit hit;
                    std::uint32_t object = 0;
                    const std::uint32_t single =
                        tracer.closestHitPrimary(cam.primaryRay(x, y), hit, object, counter)
                            ? object + 1
                            : 0;
                    hits += single != 0;
                    if (single == objects[k] && (single == 0 || hit.t == t[k])) continue;
                    if (differing++ == 0)
                        ADD_FAILURE()
                            << "pixel " << x << "," << y << ": single ray object " << single
                            << " at " << hit.t << ", packet " << objects[k] << " at " << t[k];
                }
            }
        EXPECT_EQ(differing, 0u) << w << "x" << h;
        EXPECT_GT(hits, size_t(w) * size_t(h) / 4) << w << "x" << h;
    }
}

// A frame's tiles of 4x4 packets walked together give each packet the hits, distances, rays and
// the same order of magnitude of tests as its own walk.
TEST_P(ShippedScene, PrimaryTilesAreThePacketsBitForBit) {
    auto scene = test::cachedScene(GetParam());
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    for (auto [w, h] : {std::pair{642, 481}, std::pair{160, 120}}) {
        Tracer tracer(*scene, TraceOptions{});
        tracer.setCamera(scene->camera(w, h));
        TestCounter counter;
        Tracer::PrimaryTile tile;
        std::uint64_t tileTests = 0, packetTests = 0;
        std::size_t differing = 0, packets = 0;
        for (int ty = 0; ty < h; ty += 16)
            for (int tx = 0; tx < w; tx += 16) {
                const std::uint32_t whole = tracer.wholeTilePackets(tx, ty, w, h);
                ASSERT_TRUE(tracer.closestHitsPrimaryTile(tx, ty, whole, tile, counter));
                for (std::uint32_t m = whole; m; m &= m - 1) {
                    const int p = std::countr_zero(m);
                    PrimaryClosest alone;
                    const ObjectId* objects = alone.objects;
                    const float* t = alone.t;
                    Tracer::PacketRays rays;
                    TestCounter own;
                    tracer.closestHitsPrimaryPacket(tx + 4 * (p % 4), ty + 4 * (p / 4), alone, own,
                                                    &rays);
                    ++packets;
                    tileTests += tile.tests[p];
                    packetTests += own.tests;
                    for (int k = 0; k < kLanes; ++k)
                        differing += tile.hits[p].objects[k] != objects[k] ||
                                     std::bit_cast<std::uint32_t>(tile.hits[p].t[k]) !=
                                         std::bit_cast<std::uint32_t>(t[k]) ||
                                     tile.rays[p].dy[k] != rays.dy[k];
                }
            }
        EXPECT_EQ(differing, 0u) << w << "x" << h;
        EXPECT_EQ(packets, std::size_t(w / 4) * std::size_t(h / 4)) << "every whole packet";
        EXPECT_GT(tileTests, packetTests / 2);
        EXPECT_LT(tileTests, packetTests * 2);
    }
}

// Packets of scattered pixels (the grid's corners): a row, a column, a single pixel, random
// ones. Each lane finds the single ray's hit bit for bit, and the packet's culling pyramid has a
// width even where its pixels share a row or a column: a pyramid through the pixels' centres
// had none there, and such a packet tested every object its plane crossed (10,000 tests a ray
// in 10,000 spheres).
TEST(PrimaryPackets, ScatteredPixelsOnARowOrAColumnAreCulledAndFindTheSingleRayHits) {
    std::string objects;
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j)
            for (int k = 0; k < 6; ++k)
                objects += std::string(objects.empty() ? "" : ", ") +
                           R"({"type": "sphere", "radius": 0.3, "center": [)" +
                           std::to_string(i - 7.5) + ", " + std::to_string(j - 7.5) + ", " +
                           std::to_string(2.0 * k) + "]}";
    auto scene = test::sceneFromText(
        R"({"camera": {"position": [0, 0, -20], "look_at": [0, 0, 0], "fov": 40},
            "objects": [)" +
        objects + "]}");
    Tracer tracer(*scene, TraceOptions{});
    tracer.setCamera(scene->camera(320, 240));
    const Camera& cam = tracer.camera();
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    Rng rng(3);
    std::vector<std::vector<std::pair<int, int>>> packets;
    for (int y : {0, 57, 120, 239}) {  // rows of 16 pixels 8 apart, and columns of 16
        std::vector<std::pair<int, int>> row, column;
        for (int k = 0; k < kLanes; ++k) {
            row.push_back({std::min(319, 20 + 8 * k), y});
            column.push_back({y * 4 / 3, std::min(239, 5 + 14 * k)});
        }
        packets.push_back(row);
        packets.push_back(column);
        packets.push_back({{y, y}});
    }
    for (int n = 0; n < 8; ++n) {
        std::vector<std::pair<int, int>> scattered;
        for (int k = 0; k < kLanes; ++k)
            scattered.push_back({int(rng.uniform(0, 319.9f)), int(rng.uniform(0, 239.9f))});
        packets.push_back(scattered);
    }
    size_t differing = 0, hits = 0;
    for (const auto& pixels : packets) {
        int px[kLanes] = {}, py[kLanes] = {};
        const int count = int(pixels.size());
        for (int k = 0; k < count; ++k)
            px[k] = pixels[size_t(k)].first, py[k] = pixels[size_t(k)].second;
        PrimaryClosest corners;
        const ObjectId* ids = corners.objects;
        const float* t = corners.t;
        Tracer::PacketRays rays;
        TestCounter packet, single;
        tracer.closestHitsPrimaryPixels(px, py, count, corners, packet, rays);
        for (int k = 0; k < count; ++k) {
            Hit hit;
            std::uint32_t object = 0;
            const bool found =
                tracer.closestHitPrimary(cam.primaryRay(px[k], py[k]), hit, object, single);
            hits += found;
            differing += found ? !(ids[k] == objectIdFromIndex(object) && t[k] == hit.t)
                               : ids[k] != kNoObject;
        }
        // A row, a column or one pixel is culled to a few single rays' worth of tests, far
        // from the 1,536 objects; pixels scattered over the image share its whole pyramid.
        const bool line = &pixels - packets.data() < 12;
        if (line) {
            EXPECT_LT(packet.tests, 4 * single.tests + std::uint64_t(count) * 64u)
                << count << " pixels from (" << px[0] << "," << py[0] << ")";
        }
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(hits, 40u);
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScene, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) { return baseName(info.param); });

// Anti-aliasing: stratified, jittered samples converge to the many-sample image, the same bytes
// at any thread count, and a refused sample count.
TEST(AntiAliasing, StratifiedSamplesConvergeAndAreTheSameAtAnyThreadCount) {
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    auto frame = [&](int spp, unsigned threads) {
        FrameOptions opt;
        opt.width = 160;
        opt.height = 120;
        opt.spp = spp;
        opt.threads = threads;
        FrameRenderer r(scene, opt);
        const FrameBuffers& b = r.render();
        EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
        EXPECT_EQ(r.stats().rays.primary, std::uint64_t(160 * 120 * spp));
        return toRgba8(b.color);
    };
    const Rgba8Image many = frame(256, 2);
    double previous = 0.0;
    for (int spp : {1, 4, 16}) {
        const double psnr = compareImages(frame(spp, 2), many).psnr;
        EXPECT_GT(psnr, previous + 3.0) << spp << " samples";
        previous = psnr;
    }
    EXPECT_GT(previous, 35.0);  // 16 samples
    const Rgba8Image two = frame(4, 2);
    EXPECT_TRUE(frame(4, 1).bytes == two.bytes);
    EXPECT_TRUE(frame(4, 3).bytes == two.bytes);
    FrameOptions bad;
    bad.spp = 3;
    EXPECT_THROW(FrameRenderer(scene, bad), Error);
}

// Progressive refinement's samples (the viewer's, at rest): sample 0 is the pixel centre, 16
// consecutive samples cover more of a pixel's 4x4 strata than random points would (a
// low-discrepancy sequence), each sample frame is the same at any thread count, and their running
// mean converges on the many-sample image as --spp does.
TEST(AntiAliasing, RefinementSamplesCoverThePixelAndTheirMeanConverges) {
    EXPECT_EQ(samplePoint(7, 3, 0), Vec2(0.5f));
    // 16 consecutive samples fall in 13.9 of the 16 strata on average (16 random points: 10.3).
    int strataHit = 0, runs = 0;
    for (int x = 0; x < 640; x += 80)
        for (int y = 0; y < 480; y += 60)
            for (unsigned start : {1u, 100u, 4000u}) {
                std::set<int> strata;
                for (unsigned i = start; i < start + 16; ++i) {
                    const Vec2 p = samplePoint(x, y, i);
                    ASSERT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f);
                    strata.insert(int(p.x * 4.0f) * 4 + int(p.y * 4.0f));
                }
                strataHit += int(strata.size());
                ++runs;
            }
    EXPECT_GT(double(strataHit) / runs, 12.5);
    EXPECT_NE(samplePoint(3, 5, 1), samplePoint(4, 5, 1)) << "rotated per pixel";
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    FrameOptions opt;
    opt.width = 160;
    opt.height = 120;
    opt.spp = 256;
    opt.threads = 2;
    const Rgba8Image many = toRgba8(FrameRenderer(scene, opt).render().color);
    opt.spp = 1;
    opt.primary = PrimaryMode::IdExact;  // ignored: every sample is traced
    FrameRenderer r(scene, opt);
    opt.threads = 3;
    FrameRenderer three(scene, opt);
    SampleAccumulator mean;
    mean.reset(opt.width, opt.height);
    double previous = 0.0;
    for (unsigned i = 0; i < 16; ++i) {
        const FrameBuffers& b = r.renderSample(i);
        EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
        EXPECT_EQ(r.stats().rays.primary, std::uint64_t(160 * 120));
        if (i == 5) {
            EXPECT_TRUE(toRgba8(three.renderSample(5).color).bytes == toRgba8(b.color).bytes);
        }
        mean.add(b.color);
        if (i == 0 || i == 3 || i == 15) {
            const double psnr = compareImages(toRgba8(mean.mean()), many).psnr;
            EXPECT_GT(psnr, previous + 3.0) << mean.count() << " samples";
            previous = psnr;
        }
    }
    EXPECT_GT(previous, 35.0);  // 16 samples
    mean.clear();
    mean.add(r.renderSample(0).color);
    EXPECT_EQ(mean.count(), 1);
}

// A sample frame's packets (rays through any point of their pixels, culled by the pyramid
// through the block's outer pixel edges) give every pixel what its single ray gives: the
// culling loses no object a jittered ray meets, at partial blocks too (an odd size).
TEST(AntiAliasing, RefinementPacketsGiveEachPixelItsSingleRaysColour) {
    for (const char* name : {"scene1", "scene2", "scene3", "csg", "glass"}) {
        SCOPED_TRACE(name);
        auto scene =
            test::cachedScene(test::sourcePath(std::string("assets/scenes/") + name + ".json"));
        FrameOptions opt;
        opt.width = 101;
        opt.height = 77;
        opt.threads = 2;
        FrameRenderer r(scene, opt);
        const Tracer& tracer = r.tracer();
        Tracer::State st = tracer.makeState();
        for (unsigned index : {0u, 1u, 7u, 1000u}) {
            const std::vector<Rgb> colors = r.renderSample(index).color.pixels();
            std::size_t differ = 0;
            for (int y = 0; y < opt.height; ++y)
                for (int x = 0; x < opt.width; ++x) {
                    const Vec2 p = samplePoint(x, y, index);
                    const Ray ray = tracer.camera().rayThrough(float(x) + p.x, float(y) + p.y);
                    differ += !(tracer.traceCameraRay(ray, st).color ==
                                colors[std::size_t(y) * std::size_t(opt.width) + std::size_t(x)]);
                }
            EXPECT_EQ(differ, 0u) << "sample " << index;
        }
    }
}

// Adaptive anti-aliasing: the one-ray frame through the primary mode, then every sample of the
// pixels at its edges. A supersampled pixel is --spp's own, every other the one-ray frame's; the
// marks fall on silhouettes and shadow edges, not on smooth shading; the same bytes at any
// thread count; closer to the many-sample image than one ray, at a fraction of the samples.
TEST(AntiAliasing, AdaptiveSamplesOnlyTheEdgesAndKeepsTheirFullSamples) {
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene3.json"));
    auto options = [&](int spp, bool adaptive, unsigned threads) {
        FrameOptions opt;
        opt.width = 160;
        opt.height = 120;
        opt.spp = spp;
        opt.adaptiveSpp = adaptive;
        opt.threads = threads;
        opt.trace.textures = false;  // textures at this size are detail nearly everywhere
        return opt;
    };
    FrameRenderer one(scene, options(1, false, 2)), every(scene, options(16, false, 2));
    const Rgba8Image single = toRgba8(one.render().color), full = toRgba8(every.render().color);
    FrameRenderer adaptive(scene, options(16, true, 2));
    const FrameBuffers& b = adaptive.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    const Rgba8Image got = toRgba8(b.color);
    const std::vector<std::uint8_t>& marked = adaptive.supersampledPixels();
    ASSERT_EQ(marked.size(), std::size_t(160 * 120));
    std::size_t count = 0, silhouettes = 0, unmarkedSilhouettes = 0;
    for (std::size_t i = 0; i < marked.size(); ++i) {
        const auto px = [&](const Rgba8Image& img) {
            return std::vector<std::uint8_t>(img.bytes.begin() + std::ptrdiff_t(4 * i),
                                             img.bytes.begin() + std::ptrdiff_t(4 * i + 4));
        };
        ASSERT_EQ(px(got), px(marked[i] ? full : single)) << "pixel " << i;
        count += marked[i];
        // A pixel whose right neighbour shows another object is a silhouette: always marked.
        if (i % 160 != 159 && one.buffers().ids[i] != one.buffers().ids[i + 1]) {
            ++silhouettes;
            unmarkedSilhouettes += !marked[i];
        }
    }
    EXPECT_EQ(adaptive.stats().supersampled, count);
    EXPECT_GT(silhouettes, 100u);
    EXPECT_EQ(unmarkedSilhouettes, 0u);
    EXPECT_LT(count, marked.size() * 3 / 4) << "smooth shading is not an edge";
    EXPECT_GT(count, marked.size() / 50);
    for (unsigned threads : {1u, 3u}) {
        FrameRenderer other(scene, options(16, true, threads));
        EXPECT_TRUE(toRgba8(other.render().color).bytes == got.bytes) << threads << " threads";
    }
    FrameRenderer manyR(scene, options(256, false, 2));
    const Rgba8Image many = toRgba8(manyR.render().color);
    EXPECT_GT(compareImages(got, many).psnr, compareImages(single, many).psnr + 6.0);
}

TEST(Views, EachDebugViewIsFiniteAndDistinct) {
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/default.json"));
    FrameBuffers b = renderWith(scene, FrameOptions{});
    std::vector<std::vector<std::uint8_t>> seen;
    for (View v : {View::Shaded, View::Id, View::Normal, View::Depth, View::Cost}) {
        Rgba8Image img = toRgba8(makeViewImage(b, v));
        for (size_t i = 0; i < img.bytes.size(); i += 4)
            ASSERT_FALSE(img.bytes[i] == 255 && img.bytes[i + 1] == 0 && img.bytes[i + 2] == 255 &&
                         v != View::Id)
                << "magenta marks a non-finite pixel";
        for (const auto& other : seen) EXPECT_NE(img.bytes, other);
        seen.push_back(img.bytes);
    }
    // The raw ID image holds the IDs bit for bit.
    Rgba8Image raw = rawIdImage(b);
    for (size_t i = 0; i < b.ids.size(); ++i) {
        ObjectId id = ObjectId(raw.bytes[4 * i]) | ObjectId(raw.bytes[4 * i + 1]) << 8 |
                      ObjectId(raw.bytes[4 * i + 2]) << 16 | ObjectId(raw.bytes[4 * i + 3]) << 24;
        ASSERT_EQ(id, b.ids[i]);
    }
}

// The depth view of a scene with a floor to the horizon spans its bounded objects (scene1's
// spheres): they show many shades, not the near-white of a range set by the plane's far pixels;
// the legend says the range, and the cost view's legend its maximum.
TEST(Views, DepthSpansTheBoundedObjectsAndTheLegendsSayTheRanges) {
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    FrameBuffers b = renderWith(scene, FrameOptions{});
    const std::vector<std::uint8_t> bounded = boundedObjects(*scene);
    std::string legend;
    const Rgba8Image withBounds =
        toRgba8(makeViewImage(b, View::Depth, nullptr, &bounded, &legend));
    const Rgba8Image plain = toRgba8(makeViewImage(b, View::Depth));
    auto sphereShades = [&](const Rgba8Image& img) {
        std::set<int> shades;
        for (size_t i = 0; i < b.ids.size(); ++i)
            if (b.ids[i] != kNoObject && bounded[indexFromObjectId(b.ids[i])])
                shades.insert(img.bytes[4 * i]);
        return shades;
    };
    const std::set<int> spread = sphereShades(withBounds), washed = sphereShades(plain);
    EXPECT_GT(spread.size(), 2 * washed.size()) << spread.size() << " against " << washed.size();
    EXPECT_GE(*spread.begin(), 25);    // the farthest sphere: dark grey (0.1), not black
    EXPECT_GE(*spread.rbegin(), 250);  // the nearest: white
    EXPECT_EQ(legend.rfind("depth ", 0), 0u) << legend;
    makeViewImage(b, View::Cost, nullptr, nullptr, &legend);
    std::uint32_t most = 0;
    for (std::uint32_t c : b.cost) most = std::max(most, c);
    EXPECT_NE(legend.find("to " + std::to_string(most) + " intersection tests"), std::string::npos)
        << legend;
    makeViewImage(b, View::Id, nullptr, nullptr, &legend);
    EXPECT_TRUE(legend.empty());
}

// Without view data a frame keeps only colours and IDs, the same ones; the views that need the
// rest refuse in words rather than read an empty buffer.
TEST(Views, WithoutViewDataTheFrameIsTheSameAndItsDataViewsRefuse) {
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    for (PrimaryMode mode : {PrimaryMode::Trace, PrimaryMode::IdFallback}) {
        FrameOptions full;
        full.primary = mode;
        FrameOptions lean = full;
        lean.viewData = false;
        const Camera cam = scene->camera(full.width, full.height);
        const IdBuffer ids = test::exactIds(*scene, cam);
        FrameRenderer a(scene, full), b(scene, lean);
        const FrameBuffers& fa =
            test::finite(mode == PrimaryMode::Trace ? a.render() : a.render(&ids));
        const FrameBuffers& fb =
            test::finite(mode == PrimaryMode::Trace ? b.render() : b.render(&ids));
        EXPECT_EQ(toRgba8(fa.color).bytes, toRgba8(fb.color).bytes) << primaryModeName(mode);
        EXPECT_EQ(fa.ids, fb.ids);
        EXPECT_TRUE(fb.normals.empty() && fb.depth.empty() && fb.cost.empty());
        EXPECT_EQ(toRgba8(makeViewImage(fb, View::Id)).bytes,
                  toRgba8(makeViewImage(fa, View::Id)).bytes);
        for (View v : {View::Normal, View::Depth, View::Cost})
            EXPECT_THROW(makeViewImage(fb, v), Error);
    }
}

// The band id-exact re-traces: every pixel within r (the square of side 2r + 1) of a pixel beside
// an ID change, r = ceil(maxErrorPx) + 1, plus the small objects' rectangles; against the
// definition, for small radii (shifted ORs) and large ones (running distances).
TEST(Band, IsTheSquareDilationOfTheIdEdgesAndTheSmallObjects) {
    auto scene = test::sceneFromText(R"({"camera": {"position": [0, 0, -5], "look_at": [0, 0, 0]},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]})");
    Tracer tracer(*scene, TraceOptions{});
    const int w = 161, h = 97;
    Rng rng(4);
    for (float error : {0.0f, 0.5f, 2.7f, 6.5f, 7.5f, 12.0f}) {
        IdBuffer ids;
        ids.resize(w, h);
        // Blobs of a few IDs: long runs, so that the band does not cover everything.
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                ids.ids[size_t(y * w + x)] = ObjectId(1 + ((x / 40 + y / 30) % 3));
        for (int n = 0; n < 3; ++n)
            ids.ids[size_t(int(rng.uniform(0, float(h))) * w + int(rng.uniform(0, float(w))))] = 9;
        ProxyPlan plan;
        plan.maxErrorPx = error;
        plan.tracedRects.push_back(PixelRect{150, 2, 155, 4});
        PrimaryResolver resolver(*scene, tracer, ProxyFit::Inscribed, w, h);
        resolver.beginFrame(&ids, &plan, PrimaryMode::IdExact);
        const int r = int(std::ceil(error)) + 1;
        auto edge = [&](int x, int y) {
            const ObjectId c = ids.at(x, y);
            return (x > 0 && ids.at(x - 1, y) != c) || (x + 1 < w && ids.at(x + 1, y) != c) ||
                   (y > 0 && ids.at(x, y - 1) != c) || (y + 1 < h && ids.at(x, y + 1) != c);
        };
        std::size_t wrong = 0, inBand = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                bool want = x >= 150 && x < 155 && y >= 2 && y < 4;
                for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r) && !want; ++yy)
                    for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r) && !want; ++xx)
                        want = edge(xx, yy);
                wrong += resolver.inBand(x, y) != want;
                inBand += want;
            }
        EXPECT_EQ(wrong, 0u) << "maxErrorPx " << error;
        EXPECT_GT(inBand, 0u);
        EXPECT_LT(inBand, std::size_t(w * h)) << "maxErrorPx " << error;
    }
}

// The viewer's animation moves spheres in the scene a renderer already holds: after
// sceneChanged, its frame is a new renderer's of the moved scene, shadows and mirror rays (the
// lane kernels' copies of the geometry) included.
TEST(Animation, AFrameAfterSceneChangedIsAFreshRenderersOfTheMovedScene) {
    auto base = test::sceneFromText(R"({"camera": {"position": [0, 4, -9], "look_at": [0, 0.5, 0]},
      "lights": [{"position": [2, 6, -2]}],
      "materials": {"mirror": {"diffuse": 0.2, "reflect": 0.7}},
      "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0},
                  {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "mirror"},
                  {"type": "sphere", "center": [2, 0.6, -1], "radius": 0.6},
                  {"type": "sphere", "center": [-2, 0.8, 1], "radius": 0.8}]})");
    auto moving = std::make_shared<Scene>(*base);
    FrameOptions opt;
    opt.width = 96;
    opt.height = 72;
    opt.threads = 2;
    opt.primary = PrimaryMode::Trace;
    FrameRenderer renderer(moving, opt);
    const Image before = test::finite(renderer.render()).color;
    SceneAnimation anim(*base);
    anim.apply(1.1, *moving);
    renderer.sceneChanged();
    const Image after = test::finite(renderer.render()).color;
    FrameRenderer fresh(std::make_shared<const Scene>(*moving), opt);
    const Image expected = test::finite(fresh.render()).color;
    auto differing = [](const Image& a, const Image& b) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.pixels().size(); ++i) n += !(a.pixels()[i] == b.pixels()[i]);
        return n;
    };
    EXPECT_EQ(differing(after, expected), 0u);
    EXPECT_GT(differing(before, expected), 100u) << "the spheres moved";
}

}  // namespace
}  // namespace paprsek
