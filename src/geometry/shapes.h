// The exact shapes of paprsek in one closed set: sphere, infinite plane, box, triangle mesh and
// CSG node, each kind in its own file pair (geometry/sphere, plane, box, mesh, csg) with all that
// the kind is, and one dispatch here that reaches them.
//
// Shape is a std::variant: the hot loops dispatch on it with no virtual call per ray. Every kind
// gives the same set of overloads, found by the dispatch below for the alternative at hand, so a
// kind that lacks one does not compile:
//   intersectShape(k, Placed, ray, iv, hit, counter)  closest hit within iv
//   occludedShape(k, Placed, ray, iv, counter)        any hit within iv
//   shapeSpans(k, Placed, ray, out, counter)          entry/exit spans for CSG (section 2.6)
//   surfaceInObject(k, hit, wantUv, ObjectSurface&)   the point put back on the surface, its
//                                                     error bound, normals, texture inputs
//   worldBounds(k, worldFromObject)                   world box (planes: empty)
//   worldForm(k, worldFromObject)                     the world-space form specialised kernels
//                                                     take (WorldForm, geometry/hit.h)
//   convexSolid(k)                                    a convex solid under any transform
// A hit records only what the closest-hit search needs (t and which leaf); the surface (point,
// normal, texture coordinates) is computed once, for the winner. The checklist for adding a
// shape is in docs/architecture.md ("Adding a shape").
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <variant>

#include "geometry/box.h"
#include "geometry/csg.h"
#include "geometry/hit.h"
#include "geometry/mesh.h"
#include "geometry/plane.h"
#include "geometry/sphere.h"
#include "geometry/transform.h"

