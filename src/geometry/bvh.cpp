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
        for (std::size_t i = from; i < to; ++i) {
            const Aabb b = boxes[i].padded();
            items[i] = BuildItem{b.lo, std::uint32_t(i), b.hi, 0};
        }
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
        root.reserved = 0;
        wide_.assign(1, root);
        return;
    }
    // A large tree's top kDeferDepth wide levels are collapsed here; the subtrees below them are
    // counted, then collapsed on every core straight into their place after the top, in the
    // order a preorder walk meets them: the same nodes whatever the number of cores, and each
    // page of wide_ first touched by the core that fills it (no copy, no growing vector).
    constexpr int kDeferDepth = 3;
    constexpr std::size_t kDeferNodes = std::size_t(1) << 15;
    if (nodes_.size() < kDeferNodes) {
        wide_.resize(wideCount(0));
        std::vector<Deferred> none;
        std::uint32_t next = 0;
        collapse(0, wide_.data(), next, -1, none);
        return;
    }
    Bvh4Node top[1 + 4 + 16];  // the most kDeferDepth levels hold
    std::vector<Deferred> deferred;
    std::uint32_t topCount = 0;
    collapse(0, top, topCount, kDeferDepth, deferred);
    std::vector<std::uint32_t> offset(deferred.size() + 1);
    ThreadPool pool(cores);
    pool.run(deferred.size(),
             [&](std::size_t t, unsigned) { offset[t + 1] = wideCount(deferred[t].node); });
    offset[0] = topCount;
    for (std::size_t t = 0; t < deferred.size(); ++t) offset[t + 1] += offset[t];
    wide_.reserve(offset.back());
    adviseHugePages(wide_);
    wide_.resize(offset.back());  // no bytes written: Bvh4Node's constructor is empty
    std::copy(top, top + topCount, wide_.begin());
    for (std::size_t t = 0; t < deferred.size(); ++t)
        wide_[deferred[t].wide].child[deferred[t].slot] = offset[t];
    pool.run(deferred.size(), [&](std::size_t t, unsigned) {
        std::vector<Deferred> none;
        std::uint32_t next = offset[t];
        collapse(deferred[t].node, wide_.data(), next, -1, none);
    });
}

// The children of the wide node made of inner node `node`: the binary tree's largest inner
// children pulled up (each replaced by its two) until four. Returns how many.
int Bvh::wideChildren(std::uint32_t node, std::uint32_t kids[4]) const {
    // Each child's area read once (a leaf's below any area, so never pulled up).
    float area[4];
    auto set = [&](int i, std::uint32_t child) {
        kids[i] = child;
        const BvhNode& b = nodes_[child];
        area[i] = b.count == 0 ? b.bounds.area() : -2.0f;
    };
    set(0, node + 1);
    set(1, nodes_[node].first);
    int n = 2;
    while (n < 4) {
        int best = -1;
        float bestArea = -1.0f;
        for (int i = 0; i < n; ++i) {
            if (area[i] > bestArea) {
                bestArea = area[i];
                best = i;
            }
        }
        if (best < 0) break;
        const std::uint32_t inner = kids[best];
        set(best, inner + 1);
        set(n++, nodes_[inner].first);
    }
    return n;
}

// How many wide nodes collapse() makes of the subtree at inner node `node`.
std::uint32_t Bvh::wideCount(std::uint32_t node) const {
    std::uint32_t kids[4];
    const int n = wideChildren(node, kids);
    std::uint32_t count = 1;
    for (int c = 0; c < n; ++c)
        if (nodes_[kids[c]].count == 0) count += wideCount(kids[c]);
    return count;
}

// Collapses the binary subtree at inner node `node` into wide nodes written from out[next] on
// in preorder, returning the wide node's index. An inner child met at wide depth `deferAt` is
// left to the caller: its slot noted in `deferred`, in the order a preorder walk meets it.
std::uint32_t Bvh::collapse(std::uint32_t node, Bvh4Node* out, std::uint32_t& next, int deferAt,
                            std::vector<Deferred>& deferred) const {
    std::uint32_t kids[4];
    const int n = wideChildren(node, kids);
    const std::uint32_t self = next++;
    Bvh4Node& w = out[self];
    w.used = (1u << n) - 1u;
    w.reserved = 0;
    for (int c = 0; c < 4; ++c) {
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
            w.child[c] = collapse(kids[c], out, next, deferAt - 1, deferred);
            w.count[c] = 0;
        }
    }
    return self;
}

