#include "geometry/shapes.h"

namespace paprsek {

bool intersect(const Primitive& prim, const Ray& ray, const Interval& iv, Hit& hit,
               TestCounter& counter) {
    return visitShape(prim.shape, [&](const auto& s) {
        return intersectShape(s, prim.placed(), ray, iv, hit, counter);
    });
}

bool spans(const Primitive& prim, const Ray& ray, SpanList& out, TestCounter& counter) {
    return visitShape(
        prim.shape, [&](const auto& s) { return shapeSpans(s, prim.placed(), ray, out, counter); });
}

void surfaceAt(const Ray& ray, const Hit& hit, bool wantUv, SurfacePoint& sp) {
    const Primitive& leaf = *hit.leaf;
    const Transform& xf = leaf.worldFromObject;
    sp.material = leaf.material;
    const Vec3 onRay = ray.at(hit.t);
    ObjectSurface os;
    os.po = xf.isIdentity() ? onRay : xf.pointToObject(onRay);
    visitShape(leaf.shape, [&](const auto& s) { surfaceInObject(s, hit, wantUv, os); });
    sp.uv = os.uv;
    sp.tint = os.tint;
    sp.objectPoint = os.framed ? os.objectPoint : os.po;
    Vec3 n = os.n, ng = os.ng;
    if (xf.isIdentity()) {
        sp.p = os.po;
        sp.pError = os.error;
    } else {
        sp.p = xf.pointToWorld(os.po);
        sp.pError = xf.pointError(os.po, os.error);
        n = xf.normalToWorld(n);
        if (ng != Vec3(0.0f)) ng = xf.normalToWorld(ng);
    }
    if (ng == Vec3(0.0f)) ng = n;
    if (hit.flip) {
        n = -n;
        ng = -ng;
    }
    sp.n = n;
    sp.ng = ng;
}

Aabb shapeBounds(const Shape& shape, const Transform& xf) {
    return visitShape(shape, [&](const auto& s) { return worldBounds(s, xf); });
}

}  // namespace paprsek
