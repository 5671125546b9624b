// The exact shapes of paprsek: sphere, infinite plane, box, triangle mesh and CSG nodes.
//
// Shape is a closed set (a std::variant): the hot loops switch on it, with no virtual call per ray.
// Every shape answers closest-hit (intersect), any-hit (occluded) and the entry/exit spans that
// CSG combines (thesis section 2.6). A hit records only what the closest-hit search needs (t and
// which leaf); the surface (point, normal, texture coordinates) is computed once, for the winner.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "core/math.h"
#include "core/rgb.h"
#include "geometry/transform.h"

namespace paprsek {

struct Primitive;
struct MeshData;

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

// The plane dot(normal, p) = offset; texture coordinates are planar along uAxis/vAxis / uvScale.
struct Plane {
    Vec3 normal{0.0f, 1.0f, 0.0f};
    float offset = 0.0f;
    Vec3 uAxis{1.0f, 0.0f, 0.0f};
    Vec3 vAxis{0.0f, 0.0f, 1.0f};
    float uvScale = 1.0f;
};

struct Box {
    Vec3 lo{-0.5f};
    Vec3 hi{0.5f};
};

struct Mesh {
    std::shared_ptr<const MeshData> data;
};

enum class CsgOp : std::uint8_t { Union, Intersection, Difference };

struct Csg {
    CsgOp op = CsgOp::Union;
    std::shared_ptr<const Primitive> a, b;
};

// The one list of shape kinds, in the order of Shape's alternatives. Code that dispatches on a
// shape switches over shapeKind() with a case per kind and no default: with -Werror=switch (on in
// every build) a new kind fails to compile wherever it is not handled. The checklist for adding
// a shape is in docs/architecture.md ("Adding a shape").
enum class ShapeKind : std::uint8_t { Sphere, Plane, Box, Mesh, Csg };
using Shape = std::variant<Sphere, Plane, Box, Mesh, Csg>;

template <class T>
struct ShapeKindOf;  // defined for every alternative of Shape, and for nothing else
template <>
struct ShapeKindOf<Sphere> {
    static constexpr ShapeKind value = ShapeKind::Sphere;
};
template <>
struct ShapeKindOf<Plane> {
    static constexpr ShapeKind value = ShapeKind::Plane;
};
template <>
struct ShapeKindOf<Box> {
    static constexpr ShapeKind value = ShapeKind::Box;
};
template <>
struct ShapeKindOf<Mesh> {
    static constexpr ShapeKind value = ShapeKind::Mesh;
};
template <>
struct ShapeKindOf<Csg> {
    static constexpr ShapeKind value = ShapeKind::Csg;
};
// Every alternative has a kind, at its own index: an alternative added to Shape fails here until
// ShapeKind and ShapeKindOf have it.
template <std::size_t... I>
constexpr bool shapeKindsMatch(std::index_sequence<I...>) {
    return ((std::size_t(ShapeKindOf<std::variant_alternative_t<I, Shape>>::value) == I) && ...);
}
static_assert(shapeKindsMatch(std::make_index_sequence<std::variant_size_v<Shape>>{}),
              "ShapeKind must list Shape's alternatives in order");

inline ShapeKind shapeKind(const Shape& shape) {
    return ShapeKind(shape.index());
}
// The alternative of a shape whose kind is known (checked in debug builds).
template <class T>
const T& shapeAs(const Shape& shape) {
    return *std::get_if<T>(&shape);
}

// A shape placed in the world: its object-to-world transform and material. Transforms of CSG
// nodes are folded into their leaves when the scene is built, so a Csg's own transform is identity.
struct Primitive {
    Shape shape;
    Transform worldFromObject;
    std::uint32_t material = 0;
    Aabb bounds;  // world space; empty-infinite for planes
    bool bounded() const { return !std::holds_alternative<Plane>(shape); }
};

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

// Closest hit within iv; on success shrinks nothing itself but fills hit and returns true.
bool intersect(const Primitive& prim, const Ray& ray, const Interval& iv, Hit& hit,
               TestCounter& counter);
// Any hit of a mesh within iv (stops at the first triangle found).
bool occludedMesh(const MeshData& mesh, const Ray& ray, const Interval& iv, TestCounter& counter);
// Any hit within iv. Inline: shadow rays make most of the tests, and one more call per test
// cost 10% of scene2's frame (docs/performance.md).
inline bool occluded(const Primitive& prim, const Ray& ray, const Interval& iv,
                     TestCounter& counter) {
    if (const Mesh* m = std::get_if<Mesh>(&prim.shape))
        return occludedMesh(*m->data, ray, iv, counter);
    Hit ignored;
    return intersect(prim, ray, iv, ignored, counter);
}
// The intervals of the line o + t d inside the solid, sorted, from out.from on (the whole line by
// default; SpanList says how a long list is cut). Only bounded solids have spans. Returns false
// if the list was cut.
bool spans(const Primitive& prim, const Ray& ray, SpanList& out, TestCounter& counter);
// A sphere's texture coordinates at the unit normal n of its texture frame: longitude from +x
// toward +z, latitude from the +y pole.
Vec2 sphereUv(const Vec3& n);
// The surface at a hit. Without `wantUv` a sphere's texture coordinates (two inverse
// trigonometric calls) are left at zero: the tracer asks for them only where a texture reads them.
// Written into `sp` (every field): a hot loop's array of points is filled in place.
// (A sphere placed by a rotation takes its texture coordinates at textureFrameNormal(frame, n)
// and its objectPoint at frame.pointToObject(p).)
void surfaceAt(const Ray& ray, const Hit& hit, bool wantUv, SurfacePoint& sp);
inline SurfacePoint surfaceAt(const Ray& ray, const Hit& hit, bool wantUv = true) {
    SurfacePoint sp;
    surfaceAt(ray, hit, wantUv, sp);
    return sp;
}

// A sphere's unit normal n in its textures' frame (Sphere::frame), made unit again.
inline Vec3 textureFrameNormal(const Transform& frame, const Vec3& n) {
    Vec3 nt = frame.vectorToObject(n);
    const float lt = glm::length(nt);
    if (lt > 0.0f) nt /= lt;
    return nt;
}

// World bounds of a shape under a transform (planes: empty).
Aabb shapeBounds(const Shape& shape, const Transform& worldFromObject);

}  // namespace paprsek
