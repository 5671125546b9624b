#include "geometry/bvh.h"

#include "core/memory.h"
#include "core/thread_pool.h"

#include <algorithm>
#include <exception>
#include <thread>

namespace paprsek {

namespace {
constexpr int kBins = 16;
constexpr float kTraversalCost = 1.0f;
constexpr float kIntersectCost = 1.0f;
constexpr std::uint32_t kLongestAxisItems = 64;  // nodes this large bin one axis
}  // namespace

Bvh::Bvh(const std::vector<Aabb>& boxes, int threads) {
    if (boxes.empty()) return;
    // The builder partitions the boxes themselves (with their centres and indices), not indices
    // into them: at a million objects every pass then reads memory in order.
    std::vector<BuildItem> items;
    items.reserve(boxes.size());
    adviseHugePages(items);
    items.resize(boxes.size());
    const unsigned cores =
        threads > 0 ? unsigned(threads) : std::max(1u, std::thread::hardware_concurrency());
    auto writeItems = [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i)
            items[i] = BuildItem{boxes[i].padded(), boxes[i].center(), std::uint32_t(i)};
    };
    if (boxes.size() >= (std::size_t(1) << 16) && cores > 1) {
        // On every core (and the pages first touched there), a range each.
        ThreadPool pool(cores);
        const std::size_t n = boxes.size();
        pool.run(cores,
                 [&](std::size_t k, unsigned) { writeItems(n * k / cores, n * (k + 1) / cores); });
    } else {
        writeItems(0, boxes.size());
    }
    nodes_.reserve(2 * boxes.size() - 1);  // the most a tree of one-box leaves has
    adviseHugePages(nodes_);
    // Subtrees for twice as many threads as cores (halves are seldom even), at most 64.
    int spawnLevels = 0;
    while (cores > 1 && (1u << spawnLevels) < 2 * cores && spawnLevels < 6) ++spawnLevels;
    depth_ = buildNode(items.data(), nodes_, 0, std::uint32_t(items.size()), 1, spawnLevels,
                       nullptr, nullptr);
    indices_.resize(items.size());
    for (size_t i = 0; i < items.size(); ++i) indices_[i] = items[i].index;
    std::vector<BuildItem>().swap(items);
    makeWide(cores);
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
    makeWide(std::max(1u, std::thread::hardware_concurrency()));
    return true;
}

// The 4-wide form of the binary tree.
void Bvh::makeWide(unsigned cores) {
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
        return;
    }
    wide_.reserve(nodes_.size() / 2 + 1);
    adviseHugePages(wide_);
    // A large tree's top kDeferDepth wide levels are collapsed here; the subtrees below them are
    // collapsed on every core, each into a vector of its own, and appended in order after the
    // top: the same nodes whatever the number of cores.
    constexpr int kDeferDepth = 3;
    constexpr std::size_t kDeferNodes = std::size_t(1) << 15;
    std::vector<Deferred> deferred;
    collapse(0, wide_, nodes_.size() >= kDeferNodes ? kDeferDepth : -1, deferred);
    if (deferred.empty()) return;
    std::vector<std::vector<Bvh4Node>> parts(deferred.size());
    ThreadPool pool(cores);
    pool.run(deferred.size(), [&](std::size_t t, unsigned) {
        std::vector<Deferred> none;
        collapse(deferred[t].node, parts[t], -1, none);
    });
    for (std::size_t t = 0; t < parts.size(); ++t) {
        const std::uint32_t offset = std::uint32_t(wide_.size());
        for (Bvh4Node& w : parts[t])
            for (int c = 0; c < 4; ++c)
                if ((w.used >> c & 1u) && w.count[c] == 0) w.child[c] += offset;
        wide_.insert(wide_.end(), parts[t].begin(), parts[t].end());
        wide_[deferred[t].wide].child[deferred[t].slot] = offset;
    }
}

// Collapses the binary subtree at inner node `node` into wide nodes appended to `out` (children
// of the binary tree's largest inner nodes pulled up until four), returning the wide node's
// index in `out`. An inner child met at wide depth `deferAt` is left to the caller: its slot
// noted in `deferred`, in the order a preorder walk meets it.
std::uint32_t Bvh::collapse(std::uint32_t node, std::vector<Bvh4Node>& out, int deferAt,
                            std::vector<Deferred>& deferred) const {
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
    const std::uint32_t self = std::uint32_t(out.size());
    out.emplace_back();
    out[self].used = (1u << n) - 1u;
    for (int c = 0; c < 4; ++c) {
        Bvh4Node& w = out[self];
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
        } else if (deferAt == 1) {
            w.child[c] = w.count[c] = 0;  // set by the caller
            deferred.push_back(Deferred{self, c, kids[c]});
        } else {
            const std::uint32_t sub = collapse(kids[c], out, deferAt - 1, deferred);
            out[self].child[c] = sub;  // `out` may have moved: index again
            out[self].count[c] = 0;
        }
    }
    return self;
}

