// A bounding volume hierarchy over boxes, built with the binned surface area heuristic.
//
// The thesis (section 3.1.3) compares BSP and KD-trees and picks the KD-tree; paprsek uses a BVH,
// as Embree and pbrt do today (docs/architecture.md says why). One builder serves the scene's
// objects and the triangles of each mesh; traversal is a template, so the per-primitive test is
// inlined and no virtual call or allocation happens per ray.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/math.h"

namespace paprsek {

struct BvhNode {
    Aabb bounds;
    std::uint32_t first = 0;  // leaf: first index into Bvh::indices; inner: right child
    std::uint16_t count = 0;  // 0 for inner nodes (the left child is the next node)
    std::uint16_t axis = 0;   // split axis of an inner node
};

// The traversal form: the binary tree collapsed into nodes of up to four children whose boxes
// are stored axis by axis, so that one ray tests all four with 4-wide SIMD (SSE2, on every
// x86-64). A child is an inner node (count 0) or a leaf (first index into Bvh::indices, count);
// `used` has a bit per child slot in use. 128 bytes, two cache lines, every byte written by the
// builder: the constructor leaves them alone, so that the builder's threads fault in the pages
// they fill instead of one thread zeroing them all first.
struct alignas(64) Bvh4Node {
    float lo[3][4];
    float hi[3][4];
    std::uint32_t child[4];
    std::uint16_t count[4];
    std::uint32_t used;
    std::uint32_t reserved;  // 0
    Bvh4Node() noexcept {}   // NOLINT: deliberately uninitialized
};
static_assert(sizeof(Bvh4Node) == 128);

class Bvh {
  public:
    static constexpr int kMaxLeafSize = 4;
    static constexpr int kMaxDepth = 64;

    Bvh() = default;
    // Builds over the boxes on `threads` threads (0: one per core); any count builds the same
    // tree.
    explicit Bvh(const std::vector<Aabb>& boxes, int threads = 0);

    // Refits the tree to moved boxes (the same count, box i the same primitive): every node's
    // box becomes the union of its children's, bottom up, and the 4-wide form is collapsed again.
    // O(n) and no SAH: the tree's quality falls as things move away from where it was built.
    // False (nothing changed) when the count differs; then build anew.
    bool refit(const std::vector<Aabb>& boxes);

    bool empty() const { return nodes_.empty(); }
    const std::vector<BvhNode>& nodes() const { return nodes_; }
    const std::vector<Bvh4Node>& wideNodes() const { return wide_; }
    const std::vector<std::uint32_t>& indices() const { return indices_; }
    int depth() const { return depth_; }

    // Visits leaves front to back. leaf(index, iv) tests primitive `index`; it may shrink
    // iv.tMax (closest hit) and returns true to stop the traversal (any hit).
    template <class LeafFn>
    void traverse(const Ray& ray, Interval& iv, LeafFn&& leaf) const;
    // The same by whole leaves: leaves(first, count, iv, enter) tests the primitives
    // indices()[first] to indices()[first + count - 1] (count <= kMaxLeafSize but at the depth
    // limit), in that order as traverse does; `enter` is where the ray enters the leaf's box
    // (hitsBoxes4's tNear, which is never above that of a box inside it: the rounding of each
    // step is monotonic).
    template <class LeavesFn>
    void traverseLeaves(const Ray& ray, Interval& iv, LeavesFn&& leaves) const {
        traverseLeavesFrom(0, ray, iv, leaves);
    }
    // The same through the subtree of wide node `root` alone.
    template <class LeavesFn>
    void traverseLeavesFrom(std::uint32_t root, const Ray& ray, Interval& iv,
                            LeavesFn&& leaves) const;

    // Calls visit(index) for every primitive whose box overlaps `box`.
    template <class Visit>
    void overlapping(const Aabb& box, Visit&& visit) const;

    // A walk of the binary tree by any test of a region: enter(node) says whether node (an
    // index into nodes()) may hold some of it, rightFirst(node) of an inner node whether to
    // visit its right child before its left, and visit(index) is called for each primitive of
    // an entered leaf, returning true to stop the walk. Returns whether it was stopped.
    template <class Enter, class RightFirst, class Visit>
    bool search(Enter&& enter, RightFirst&& rightFirst, Visit&& visit) const;

