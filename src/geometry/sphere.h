// The sphere: everything paprsek knows of it in one place. Its kernels (intersection, any-hit,
// spans), its surface point and spawn-error bound, its bounds, its world form, and the thesis's
// primary-ray form with its per-frame constant. The lane kernels that take world-space spheres
// over SIMD lanes (lanes/, trace/) are the same arithmetic, kept equal by the lane tests.
#pragma once

#include <cmath>
#include <memory>
#include <utility>

#include "geometry/hit.h"

namespace paprsek {

// In world space whenever the scene can make it so. A sphere placed by a rotation (with any
// translation and uniform scale) is still a sphere: it is intersected in world space like any
// other, and `frame`, where set, is the placement, which orients its textures (uv and the solid
// textures' object point are taken in the scene file's object space).
struct Sphere {
    Vec3 center{0.0f};
    float radius = 1.0f;
    std::shared_ptr<const Transform> frame;
    Sphere() = default;
    Sphere(const Vec3& c, float r, std::shared_ptr<const Transform> f = nullptr)
        : center(c), radius(r), frame(std::move(f)) {}
};

// How far below zero the thesis's b^2 - c may fall from rounding alone, relative to
// b^2 + |c|: b (a dot product) carries about 3 units of 2^-24 of |oc|, b^2 twice that plus one,
// c (|oc|^2 - r^2) about 3, the difference one more; 2^-20 is twice their sum. Far spheres need
// it: at |oc|^2 = 4e6 one float step is 0.25, the size of r^2 for r = 0.5, and an exact zero
// threshold threw out a quarter of the true hits (docs/architecture.md, "How exact a hit is").
constexpr float kSphereRejectSlack = 0x1p-20f;

// Ray-sphere for a unit direction in the thesis's form (section 3.1.2.3): oc = origin - centre
// and c = |oc|^2 - r^2 are given, so that a primary ray's c, which depends only on the camera,
// can be computed once per frame. Primary rays use it with and without the precomputation,
// so both agree to the last bit. b^2 - c < 0 rejects most misses at once (the thesis's test),
// but b^2 - c cancels badly when |oc| >> r: at 87 units a ray passing 0.0044 outside a sphere of
// radius 0.222 passed it, and its hit lay outside the sphere's box, so that whether the tracer
// found it depended on the BVH's traversal order; the root itself was 7e-4 off the surface at
// 36 units (shadow acne). So a ray that passes the thesis's test is decided, and its distance
// taken, from its closest approach, r^2 - |oc - b d|^2 (as sphereRootsUnit), which keeps the
// precision of r^2 at any distance; then one Newton step on |oc + t d|^2 = r^2 puts the hit on
// the surface to the precision that shadow rays leaving it need (a sphere of radius 0.3 at 40
// units shadows itself without it). A step longer than 1e-3 r means a grazing ray, where the
// slope is too small to trust; it is not taken, so no hit moves out of its sphere's box.
// Secondary rays use sphereRootsUnit.
inline bool intersectSpherePrimary(const Vec3& oc, float c, float radius, const Vec3& dir,
                                   const Interval& iv, float& tHit) {
    float b = glm::dot(oc, dir);
    float disc = b * b - c;
    if (disc < -kSphereRejectSlack * (b * b + std::abs(c))) return false;
    const Vec3 f = oc - b * dir;
    const float h = radius * radius - glm::dot(f, f);
    if (h < 0.0f) return false;
    float s = std::sqrt(h);
    float t = -b - s;
    if (!(t > iv.tMin)) t = -b + s;
    const Vec3 q = oc + t * dir;  // about on the sphere
    const float step = (glm::dot(q, q) - radius * radius) / (2.0f * glm::dot(q, dir));
    if (std::abs(step) <= 1e-3f * radius) t -= step;
    if (!(t > iv.tMin && t < iv.tMax)) return false;
    tHit = t;
    return true;
}
inline float sphereConstant(const Vec3& oc, float radius) {
    return glm::dot(oc, oc) - radius * radius;
}

// Both roots of ray-sphere for a unit direction, robust for any distance: the discriminant
// from the ray's closest approach (r^2 - |oc - b d|^2), the roots without cancellation
// (Haines et al., "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems 2019).
inline bool sphereRootsUnit(const Vec3& oc, float radius, const Vec3& dir, float& t0, float& t1) {
    float b = glm::dot(oc, dir);
    Vec3 f = oc - b * dir;
    float disc = radius * radius - glm::dot(f, f);
    if (disc < 0.0f) return false;
    float s = std::sqrt(disc);
    float q = b > 0.0f ? -b - s : -b + s;
    if (q == 0.0f) return false;  // the origin touches the sphere along a tangent
    float c = sphereConstant(oc, radius);
    t0 = c / q;
    t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// Both roots of a ray-sphere equation for any direction; false if the line misses. A transformed
// sphere's direction is not unit in object space: its roots come from the robust form too, the
// discriminant b^2 - a c as a (r^2 - |oc - (b / a) d|^2) from the line's closest approach and the
// roots without cancellation, q = -(b + sign(b) sqrt(disc)), t = c / q and q / a (the
// quadratic's own b^2 - a c cancels as |oc| / r grows: at 40 radii away its near root was off by
// 1e-4 of the radius, and an ellipsoid's shadow rays found their own surface in half its lit
// pixels).
inline bool sphereRoots(const Sphere& s, const Ray& r, bool unitDir, float& t0, float& t1) {
    Vec3 oc = r.origin - s.center;
    if (unitDir) return sphereRootsUnit(oc, s.radius, r.dir, t0, t1);
    const float a = glm::dot(r.dir, r.dir), b = glm::dot(oc, r.dir);
    const Vec3 f = oc - (b / a) * r.dir;
    const float disc = a * (s.radius * s.radius - glm::dot(f, f));
    if (!(disc >= 0.0f)) return false;  // (a zero direction: NaN)
    const float root = std::sqrt(disc);
    const float q = b > 0.0f ? -b - root : -b + root;
    if (q == 0.0f) return false;  // the origin touches the sphere along a tangent
    t0 = sphereConstant(oc, s.radius) / q;
    t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// The kind's kernels (the interface every kind gives, listed in shapes.h).
inline bool intersectShape(const Sphere& s, const Placed& at, const Ray& ray, const Interval& iv,
                           Hit& hit, TestCounter& counter) {
    ++counter.tests;
    float t, t0, t1;
    const bool unit = at.worldFromObject.isIdentity();
    if (!sphereRoots(s, rayToObject(at.worldFromObject, ray), unit, t0, t1) ||
        !pickRoot(t0, t1, iv, t))
        return false;
    hit = Hit{t, at.self, 0, 0.0f, 0.0f, false};
    return true;
}
inline bool occludedShape(const Sphere& s, const Placed& at, const Ray& ray, const Interval& iv,
                          TestCounter& counter) {
    Hit ignored;
    return intersectShape(s, at, ray, iv, ignored, counter);
}
inline bool shapeSpans(const Sphere& s, const Placed& at, const Ray& ray, SpanList& out,
                       TestCounter& counter) {
    ++counter.tests;
    float t0, t1;
    const bool unit = at.worldFromObject.isIdentity();
    if (sphereRoots(s, rayToObject(at.worldFromObject, ray), unit, t0, t1))
        return pushSpan(at.self, t0, t1, out);
    return true;
}
// The surface at a hit, po (on input o + t d in object space) put back on the sphere: c + r n for
// the unit normal n of (p - c) / r. However far p was from the surface, this is on it up to n's
// rounding (|n| = 1 within 3u, r n within 4u r) and the sum's (u |c + r n|): per axis within
// gamma(6) (|c|_inf + r). Without wantUv the texture coordinates (two inverse trigonometric
// calls) are left at zero.
void surfaceInObject(const Sphere& s, const Hit& hit, bool wantUv, ObjectSurface& out);
Aabb worldBounds(const Sphere& s, const Transform& worldFromObject);
inline WorldForm worldForm(const Sphere& s, const Transform& worldFromObject) {
    WorldForm f;
    if (worldFromObject.isIdentity()) f.sphere = &s;
    return f;
}
// A convex solid under any transform (an ellipsoid too).
inline bool convexSolid(const Sphere&) {
    return true;
}
// A sphere in object space placed by `world`: a world-space sphere wherever the transform keeps
// it one (translation and uniform scale exactly; a rotation too, its textures keeping it as the
// frame), else the object-space sphere under the transform (an ellipsoid).
void placeShape(const Sphere& objectSpace, const Transform& world, Sphere& out,
                Transform& worldFromObject);

// A sphere's texture coordinates at the unit normal n of its texture frame: longitude from +x
// toward +z, latitude from the +y pole.
Vec2 sphereUv(const Vec3& n);
// A sphere's unit normal n in its textures' frame (Sphere::frame), made unit again.
inline Vec3 textureFrameNormal(const Transform& frame, const Vec3& n) {
    Vec3 nt = frame.vectorToObject(n);
    const float lt = glm::length(nt);
    if (lt > 0.0f) nt /= lt;
    return nt;
}
// The texture coordinates surfaceAt gives a world-space sphere at its unit normal n.
inline Vec2 sphereUvAt(const Sphere& s, const Vec3& n) {
    return sphereUv(s.frame ? textureFrameNormal(*s.frame, n) : n);
}

}  // namespace paprsek
