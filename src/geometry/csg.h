// Constructive solid geometry through interval lists (thesis section 2.6): each child gives the
// spans of the ray inside it, and the node combines them with its set operation. A CSG node is a
// shape kind like the others: its kernels are its children's spans combined; a hit names the
// leaf it met, never the node.
#pragma once

#include <cstdint>
#include <memory>

#include "geometry/hit.h"

namespace paprsek {

enum class CsgOp : std::uint8_t { Union, Intersection, Difference };

struct Csg {
    CsgOp op = CsgOp::Union;
    std::shared_ptr<const Primitive> a, b;
};

bool csgSpans(const Csg& csg, const Ray& ray, SpanList& out, TestCounter& counter);
bool intersectCsg(const Csg& csg, const Ray& ray, const Interval& iv, Hit& hit,
                  TestCounter& counter);
Aabb csgBounds(const Csg& csg);

// Combines two sorted, disjoint span lists, up to where both are exact (SpanList::validTo).
// Surfaces taken from B in a difference face inward, so their hits are flipped. Returns false
// if out is cut (by its own size or by a child's).
bool combineSpans(CsgOp op, const SpanList& a, const SpanList& b, SpanList& out);

// The kind's kernels. Transforms of CSG nodes are folded into their leaves when the scene is
// built, so a node is in world space.
inline bool intersectShape(const Csg& c, const Placed&, const Ray& ray, const Interval& iv,
                           Hit& hit, TestCounter& counter) {
    return intersectCsg(c, ray, iv, hit, counter);
}
inline bool occludedShape(const Csg& c, const Placed&, const Ray& ray, const Interval& iv,
                          TestCounter& counter) {
    Hit ignored;
    return intersectCsg(c, ray, iv, ignored, counter);
}
inline bool shapeSpans(const Csg& c, const Placed&, const Ray& ray, SpanList& out,
                       TestCounter& counter) {
    return csgSpans(c, ray, out, counter);
}
// Hits name the leaf they met, never a CSG node: nothing to do.
inline void surfaceInObject(const Csg&, const Hit&, bool, ObjectSurface&) {}
inline Aabb worldBounds(const Csg& c, const Transform&) {
    return csgBounds(c);
}
// Not convex in general (an intersection of convex solids is, but paprsek does not track it).
inline bool convexSolid(const Csg&) {
    return false;
}
inline WorldForm worldForm(const Csg&, const Transform&) {
    return WorldForm();
}

}  // namespace paprsek
