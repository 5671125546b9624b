// The box: its slab kernels, surface point (the face's coordinate exact), bounds and placement.
#pragma once

#include <algorithm>

#include "geometry/hit.h"

namespace paprsek {

struct Box {
    Vec3 lo{-0.5f};
    Vec3 hi{0.5f};
};

inline bool boxSlabs(const Box& box, const Ray& r, float& tNear, float& tFar) {
    Vec3 inv = 1.0f / r.dir;
    Vec3 a = (box.lo - r.origin) * inv;
    Vec3 b = (box.hi - r.origin) * inv;
    Vec3 lo = glm::min(a, b), hi = glm::max(a, b);
    tNear = std::max({lo.x, lo.y, lo.z});
    tFar = std::min({hi.x, hi.y, hi.z});
    // NaN (origin on a slab plane with a parallel ray) fails this comparison: a miss.
    return tNear <= tFar;
}

inline bool intersectShape(const Box& b, const Placed& at, const Ray& ray, const Interval& iv,
                           Hit& hit, TestCounter& counter) {
    ++counter.tests;
    float t0, t1, t;
    if (!boxSlabs(b, rayToObject(at.worldFromObject, ray), t0, t1) || !pickRoot(t0, t1, iv, t))
        return false;
    hit = Hit{t, at.self, 0, 0.0f, 0.0f, false};
    return true;
}
inline bool occludedShape(const Box& b, const Placed& at, const Ray& ray, const Interval& iv,
                          TestCounter& counter) {
    Hit ignored;
    return intersectShape(b, at, ray, iv, ignored, counter);
}
inline bool shapeSpans(const Box& b, const Placed& at, const Ray& ray, SpanList& out,
                       TestCounter& counter) {
    ++counter.tests;
    float t0, t1;
    if (boxSlabs(b, rayToObject(at.worldFromObject, ray), t0, t1))
        return pushSpan(at.self, t0, t1, out);
    return true;
}
// po on the face the hit is nearest to: that face's own coordinate is the face's value, exactly,
// the others lie along it (error 0). Each face maps its two other axes onto [0, 1]^2.
void surfaceInObject(const Box& b, const Hit& hit, bool wantUv, ObjectSurface& out);
inline Aabb worldBounds(const Box& b, const Transform& xf) {
    return xf.boundsToWorld(Aabb{b.lo, b.hi});
}
inline WorldForm worldForm(const Box& b, const Transform& worldFromObject) {
    WorldForm f;
    if (worldFromObject.isIdentity()) f.box = &b;
    return f;
}
// A convex solid under any transform.
inline bool convexSolid(const Box&) {
    return true;
}
// Axis-aligned in world space where `world` is a positive diagonal plus a translation; else
// the object-space box under the transform.
void placeShape(const Box& objectSpace, const Transform& world, Box& out,
                Transform& worldFromObject);

}  // namespace paprsek