namespace {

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

// A box per bin, as SSE registers (x, y, z and a lane that is not read), cleared to empty boxes:
// a bin's first item then costs what any other does, where a test for it was a branch
// mispredicted at every small node.
struct BoxBins {
    __m128 lo[kBins], hi[kBins];
    void clear() {
        for (int b = 0; b < kBins; ++b) {
            lo[b] = _mm_set1_ps(kInfinity);
            hi[b] = _mm_set1_ps(-kInfinity);
        }
    }
    void merge(int b, const BoxBins& o) { extendBox(lo[b], hi[b], o.lo[b], o.hi[b]); }
    // The union of the bins in `bits`.
    Aabb unionOf(unsigned bits) const {
        __m128 l = _mm_set1_ps(kInfinity), h = _mm_set1_ps(-kInfinity);
        for (; bits; bits &= bits - 1) {
            const int b = __builtin_ctz(bits);
            extendBox(l, h, lo[b], hi[b]);
        }
        return toAabb(l, h);
    }
};

// The boxes binned along one axis, their counts, and a bit per bin in use. The children's
// centroid bounds come from CenterBins where a node bins one axis (the bins are then those of
// the split), else from the partition, which sees every item on its way to its side.
struct AxisBins : BoxBins {
    int count[kBins];
    unsigned used;
    void clear() {
        BoxBins::clear();
        used = 0;
        for (int b = 0; b < kBins; ++b) count[b] = 0;
    }
};

// The centroids' bounds of each bin along the one axis a large node bins.
using CenterBins = BoxBins;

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

// An item's corners in registers, their fourth lanes (the index's bits, a zero) cleared so that
// no arithmetic meets them, and lo + hi, the centroid the builder bins.
struct ItemLoad {
    __m128 lo, hi, center2;
    template <class Item>
    explicit ItemLoad(const Item& it) {
        const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
        lo = _mm_and_ps(_mm_load_ps(&it.lo.x), xyz);
        hi = _mm_load_ps(&it.hi.x);
        center2 = _mm_add_ps(lo, hi);
    }
};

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
    bool centersKnown = false;  // the sides' centroid bounds, where the bins kept them
    Aabb centers[2];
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
    for (int axis = axisFrom; axis < axisTo; ++axis) bins[axis].clear();
    CenterBins centers[2];
    bool oneAxis = false;
    if (axisTo == axisFrom + 1) {
        // One axis: each item's bin by scalar arithmetic (the operations of ItemBins' lane), and
        // the items binned alternately into two sets, merged after, so that neighbours falling
        // in one bin do not wait on each other's stores. min, max and sums do not care in which
        // order they meet the items: the same bins.
        const int axis = axisFrom;
        const float o = frame.origin[axis], s = frame.scale[axis];
        auto binOf = [&](const BuildItem& it) {
            const int b = _mm_cvttss_si32(_mm_set_ss((it.lo[axis] + it.hi[axis] - o) * s));
            return std::clamp(b, 0, kBins - 1);
        };
        AxisBins& even = bins[axis];
        AxisBins odd;
        odd.clear();
        centers[0].clear();
        centers[1].clear();
        unsigned used = 0;
        auto add = [&](AxisBins& ab, CenterBins& cb, const BuildItem& item) {
            const int b = binOf(item);
            const ItemLoad it(item);
            used |= 1u << b;
            extendBox(ab.lo[b], ab.hi[b], it.lo, it.hi);
            extendBox(cb.lo[b], cb.hi[b], it.center2, it.center2);
            ++ab.count[b];
        };
        std::uint32_t i = 0;
        for (; i + 1 < n; i += 2) {
            add(even, centers[0], items[i]);
            add(odd, centers[1], items[i + 1]);
        }
        if (i < n) add(even, centers[0], items[i]);
        for (unsigned bits = used; bits; bits &= bits - 1) {
            const int b = __builtin_ctz(bits);
            even.merge(b, odd);
            centers[0].merge(b, centers[1]);
            even.count[b] += odd.count[b];
        }
        even.used = used;
        oneAxis = true;
    } else {
        for (std::uint32_t i = 0; i < n; ++i) {
            const ItemLoad it(items[i]);
            const ItemBins bin(it.center2, origin, scale);
            for (int axis = 0; axis < 3; ++axis) {
                const int b = bin.axis[axis];
                AxisBins& ab = bins[axis];
                ab.used |= 1u << b;
                extendBox(ab.lo[b], ab.hi[b], it.lo, it.hi);
                ++ab.count[b];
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
            const unsigned side = ab.used & (k ? ~leftBins : leftBins);
            best.side[k] = ab.unionOf(side);
            if (oneAxis) best.centers[k] = centers[0].unionOf(side);
        }
        best.centersKnown = oneAxis;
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
    const ItemBins bin[2] = {ItemBins(ItemLoad(items[begin]).center2, origin, scale),
                             ItemBins(ItemLoad(items[begin + 1]).center2, origin, scale)};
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
    const float cost = items[begin].box().area() * 1.0f + items[begin + 1].box().area() * 1.0f;
    const float splitCost = kTraversalCost + kIntersectCost * cost / node.bounds.area();
    if (kIntersectCost * 2.0f <= splitCost) return leaf();
    // std::partition of the pair: the item of the lower bin first.
    if (bin[0].axis[axis] > bin[1].axis[axis]) std::iter_swap(items + begin, items + begin + 1);
    node.axis = std::uint16_t(axis);
    node.count = 0;
    node.first = self + 2;
    for (int k = 0; k < 2; ++k) {
        BvhNode child;
        child.bounds = items[begin + k].box();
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
            bounds.extend(items[i].box());
            centerBounds.extend(items[i].center2());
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
            return std::min(kBins - 1, int((it.lo[bestAxis] + it.hi[bestAxis] - lo) * s)) <=
                   bestSplit;
        };
        // A branch-free partition (each item swapped with the first of the right side, which
        // moves on when the item belongs left): whether an item goes left is a coin toss the
        // branch predictor loses half the time, at every level. Where the bins did not keep the
        // sides' centroid bounds (small nodes, binned on three axes), they are kept on the way,
        // the other side's lanes left as they were by a mask.
        BuildItem* first = items + begin;
        auto swapIn = [&](BuildItem* it, bool goesLeft) {
            const BuildItem moved = *it;
            *it = *first;
            *first = moved;
            first += goesLeft;
        };
        if (best.centersKnown) {
            for (BuildItem *it = first, *stop = items + end; it != stop; ++it)
                swapIn(it, left(*it));
            sideCenters[0] = best.centers[0];
            sideCenters[1] = best.centers[1];
        } else {
            __m128 leftLo = _mm_set1_ps(kInfinity), leftHi = _mm_set1_ps(-kInfinity);
            __m128 rightLo = leftLo, rightHi = leftHi;
            for (BuildItem *it = first, *stop = items + end; it != stop; ++it) {
                const bool goesLeft = left(*it);
                const __m128 c = ItemLoad(*it).center2;
                const __m128 toLeft = _mm_castsi128_ps(_mm_set1_epi32(-int(goesLeft)));
                leftLo = select(toLeft, _mm_min_ps(c, leftLo), leftLo);
                leftHi = select(toLeft, _mm_max_ps(c, leftHi), leftHi);
                rightLo = select(toLeft, rightLo, _mm_min_ps(c, rightLo));
                rightHi = select(toLeft, rightHi, _mm_max_ps(c, rightHi));
                swapIn(it, goesLeft);
            }
            sideCenters[0] = toAabb(leftLo, leftHi);
            sideCenters[1] = toAabb(rightLo, rightHi);
        }
        mid = std::uint32_t(first - items);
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
        adviseHugePages(right);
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
