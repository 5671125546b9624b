#include "geometry/shapes.h"

#include <algorithm>

#include "geometry/csg.h"
#include "geometry/mesh.h"

namespace paprsek {

namespace {

Ray toObject(const Primitive& prim, const Ray& ray) {
    if (prim.worldFromObject.isIdentity()) return ray;
    // The direction is not renormalised, so t means the same in both spaces.
    return Ray{prim.worldFromObject.pointToObject(ray.origin),
               prim.worldFromObject.vectorToObject(ray.dir)};
}

// Both roots of a ray-sphere equation for any direction; false if the line misses. A transformed
// sphere's direction is not unit in object space: its roots come from the robust form too, the
// discriminant b^2 - a c as a (r^2 - |oc - (b / a) d|^2) from the line's closest approach and the
// roots without cancellation, q = -(b + sign(b) sqrt(disc)), t = c / q and q / a (the
// quadratic's own b^2 - a c cancels as |oc| / r grows: at 40 radii away its near root was off by
// 1e-4 of the radius, and an ellipsoid's shadow rays found their own surface in half its lit
// pixels).
bool sphereRoots(const Sphere& s, const Ray& r, bool unitDir, float& t0, float& t1) {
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

bool boxSlabs(const Box& box, const Ray& r, float& tNear, float& tFar) {
    Vec3 inv = 1.0f / r.dir;
    Vec3 a = (box.lo - r.origin) * inv;
    Vec3 b = (box.hi - r.origin) * inv;
    Vec3 lo = glm::min(a, b), hi = glm::max(a, b);
    tNear = std::max({lo.x, lo.y, lo.z});
    tFar = std::min({hi.x, hi.y, hi.z});
    // NaN (origin on a slab plane with a parallel ray) fails this comparison: a miss.
    return tNear <= tFar;
}

bool pickRoot(float t0, float t1, const Interval& iv, float& t) {
    if (t0 > iv.tMin && t0 < iv.tMax) {
        t = t0;
        return true;
    }
    if (t1 > iv.tMin && t1 < iv.tMax) {
        t = t1;
        return true;
    }
    return false;
}

// Triangle `tri` of a mesh against a ray.
bool hitTriangle(const MeshData& m, std::uint32_t tri, const Ray& ray, const Interval& iv, float& t,
                 float& b1, float& b2) {
    const std::uint32_t* ix = &m.indices[3 * size_t(tri)];
    return intersectTriangle(m.positions[ix[0]], m.positions[ix[1]], m.positions[ix[2]], ray, iv, t,
                             b1, b2);
}

bool intersectMesh(const Primitive& prim, const MeshData& m, const Ray& ray, const Interval& iv,
                   Hit& hit, TestCounter& counter) {
    Interval range = iv;
    bool found = false;
    m.bvh.traverse(ray, range, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        if (hitTriangle(m, tri, ray, r, t, b1, b2)) {
            r.tMax = t;
            hit = Hit{t, &prim, tri, b1, b2, false};
            found = true;
        }
        return false;
    });
    return found;
}

}  // namespace

bool occludedMesh(const MeshData& m, const Ray& ray, const Interval& iv, TestCounter& counter) {
    Interval range = iv;
    bool found = false;
    m.bvh.traverse(ray, range, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        found = hitTriangle(m, tri, ray, r, t, b1, b2);
        return found;
    });
    return found;
}