  private:
    // A box to build over, 32 bytes (two to a cache line, none split across two): its padded
    // corners, each with a fourth word that the SSE loads bring along -- the box's index, and a
    // zero. The centroid is never stored: the builder bins lo + hi, twice the centre, which
    // orders and bins the boxes as the centre does.
    struct alignas(32) BuildItem {
        Vec3 lo;
        std::uint32_t index;
        Vec3 hi;
        std::uint32_t zero;
        Aabb box() const { return Aabb{lo, hi}; }
        Vec3 center2() const { return lo + hi; }
    };
    static int buildNode(BuildItem* items, std::vector<BvhNode>& nodes, std::uint32_t begin,
                         std::uint32_t end, int depth, int spawnLevels, const Aabb* bounds,
                         const Aabb* centerBounds);
    struct BinFrame;  // where a node's bins lie (bvh.cpp)
    struct SahSplit;  // the best split of a node's items (bvh.cpp)
    static SahSplit binnedSplit(const BuildItem* items, std::uint32_t n, const BinFrame& frame,
                                const Vec3& extent);
    static int buildPair(BuildItem* items, std::vector<BvhNode>& nodes, std::uint32_t self,
                         std::uint32_t begin, int depth, const Aabb& centerBounds);
    struct Deferred {  // a wide node's slot whose subtree is collapsed apart
        std::uint32_t wide;
        int slot;
        std::uint32_t node;
    };
    int wideChildren(std::uint32_t node, std::uint32_t kids[4]) const;
    std::uint32_t wideCount(std::uint32_t node) const;
    std::uint32_t collapse(std::uint32_t node, Bvh4Node* out, std::uint32_t& next, int deferAt,
                           std::vector<Deferred>& deferred) const;
    void makeWide(unsigned cores);

    std::vector<BvhNode> nodes_;  // the binary tree (box queries)
    std::vector<Bvh4Node> wide_;  // the same tree, four children a node (ray traversal)
    std::vector<std::uint32_t> indices_;
    int depth_ = 0;
};

// One ray against a wide node's four boxes: the slab test of hitsBox (conservative exit), four
// children at once. Returns the mask of children hit and their entry distances.
struct WideRay {
#if defined(__SSE2__)
    __m128 origin[3], invDir[3];
    WideRay(const Vec3& o, const Vec3& inv) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = _mm_set1_ps(o[a]);
            invDir[a] = _mm_set1_ps(inv[a]);
        }
    }
#else
    Vec3 origin, invDir;
    WideRay(const Vec3& o, const Vec3& inv) : origin(o), invDir(inv) {}
#endif
};

inline int hitsBoxes4(const Bvh4Node& n, const WideRay& r, const Interval& iv, float enter[4]) {
#if defined(__SSE2__)
    __m128 tNear = _mm_set1_ps(iv.tMin), tFar = _mm_set1_ps(iv.tMax);
    const __m128 widen = _mm_set1_ps(kBoxExitWiden);
    for (int a = 0; a < 3; ++a) {
        const __m128 t0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.lo[a]), r.origin[a]), r.invDir[a]);
        const __m128 t1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.hi[a]), r.origin[a]), r.invDir[a]);
        // glm::min(t0, t1) is (t1 < t0 ? t1 : t0): minps(t1, t0) gives the same, NaN included.
        const __m128 lo = _mm_min_ps(t1, t0), hi = _mm_mul_ps(_mm_max_ps(t1, t0), widen);
        tNear = _mm_max_ps(lo, tNear);
        tFar = _mm_min_ps(hi, tFar);
    }
    _mm_storeu_ps(enter, tNear);
    return _mm_movemask_ps(_mm_cmple_ps(tNear, tFar)) & int(n.used);
#else
    int mask = 0;
    for (int c = 0; c < 4; ++c) {
        Aabb b{Vec3(n.lo[0][c], n.lo[1][c], n.lo[2][c]), Vec3(n.hi[0][c], n.hi[1][c], n.hi[2][c])};
        if ((n.used >> c & 1u) && hitsBox(b, r.origin, r.invDir, iv)) mask |= 1 << c;
        enter[c] = iv.tMin;
    }
    return mask;
#endif
}