namespace {

// The boxes binned along one axis, as SSE registers (x, y, z and a lane that is not read). A bin
// is written when first used (`used` has a bit per bin), so small nodes do not pay for clearing
// 16 bins three times. The children's centroid bounds are not binned: the partition, which sees
// every item on its way to its side, keeps them in registers.
struct AxisBins {
    __m128 lo[kBins], hi[kBins];
    int count[kBins];
    unsigned used;
};

Aabb toAabb(__m128 lo, __m128 hi) {
    alignas(16) float l[4], h[4];
    _mm_store_ps(l, lo);
    _mm_store_ps(h, hi);
    return Aabb{Vec3(l[0], l[1], l[2]), Vec3(h[0], h[1], h[2])};
}

// Aabb::area of a box of registers (not empty), the same operations in the same order -- 2 *
// ((x*y + y*z) + z*x) -- without storing the box first (no faster measurably; the sweeps read
// simpler so).
inline float boxArea(__m128 lo, __m128 hi) {
    const __m128 e = _mm_sub_ps(hi, lo);
    const __m128 p = _mm_mul_ps(e, _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1)));  // xy yz zx
    const __m128 sum = _mm_add_ss(_mm_add_ss(p, _mm_shuffle_ps(p, p, 1)), _mm_movehl_ps(p, p));
    return 2.0f * _mm_cvtss_f32(sum);
}

// mask ? a : b, lane by lane (a mask lane is all ones or all zeros).
inline __m128 select(__m128 mask, __m128 a, __m128 b) {
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

// Aabb::extend (lo = p < lo ? p : lo, hi = hi < p ? p : hi) over SSE: minps(a, b) is a < b ? a : b.
inline void extendBox(__m128& lo, __m128& hi, __m128 plo, __m128 phi) {
    lo = _mm_min_ps(plo, lo);
    hi = _mm_max_ps(phi, hi);
}

// The item's bin on each axis, taken from the register, clamped at both ends: a centroid that
// the scale turns to NaN or past the int range (a subnormal or overflowing extent, from a
// model's extreme coordinates) converts to INT_MIN.
struct ItemBins {
    int axis[3];
    ItemBins(__m128 center, __m128 origin, __m128 scale) {
        const __m128i b = _mm_cvttps_epi32(_mm_mul_ps(_mm_sub_ps(center, origin), scale));
        axis[0] = std::clamp(_mm_cvtsi128_si32(b), 0, kBins - 1);
        axis[1] = std::clamp(_mm_cvtsi128_si32(_mm_shuffle_epi32(b, 1)), 0, kBins - 1);
        axis[2] = std::clamp(_mm_cvtsi128_si32(_mm_shuffle_epi32(b, 2)), 0, kBins - 1);
    }
};

}  // namespace

