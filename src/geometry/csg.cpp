#include "geometry/csg.h"

namespace paprsek {

namespace {
bool inside(CsgOp op, bool inA, bool inB) {
    switch (op) {
        case CsgOp::Union:
            return inA || inB;
        case CsgOp::Intersection:
            return inA && inB;
        case CsgOp::Difference:
            return inA && !inB;
    }
    return false;
}
}  // namespace

bool combineSpans(CsgOp op, const SpanList& a, const SpanList& b, SpanList& out) {
    // Walk the endpoints of both lists in order of t: 2 per span, even = enter, odd = exit.
    int ia = 0, ib = 0;
    const int na = 2 * a.count, nb = 2 * b.count;
    bool inA = false, inB = false, in = false, ok = true;
    Span current;
    while (ia < na || ib < nb) {
        const Hit* ha =
            ia < na ? (ia % 2 ? &a.items[ia / 2].exit : &a.items[ia / 2].enter) : nullptr;
        const Hit* hb =
            ib < nb ? (ib % 2 ? &b.items[ib / 2].exit : &b.items[ib / 2].enter) : nullptr;
        bool fromA = hb == nullptr || (ha != nullptr && ha->t <= hb->t);
        Hit event = fromA ? *ha : *hb;
        if (fromA) {
            inA = (ia % 2) == 0;
            ++ia;
        } else {
            inB = (ib % 2) == 0;
            ++ib;
            if (op == CsgOp::Difference) event.flip = !event.flip;
        }
        bool now = inside(op, inA, inB);
        if (now == in) continue;
        in = now;
        if (now) {
            current.enter = event;
        } else {
            current.exit = event;
            // Zero-length spans (touching surfaces) are no solid.
            if (current.exit.t > current.enter.t && !out.push(current)) ok = false;
        }
    }
    return ok;
}

bool csgSpans(const Csg& csg, const Ray& ray, SpanList& out, TestCounter& counter) {
    SpanList a, b;
    bool ok = spans(*csg.a, ray, a, counter);
    // An empty A leaves nothing for intersection and difference.
    if (a.count == 0 && csg.op != CsgOp::Union) return ok;
    ok = spans(*csg.b, ray, b, counter) && ok;
    return combineSpans(csg.op, a, b, out) && ok;
}

bool intersectCsg(const Csg& csg, const Ray& ray, const Interval& iv, Hit& hit,
                  TestCounter& counter) {
    SpanList list;
    csgSpans(csg, ray, list, counter);
    for (int i = 0; i < list.count; ++i) {
        const Span& s = list.items[i];
        if (s.enter.t >= iv.tMax) return false;
        if (s.enter.t > iv.tMin) {
            hit = s.enter;
            return true;
        }
        if (s.exit.t > iv.tMin && s.exit.t < iv.tMax) {
            hit = s.exit;
            return true;
        }
    }
    return false;
}

Aabb csgBounds(const Csg& csg) {
    Aabb a = csg.a->bounds, b = csg.b->bounds;
    switch (csg.op) {
        case CsgOp::Union:
            a.extend(b);
            return a;
        case CsgOp::Intersection: {
            Aabb r{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
            if (r.lo.x > r.hi.x || r.lo.y > r.hi.y || r.lo.z > r.hi.z) return Aabb();
            return r;
        }
        case CsgOp::Difference:  // within its first child
            return a;
    }
    return a;
}

}  // namespace paprsek
