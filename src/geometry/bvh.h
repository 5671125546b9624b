// A bounding volume hierarchy over boxes, built with the binned surface area heuristic.
//
// The thesis (section 3.1.3) compares BSP and KD-trees and picks the KD-tree; paprsek uses a BVH,
// as Embree and pbrt do today (docs/architecture.md says why). One builder serves the scene's
// objects and the triangles of each mesh; traversal is a template, so the per-primitive test is
// inlined and no virtual call or allocation happens per ray.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace paprsek {

struct BvhNode {
    Aabb bounds;
    std::uint32_t first = 0;  // leaf: first index into Bvh::indices; inner: right child
    std::uint16_t count = 0;  // 0 for inner nodes (the left child is the next node)
    std::uint16_t axis = 0;   // split axis of an inner node
};

class Bvh {
  public:
    static constexpr int kMaxLeafSize = 4;
    static constexpr int kMaxDepth = 64;

    Bvh() = default;
    explicit Bvh(const std::vector<Aabb>& boxes);

    bool empty() const { return nodes_.empty(); }
    const std::vector<BvhNode>& nodes() const { return nodes_; }
    const std::vector<std::uint32_t>& indices() const { return indices_; }
    int depth() const { return depth_; }

    // Visits leaves front to back. leaf(index, iv) tests primitive `index`; it may shrink
    // iv.tMax (closest hit) and returns true to stop the traversal (any hit).
    template <class LeafFn>
    void traverse(const Ray& ray, Interval& iv, LeafFn&& leaf) const;

    // Calls visit(index) for every primitive whose box overlaps `box`.
    template <class Visit>
    void overlapping(const Aabb& box, Visit&& visit) const;

  private:
    std::uint32_t buildNode(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centers,
                            std::uint32_t begin, std::uint32_t end, int depth);

    std::vector<BvhNode> nodes_;
    std::vector<std::uint32_t> indices_;
    int depth_ = 0;
};

template <class LeafFn>
void Bvh::traverse(const Ray& ray, Interval& iv, LeafFn&& leaf) const {
    if (nodes_.empty()) return;
    const Vec3 invDir = 1.0f / ray.dir;
    const bool negative[3] = {ray.dir.x < 0.0f, ray.dir.y < 0.0f, ray.dir.z < 0.0f};
    std::uint32_t stack[kMaxDepth + 1];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode& n = nodes_[node];
        if (hitsBox(n.bounds, ray.origin, invDir, iv)) {
            if (n.count > 0) {
                for (std::uint32_t i = 0; i < n.count; ++i)
                    if (leaf(indices_[n.first + i], iv)) return;
            } else {
                // Nearer child first.
                std::uint32_t nearChild = node + 1, farChild = n.first;
                if (negative[n.axis]) std::swap(nearChild, farChild);
                stack[top++] = farChild;
                node = nearChild;
                continue;
            }
        }
        if (top == 0) return;
        node = stack[--top];
    }
}

template <class Visit>
void Bvh::overlapping(const Aabb& box, Visit&& visit) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[kMaxDepth + 1];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode& n = nodes_[node];
        bool overlaps = n.bounds.lo.x <= box.hi.x && n.bounds.hi.x >= box.lo.x &&
                        n.bounds.lo.y <= box.hi.y && n.bounds.hi.y >= box.lo.y &&
                        n.bounds.lo.z <= box.hi.z && n.bounds.hi.z >= box.lo.z;
        if (overlaps) {
            if (n.count > 0) {
                for (std::uint32_t i = 0; i < n.count; ++i) visit(indices_[n.first + i]);
            } else {
                stack[top++] = n.first;
                node = node + 1;
                continue;
            }
        }
        if (top == 0) return;
        node = stack[--top];
    }
}

}  // namespace paprsek