namespace {

// Spans of a closed mesh: crossings sorted along the line; entering where the ray runs against
// the outward normal.
bool meshSpans(const Primitive& prim, const MeshData& m, const Ray& ray, SpanList& out,
               TestCounter& counter) {
    // The nearest crossings from out.from on, kept sorted as the BVH finds them in any order;
    // `cut` is the nearest one that did not fit (the list is exact before it).
    constexpr int kMaxCrossings = 2 * kMaxSpans;
    Hit crossings[kMaxCrossings];
    int n = 0;
    float cut = kInfinity;
    // Before out.from only the last crossing matters: the ray is inside after it if it enters.
    float lastBefore = -kInfinity;
    bool insideAtFrom = false;
    auto entering = [&](std::uint32_t tri) {
        const std::uint32_t* ix = &m.indices[3 * size_t(tri)];
        const Vec3 ng = glm::cross(m.positions[ix[1]] - m.positions[ix[0]],
                                   m.positions[ix[2]] - m.positions[ix[0]]);
        return glm::dot(ng, ray.dir) < 0.0f;
    };
    Interval all{-kInfinity, kInfinity};
    m.bvh.traverse(ray, all, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        if (!hitTriangle(m, tri, ray, r, t, b1, b2)) return false;
        if (t < out.from) {
            if (t > lastBefore) lastBefore = t, insideAtFrom = entering(tri);
            return false;
        }
        if (t >= cut) return false;
        const Hit h{t, &prim, tri, b1, b2, false};
        if (n == kMaxCrossings) {
            if (t >= crossings[n - 1].t) {
                cut = t;
                return false;
            }
            cut = crossings[--n].t;  // the farthest kept makes room
        }
        int i = n++;
        for (; i > 0 && crossings[i - 1].t > t; --i) crossings[i] = crossings[i - 1];
        crossings[i] = h;
        return false;
    });
    bool inside = insideAtFrom;
    Span current;
    current.enter = Hit{out.from, nullptr, 0, 0.0f, 0.0f, false};  // the window's start
    for (int i = 0; i < n; ++i) {
        const bool in = entering(crossings[i].triangle);
        if (in && !inside) {
            current.enter = crossings[i];
            inside = true;
        } else if (!in && inside) {
            current.exit = crossings[i];
            inside = false;
            out.push(current);
        }
    }
    if (cut < kInfinity) {
        // Inside where the kept crossings end: the span is open at the cut.
        if (inside) {
            current.exit = Hit{cut, nullptr, 0, 0.0f, 0.0f, false};
            out.push(current);
        }
        out.validTo = std::min(out.validTo, cut);
    }
    return out.complete();
}

// A solid's one span [t0, t1] from `from` on (starting at the window's start, no surface,
// when it holds it).
bool pushSpan(const Primitive& prim, float t0, float t1, SpanList& out) {
    if (t1 <= out.from) return true;
    const Hit enter =
        t0 >= out.from ? Hit{t0, &prim, 0, 0, 0, false} : Hit{out.from, nullptr, 0, 0, 0, false};
    return out.push(Span{enter, Hit{t1, &prim, 0, 0, 0, false}});
}

}  // namespace

bool intersect(const Primitive& prim, const Ray& ray, const Interval& iv, Hit& hit,
               TestCounter& counter) {
    switch (shapeKind(prim.shape)) {
        case ShapeKind::Sphere: {
            ++counter.tests;
            const Sphere& s = shapeAs<Sphere>(prim.shape);
            float t, t0, t1;
            bool unit = prim.worldFromObject.isIdentity();
            if (!sphereRoots(s, toObject(prim, ray), unit, t0, t1) || !pickRoot(t0, t1, iv, t))
                return false;
            hit = Hit{t, &prim, 0, 0.0f, 0.0f, false};
            return true;
        }
        case ShapeKind::Plane: {
            ++counter.tests;
            const Plane& pl = shapeAs<Plane>(prim.shape);
            Ray r = toObject(prim, ray);
            float t;
            if (!intersectPlaneWorld(pl, pl.offset - glm::dot(pl.normal, r.origin), r.dir, iv, t))
                return false;
            hit = Hit{t, &prim, 0, 0.0f, 0.0f, false};
            return true;
        }
        case ShapeKind::Box: {
            ++counter.tests;
            float t0, t1, t;
            if (!boxSlabs(shapeAs<Box>(prim.shape), toObject(prim, ray), t0, t1) ||
                !pickRoot(t0, t1, iv, t))
                return false;
            hit = Hit{t, &prim, 0, 0.0f, 0.0f, false};
            return true;
        }
        case ShapeKind::Mesh:  // world space
            return intersectMesh(prim, *shapeAs<Mesh>(prim.shape).data, ray, iv, hit, counter);
        case ShapeKind::Csg:
            return intersectCsg(shapeAs<Csg>(prim.shape), ray, iv, hit, counter);
    }
    return false;
}

