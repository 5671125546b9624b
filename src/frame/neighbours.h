// Neighbour lists for id-exact: for each object A, the objects B that can be nearer than A at a
// pixel whose buffered ID names A, away from ID edges, although the exact hit on A lies outside
// B's box. docs/architecture.md gives the argument. With inscribed proxies these are the objects
// whose interiors may overlap A's (two convex solids that only touch cannot hide each other
// there); the B whose box holds A's hit point are found per pixel instead. Circumscribed proxies
// reach beyond the boxes, and there every B whose widened box overlaps A's is listed.
#pragma once

#include <cstdint>
#include <vector>

#include "frame/proxy_plan.h"

namespace paprsek {

struct NeighbourLists {
    std::vector<std::uint32_t> offsets;  // objects + 1 entries
    std::vector<std::uint32_t> items;    // object indices
    float margin = 0.0f;                 // the depth tolerance they were built with
    const std::uint32_t* begin(std::uint32_t object) const {
        return items.data() + offsets[object];
    }
    const std::uint32_t* end(std::uint32_t object) const {
        return items.data() + offsets[object + 1];
    }
    // For a bounded object with inscribed proxies: the other bounded objects whose widened boxes
    // overlap its own and are not in its list above, i.e. every object whose box can hold one of
    // its hit points (the proof's case (a), the boxes, found without a box query per pixel;
    // the list above is its case (b), the neighbours), unless there are
    // more than kMostBoxed: then, and for planes, boxQuery(object) and the list is empty.
    static constexpr std::uint32_t kMostBoxed = 16;
    std::vector<std::uint32_t> boxOffsets;  // objects + 1 entries
    std::vector<std::uint32_t> boxItems;
    std::vector<std::uint8_t> boxQueries;  // 1: ask the BVH
    bool boxQuery(std::uint32_t object) const { return boxQueries[object] != 0; }
    const std::uint32_t* boxBegin(std::uint32_t object) const {
        return boxItems.data() + boxOffsets[object];
    }
    const std::uint32_t* boxEnd(std::uint32_t object) const {
        return boxItems.data() + boxOffsets[object + 1];
    }
};

// The box that holds an object and every proxy the plan may draw for it.
Aabb neighbourBox(const Primitive& prim, ProxyFit fit);
// Builds the lists with boxes widened by `margin` (world units).
// Whether two objects' interiors can overlap: false only where that is proven for convex shapes
// (spheres, axis-aligned boxes, planes); true for everything else whose boxes overlap.
bool interiorsMayOverlap(const Primitive& a, const Primitive& b);
NeighbourLists buildNeighbours(const Scene& scene, ProxyFit fit, float margin);
// The depth tolerance for a camera: a relative 1e-5 of the farthest distance at which objects
// are drawn, plus 1e-5 of the scene's size.
float depthMargin(const Scene& scene, const Camera& camera);

}  // namespace paprsek
