// The infinite plane: its kernels, surface point and spawn-error bound, and its placement. Planes
// are unbounded: they have no spans (the loader keeps them out of CSG), no box, and the BVH
// leaves them out (Scene::planes lists them).
#pragma once

#include "geometry/hit.h"

namespace paprsek {

// The plane dot(normal, p) = offset; texture coordinates are planar along uAxis/vAxis / uvScale.
struct Plane {
    Vec3 normal{0.0f, 1.0f, 0.0f};
    float offset = 0.0f;
    Vec3 uAxis{1.0f, 0.0f, 0.0f};
    Vec3 vAxis{0.0f, 0.0f, 1.0f};
    float uvScale = 1.0f;
    // The signed distance of p from the plane (along the unit normal).
    float distance(const Vec3& p) const { return glm::dot(normal, p) - offset; }
};

// Ray-plane in world space with the numerator offset - dot(n, origin) given (precomputable for
// primary rays, whose origin is fixed).
inline bool intersectPlaneWorld(const Plane& pl, float numerator, const Vec3& dir,
                                const Interval& iv, float& tHit) {
    float den = glm::dot(pl.normal, dir);
    if (den == 0.0f) return false;
    float t = numerator / den;
    if (!(t > iv.tMin && t < iv.tMax)) return false;
    tHit = t;
    return true;
}

inline bool intersectShape(const Plane& pl, const Placed& at, const Ray& ray, const Interval& iv,
                           Hit& hit, TestCounter& counter) {
    ++counter.tests;
    const Ray r = rayToObject(at.worldFromObject, ray);
    float t;
    if (!intersectPlaneWorld(pl, pl.offset - glm::dot(pl.normal, r.origin), r.dir, iv, t))
        return false;
    hit = Hit{t, at.self, 0, 0.0f, 0.0f, false};
    return true;
}
inline bool occludedShape(const Plane& pl, const Placed& at, const Ray& ray, const Interval& iv,
                          TestCounter& counter) {
    Hit ignored;
    return intersectShape(pl, at, ray, iv, ignored, counter);
}
inline bool shapeSpans(const Plane&, const Placed&, const Ray&, SpanList&, TestCounter&) {
    return true;  // unbounded: never a CSG child
}
// po put back on the plane: p - s n with s = dot(n, p) - offset: s within
// gamma(4) (|n|_1 |p|_inf + |offset|), the step and the difference add 2u of |s| and u |p|;
// along the normal within gamma(8) (3 |p|_inf + |offset|) (|n|_1 <= sqrt(3), |s| below the same
// terms).
void surfaceInObject(const Plane& pl, const Hit& hit, bool wantUv, ObjectSurface& out);
inline Aabb worldBounds(const Plane&, const Transform&) {
    return Aabb();
}
inline WorldForm worldForm(const Plane& pl, const Transform& worldFromObject) {
    WorldForm f;
    if (worldFromObject.isIdentity()) f.plane = &pl;
    return f;
}
// A surface, no solid.
inline bool convexSolid(const Plane&) {
    return false;
}
// The plane dot(normal, p) = offset of object space (normal unit; uvScale kept) placed in world
// space: always a world-space plane, with texture axes of its own.
void placeShape(const Plane& objectSpace, const Transform& world, Plane& out,
                Transform& worldFromObject);

}  // namespace paprsek