namespace paprsek {

// The one list of shape kinds, in the order of Shape's alternatives.
enum class ShapeKind : std::uint8_t { Sphere, Plane, Box, Mesh, Csg };
using Shape = std::variant<Sphere, Plane, Box, Mesh, Csg>;

// What a kind is before it has a shape: its name in the scene format and whether it has bounds
// (a BVH leaf, a CSG child; all but the plane).
template <class T>
struct ShapeKindOf;  // defined for every alternative of Shape, and for nothing else
template <>
struct ShapeKindOf<Sphere> {
    static constexpr ShapeKind value = ShapeKind::Sphere;
    static constexpr const char* name = "sphere";
    static constexpr bool bounded = true;
};
template <>
struct ShapeKindOf<Plane> {
    static constexpr ShapeKind value = ShapeKind::Plane;
    static constexpr const char* name = "plane";
    static constexpr bool bounded = false;
};
template <>
struct ShapeKindOf<Box> {
    static constexpr ShapeKind value = ShapeKind::Box;
    static constexpr const char* name = "box";
    static constexpr bool bounded = true;
};
template <>
struct ShapeKindOf<Mesh> {
    static constexpr ShapeKind value = ShapeKind::Mesh;
    static constexpr const char* name = "mesh";
    static constexpr bool bounded = true;
};
template <>
struct ShapeKindOf<Csg> {
    static constexpr ShapeKind value = ShapeKind::Csg;
    static constexpr const char* name = "CSG object";
    static constexpr bool bounded = true;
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

// f(alternative) for the shape's kind: the one dispatch over shapes. A switch with a case per
// kind and no default (-Werror=switch, on in every build, fails on a kind left out), each case
// calling f with its own type, so an f without an overload for a kind does not compile either.
template <class F>
PAPRSEK_ALWAYS_INLINE decltype(auto) visitShape(const Shape& shape, F&& f) {
    switch (shapeKind(shape)) {
        case ShapeKind::Sphere:
            return f(shapeAs<Sphere>(shape));
        case ShapeKind::Plane:
            return f(shapeAs<Plane>(shape));
        case ShapeKind::Box:
            return f(shapeAs<Box>(shape));
        case ShapeKind::Mesh:
            return f(shapeAs<Mesh>(shape));
        case ShapeKind::Csg:
            break;
    }
    return f(shapeAs<Csg>(shape));
}
// f(ShapeKindOf<T>{}) for the kind's alternative T: the same dispatch for a kind alone.
template <class F>
decltype(auto) visitKind(ShapeKind kind, F&& f) {
    switch (kind) {
        case ShapeKind::Sphere:
            return f(ShapeKindOf<Sphere>{});
        case ShapeKind::Plane:
            return f(ShapeKindOf<Plane>{});
        case ShapeKind::Box:
            return f(ShapeKindOf<Box>{});
        case ShapeKind::Mesh:
            return f(ShapeKindOf<Mesh>{});
        case ShapeKind::Csg:
            break;
    }
    return f(ShapeKindOf<Csg>{});
}
// Overloaded{[](const Sphere&) {...}, ...}: a visitor with one lambda per kind (every kind named,
// no catch-all, so that a new kind fails to compile where it is not handled).
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

inline const char* shapeKindName(ShapeKind kind) {
    return visitKind(kind, [](auto k) { return decltype(k)::name; });
}
inline bool shapeKindBounded(ShapeKind kind) {
    return visitKind(kind, [](auto k) { return decltype(k)::bounded; });
}

// A shape placed in the world: its object-to-world transform and material. Transforms of CSG
// nodes are folded into their leaves when the scene is built, so a Csg's own transform is identity.
struct Primitive {
    Shape shape;
    Transform worldFromObject;
    std::uint32_t material = 0;
    Aabb bounds;  // world space; empty-infinite for planes
    bool bounded() const { return shapeKindBounded(shapeKind(shape)); }
    Placed placed() const { return Placed{worldFromObject, this}; }
};

// Closest hit within iv; on success shrinks nothing itself but fills hit and returns true.
bool intersect(const Primitive& prim, const Ray& ray, const Interval& iv, Hit& hit,
               TestCounter& counter);
// Any hit within iv. Inline: shadow rays make most of the tests, and one more call per test
// cost 10% of scene2's frame (docs/performance.md).
inline bool occluded(const Primitive& prim, const Ray& ray, const Interval& iv,
                     TestCounter& counter) {
    if (const Mesh* m = std::get_if<Mesh>(&prim.shape))
        return occludedShape(*m, prim.placed(), ray, iv, counter);
    Hit ignored;
    return intersect(prim, ray, iv, ignored, counter);
}
// The intervals of the line o + t d inside the solid, sorted, from out.from on (the whole line by
// default; SpanList says how a long list is cut). Only bounded solids have spans. Returns false
// if the list was cut.
bool spans(const Primitive& prim, const Ray& ray, SpanList& out, TestCounter& counter);
// The surface at a hit. Without `wantUv` a sphere's texture coordinates (two inverse
// trigonometric calls) are left at zero: the tracer asks for them only where a texture reads them.
// Written into `sp` (every field): a hot loop's array of points is filled in place.
// (A sphere placed by a rotation takes its texture coordinates at textureFrameNormal(frame, n)
// and its objectPoint at frame.pointToObject(p).) The point is put back on the surface by its
// kind (surfaceInObject) and a transform to world space adds Transform::pointError's bound
// (docs/architecture.md, "Rays leaving surfaces").
void surfaceAt(const Ray& ray, const Hit& hit, bool wantUv, SurfacePoint& sp);
inline SurfacePoint surfaceAt(const Ray& ray, const Hit& hit, bool wantUv = true) {
    SurfacePoint sp;
    surfaceAt(ray, hit, wantUv, sp);
    return sp;
}

// World bounds of a shape under a transform (planes: empty).
Aabb shapeBounds(const Shape& shape, const Transform& worldFromObject);
// Whether the primitive is a convex solid (a ray to a point between blocked rays is blocked).
inline bool convexSolid(const Primitive& prim) {
    return visitShape(prim.shape, [](const auto& s) { return convexSolid(s); });
}
// The world-space form of a primitive that specialised kernels take, if it has one.
PAPRSEK_ALWAYS_INLINE WorldForm worldForm(const Primitive& prim) {
    return visitShape(prim.shape,
                      [&](const auto& s) { return worldForm(s, prim.worldFromObject); });
}

}  // namespace paprsek
