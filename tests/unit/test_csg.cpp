// CSG interval algebra (thesis section 2.6) on hand-made span lists, and on real solids.
#include <gtest/gtest.h>

#include "geometry/csg.h"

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

}  // namespace
}  // namespace paprsek
