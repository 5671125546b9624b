// Each primitive against hand-computed hits, normals and texture coordinates, and the ray
// offset's promise: leaving a surface never hits that surface again.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/rng.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "geometry/tessellate.h"
#include "test_util.h"

namespace paprsek {
namespace {

Primitive make(Shape s, Transform xf = Transform()) {
    Primitive p;
    p.shape = std::move(s);
    p.worldFromObject = xf;
    p.bounds = shapeBounds(p.shape, xf);
    return p;
}

std::shared_ptr<const MeshData> quadMesh() {
    auto m = std::make_shared<MeshData>();
    m->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m->indices = {0, 2, 1, 0, 3, 2};  // facing -z
    m->uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m->finalize();
    return m;
}

TEST(Sphere, HitFromOutsideGivesNearRootNormalAndUv) {
    Primitive p = make(Sphere{{0, 0, 5}, 2});
    Ray r{{0, 0, 0}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_FLOAT_EQ(h.t, 3.0f);
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_NEAR(sp.n.z, -1.0f, 1e-6f);
    // Point (0, 0, -1) of the unit sphere: atan2(-1, 0) = -pi/2 gives u = 0.25; v = acos(0)/pi.
    EXPECT_NEAR(sp.uv.x, 0.25f, 1e-6f);
    EXPECT_NEAR(sp.uv.y, 0.5f, 1e-6f);
    EXPECT_EQ(c.tests, 1u);
}

TEST(Sphere, HitFromInsideGivesFarRoot) {
    Primitive p = make(Sphere{{0, 0, 0}, 2});
    Ray r{{0, 0, 0}, {1, 0, 0}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_FLOAT_EQ(h.t, 2.0f);
    EXPECT_NEAR(surfaceAt(r, h).n.x, 1.0f, 1e-6f);
}

TEST(Sphere, MissesBesideAndBehindAndOutsideTheInterval) {
    Primitive p = make(Sphere{{0, 0, 5}, 1});
    Hit h;
    TestCounter c;
    EXPECT_FALSE(intersect(p, Ray{{1.01f, 0, 0}, {0, 0, 1}}, Interval{}, h, c));
    EXPECT_FALSE(intersect(p, Ray{{0, 0, 0}, {0, 0, -1}}, Interval{}, h, c));
    EXPECT_FALSE(intersect(p, Ray{{0, 0, 0}, {0, 0, 1}}, Interval{0, 3.9f}, h, c));
    EXPECT_TRUE(intersect(p, Ray{{0, 0, 0}, {0, 0, 1}}, Interval{0, 4.1f}, h, c));
}

TEST(Sphere, ScaledNonUniformlyIsAnEllipsoid) {
    // Unit sphere scaled by (2, 1, 1): the ray along x meets it at x = -2.
    Primitive p = make(Sphere{{0, 0, 0}, 1}, Transform::scale({2, 1, 1}));
    Ray r{{-5, 0, 0}, {1, 0, 0}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_NEAR(h.t, 3.0f, 1e-5f);
    // At (0, 1, 0) the ellipsoid's normal is +y; at 45 degrees it leans towards y (inverse
    // transpose), not along the position.
    Ray down{{1.0f, 5, 0}, {0, -1, 0}};
    ASSERT_TRUE(intersect(p, down, Interval{}, h, c));
    SurfacePoint sp = surfaceAt(down, h);
    float y = std::sqrt(1.0f - 0.25f);  // x = 1 on the ellipsoid x^2/4 + y^2 = 1
    EXPECT_NEAR(h.t, 5.0f - y, 1e-5f);
    Vec3 expected = glm::normalize(Vec3(1.0f / 4.0f, y, 0.0f));
    EXPECT_NEAR(glm::dot(sp.n, expected), 1.0f, 1e-5f);
}

TEST(Transform, SimilaritiesAreRotationsTimesAUniformScale) {
    float s = 0.0f;
    EXPECT_TRUE(Transform::rotateXyz({10, 30, -70}).isSimilarity(&s));
    EXPECT_NEAR(s, 1.0f, 1e-6f);
    EXPECT_TRUE((Transform::translate({1, 2, 3}) * Transform::rotateXyz({0, 45, 0}) *
                 Transform::scale({2.5f, 2.5f, 2.5f}))
                    .isSimilarity(&s));
    EXPECT_NEAR(s, 2.5f, 1e-5f);
    EXPECT_FALSE(Transform::scale({1, 2, 1}).isSimilarity(nullptr));
    EXPECT_FALSE(Transform::scale({-1, 1, 1}).isSimilarity(nullptr));  // a mirror
    EXPECT_FALSE(Transform(Mat3(1, 0.1f, 0, 0, 1, 0, 0, 0, 1), Vec3(0)).isSimilarity(nullptr));
    EXPECT_FALSE(Transform::scale({0, 0, 0}).isSimilarity(nullptr));
}

// A sphere the scene rotates is a world-space sphere (the lanes', impostors' and peers' kind),
// and its textures turn with it: a point on it has the uv that the same object-space point has
// on the sphere unrotated.
TEST(Sphere, RotatedInTheSceneIsAWorldSphereWithTurnedTextures) {
    auto scene = test::sceneFromText(R"({"camera": {"position": [0, 0, -10], "look_at": [0, 0, 0]},
      "objects": [
        {"type": "sphere", "center": [1, 2, 3], "radius": 1.5, "transform": {"rotate": [0, 90, 0]}},
        {"type": "sphere", "center": [1, 2, 3], "radius": 1.5},
        {"type": "sphere", "center": [0, 0, 0], "radius": 1, "transform": {"scale": [1, 2, 1]}}]})");
    ASSERT_EQ(scene->objects.size(), 3u);
    const Primitive& turned = scene->objects[0].prim;
    const Primitive& plain = scene->objects[1].prim;
    ASSERT_EQ(shapeKind(turned.shape), ShapeKind::Sphere);
    EXPECT_TRUE(turned.worldFromObject.isIdentity());
    const Sphere& ts = shapeAs<Sphere>(turned.shape);
    ASSERT_NE(ts.frame, nullptr);
    EXPECT_NEAR(glm::length(ts.center - Vec3(1, 2, 3)), 0.0f, 1e-5f);  // rotated about its centre
    EXPECT_FLOAT_EQ(ts.radius, 1.5f);
    EXPECT_EQ(shapeAs<Sphere>(plain.shape).frame, nullptr);
    // Non-uniform scale: still an ellipsoid in object space.
    EXPECT_FALSE(scene->objects[2].prim.worldFromObject.isIdentity());
    Rng rng(8);
    for (int i = 0; i < 200; ++i) {
        const Vec3 d =
            glm::normalize(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
        const Ray ray{Vec3(1, 2, 3) - 10.0f * d, d};
        TestCounter counter;
        Hit h;
        ASSERT_TRUE(intersect(turned, ray, Interval{}, h, counter));
        const SurfacePoint sp = surfaceAt(ray, h);
        EXPECT_NEAR(glm::length(sp.p - Vec3(1, 2, 3)), 1.5f, 1e-5f);
        EXPECT_NEAR(glm::length(sp.n - (sp.p - Vec3(1, 2, 3)) / 1.5f), 0.0f, 1e-5f);
        // The same object-space point on the sphere unrotated: rotating by -90 about y.
        const Vec3 local = ts.frame->pointToObject(sp.p);
        EXPECT_NEAR(glm::length(sp.objectPoint - local), 0.0f, 1e-6f);
        const Vec3 q = local - Vec3(1, 2, 3);
        const Ray toQ{Vec3(1, 2, 3) + 3.0f * q, -glm::normalize(q)};
        Hit hp;
        ASSERT_TRUE(intersect(plain, toQ, Interval{}, hp, counter));
        const SurfacePoint ref = surfaceAt(toQ, hp);
        if (std::abs(sp.uv.x - ref.uv.x) > 0.5f) continue;  // across the seam at u = 0 / 1
        EXPECT_NEAR(sp.uv.x, ref.uv.x, 1e-4f);
        EXPECT_NEAR(sp.uv.y, ref.uv.y, 1e-4f);
    }
}

TEST(Plane, HitNormalAndPlanarUv) {
    Plane pl;
    pl.normal = {0, 1, 0};
    pl.offset = -1;
    pl.uAxis = {1, 0, 0};
    pl.vAxis = {0, 0, 1};
    pl.uvScale = 2;
    Primitive p = make(pl);
    Ray r{{3, 1, 4}, glm::normalize(Vec3(0, -1, 0))};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_FLOAT_EQ(h.t, 2.0f);
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_EQ(sp.n, Vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(sp.uv.x, 1.5f);
    EXPECT_FLOAT_EQ(sp.uv.y, 2.0f);
    EXPECT_FALSE(intersect(p, Ray{{0, 1, 0}, {1, 0, 0}}, Interval{}, h, c));  // parallel
    EXPECT_FALSE(intersect(p, Ray{{0, 1, 0}, {0, 1, 0}}, Interval{}, h, c));  // away
}

TEST(Box, EachFaceHasItsNormalAndUv) {
    Primitive p = make(Box{{-1, -2, -3}, {1, 2, 3}});
    struct Case {
        Ray ray;
        float t;
        Vec3 n;
    } cases[] = {
        {{{-5, 0, 0}, {1, 0, 0}}, 4, {-1, 0, 0}}, {{{5, 0, 0}, {-1, 0, 0}}, 4, {1, 0, 0}},
        {{{0, -5, 0}, {0, 1, 0}}, 3, {0, -1, 0}}, {{{0, 5, 0}, {0, -1, 0}}, 3, {0, 1, 0}},
        {{{0, 0, -5}, {0, 0, 1}}, 2, {0, 0, -1}}, {{{0, 0, 5}, {0, 0, -1}}, 2, {0, 0, 1}},
    };
    for (const Case& k : cases) {
        Hit h;
        TestCounter c;
        ASSERT_TRUE(intersect(p, k.ray, Interval{}, h, c));
        EXPECT_FLOAT_EQ(h.t, k.t);
        SurfacePoint sp = surfaceAt(k.ray, h);
        EXPECT_EQ(sp.n, k.n);
        EXPECT_FLOAT_EQ(sp.uv.x, 0.5f);  // the centre of every face
        EXPECT_FLOAT_EQ(sp.uv.y, 0.5f);
    }
    // A corner of the -z face: (x, y) = (1, 2) maps to u = 1, v = 0.
    Ray corner{{0.999f, 1.999f, -5}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, corner, Interval{}, h, c));
    SurfacePoint sp = surfaceAt(corner, h);
    EXPECT_NEAR(sp.uv.x, 1.0f, 1e-3f);
    EXPECT_NEAR(sp.uv.y, 0.0f, 1e-3f);
}

TEST(Box, RotatedBoxHitsAtTheDiagonal) {
    // A unit cube rotated 45 degrees about y: along x its half-width is sqrt(2)/2.
    Primitive p =
        make(Box{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}, Transform::rotateXyz({0, 45, 0}));
    Ray r{{-3, 0, 0}, {1, 0, 0}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_NEAR(h.t, 3.0f - std::sqrt(0.5f), 1e-5f);
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_NEAR(std::abs(sp.n.x), std::sqrt(0.5f), 1e-5f);
    EXPECT_NEAR(std::abs(sp.n.z), std::sqrt(0.5f), 1e-5f);
}

TEST(Mesh, TriangleHitBarycentricUvAndMiss) {
    Primitive p = make(Mesh{quadMesh()});
    // uv = ((x + 1) / 2, (1 - y) / 2) over the quad.
    Ray r{{0.5f, -0.5f, -2}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(p, r, Interval{}, h, c));
    EXPECT_FLOAT_EQ(h.t, 2.0f);
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_NEAR(sp.n.z, -1.0f, 1e-6f);
    EXPECT_NEAR(sp.uv.x, 0.75f, 1e-6f);
    EXPECT_NEAR(sp.uv.y, 0.75f, 1e-6f);
    EXPECT_FALSE(intersect(p, Ray{{1.5f, 0, -2}, {0, 0, 1}}, Interval{}, h, c));
}

TEST(Mesh, DegenerateTriangleIsNeverHit) {
    auto m = std::make_shared<MeshData>();
    m->positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m->indices = {0, 1, 2};
    m->finalize();
    Primitive p = make(Mesh{m});
    Hit h;
    TestCounter c;
    EXPECT_FALSE(intersect(p, Ray{{1, 0, -1}, {0, 0, 1}}, Interval{}, h, c));
    EXPECT_FALSE(intersect(p, Ray{{-1, 0, 0}, {1, 0, 0}}, Interval{}, h, c));
}

// Property: from any hit, a ray leaving through the offset origin into the open side (outside
// for reflections, inside for refractions) never hits the same surface at t ~ 0.
// The leaf kernel (hitTriangleSlots, four triangles a call) is intersectTriangle bit for bit, in
// every slot of every leaf: hits, misses, t and barycentrics, for rays through the triangles'
// corners and edges (u, v at 0 and 1 exactly), grazing their planes, from points on them,
// along an axis, and of triangles large and tiny, slivers and degenerate ones, far from the
// origin; and intersectMesh and occludedMesh, which use it, find what the BVH walked with one
// triangle test at a time finds.
TEST(Mesh, LeafKernelIsTheTriangleTestBitForBit) {
    Rng rng(42);
    std::size_t hits = 0, tested = 0, edges = 0;
    for (int round = 0; round < 40; ++round) {
        const float scale = std::pow(10.0f, rng.uniform(-3.0f, 4.0f));
        const Vec3 centre = round % 4 == 3 ? Vec3(1e5f, -3e4f, 2e5f) : Vec3(0.0f);
        auto point = [&] {
            return centre +
                   scale * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        };
        // Leaves of 1 to 4, and groups cut short.
        const auto m = test::triangleSoup(rng, centre, scale, 61, false);
        Primitive prim;
        prim.shape = Mesh{m};
        const std::vector<std::uint32_t>& order = m->bvh.indices();
        for (int n = 0; n < 300; ++n) {
            // A ray at a random triangle's corner, edge or inside, or anywhere.
            const std::uint32_t tri = std::uint32_t(rng.uniform() * 61.0f) % 61u;
            const Vec3& p0 = m->positions[m->indices[3 * tri]];
            const Vec3& p1 = m->positions[m->indices[3 * tri + 1]];
            const Vec3& p2 = m->positions[m->indices[3 * tri + 2]];
            const float pick = rng.uniform();
            Vec3 target = pick < 0.2f   ? p0
                          : pick < 0.4f ? 0.5f * (p1 + p2)
                          : pick < 0.7f ? (p0 + p1 + p2) / 3.0f
                                        : point();
            Vec3 origin = n % 7 == 0 ? p0 : point() + scale * Vec3(0.0f, 0.0f, -3.0f);
            if (n % 11 == 0) origin = target + Vec3(scale, 0.0f, 0.0f);  // along an axis
            Vec3 d = target - origin;
            if (n % 7 == 0) d = glm::cross(p1 - p0, p2 - p0) + (p1 - p0);  // from a point on it
            if (glm::length(d) == 0.0f) continue;
            const Ray ray{origin, glm::normalize(d)};
            const Interval iv{n % 5 == 0 ? 1e-4f * scale : 0.0f, n % 9 == 0 ? scale : kInfinity};
            for (std::uint32_t first = 0; first < order.size(); first += 4) {
                const std::uint32_t count =
                    std::min<std::uint32_t>(4, std::uint32_t(order.size()) - first);
                float t[4], b1[4], b2[4];
                const std::uint32_t mask = hitTriangleSlots(*m, first, count, ray, iv, t, b1, b2);
                for (std::uint32_t i = 0; i < count; ++i) {
                    const std::uint32_t* ix = &m->indices[3 * std::size_t(order[first + i])];
                    float ts = 0, b1s = 0, b2s = 0;
                    const bool single =
                        intersectTriangle(m->positions[ix[0]], m->positions[ix[1]],
                                          m->positions[ix[2]], ray, iv, ts, b1s, b2s);
                    ++tested;
                    ASSERT_EQ((mask >> i & 1u) != 0, single)
                        << "round " << round << ", ray " << n << ", slot " << first + i;
                    if (!single) continue;
                    ++hits;
                    edges += b1s == 0.0f || b2s == 0.0f || b1s + b2s == 1.0f;
                    EXPECT_EQ(std::bit_cast<std::uint32_t>(t[i]), std::bit_cast<std::uint32_t>(ts));
                    EXPECT_EQ(std::bit_cast<std::uint32_t>(b1[i]),
                              std::bit_cast<std::uint32_t>(b1s));
                    EXPECT_EQ(std::bit_cast<std::uint32_t>(b2[i]),
                              std::bit_cast<std::uint32_t>(b2s));
                }
            }
            // The mesh's own queries against every leaf of the same BVH that the ray's box
            // tests reach, with no culling by distance, one triangle test at a time (the nearest
            // at or beyond its leaf's box, and of several at one distance the one of the lowest
            // leaf slot): what culling leaves out can never change the answer.
            Hit expect;
            bool any = false;
            std::uint32_t expectSlot = ~0u;
            Interval r = iv;
            m->bvh.traverseLeaves(
                ray, r, [&](std::uint32_t first, std::uint32_t count, Interval&, float enter) {
                    for (std::uint32_t s = first; s < first + count; ++s) {
                        const std::uint32_t* ix = &m->indices[3 * std::size_t(order[s])];
                        float ts, b1s, b2s;
                        if (!intersectTriangle(m->positions[ix[0]], m->positions[ix[1]],
                                               m->positions[ix[2]], ray, iv, ts, b1s, b2s) ||
                            ts * kMeshBoxSlack < enter ||
                            (any && !(ts < expect.t || (ts == expect.t && s < expectSlot))))
                            continue;
                        expect = Hit{ts, &prim, order[s], b1s, b2s, false};
                        expectSlot = s;
                        any = true;
                    }
                    return false;
                });
            TestCounter counter;
            Hit got;
            ASSERT_EQ(intersectMesh(*m, &prim, ray, iv, got, counter), any);
            EXPECT_EQ(occludedMesh(*m, ray, iv, counter), any);
            if (!any) continue;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(got.t), std::bit_cast<std::uint32_t>(expect.t));
            EXPECT_EQ(got.triangle, expect.triangle);
            EXPECT_EQ(got.b1, expect.b1);
            EXPECT_EQ(got.b2, expect.b2);
        }
    }
    EXPECT_GT(hits, tested / 50);
    EXPECT_GT(edges, 0u);  // rays through corners and edges were among them
}

TEST(RayOffset, NoSelfHitAtGrazingAnglesAcrossScales) {
    Rng rng(42);
    for (float scale : {1e-3f, 1.0f, 1e3f, 1e5f}) {
        Primitive shapes[] = {
            make(Sphere{Vec3(0.3f, -0.2f, 0.1f) * scale, 0.7f * scale}),
            make(Box{Vec3(-0.5f) * scale, Vec3(0.6f, 0.4f, 0.5f) * scale}),
            make(Sphere{Vec3(0.0f), 0.5f * scale},
                 Transform::rotateXyz({10, 20, 30}) * Transform::scale({1.0f, 2.0f, 0.5f})),
        };
        for (const Primitive& p : shapes) {
            int selfHits = 0, hits = 0;
            for (int i = 0; i < 2000; ++i) {
                Vec3 o = Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)) * scale;
                Vec3 d = glm::normalize(
                    p.bounds.center() - o +
                    Vec3(rng.uniform(-.5f, .5f), rng.uniform(-.5f, .5f), rng.uniform(-.5f, .5f)) *
                        scale);
                Ray r{o, d};
                Hit h;
                TestCounter c;
                if (!intersect(p, r, Interval{}, h, c)) continue;
                ++hits;
                SurfacePoint sp = surfaceAt(r, h);
                // A grazing direction: almost in the tangent plane, on the outside.
                Vec3 t = glm::normalize(glm::cross(sp.ng, Vec3(0.3f, 0.5f, 0.7f)));
                Vec3 out = glm::normalize(t + 1e-3f * sp.ng);
                float sceneScale = 3.0f * scale;
                Ray leave{offsetRayOrigin(sp.p, sp.pError, sp.ng, out, sceneScale), out};
                Hit again;
                // For the convex shapes an outward tangent ray can only re-hit itself.
                if (intersect(p, leave, Interval{0.0f, 1e-2f * scale}, again, c)) ++selfHits;
            }
            EXPECT_GT(hits, 500) << "scale " << scale;
            EXPECT_EQ(selfHits, 0) << "scale " << scale;
        }
    }
}

// Spawn points from error bounds (SurfacePoint::pError): for every shape kind, transformed or
// not, at sizes from 1e-3 to 1e5 and placed up to 40 of their sizes from the origin, a ray that
// leaves a hit point through offsetRayOrigin to either side (outward as reflections and shadow
// rays leave, inward as refractions) at a grazing angle never meets the surface it left within
// a ten-thousandth of the shape's size. Every shape here is convex, so an outward ray meets nothing
// of it, and an inward one first meets its far side.
TEST(SpawnPoint, NoShapeMeetsItselfAgainAtAnyScaleOrPlace) {
    Rng rng(4242);
    auto ico = icosphere(3);
    for (float scale : {1e-3f, 1.0f, 1e3f, 1e5f}) {
        for (float away : {0.0f, 8.0f, 40.0f}) {
            const Vec3 at = Vec3(0.6f, -0.3f, 0.75f) * away * scale;
            auto mesh = std::make_shared<MeshData>();
            for (const Vec3& v : ico.positions) mesh->positions.push_back(at + 0.8f * scale * v);
            mesh->indices = ico.indices;
            mesh->finalize();
            Plane tilted;
            tilted.normal = glm::normalize(Vec3(0.2f, 1.0f, -0.3f));
            tilted.offset = glm::dot(tilted.normal, at);
            const Transform ellipsoid = Transform::translate(at) *
                                        Transform::rotateXyz({89.7159f, -74.2319f, -92.2622f}) *
                                        Transform::scale({0.6731f, 1.9421f, 1.884f});
            const Primitive shapes[] = {
                make(Sphere{at + Vec3(0.3f, -0.2f, 0.1f) * scale, 0.7f * scale}),
                make(Box{at - Vec3(0.5f) * scale, at + Vec3(0.6f, 0.4f, 0.5f) * scale}),
                make(Sphere{Vec3(0.0f), 0.5f * scale}, ellipsoid),
                // The issue's ellipsoid: its centre in object space, its transform about it.
                make(Sphere{at + Vec3(0.3f) * scale, 0.2631f * scale},
                     Transform::translate(at + Vec3(0.3f) * scale) *
                         Transform::rotateXyz({89.7159f, -74.2319f, -92.2622f}) *
                         Transform::scale({0.6731f, 1.9421f, 1.884f}) *
                         Transform::translate(-(at + Vec3(0.3f) * scale))),
                make(Box{Vec3(-0.5f) * scale, Vec3(0.5f) * scale},
                     Transform::translate(at) * Transform::rotateXyz({30, -50, 70}) *
                         Transform::scale({0.3f, 2.0f, 1.1f})),
                make(Plane{tilted}),
                make(Mesh{mesh}),
            };
            for (const Primitive& p : shapes) {
                const bool plane = !p.bounded();
                const Vec3 centre = plane ? at : p.bounds.center();
                int selfHits = 0, hits = 0;
                for (int i = 0; i < 1500; ++i) {
                    const Vec3 o =
                        centre +
                        Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)) * scale;
                    const Vec3 d =
                        glm::normalize(centre - o +
                                       Vec3(rng.uniform(-.5f, .5f), rng.uniform(-.5f, .5f),
                                            rng.uniform(-.5f, .5f)) *
                                           scale);
                    const Ray r{o, d};
                    Hit h;
                    TestCounter c;
                    if (!intersect(p, r, Interval{}, h, c)) continue;
                    ++hits;
                    const SurfacePoint sp = surfaceAt(r, h);
                    const Vec3 t = glm::normalize(glm::cross(sp.ng, Vec3(0.3f, 0.5f, 0.7f)));
                    const float sceneScale = 3.0f * scale * (1.0f + away);
                    for (float side : {1.0f, -1.0f}) {
                        const Vec3 dir = glm::normalize(t + side * 1e-3f * sp.ng);
                        const Ray leave{offsetRayOrigin(sp.p, sp.pError, sp.ng, dir, sceneScale),
                                        dir};
                        Hit again;
                        // A plane is one-sided here too: the inward ray must not meet it at all.
                        const float reach = plane ? kInfinity : 1e-4f * scale;
                        // (An inward ray near a mesh's edge leaves through the next
                        // triangle, as it should: only its own triangle counts.)
                        if (intersect(p, leave, Interval{0.0f, reach}, again, c) &&
                            again.triangle == h.triangle)
                            ++selfHits;
                    }
                }
                EXPECT_GT(hits, 300) << "scale " << scale << " away " << away;
                EXPECT_EQ(selfHits, 0) << "shape " << int(shapeKind(p.shape)) << " scale " << scale
                                       << " away " << away << " of " << hits;
            }
        }
    }
}

}  // namespace
}  // namespace paprsek
