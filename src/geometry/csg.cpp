#include "geometry/csg.h"

#include <algorithm>

#include "geometry/shapes.h"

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
    // Walk the endpoints of both lists in order of t: 2 per span, even = enter, odd = exit, up
    // to where both lists are exact.
    const float limit = std::min(a.validTo, b.validTo);
    int ia = 0, ib = 0;
    const int na = 2 * a.count, nb = 2 * b.count;
    bool inA = false, inB = false, in = false;
    Span current;
    while (ia < na || ib < nb) {
        const Hit* ha =
            ia < na ? (ia % 2 ? &a.items[ia / 2].exit : &a.items[ia / 2].enter) : nullptr;
        const Hit* hb =
            ib < nb ? (ib % 2 ? &b.items[ib / 2].exit : &b.items[ib / 2].enter) : nullptr;
        bool fromA = hb == nullptr || (ha != nullptr && ha->t <= hb->t);
        Hit event = fromA ? *ha : *hb;
        if (event.t >= limit) break;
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
            if (current.exit.t > current.enter.t) out.push(current);
        }
    }
    if (limit < kInfinity) {
        // A child's list was cut: so is this one, open at the cut if inside there.
        if (in && limit > current.enter.t) {
            current.exit = Hit{limit, nullptr, 0, 0.0f, 0.0f, false};
            out.push(current);
        }
        out.validTo = std::min(out.validTo, limit);
    }
    return out.complete();
}

bool csgSpans(const Csg& csg, const Ray& ray, SpanList& out, TestCounter& counter) {
    SpanList a, b;
    a.from = b.from = out.from;
    spans(*csg.a, ray, a, counter);
    // An empty A leaves nothing for intersection and difference (up to where A is exact).
    if (a.count == 0 && csg.op != CsgOp::Union) {
        out.validTo = std::min(out.validTo, a.validTo);
        return out.complete();
    }
    spans(*csg.b, ray, b, counter);
    return combineSpans(csg.op, a, b, out);
}

bool intersectCsg(const Csg& csg, const Ray& ray, const Interval& iv, Hit& hit,
                  TestCounter& counter) {
    // A tree with more spans than a list holds is asked again from where its list was cut;
    // each round starts past the last, kMaxSpans spans or more further. A window's ends are no
    // surface (their hits name no leaf) and are never the answer.
    float from = -kInfinity;
    for (;;) {
        SpanList list;
        list.from = from;
        csgSpans(csg, ray, list, counter);
        for (int i = 0; i < list.count; ++i) {
            const Span& s = list.items[i];
            if (s.enter.t >= iv.tMax) return false;
            if (s.enter.leaf && s.enter.t > iv.tMin) {
                hit = s.enter;
                return true;
            }
            if (s.exit.leaf && s.exit.t > iv.tMin && s.exit.t < iv.tMax) {
                hit = s.exit;
                return true;
            }
        }
        if (list.complete() || list.validTo >= iv.tMax || !(list.validTo > from)) return false;
        from = list.validTo;
    }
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