// Where a node's centroid bounds put the bins: kBins along each axis of non-zero extent (an axis
// of none has scale 0, every centroid in bin 0).
struct Bvh::BinFrame {
    alignas(16) float scale[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    alignas(16) float origin[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    explicit BinFrame(const Aabb& centerBounds) {
        const Vec3 extent = centerBounds.extent();
        for (int axis = 0; axis < 3; ++axis) {
            origin[axis] = centerBounds.lo[axis];
            if (extent[axis] > 0.0f) scale[axis] = float(kBins) / extent[axis];
        }
    }
};

// The best split a node's bins offer: the axis (-1: none), the last bin of the left side, its
// cost (area x count, both sides) and the sides' boxes.
struct Bvh::SahSplit {
    float cost = kInfinity;
    int axis = -1, bin = 0;
    Aabb side[2];
};

// The binned SAH over n items: the axes binned in one pass, then each axis swept over its used
// bins. The sweeps visit the used bins only: an empty bin changes neither side's box nor
// count, so a split after it costs what the split before it does, and the strict < keeps the
// first.
Bvh::SahSplit Bvh::binnedSplit(const BuildItem* items, std::uint32_t n, const BinFrame& frame,
                               const Vec3& extent) {
    const __m128 scale = _mm_load_ps(frame.scale), origin = _mm_load_ps(frame.origin);
    // A large node is binned along the longest axis of its centroids only (a third of the
    // binning, which is most of a large build's time); its best split lies along that axis
    // almost always (a million random spheres: the tree's SAH cost 0.12% higher). Small nodes,
    // whose binning costs little, try all three.
    int axisFrom = 0, axisTo = 3;
    if (n >= kLongestAxisItems) {
        axisFrom = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
        axisTo = axisFrom + 1;
    }
    AxisBins bins[3];
    for (AxisBins& b : bins) b.used = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const BuildItem& it = items[i];
        // lo.xyz hi.x | hi.xyz center.x | center.xyz index: the fourth lanes are never read.
        const __m128 lo = _mm_loadu_ps(&it.box.lo.x), hi = _mm_loadu_ps(&it.box.hi.x);
        const ItemBins bin(_mm_loadu_ps(&it.center.x), origin, scale);
        for (int axis = axisFrom; axis < axisTo; ++axis) {
            const int b = bin.axis[axis];
            AxisBins& ab = bins[axis];
            if (ab.used >> b & 1u) {
                extendBox(ab.lo[b], ab.hi[b], lo, hi);
                ++ab.count[b];
            } else {
                ab.used |= 1u << b;
                ab.lo[b] = lo;
                ab.hi[b] = hi;
                ab.count[b] = 1;
            }
        }
    }
    SahSplit best;
    for (int axis = axisFrom; axis < axisTo; ++axis) {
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
            rightArea[j] = boxArea(accLo, accHi);
            rightCount[j] = cnt;
        }
        accLo = _mm_set1_ps(kInfinity);
        accHi = _mm_set1_ps(-kInfinity);
        cnt = 0;
        for (int j = 0; j + 1 < m; ++j) {
            extendBox(accLo, accHi, ab.lo[used[j]], ab.hi[used[j]]);
            cnt += ab.count[used[j]];
            const float cost =
                boxArea(accLo, accHi) * float(cnt) + rightArea[j + 1] * float(rightCount[j + 1]);
            if (cost < best.cost) {
                best.cost = cost;
                best.axis = axis;
                best.bin = used[j];
            }
        }
    }
    if (best.axis >= 0) {
        const AxisBins& ab = bins[best.axis];
        const unsigned leftBins = (2u << best.bin) - 1u;
        for (int k = 0; k < 2; ++k) {
            __m128 lo = _mm_set1_ps(kInfinity), hi = _mm_set1_ps(-kInfinity);
            for (unsigned bits = ab.used & (k ? ~leftBins : leftBins); bits; bits &= bits - 1) {
                const int b = __builtin_ctz(bits);
                extendBox(lo, hi, ab.lo[b], ab.hi[b]);
            }
            best.side[k] = toAabb(lo, hi);
        }
    }
    return best;
}

// The general path's result for two items, without its bins (a third of a large tree's inner
// nodes hold two). Each axis along which the items' centroids fall in different bins (0 and the
// last, unless the scale overflows) offers the one split of a pair, at the same cost
// (area + area, whichever item is first); the strict < of the sweeps keeps the first such axis.
int Bvh::buildPair(BuildItem* items, std::vector<BvhNode>& nodes, std::uint32_t self,
                   std::uint32_t begin, int depth, const Aabb& centerBounds) {
    const BinFrame frame(centerBounds);
    const __m128 scale = _mm_load_ps(frame.scale), origin = _mm_load_ps(frame.origin);
    const ItemBins bin[2] = {ItemBins(_mm_loadu_ps(&items[begin].center.x), origin, scale),
                             ItemBins(_mm_loadu_ps(&items[begin + 1].center.x), origin, scale)};
    const Vec3 extent = centerBounds.extent();
    int axis = -1;
    for (int a = 0; a < 3 && axis < 0; ++a)
        if (extent[a] > 0.0f && bin[0].axis[a] != bin[1].axis[a]) axis = a;
    BvhNode& node = nodes[self];
    auto leaf = [&] {
        node.first = begin;
        node.count = 2;
        return depth;
    };
    if (axis < 0) return leaf();  // no split: a leaf of two (kMaxLeafSize allows it)
    const float cost = items[begin].box.area() * 1.0f + items[begin + 1].box.area() * 1.0f;
    const float splitCost = kTraversalCost + kIntersectCost * cost / node.bounds.area();
    if (kIntersectCost * 2.0f <= splitCost) return leaf();
    // std::partition of the pair: the item of the lower bin first.
    if (bin[0].axis[axis] > bin[1].axis[axis]) std::iter_swap(items + begin, items + begin + 1);
    node.axis = std::uint16_t(axis);
    node.count = 0;
    node.first = self + 2;
    for (int k = 0; k < 2; ++k) {
        BvhNode child;
        child.bounds = items[begin + k].box;
        child.first = begin + std::uint32_t(k);
        child.count = 1;
        nodes.push_back(child);
    }
    return depth + 1;
}

