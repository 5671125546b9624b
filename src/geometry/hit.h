// What every shape kind's kernels take and give: hit records, surface points, span lists, the
// test counter, and the placement (transform and owner) a kernel sees its shape under. The kinds
// themselves are in geometry/sphere.h, plane.h, box.h, mesh.h and csg.h; geometry/shapes.h puts
// them in one variant behind one dispatch.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/math.h"
#include "core/rgb.h"
#include "geometry/transform.h"

namespace paprsek {

struct Primitive;

// The closest-hit record. leaf is the primitive actually hit (a CSG child for CSG nodes).
struct Hit {
    float t = kInfinity;
    const Primitive* leaf = nullptr;
    std::uint32_t triangle = 0;
    float b1 = 0.0f, b2 = 0.0f;  // barycentrics of a mesh hit
    bool flip = false;           // normal points into the solid (CSG difference cuts)
};

// What shading needs of a hit, computed once per shaded point.
struct SurfacePoint {
    Vec3 p{0.0f};               // world
    Vec3 n{0.0f, 1.0f, 0.0f};   // unit shading normal, world, outward of the solid
    Vec3 ng{0.0f, 1.0f, 0.0f};  // unit geometric normal, world, outward of the solid
    Vec2 uv{0.0f};
    Vec3 objectPoint{0.0f};  // for solid procedural textures
    Rgb tint{1.0f};          // a mesh's vertex colour, multiplying the texel; 1 elsewhere
    std::uint32_t material = 0;
    // A bound on p's distance from the exact surface, per axis: p is put back on the surface
    // (a sphere's centre plus radius times normal, a plane's point less its distance, a box's
    // face coordinate, a triangle's barycentric combination) rather than taken as o + t d, whose
    // error grows with t and with the intersection's conditioning; pError bounds the rounding of
    // that step and of the transform to world space. Secondary rays start beyond it
    // (offsetRayOrigin, core/math.h).
    float pError = 0.0f;
};

// A hit's surface in the shape's object space, as each kind's surfaceInObject gives it: the
// point put back on the surface (in: o + t d taken to object space), its error bound there, the
// normals (ng zero: the same as n) and the texture inputs. surfaceAt (shapes.h) takes it to
// world space.
struct ObjectSurface {
    Vec3 po{0.0f};
    float error = 0.0f;
    Vec3 n{0.0f, 1.0f, 0.0f};
    Vec3 ng{0.0f};
    Vec2 uv{0.0f};
    Rgb tint{1.0f};
    bool framed = false;  // objectPoint set (a sphere placed by a rotation); else po
    Vec3 objectPoint{0.0f};
};

// Counts intersection tests (the thesis's measure of work; the "cost" debug view shows it).
struct TestCounter {
    std::uint64_t tests = 0;
};

// An interval of a ray inside a solid, with the hits that bound it.
struct Span {
    Hit enter, exit;
};
constexpr int kMaxSpans = 16;
// The spans of a ray's line inside a solid, in order, for t from `from` on: a span that holds
// `from` starts there (an enter at t = from that names no leaf: no surface). A list holds
// kMaxSpans; a solid with more keeps the nearest, and `validTo` says up to where the list is the
// solid's: every event before it is exact, a span still open there ends at t = validTo (again
// naming no leaf), and a caller that needs more asks again from validTo (intersectCsg does; a
// surface exactly at validTo comes in that next list).
struct SpanList {
    Span items[kMaxSpans];
    int count = 0;
    float from = -kInfinity;
    float validTo = kInfinity;
    bool complete() const { return validTo == kInfinity; }
    // Appends s, or, when full, cuts the list at s's start.
    bool push(const Span& s) {
        if (count == kMaxSpans) {
            validTo = std::min(validTo, s.enter.t);
            return false;
        }
        items[count++] = s;
        return true;
    }
};

// Where a kernel's shape stands: its object-to-world transform and the primitive that owns it
// (what a hit names as its leaf).
struct Placed {
    const Transform& worldFromObject;
    const Primitive* self;
};

// A ray in the shape's object space. The direction is not renormalised, so t means the same in
// both spaces.
inline Ray rayToObject(const Transform& xf, const Ray& ray) {
    if (xf.isIdentity()) return ray;
    return Ray{xf.pointToObject(ray.origin), xf.vectorToObject(ray.dir)};
}

// The first root of a solid's entry/exit pair inside iv.
inline bool pickRoot(float t0, float t1, const Interval& iv, float& t) {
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

// A solid's one span [t0, t1] from `from` on (starting at the window's start, no surface,
// when it holds it).
inline bool pushSpan(const Primitive* self, float t0, float t1, SpanList& out) {
    if (t1 <= out.from) return true;
    const Hit enter =
        t0 >= out.from ? Hit{t0, self, 0, 0, 0, false} : Hit{out.from, nullptr, 0, 0, 0, false};
    return out.push(Span{enter, Hit{t1, self, 0, 0, 0, false}});
}

// The world-space forms that kernels outside the general dispatch are written for: the lane
// kernels and per-frame primary constants (spheres, planes), the shadow balls and the animation
// (spheres), the id-exact proof's convex pairs (spheres, boxes, planes), Embree's geometry
// (spheres, meshes). Each kind says in its own file which form it takes (worldForm); a primitive
// with none goes through the general dispatch everywhere.
struct Sphere;
struct Plane;
struct Box;
struct MeshData;
struct WorldForm {
    const Sphere* sphere = nullptr;  // a sphere in world space (a rotation only in its frame)
    const Plane* plane = nullptr;
    const Box* box = nullptr;  // axis-aligned in world space
    const MeshData* mesh = nullptr;
    bool convex() const { return sphere || plane || box; }
};

}  // namespace paprsek
