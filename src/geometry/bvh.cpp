#include "geometry/bvh.h"

#include <algorithm>
#include <numeric>

namespace paprsek {

namespace {
constexpr int kBins = 16;
constexpr float kTraversalCost = 1.0f;
constexpr float kIntersectCost = 1.0f;
}  // namespace

Bvh::Bvh(const std::vector<Aabb>& boxes) {
    if (boxes.empty()) return;
    indices_.resize(boxes.size());
    std::iota(indices_.begin(), indices_.end(), 0u);
    std::vector<Aabb> padded(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) padded[i] = boxes[i].padded();
    std::vector<Vec3> centers(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) centers[i] = boxes[i].center();
    nodes_.reserve(2 * boxes.size() / kMaxLeafSize + 1);
    buildNode(padded, centers, 0, std::uint32_t(boxes.size()), 1);
    if (nodes_[0].count > 0) {
        // A single leaf: one wide node holding it.
        Bvh4Node root;
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 4; ++c) root.lo[a][c] = root.hi[a][c] = 0.0f;
        for (int a = 0; a < 3; ++a) {
            root.lo[a][0] = nodes_[0].bounds.lo[a];
            root.hi[a][0] = nodes_[0].bounds.hi[a];
        }
        root.child[0] = nodes_[0].first;
        root.count[0] = nodes_[0].count;
        for (int c = 1; c < 4; ++c) root.child[c] = root.count[c] = 0;
        root.used = 1u;
        wide_.push_back(root);
    } else {
        wide_.reserve(nodes_.size() / 2 + 1);
        collapse(0);
    }
}

// Collapses the binary subtree at inner node `node` into wide nodes (children of the binary
// tree's largest inner nodes pulled up until four), returning the wide node's index.
std::uint32_t Bvh::collapse(std::uint32_t node) {
    std::uint32_t kids[4] = {node + 1, nodes_[node].first, 0, 0};
    int n = 2;
    while (n < 4) {
        int best = -1;
        float bestArea = -1.0f;
        for (int i = 0; i < n; ++i) {
            const BvhNode& b = nodes_[kids[i]];
            if (b.count == 0 && b.bounds.area() > bestArea) {
                bestArea = b.bounds.area();
                best = i;
            }
        }
        if (best < 0) break;
        const std::uint32_t inner = kids[best];
        kids[best] = inner + 1;
        kids[n++] = nodes_[inner].first;
    }
    const std::uint32_t self = std::uint32_t(wide_.size());
    wide_.emplace_back();
    wide_[self].used = (1u << n) - 1u;
    for (int c = 0; c < 4; ++c) {
        Bvh4Node& w = wide_[self];
        if (c >= n) {
            for (int a = 0; a < 3; ++a) w.lo[a][c] = w.hi[a][c] = 0.0f;
            w.child[c] = w.count[c] = 0;
            continue;
        }
        const BvhNode& b = nodes_[kids[c]];
        for (int a = 0; a < 3; ++a) {
            w.lo[a][c] = b.bounds.lo[a];
            w.hi[a][c] = b.bounds.hi[a];
        }
        if (b.count > 0) {
            w.child[c] = b.first;
            w.count[c] = b.count;
        } else {
            const std::uint32_t sub = collapse(kids[c]);  // may move wide_: index again
            wide_[self].child[c] = sub;
            wide_[self].count[c] = 0;
        }
    }
    return self;
}

std::uint32_t Bvh::buildNode(const std::vector<Aabb>& boxes, const std::vector<Vec3>& centers,
                             std::uint32_t begin, std::uint32_t end, int depth) {
    depth_ = std::max(depth_, depth);
    std::uint32_t self = std::uint32_t(nodes_.size());
    nodes_.emplace_back();
    Aabb bounds, centerBounds;
    for (std::uint32_t i = begin; i < end; ++i) {
        bounds.extend(boxes[indices_[i]]);
        centerBounds.extend(centers[indices_[i]]);
    }
    nodes_[self].bounds = bounds;
    std::uint32_t n = end - begin;

    auto makeLeaf = [&] {
        nodes_[self].first = begin;
        nodes_[self].count = std::uint16_t(n);
        return self;
    };
    if (n <= 1 || depth >= kMaxDepth) return makeLeaf();

    // Binned SAH: try kBins-1 split planes on each axis of the centroid bounds.
    float bestCost = kInfinity;
    int bestAxis = -1, bestSplit = 0;
    Vec3 extent = centerBounds.extent();
    for (int axis = 0; axis < 3; ++axis) {
        if (!(extent[axis] > 0.0f)) continue;
        Aabb binBox[kBins];
        int binCount[kBins] = {};
        float scale = float(kBins) / extent[axis];
        for (std::uint32_t i = begin; i < end; ++i) {
            std::uint32_t p = indices_[i];
            int b = std::min(kBins - 1, int((centers[p][axis] - centerBounds.lo[axis]) * scale));
            binBox[b].extend(boxes[p]);
            ++binCount[b];
        }
        float rightArea[kBins];
        int rightCount[kBins];
        Aabb acc;
        int cnt = 0;
        for (int b = kBins - 1; b > 0; --b) {
            acc.extend(binBox[b]);
            cnt += binCount[b];
            rightArea[b] = acc.area();
            rightCount[b] = cnt;
        }
        acc = Aabb();
        cnt = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            acc.extend(binBox[b]);
            cnt += binCount[b];
            if (cnt == 0 || rightCount[b + 1] == 0) continue;
            float cost = acc.area() * float(cnt) + rightArea[b + 1] * float(rightCount[b + 1]);
            if (cost < bestCost) {
                bestCost = cost;
                bestAxis = axis;
                bestSplit = b;
            }
        }
    }
    float leafCost = kIntersectCost * float(n);
    float splitCost =
        bestAxis < 0 ? kInfinity : kTraversalCost + kIntersectCost * bestCost / bounds.area();
    if (n <= std::uint32_t(kMaxLeafSize) && leafCost <= splitCost) return makeLeaf();

    std::uint32_t mid;
    if (bestAxis >= 0) {
        float scale = float(kBins) / extent[bestAxis];
        auto* split =
            std::partition(indices_.data() + begin, indices_.data() + end, [&](std::uint32_t p) {
                int b = std::min(kBins - 1,
                                 int((centers[p][bestAxis] - centerBounds.lo[bestAxis]) * scale));
                return b <= bestSplit;
            });
        mid = std::uint32_t(split - indices_.data());
        nodes_[self].axis = std::uint16_t(bestAxis);
    } else {
        // All centroids coincide: split the list in half (keeps leaves small).
        mid = begin + n / 2;
        nodes_[self].axis = 0;
    }
    buildNode(boxes, centers, begin, mid, depth + 1);
    std::uint32_t right = buildNode(boxes, centers, mid, end, depth + 1);
    nodes_[self].first = right;
    nodes_[self].count = 0;
    return self;
}

}  // namespace paprsek