// Builds the subtree over items[begin, end) into `nodes` in preorder (the left child follows its
// parent; an inner node's `first` is its right child) and returns the subtree's depth. `bounds`
// and `centerBounds` are those of the items, known from the parent's bins and partition (null at
// the root). Large subtrees build their right half on a thread of its own (spawnLevels deep) into
// a vector of their own, spliced in after the left half: the same tree, node for node, as one
// thread builds (the same bins, the same candidates in the same order, the same partition).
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
    if (n == 2) return buildPair(items, nodes, self, begin, depth, centerBounds);

    // Binned SAH: kBins-1 split planes on each axis of the centroid bounds.
    const BinFrame frame(centerBounds);
    const SahSplit best = binnedSplit(items + begin, n, frame, centerBounds.extent());
    float leafCost = kIntersectCost * float(n);
    float splitCost =
        best.axis < 0 ? kInfinity : kTraversalCost + kIntersectCost * best.cost / bounds.area();
    if (n <= std::uint32_t(kMaxLeafSize) && leafCost <= splitCost) return makeLeaf();

    std::uint32_t mid;
    Aabb sideCenters[2];  // the children's centroid bounds, from the partition
    const bool sidesKnown = best.axis >= 0;
    const int bestAxis = best.axis, bestSplit = best.bin;
    if (sidesKnown) {
        const float s = frame.scale[bestAxis], lo = centerBounds.lo[bestAxis];
        auto left = [&](const BuildItem& it) {
            return std::min(kBins - 1, int((it.center[bestAxis] - lo) * s)) <= bestSplit;
        };
        // A branch-free partition (each item swapped with the first of the right side, which
        // moves on when the item belongs left): whether an item goes left is a coin toss the
        // branch predictor loses half the time, at every level. Each side's centroid bounds are
        // kept on the way, the other side's lanes left as they were by a mask.
        __m128 leftLo = _mm_set1_ps(kInfinity), leftHi = _mm_set1_ps(-kInfinity);
        __m128 rightLo = leftLo, rightHi = leftHi;
        BuildItem* first = items + begin;
        for (BuildItem *it = first, *stop = items + end; it != stop; ++it) {
            const bool goesLeft = left(*it);
            const __m128 c = _mm_loadu_ps(&it->center.x);
            const __m128 toLeft = _mm_castsi128_ps(_mm_set1_epi32(-int(goesLeft)));
            leftLo = select(toLeft, _mm_min_ps(c, leftLo), leftLo);
            leftHi = select(toLeft, _mm_max_ps(c, leftHi), leftHi);
            rightLo = select(toLeft, rightLo, _mm_min_ps(c, rightLo));
            rightHi = select(toLeft, rightHi, _mm_max_ps(c, rightHi));
            const BuildItem moved = *it;
            *it = *first;
            *first = moved;
            first += goesLeft;
        }
        mid = std::uint32_t(first - items);
        sideCenters[0] = toAabb(leftLo, leftHi);
        sideCenters[1] = toAabb(rightLo, rightHi);
        nodes[self].axis = std::uint16_t(bestAxis);
    } else {
        // All centroids coincide: split the list in half (keeps leaves small).
        mid = begin + n / 2;
        nodes[self].axis = 0;
    }
    const Aabb* leftBounds = sidesKnown ? &best.side[0] : nullptr;
    const Aabb* rightBounds = sidesKnown ? &best.side[1] : nullptr;
    const Aabb* leftCenters = sidesKnown ? &sideCenters[0] : nullptr;
    const Aabb* rightCenters = sidesKnown ? &sideCenters[1] : nullptr;
    nodes[self].count = 0;
    constexpr std::uint32_t kSpawnItems = 1u << 12;  // 10,000 boxes gain from it (performance.md)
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
