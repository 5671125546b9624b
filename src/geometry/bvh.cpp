#include "geometry/bvh.h"

#include "core/memory.h"

#include <algorithm>
#include <exception>
#include <thread>

namespace paprsek {

namespace {
constexpr int kBins = 16;
constexpr float kTraversalCost = 1.0f;
constexpr float kIntersectCost = 1.0f;
}  // namespace

Bvh::Bvh(const std::vector<Aabb>& boxes, int threads) {
    if (boxes.empty()) return;
    // The builder partitions the boxes themselves (with their centres and indices), not indices
    // into them: at a million objects every pass then reads memory in order.
    std::vector<BuildItem> items;
    items.reserve(boxes.size());
    adviseHugePages(items);
    items.resize(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i)
        items[i] = BuildItem{boxes[i].padded(), boxes[i].center(), std::uint32_t(i)};
    nodes_.reserve(2 * boxes.size() - 1);  // the most a tree of one-box leaves has
    adviseHugePages(nodes_);
    // Subtrees for twice as many threads as cores (halves are seldom even), at most 64.
    const unsigned cores =
        threads > 0 ? unsigned(threads) : std::max(1u, std::thread::hardware_concurrency());
    int spawnLevels = 0;
    while (cores > 1 && (1u << spawnLevels) < 2 * cores && spawnLevels < 6) ++spawnLevels;
    depth_ = buildNode(items.data(), nodes_, 0, std::uint32_t(items.size()), 1, spawnLevels,
                       nullptr, nullptr);
    indices_.resize(items.size());
    for (size_t i = 0; i < items.size(); ++i) indices_[i] = items[i].index;
    std::vector<BuildItem>().swap(items);
    makeWide();
}

bool Bvh::refit(const std::vector<Aabb>& boxes) {
    if (nodes_.empty() || boxes.size() != indices_.size()) return false;
    // Preorder: children come after their parent, so a reverse walk sees them first.
    for (std::size_t i = nodes_.size(); i-- > 0;) {
        BvhNode& n = nodes_[i];
        Aabb b;
        if (n.count > 0) {
            for (std::uint32_t k = 0; k < n.count; ++k)
                b.extend(boxes[indices_[n.first + k]].padded());
        } else {
            b = nodes_[i + 1].bounds;
            b.extend(nodes_[n.first].bounds);
        }
        n.bounds = b;
    }
    wide_.clear();
    makeWide();
    return true;
}

// The 4-wide form of the binary tree.
void Bvh::makeWide() {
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
        adviseHugePages(wide_);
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

namespace {

// The boxes and centres binned along one axis, as SSE registers (x, y, z and a lane that is not
// read). A bin is written when first used (`used` has a bit per bin), so small nodes do not pay
// for clearing 16 bins three times.
struct AxisBins {
    __m128 lo[kBins], hi[kBins], centerLo[kBins], centerHi[kBins];
    int count[kBins];
    unsigned used;
};

Aabb toAabb(__m128 lo, __m128 hi) {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    return Aabb{Vec3(l[0], l[1], l[2]), Vec3(h[0], h[1], h[2])};
}

// Aabb::extend (lo = p < lo ? p : lo, hi = hi < p ? p : hi) over SSE: minps(a, b) is a < b ? a : b.
inline void extendBox(__m128& lo, __m128& hi, __m128 plo, __m128 phi) {
    lo = _mm_min_ps(plo, lo);
    hi = _mm_max_ps(phi, hi);
}

}  // namespace

// Builds the subtree over items[begin, end) into `nodes` in preorder (the left child follows its
// parent; an inner node's `first` is its right child) and returns the subtree's depth. `bounds`
// and `centerBounds` are those of the items, known from the parent's bins (null at the root).
// Large subtrees build their right half on a thread of its own (spawnLevels deep) into a vector
// of their own, spliced in after the left half: the same tree, node for node, as one thread
// builds, and the same as the one-pass-per-axis builder before it (the same bins, the same
// candidates in the same order, the same std::partition).
int Bvh::buildNode(BuildItem* items, std::vector<BvhNode>& nodes, std::uint32_t begin,
                   std::uint32_t end, int depth, int spawnLevels, const Aabb* knownBounds,
                   const Aabb* knownCenterBounds) {
    const std::uint32_t self = std::uint32_t(nodes.size());
    nodes.emplace_back();
    Aabb bounds, centerBounds;
    if (knownBounds) {
        bounds = *knownBounds;
        centerBounds = *knownCenterBounds;
    } else {
        for (std::uint32_t i = begin; i < end; ++i) {
            bounds.extend(items[i].box);
            centerBounds.extend(items[i].center);
        }
    }
    nodes[self].bounds = bounds;
    const std::uint32_t n = end - begin;

    auto makeLeaf = [&] {
        nodes[self].first = begin;
        nodes[self].count = std::uint16_t(n);
        return depth;
    };
    if (n <= 1 || depth >= kMaxDepth) return makeLeaf();

    // Binned SAH: kBins-1 split planes on each axis of the centroid bounds, the three axes binned
    // in one pass over the items.
    const Vec3 extent = centerBounds.extent();
    alignas(16) float scaleLanes[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    alignas(16) float originLanes[4] = {centerBounds.lo.x, centerBounds.lo.y, centerBounds.lo.z,
                                        0.0f};
    for (int axis = 0; axis < 3; ++axis)
        if (extent[axis] > 0.0f) scaleLanes[axis] = float(kBins) / extent[axis];
    const __m128 scale = _mm_load_ps(scaleLanes), origin = _mm_load_ps(originLanes);
    AxisBins bins[3];
    for (AxisBins& b : bins) b.used = 0;
    for (std::uint32_t i = begin; i < end; ++i) {
        const BuildItem& it = items[i];
        // lo.xyz hi.x | hi.xyz center.x | center.xyz index: the fourth lanes are never read.
        const __m128 lo = _mm_loadu_ps(&it.box.lo.x), hi = _mm_loadu_ps(&it.box.hi.x);
        const __m128 c = _mm_loadu_ps(&it.center.x);
        alignas(16) std::int32_t bin[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(bin),
                        _mm_cvttps_epi32(_mm_mul_ps(_mm_sub_ps(c, origin), scale)));
        for (int axis = 0; axis < 3; ++axis) {
            // Clamped at both ends: a centroid that the scale turns to NaN or past the int range
            // (a subnormal or overflowing extent, from a model's extreme coordinates) converts
            // to INT_MIN.
            const int b = std::clamp(bin[axis], 0, kBins - 1);
            AxisBins& ab = bins[axis];
            if (ab.used >> b & 1u) {
                extendBox(ab.lo[b], ab.hi[b], lo, hi);
                extendBox(ab.centerLo[b], ab.centerHi[b], c, c);
                ++ab.count[b];
            } else {
                ab.used |= 1u << b;
                ab.lo[b] = lo;
                ab.hi[b] = hi;
                ab.centerLo[b] = ab.centerHi[b] = c;
                ab.count[b] = 1;
            }
        }
    }
    // The sweeps visit the used bins only: an empty bin changes neither side's box nor count, so
    // a split after it costs what the split before it does, and the strict < keeps the first.
    float bestCost = kInfinity;
    int bestAxis = -1, bestSplit = 0;
    for (int axis = 0; axis < 3; ++axis) {
        if (!(extent[axis] > 0.0f)) continue;
        const AxisBins& ab = bins[axis];
        int used[kBins], m = 0;
        for (unsigned bits = ab.used; bits; bits &= bits - 1) used[m++] = __builtin_ctz(bits);
        float rightArea[kBins];
        int rightCount[kBins];
        __m128 accLo = _mm_set1_ps(kInfinity), accHi = _mm_set1_ps(-kInfinity);
        int cnt = 0;
        for (int j = m - 1; j > 0; --j) {
            extendBox(accLo, accHi, ab.lo[used[j]], ab.hi[used[j]]);
            cnt += ab.count[used[j]];
            rightArea[j] = toAabb(accLo, accHi).area();
            rightCount[j] = cnt;
        }
        accLo = _mm_set1_ps(kInfinity);
        accHi = _mm_set1_ps(-kInfinity);
        cnt = 0;
        for (int j = 0; j + 1 < m; ++j) {
            extendBox(accLo, accHi, ab.lo[used[j]], ab.hi[used[j]]);
            cnt += ab.count[used[j]];
            const float cost = toAabb(accLo, accHi).area() * float(cnt) +
                               rightArea[j + 1] * float(rightCount[j + 1]);
            if (cost < bestCost) {
                bestCost = cost;
                bestAxis = axis;
                bestSplit = used[j];
            }
        }
    }
    float leafCost = kIntersectCost * float(n);
    float splitCost =
        bestAxis < 0 ? kInfinity : kTraversalCost + kIntersectCost * bestCost / bounds.area();
    if (n <= std::uint32_t(kMaxLeafSize) && leafCost <= splitCost) return makeLeaf();

    std::uint32_t mid;
    Aabb side[2], sideCenters[2];  // the children's bounds, from the bins
    const bool sidesKnown = bestAxis >= 0;
    if (sidesKnown) {
        const AxisBins& ab = bins[bestAxis];
        for (int k = 0; k < 2; ++k) {
            __m128 lo = _mm_set1_ps(kInfinity), hi = _mm_set1_ps(-kInfinity);
            __m128 clo = lo, chi = hi;
            for (int b = k ? bestSplit + 1 : 0; b < (k ? kBins : bestSplit + 1); ++b) {
                if (!(ab.used >> b & 1u)) continue;
                extendBox(lo, hi, ab.lo[b], ab.hi[b]);
                extendBox(clo, chi, ab.centerLo[b], ab.centerHi[b]);
            }
            side[k] = toAabb(lo, hi);
            sideCenters[k] = toAabb(clo, chi);
        }
        const float s = scaleLanes[bestAxis], lo = centerBounds.lo[bestAxis];
        auto* split = std::partition(items + begin, items + end, [&](const BuildItem& it) {
            return std::min(kBins - 1, int((it.center[bestAxis] - lo) * s)) <= bestSplit;
        });
        mid = std::uint32_t(split - items);
        nodes[self].axis = std::uint16_t(bestAxis);
    } else {
        // All centroids coincide: split the list in half (keeps leaves small).
        mid = begin + n / 2;
        nodes[self].axis = 0;
    }
    const Aabb* leftBounds = sidesKnown ? &side[0] : nullptr;
    const Aabb* rightBounds = sidesKnown ? &side[1] : nullptr;
    const Aabb* leftCenters = sidesKnown ? &sideCenters[0] : nullptr;
    const Aabb* rightCenters = sidesKnown ? &sideCenters[1] : nullptr;
    nodes[self].count = 0;
    constexpr std::uint32_t kSpawnItems = 1u << 14;
    if (spawnLevels > 0 && end - mid >= kSpawnItems && mid - begin >= kSpawnItems) {
        std::vector<BvhNode> right;
        right.reserve(2 * (end - mid) - 1);
        int rightDepth = 0;
        std::exception_ptr failed;
        std::thread worker([&] {
            try {
                rightDepth = buildNode(items, right, mid, end, depth + 1, spawnLevels - 1,
                                       rightBounds, rightCenters);
            } catch (...) {
                failed = std::current_exception();
            }
        });
        int leftDepth = 0;
        try {
            leftDepth = buildNode(items, nodes, begin, mid, depth + 1, spawnLevels - 1, leftBounds,
                                  leftCenters);
        } catch (...) {
            worker.join();
            throw;
        }
        worker.join();
        if (failed) std::rethrow_exception(failed);
        const std::uint32_t offset = std::uint32_t(nodes.size());
        for (BvhNode& r : right)
            if (r.count == 0) r.first += offset;
        nodes.insert(nodes.end(), right.begin(), right.end());
        nodes[self].first = offset;
        return std::max(leftDepth, rightDepth);
    }
    const int leftDepth =
        buildNode(items, nodes, begin, mid, depth + 1, spawnLevels, leftBounds, leftCenters);
    nodes[self].first = std::uint32_t(nodes.size());
    const int rightDepth =
        buildNode(items, nodes, mid, end, depth + 1, spawnLevels, rightBounds, rightCenters);
    return std::max(leftDepth, rightDepth);
}

}  // namespace paprsek
