// Neighbour lists for id-exact: for each object, the objects that can be nearer than it at a
// pixel whose buffered ID names it, although the ID pass drew it in front. docs/architecture.md
// gives the argument: away from ID edges, the buffered object can be wrong only where another
// object's box overlaps its own (the proxies lie inside the boxes), within the depth precision.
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
};

// The box that holds an object and every proxy the plan may draw for it.
Aabb neighbourBox(const Primitive& prim, ProxyFit fit);
// Builds the lists with boxes widened by `margin` (world units).
NeighbourLists buildNeighbours(const Scene& scene, ProxyFit fit, float margin);
// The depth tolerance for a camera: a relative 1e-5 of the farthest distance at which objects
// are drawn, plus 1e-5 of the scene's size.
float depthMargin(const Scene& scene, const Camera& camera);

}  // namespace paprsek