bool spans(const Primitive& prim, const Ray& ray, SpanList& out, TestCounter& counter) {
    switch (shapeKind(prim.shape)) {
        case ShapeKind::Sphere: {
            ++counter.tests;
            float t0, t1;
            bool unit = prim.worldFromObject.isIdentity();
            if (sphereRoots(shapeAs<Sphere>(prim.shape), toObject(prim, ray), unit, t0, t1))
                return pushSpan(prim, t0, t1, out);
            return true;
        }
        case ShapeKind::Box: {
            ++counter.tests;
            float t0, t1;
            if (boxSlabs(shapeAs<Box>(prim.shape), toObject(prim, ray), t0, t1))
                return pushSpan(prim, t0, t1, out);
            return true;
        }
        case ShapeKind::Mesh:
            return meshSpans(prim, *shapeAs<Mesh>(prim.shape).data, ray, out, counter);
        case ShapeKind::Csg:
            return csgSpans(shapeAs<Csg>(prim.shape), ray, out, counter);
        case ShapeKind::Plane:
            return true;  // planes are unbounded: the loader keeps them out of CSG
    }
    return true;
}

Vec2 sphereUv(const Vec3& n) {
    return Vec2(0.5f + std::atan2(n.z, n.x) / (2.0f * kPi),
                std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi);
}

