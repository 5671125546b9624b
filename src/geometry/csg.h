// Constructive solid geometry through interval lists (thesis section 2.6): each child gives the
// spans of the ray inside it, and the node combines them with its set operation.
#pragma once

#include "geometry/shapes.h"

namespace paprsek {

bool csgSpans(const Csg& csg, const Ray& ray, SpanList& out, TestCounter& counter);
bool intersectCsg(const Csg& csg, const Ray& ray, const Interval& iv, Hit& hit,
                  TestCounter& counter);
Aabb csgBounds(const Csg& csg);

// Combines two sorted, disjoint span lists, up to where both are exact (SpanList::validTo).
// Surfaces taken from B in a difference face inward, so their hits are flipped. Returns false
// if out is cut (by its own size or by a child's).
bool combineSpans(CsgOp op, const SpanList& a, const SpanList& b, SpanList& out);

}  // namespace paprsek