// A wide node's four boxes against a pyramid of rays from `eye` (a packet of primary rays): the
// four planes through the eye with normals `planes` pointing inwards, and the distance maxT from
// the eye. Returns the children that may hold a point the pyramid's rays reach within maxT (a box
// wholly behind one plane, by more than the rounding of the test, or farther than maxT is out),
// with each one's squared distance from the eye in dist2 (no ray of the pyramid meets the box
// before its square root).
inline int frustumBoxes4(const Bvh4Node& n, const Vec3& eye, const Vec3 planes[4], float maxT,
                         float dist2[4]) {
    int mask = int(n.used);
#if defined(__SSE2__)
    __m128 d2 = _mm_setzero_ps();
    for (int a = 0; a < 3; ++a) {
        const __m128 ea = _mm_set1_ps(eye[a]);
        const __m128 below = _mm_sub_ps(_mm_load_ps(n.lo[a]), ea);
        const __m128 above = _mm_sub_ps(ea, _mm_load_ps(n.hi[a]));
        const __m128 gap = _mm_max_ps(_mm_max_ps(below, above), _mm_setzero_ps());
        d2 = _mm_add_ps(d2, _mm_mul_ps(gap, gap));
    }
    _mm_storeu_ps(dist2, d2);
    mask &= _mm_movemask_ps(_mm_cmple_ps(d2, _mm_set1_ps(maxT * maxT)));
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    for (int i = 0; i < 4 && mask; ++i) {
        // The box's corner farthest along the plane's normal; outside if even it is behind the
        // plane (by more than the rounding of the sum).
        __m128 v = _mm_setzero_ps(), size = _mm_setzero_ps();
        for (int a = 0; a < 3; ++a) {
            const float na = planes[i][a];
            const __m128 sel =
                _mm_sub_ps(_mm_load_ps(na >= 0.0f ? n.hi[a] : n.lo[a]), _mm_set1_ps(eye[a]));
            const __m128 term = _mm_mul_ps(_mm_set1_ps(na), sel);
            v = _mm_add_ps(v, term);
            size = _mm_add_ps(size, _mm_and_ps(term, absMask));
        }
        const __m128 slack = _mm_mul_ps(size, _mm_set1_ps(-1e-5f));
        mask &= _mm_movemask_ps(_mm_cmpge_ps(v, slack));
    }
#else
    for (int c = 0; c < 4; ++c) {
        float d2 = 0.0f;
        for (int a = 0; a < 3; ++a) {
            const float gap = std::max({n.lo[a][c] - eye[a], eye[a] - n.hi[a][c], 0.0f});
            d2 += gap * gap;
        }
        dist2[c] = d2;
        if (d2 > maxT * maxT) mask &= ~(1 << c);
    }
    (void)planes;
#endif
    return mask;
}

// A child of a wide node waiting on a traversal stack, with the distance at which the ray (or
// packet) enters its box.
struct WideEntry {
    std::uint32_t child, count;
    float enter;
};

// Pushes the children of `n` in `mask` onto the stack, farthest first, so that the nearest is
// taken next.
inline void pushNearestLast(const Bvh4Node& n, int mask, const float enter[4], WideEntry* stack,
                            int& top) {
    const int base = top;
    for (; mask; mask &= mask - 1) {
        const int c = __builtin_ctz(unsigned(mask));
        const WideEntry x{n.child[c], n.count[c], enter[c]};
        int j = top++;
        while (j > base && stack[j - 1].enter < x.enter) {
            stack[j] = stack[j - 1];
            --j;
        }
        stack[j] = x;
    }
}

template <class LeafFn>
void Bvh::traverse(const Ray& ray, Interval& iv, LeafFn&& leaf) const {
    traverseLeaves(ray, iv, [&](std::uint32_t first, std::uint32_t count, Interval& r, float) {
        for (std::uint32_t i = 0; i < count; ++i)
            if (leaf(indices_[first + i], r)) return true;
        return false;
    });
}

template <class LeavesFn>
void Bvh::traverseLeavesFrom(std::uint32_t root, const Ray& ray, Interval& iv,
                             LeavesFn&& leaves) const {
    if (wide_.empty()) return;
    const WideRay r(ray.origin, 1.0f / ray.dir);
    // An entry entered beyond the closest hit found since it was pushed is skipped.
    WideEntry stack[3 * kMaxDepth + 4];
    int top = 0;
    WideEntry cur{root, 0, iv.tMin};
    for (;;) {
        if (cur.count > 0) {
            if (leaves(cur.child, cur.count, iv, cur.enter)) return;
        } else {
            const Bvh4Node& n = wide_[cur.child];
            float enter[4];
            const int mask = hitsBoxes4(n, r, iv, enter);
            if (mask) {
                if (!(mask & (mask - 1))) {  // one child hit: straight into it
                    const int c = __builtin_ctz(unsigned(mask));
                    cur = WideEntry{n.child[c], n.count[c], enter[c]};
                } else {
                    pushNearestLast(n, mask, enter, stack, top);
                    cur = stack[--top];
                }
                continue;
            }
        }
        do {
            if (top == 0) return;
            cur = stack[--top];
        } while (cur.enter > iv.tMax);
    }
}

template <class Enter, class RightFirst, class Visit>
bool Bvh::search(Enter&& enter, RightFirst&& rightFirst, Visit&& visit) const {
    if (nodes_.empty()) return false;
    std::uint32_t stack[kMaxDepth + 1];
    int top = 0;
    std::uint32_t node = 0;
    for (;;) {
        if (enter(node)) {
            const BvhNode& n = nodes_[node];
            if (n.count == 0) {
                const std::uint32_t left = node + 1, right = n.first;
                const bool r = rightFirst(node);
                stack[top++] = r ? left : right;
                node = r ? right : left;
                continue;
            }
            for (std::uint32_t i = 0; i < n.count; ++i)
                if (visit(indices_[n.first + i])) return true;
        }
        if (top == 0) return false;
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
