// CSG interval algebra (thesis section 2.6) on hand-made span lists, on real solids, and against
// an oracle that shares no code with the span lists.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/rng.h"
#include "geometry/csg.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"

namespace paprsek {
namespace {

SpanList list(std::initializer_list<std::pair<float, float>> spans) {
    SpanList l;
    for (auto [a, b] : spans) l.push(Span{Hit{a}, Hit{b}});
    return l;
}

std::vector<std::pair<float, float>> pairs(const SpanList& l) {
    std::vector<std::pair<float, float>> out;
    for (int i = 0; i < l.count; ++i) out.emplace_back(l.items[i].enter.t, l.items[i].exit.t);
    return out;
}

using P = std::vector<std::pair<float, float>>;

TEST(CsgAlgebra, UnionMergesOverlapsAndKeepsGaps) {
    SpanList out;
    ASSERT_TRUE(combineSpans(CsgOp::Union, list({{1, 3}, {6, 7}}), list({{2, 4}, {8, 9}}), out));
    EXPECT_EQ(pairs(out), (P{{1, 4}, {6, 7}, {8, 9}}));
}

TEST(CsgAlgebra, IntersectionKeepsOnlyTheOverlap) {
    SpanList out;
    ASSERT_TRUE(combineSpans(CsgOp::Intersection, list({{1, 5}}), list({{2, 3}, {4, 6}}), out));
    EXPECT_EQ(pairs(out), (P{{2, 3}, {4, 5}}));
    SpanList none;
    ASSERT_TRUE(combineSpans(CsgOp::Intersection, list({{1, 2}}), list({{3, 4}}), none));
    EXPECT_EQ(none.count, 0);
}

TEST(CsgAlgebra, DifferenceCutsAndFlipsTheCutSurfaces) {
    SpanList out;
    ASSERT_TRUE(combineSpans(CsgOp::Difference, list({{1, 5}}), list({{2, 3}}), out));
    EXPECT_EQ(pairs(out), (P{{1, 2}, {3, 5}}));
    EXPECT_FALSE(out.items[0].enter.flip);  // A's own surface
    EXPECT_TRUE(out.items[0].exit.flip);    // B's entry, seen from inside A - B
    EXPECT_TRUE(out.items[1].enter.flip);   // B's exit
    EXPECT_FALSE(out.items[1].exit.flip);
}

TEST(CsgAlgebra, TouchingSolidsLeaveNoZeroLengthSpan) {
    SpanList out;
    ASSERT_TRUE(combineSpans(CsgOp::Intersection, list({{1, 2}}), list({{2, 3}}), out));
    EXPECT_EQ(out.count, 0);
}

std::shared_ptr<const Primitive> sphere(Vec3 c, float r) {
    auto p = std::make_shared<Primitive>();
    p->shape = Sphere{c, r};
    p->bounds = shapeBounds(p->shape, Transform());
    return p;
}

TEST(CsgSolids, LensIsTheIntersectionOfTwoSpheres) {
    // Spheres of radius 2 at z = -1 and z = +1: the lens spans z in [-1, 1] on the axis.
    Primitive lens;
    lens.shape = Csg{CsgOp::Intersection, sphere({0, 0, -1}, 2), sphere({0, 0, 1}, 2)};
    lens.bounds = shapeBounds(lens.shape, Transform());
    EXPECT_NEAR(lens.bounds.lo.z, -1.0f, 1e-6f);
    EXPECT_NEAR(lens.bounds.hi.z, 1.0f, 1e-6f);
    Ray r{{0, 0, -10}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(lens, r, Interval{}, h, c));
    EXPECT_NEAR(h.t, 9.0f, 1e-5f);  // z = -1 lies on the far sphere (centre +1)
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_NEAR(sp.n.z, -1.0f, 1e-5f);
    // Off axis at x = 1.9 the lens is absent (its rim radius is sqrt(3)).
    EXPECT_FALSE(intersect(lens, Ray{{1.9f, 0, -10}, {0, 0, 1}}, Interval{}, h, c));
}

TEST(CsgSolids, HoleThroughASphereLetsTheRayPassAndFacesInward) {
    Primitive holed;
    holed.shape = Csg{CsgOp::Difference, sphere({0, 0, 0}, 2), sphere({0, 0, -2}, 1)};
    holed.bounds = shapeBounds(holed.shape, Transform());
    Ray r{{0, 0, -10}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    // The bite removes z in [-3, -1]: the first surface is the bite's far wall at z = -1.
    ASSERT_TRUE(intersect(holed, r, Interval{}, h, c));
    EXPECT_NEAR(h.t, 9.0f, 1e-5f);
    SurfacePoint sp = surfaceAt(r, h);
    EXPECT_NEAR(sp.n.z, -1.0f, 1e-5f);  // faces the ray: the cut surface is flipped
    // Occlusion agrees.
    EXPECT_TRUE(occluded(holed, r, Interval{0, 9.5f}, c));
    EXPECT_FALSE(occluded(holed, r, Interval{0, 8.5f}, c));
}

TEST(CsgSolids, RayStartingInsideAUnionLeavesThroughTheFarSide) {
    Primitive u;
    u.shape = Csg{CsgOp::Union, sphere({0, 0, 0}, 1), sphere({0, 0, 1.5f}, 1)};
    u.bounds = shapeBounds(u.shape, Transform());
    Ray r{{0, 0, 0}, {0, 0, 1}};
    Hit h;
    TestCounter c;
    ASSERT_TRUE(intersect(u, r, Interval{}, h, c));
    EXPECT_NEAR(h.t, 2.5f, 1e-5f);
}

// A random CSG tree of spheres and boxes (at most 8 leaves: no span list can overflow) and,
// beside it, its point-membership test written from the set operations alone.
struct Solid {
    std::shared_ptr<const Primitive> prim;
    std::function<bool(const Vec3&)> inside;
};

Solid randomSolid(Rng& rng, int depth) {
    if (depth == 0 || rng.uniform() < 0.2f) {
        const Vec3 c(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
        auto p = std::make_shared<Primitive>();
        if (rng.uniform() < 0.5f) {
            const float r = rng.uniform(0.3f, 1.5f);
            p->shape = Sphere{c, r};
            p->bounds = shapeBounds(p->shape, Transform());
            return {p, [c, r](const Vec3& q) {
                        const glm::dvec3 d = glm::dvec3(q) - glm::dvec3(c);
                        return glm::dot(d, d) < double(r) * double(r);
                    }};
        }
        const Vec3 h(rng.uniform(0.2f, 1.2f), rng.uniform(0.2f, 1.2f), rng.uniform(0.2f, 1.2f));
        p->shape = Box{c - h, c + h};
        p->bounds = shapeBounds(p->shape, Transform());
        const Vec3 lo = c - h, hi = c + h;
        return {p, [lo, hi](const Vec3& q) {
                    return q.x > lo.x && q.x < hi.x && q.y > lo.y && q.y < hi.y && q.z > lo.z &&
                           q.z < hi.z;
                }};
    }
    const Solid a = randomSolid(rng, depth - 1), b = randomSolid(rng, depth - 1);
    const CsgOp op = CsgOp(int(rng.uniform(0.0f, 2.999f)));
    auto p = std::make_shared<Primitive>();
    p->shape = Csg{op, a.prim, b.prim};
    p->bounds = shapeBounds(p->shape, Transform());
    auto ia = a.inside, ib = b.inside;
    return {p, [op, ia, ib](const Vec3& q) {
                const bool x = ia(q), y = ib(q);
                return op == CsgOp::Union ? x || y : op == CsgOp::Intersection ? x && y : x && !y;
            }};
}

// The first hit of random rays (from outside and from inside) on random trees: the span lists'
// against membership sampled every 1/500 along the ray and refined by bisection, and the hit's
// normal against the side the ray comes from.
TEST(CsgOracle, FirstHitsOfRandomTreesMatchPointMembershipAlongTheRay) {
    Rng rng(2026);
    int rays = 0, hits = 0, farOff = 0, wrongSide = 0, missedOrExtra = 0;
    const float tEnd = 24.0f, step = 0.002f;
    for (int tree = 0; tree < 60; ++tree) {
        const Solid solid = randomSolid(rng, 3);
        for (int i = 0; i < 40; ++i, ++rays) {
            const Vec3 target(rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f),
                              rng.uniform(-1.5f, 1.5f));
            Vec3 o(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
            o = i % 4 == 0 ? 1.5f * o : target + 9.0f * glm::normalize(o + Vec3(0.01f, 0, 0));
            const Vec3 d = glm::normalize(target - o + Vec3(0.0f, 1e-4f, 0.0f));
            const Ray ray{o, d};
            auto in = [&](float t) { return solid.inside(o + t * d); };
            // The oracle's first change of membership after t = step.
            const bool startIn = in(step);
            float found = -1.0f;
            for (float t = 2 * step; t < tEnd; t += step)
                if (in(t) != startIn) {
                    float lo = t - step, hi = t;
                    for (int k = 0; k < 40; ++k) {
                        const float mid = 0.5f * (lo + hi);
                        (in(mid) == startIn ? lo : hi) = mid;
                    }
                    found = hi;
                    break;
                }
            Hit hit;
            TestCounter counter;
            const bool got = intersect(*solid.prim, ray, Interval{step, tEnd}, hit, counter);
            if (got != (found >= 0.0f)) {
                ++missedOrExtra;
                continue;
            }
            if (!got) continue;
            ++hits;
            if (std::abs(hit.t - found) > 1e-3f) ++farOff;
            // Entering a solid the normal faces the ray; leaving it, it faces along it.
            const SurfacePoint sp = surfaceAt(ray, hit);
            if ((glm::dot(sp.n, d) < 0.0f) != !startIn) ++wrongSide;
        }
    }
    EXPECT_GT(hits, rays / 8) << "of " << rays << " rays";  // many trees are small or empty
    std::printf("csg oracle: %d rays, %d hits, %d missed or extra, %d off by > 1e-3\n", rays, hits,
                missedOrExtra, farOff);
    // Sampling can miss a sliver thinner than its step, or see a grazing ray either way:
    // a handful, never a pattern.
    EXPECT_LE(missedOrExtra, rays / 200) << "of " << rays << " rays";
    EXPECT_LE(farOff, hits / 200) << "of " << hits << " hits";
    EXPECT_EQ(wrongSide, 0) << "of " << hits << " hits";
}

// Trees with more spans along a ray than a list holds (kMaxSpans): a union of 30 beads on a
// string, cut by a box that hides the first 20, and a mesh of 30 cubes (60 crossings, more than
// a mesh's list of crossings keeps). The first hit is the 21st bead or cube, found by asking the
// tree again from where its list was cut; before, the cut lists left nothing or the wrong one.
std::shared_ptr<const Primitive> box(Vec3 lo, Vec3 hi) {
    auto p = std::make_shared<Primitive>();
    p->shape = Box{lo, hi};
    p->bounds = shapeBounds(p->shape, Transform());
    return p;
}

std::shared_ptr<const Primitive> node(CsgOp op, std::shared_ptr<const Primitive> a,
                                      std::shared_ptr<const Primitive> b) {
    auto p = std::make_shared<Primitive>();
    p->shape = Csg{op, std::move(a), std::move(b)};
    p->bounds = shapeBounds(p->shape, Transform());
    return p;
}

// 30 cubes of side 0.4 centred at x = 0, 0.5, 1, ...: one closed mesh, wound outward.
std::shared_ptr<const Primitive> cubeRow() {
    auto m = std::make_shared<MeshData>();
    for (int k = 0; k < 30; ++k) {
        const Vec3 c(0.5f * float(k), 0.0f, 0.0f);
        const auto base = std::uint32_t(m->positions.size());
        for (int v = 0; v < 8; ++v)
            m->positions.push_back(c + 0.2f * Vec3(v & 1 ? 1 : -1, v & 2 ? 1 : -1, v & 4 ? 1 : -1));
        // Faces as quads of corner numbers, counter-clockwise seen from outside.
        const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& q : quads)
            for (int t : {0, 1, 2, 0, 2, 3}) m->indices.push_back(base + std::uint32_t(q[t]));
    }
    m->finalize();
    auto p = std::make_shared<Primitive>();
    p->shape = Mesh{m};
    p->bounds = shapeBounds(p->shape, Transform());
    return p;
}

TEST(CsgOracle, TreesWithMoreSpansThanAListHoldsFindTheRightFirstHit) {
    std::shared_ptr<const Primitive> beads = sphere({0, 0, 0}, 0.2f);
    for (int k = 1; k < 30; ++k)
        beads = node(CsgOp::Union, beads, sphere({0.5f * float(k), 0, 0}, 0.2f));
    const Ray ray{{-5, 0, 0}, {1, 0, 0}};
    Hit hit;
    TestCounter c;
    // Beads 0..19 (x up to 9.7) lie inside the box: bead 20's front at x = 9.8 is the first.
    const auto hidden = node(CsgOp::Difference, beads, box({-1, -1, -1}, {9.75f, 1, 1}));
    ASSERT_TRUE(intersect(*hidden, ray, Interval{}, hit, c));
    EXPECT_NEAR(hit.t, 5.0f + 9.8f, 1e-4f);
    // Kept: only beads 24.. (x from 11.8).
    const auto kept = node(CsgOp::Intersection, beads, box({11.7f, -1, -1}, {20, 1, 1}));
    ASSERT_TRUE(intersect(*kept, ray, Interval{}, hit, c));
    EXPECT_NEAR(hit.t, 5.0f + 11.8f, 1e-4f);
    // From inside bead 25, looking back: its near wall at x = 12.3 is the first surface.
    ASSERT_TRUE(intersect(*beads, Ray{{12.45f, 0, 0}, {-1, 0, 0}}, Interval{}, hit, c));
    EXPECT_NEAR(hit.t, 0.15f, 1e-4f);
    // Occlusion past all of them, and none where the box leaves nothing.
    EXPECT_TRUE(occluded(*hidden, ray, Interval{0, 20}, c));
    EXPECT_FALSE(occluded(*hidden, ray, Interval{0, 14.7f}, c));

    const auto cubes = cubeRow();
    const auto cut = node(CsgOp::Difference, cubes, box({-1, -1, -1}, {9.75f, 1, 1}));
    ASSERT_TRUE(intersect(*cut, ray, Interval{}, hit, c));
    EXPECT_NEAR(hit.t, 5.0f + 9.8f, 1e-4f) << "the 21st cube's front face";
    const SurfacePoint sp = surfaceAt(ray, hit);
    EXPECT_LT(sp.n.x, -0.99f) << "it faces the ray";
    const auto far = node(CsgOp::Intersection, cubes, box({13.7f, -1, -1}, {20, 1, 1}));
    ASSERT_TRUE(intersect(*far, ray, Interval{}, hit, c));
    EXPECT_NEAR(hit.t, 5.0f + 13.8f, 1e-4f);
    // A window's ends are no surface: within (0, 14.7) the cut row has nothing.
    EXPECT_FALSE(intersect(*cut, ray, Interval{0, 14.7f}, hit, c));
}

}  // namespace
}  // namespace paprsek