// surfaceAt puts the point back on its surface in object space and bounds what is left of its
// error there (docs/architecture.md, "Rays leaving surfaces"):
// - a sphere: c + r n for the unit normal n of (p - c) / r. However far p was from the surface,
//   this is on it up to n's rounding (|n| = 1 within 3u, r n within 4u r) and the sum's
//   (u |c + r n|): per axis within gamma(6) (|c|_inf + r).
// - a plane: p - s n with s = dot(n, p) - offset: s within gamma(4) (|n|_1 |p|_inf + |offset|),
//   the step and the difference add 2u of |s| and u |p|; along the normal within
//   gamma(8) (3 |p|_inf + |offset|) (|n|_1 <= sqrt(3), |s| below the same terms).
// - a box: the face's own coordinate is the face's value, exactly; the others lie along it.
// - a triangle: b0 p0 + b1 p1 + b2 p2, within MeshData::spawnError's bound for the triangle.
// A transform to world space adds Transform::pointError's bound.
void surfaceAt(const Ray& ray, const Hit& hit, bool wantUv, SurfacePoint& sp) {
    const Primitive& leaf = *hit.leaf;
    const Transform& xf = leaf.worldFromObject;
    sp.uv = Vec2(0.0f);
    sp.tint = Rgb(1.0f);
    sp.material = leaf.material;
    const Vec3 onRay = ray.at(hit.t);
    Vec3 po = xf.isIdentity() ? onRay : xf.pointToObject(onRay);
    float error = 0.0f;  // po's, in object space
    Vec3 n(0.0f, 1.0f, 0.0f), ng(0.0f);
    bool framed = false;  // a sphere placed by a rotation: its textures' frame gives objectPoint
    switch (shapeKind(leaf.shape)) {
        case ShapeKind::Sphere: {
            const Sphere& s = shapeAs<Sphere>(leaf.shape);
            n = (po - s.center) / s.radius;
            float len = glm::length(n);
            if (len > 0.0f) {
                n /= len;
                po = s.center + s.radius * n;
            }
            error = gammaBound(6) * (maxAbs(s.center) + s.radius);
            if (s.frame) {  // (then xf is the identity: po is the world point)
                sp.objectPoint = s.frame->pointToObject(po);
                framed = true;
            }
            if (wantUv) sp.uv = sphereUv(s.frame ? textureFrameNormal(*s.frame, n) : n);
            break;
        }
        case ShapeKind::Plane: {
            const Plane& pl = shapeAs<Plane>(leaf.shape);
            n = pl.normal;
            const float dist = glm::dot(pl.normal, po) - pl.offset;
            error = gammaBound(8) * (3.0f * maxAbs(po) + std::abs(pl.offset));
            po = po - dist * pl.normal;
            sp.uv = Vec2(glm::dot(po, pl.uAxis), glm::dot(po, pl.vAxis)) / pl.uvScale;
            break;
        }
        case ShapeKind::Box: {
            const Box& b = shapeAs<Box>(leaf.shape);
            Vec3 c = 0.5f * (b.lo + b.hi), h = 0.5f * (b.hi - b.lo);
            Vec3 q = (po - c) / h;  // in [-1, 1]^3
            int axis = 0;
            if (std::abs(q.y) > std::abs(q[axis])) axis = 1;
            if (std::abs(q.z) > std::abs(q[axis])) axis = 2;
            n = Vec3(0.0f);
            n[axis] = q[axis] >= 0.0f ? 1.0f : -1.0f;
            po[axis] = q[axis] >= 0.0f ? b.hi[axis] : b.lo[axis];
            int ua = axis == 0 ? 2 : 0, va = axis == 1 ? 2 : 1;
            // Each face maps its two other axes onto [0, 1]^2.
            sp.uv = Vec2(0.5f + 0.5f * q[ua], 0.5f - 0.5f * q[va]);
            break;
        }
        case ShapeKind::Mesh: {
            const MeshData& m = *shapeAs<Mesh>(leaf.shape).data;
            const std::uint32_t* ix = &m.indices[3 * size_t(hit.triangle)];
            float b0 = 1.0f - hit.b1 - hit.b2;
            const Vec3 &p0 = m.positions[ix[0]], &p1 = m.positions[ix[1]], &p2 = m.positions[ix[2]];
            ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
            n = ng;
            po = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
            error = m.spawnError[hit.triangle];
            if (!m.normals.empty()) {
                Vec3 sn =
                    b0 * m.normals[ix[0]] + hit.b1 * m.normals[ix[1]] + hit.b2 * m.normals[ix[2]];
                float len = glm::length(sn);
                if (len > 0.0f) n = sn / len;
            }
            if (!m.colors.empty())
                sp.tint =
                    b0 * m.colors[ix[0]] + hit.b1 * m.colors[ix[1]] + hit.b2 * m.colors[ix[2]];
            if (!m.uvs.empty()) {
                sp.uv = b0 * m.uvs[ix[0]] + hit.b1 * m.uvs[ix[1]] + hit.b2 * m.uvs[ix[2]];
            } else {
                Vec3 e = glm::max(m.bounds.extent(), Vec3(1e-20f));
                sp.uv = Vec2((po[m.uAxis] - m.bounds.lo[m.uAxis]) / e[m.uAxis],
                             (po[m.vAxis] - m.bounds.lo[m.vAxis]) / e[m.vAxis]);
            }
            break;
        }
        case ShapeKind::Csg:  // hits name the leaf they met, never a CSG node
            break;
    }
    if (!framed) sp.objectPoint = po;
    if (xf.isIdentity()) {
        sp.p = po;
        sp.pError = error;
    } else {
        sp.p = xf.pointToWorld(po);
        sp.pError = xf.pointError(po, error);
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
    switch (shapeKind(shape)) {
        case ShapeKind::Sphere: {
            const Sphere& s = shapeAs<Sphere>(shape);
            return xf.boundsToWorld(Aabb{s.center - Vec3(s.radius), s.center + Vec3(s.radius)});
        }
        case ShapeKind::Box: {
            const Box& b = shapeAs<Box>(shape);
            return xf.boundsToWorld(Aabb{b.lo, b.hi});
        }
        case ShapeKind::Mesh:
            return xf.boundsToWorld(shapeAs<Mesh>(shape).data->bounds);
        case ShapeKind::Csg:
            return csgBounds(shapeAs<Csg>(shape));
        case ShapeKind::Plane:
            return Aabb();
    }
    return Aabb();
}

}  // namespace paprsek
