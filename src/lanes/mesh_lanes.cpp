// The mesh packet kernels (lanes/mesh_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/mesh_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"
#include "lanes/packet_ops-inl.h"

#include <algorithm>
#include <limits>

#include "geometry/hit.h"
#include "geometry/mesh.h"
#include "lanes/mesh_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;
using DI = hn::RebindToSigned<D>;
using ops::bitsOf;
using ops::groupBits;
using ops::Inverse;
using ops::inverseOf;
using ops::slabMask;

// Leaf slot s of the mesh against one SIMD group of lanes (from lane g) with ends tMax:
// intersectTriangle's operations lane by lane (glm's cross x.y y.z - y.y x.z, ..., its dot
// (x + y) + z, its tests as ordered comparisons, so NaN fails them as it fails the scalar ones).
// Returns the lanes that hit, with their distance and barycentrics.
struct TriangleLanes {
    V t, u, v;
    hn::Mask<D> hit;
};
HWY_INLINE TriangleLanes triangleLanes(const MeshData::LeafTriangles& L, std::uint32_t s,
                                       const ShadowPacket& p, const float* tMax, size_t g) {
    const D d;
    const V p0x = hn::Set(d, L.p0[0][s]), p0y = hn::Set(d, L.p0[1][s]),
            p0z = hn::Set(d, L.p0[2][s]);
    const V e1x = hn::Set(d, L.e1[0][s]), e1y = hn::Set(d, L.e1[1][s]),
            e1z = hn::Set(d, L.e1[2][s]);
    const V e2x = hn::Set(d, L.e2[0][s]), e2y = hn::Set(d, L.e2[1][s]),
            e2z = hn::Set(d, L.e2[2][s]);
    const V dx = hn::LoadU(d, p.dx + g), dy = hn::LoadU(d, p.dy + g), dz = hn::LoadU(d, p.dz + g);
    // pv = cross(d, e2)
    const V pvx = hn::Sub(hn::Mul(dy, e2z), hn::Mul(e2y, dz));
    const V pvy = hn::Sub(hn::Mul(dz, e2x), hn::Mul(e2z, dx));
    const V pvz = hn::Sub(hn::Mul(dx, e2y), hn::Mul(e2x, dy));
    const V det = ops::dot3(e1x, e1y, e1z, pvx, pvy, pvz);
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    auto ok = hn::And(hn::Ne(det, zero), hn::Lt(hn::Abs(det), hn::Set(d, kInfinity)));
    const V inv = hn::Div(one, det);
    // tv = origin - p0
    const V tvx = hn::Sub(hn::LoadU(d, p.ox + g), p0x);
    const V tvy = hn::Sub(hn::LoadU(d, p.oy + g), p0y);
    const V tvz = hn::Sub(hn::LoadU(d, p.oz + g), p0z);
    const V u = hn::Mul(ops::dot3(tvx, tvy, tvz, pvx, pvy, pvz), inv);
    ok = hn::AndNot(hn::Or(hn::Lt(u, zero), hn::Gt(u, one)), ok);
    // qv = cross(tv, e1)
    const V qvx = hn::Sub(hn::Mul(tvy, e1z), hn::Mul(e1y, tvz));
    const V qvy = hn::Sub(hn::Mul(tvz, e1x), hn::Mul(e1z, tvx));
    const V qvz = hn::Sub(hn::Mul(tvx, e1y), hn::Mul(e1x, tvy));
    const V v = hn::Mul(ops::dot3(dx, dy, dz, qvx, qvy, qvz), inv);
    ok = hn::AndNot(hn::Or(hn::Lt(v, zero), hn::Gt(hn::Add(u, v), one)), ok);
    const V t = hn::Mul(ops::dot3(e2x, e2y, e2z, qvx, qvy, qvz), inv);
    ok = hn::And(ok, hn::And(hn::Gt(t, zero), hn::Lt(t, hn::LoadU(d, tMax + g))));
    return TriangleLanes{t, u, v, ok};
}

HWY_INLINE std::uint32_t boxLanes(const Bvh4Node& n, int c, const ShadowPacket& p, const Inverse& l,
                                  const float* tMax, std::uint32_t mask, float& enter,
                                  bool wantEnter, float* nearOut = nullptr) {
    const float lo[3] = {n.lo[0][c], n.lo[1][c], n.lo[2][c]};
    const float hi[3] = {n.hi[0][c], n.hi[1][c], n.hi[2][c]};
    return wantEnter ? slabMask<true>(lo, hi, p, l, tMax, mask, enter, nearOut)
                     : slabMask<false>(lo, hi, p, l, tMax, mask, enter, nearOut);
}

// A leaf's stack entry: its slots, the lanes in it, the least entry of those lanes (the walk's
// order and culling) and where its box is (child `slot` of wide node `parent`).
struct LeafEntry {
    std::uint32_t child, count, mask;
    float enter;
    std::uint32_t parent, slot;
};

// The lanes' entry distances of the leaf's box (hitsBoxes4's tNear, as Bvh::traverseLeaves
// hands the single ray's to intersectMesh): a triangle's hit before it is not taken there.
HWY_INLINE void leafNear(const std::vector<Bvh4Node>& nodes, const LeafEntry& e,
                         const ShadowPacket& p, const Inverse& l, const float* tMax, float* near) {
    float unused;
    boxLanes(nodes[e.parent], int(e.slot), p, l, tMax, e.mask, unused, false, near);
}

// At most this many lanes left in a node, each walks the rest of its subtree alone: one ray
// meets a node's four boxes in one SSE test (hitsBoxes4) where the packet tests each box over
// all its lanes, and deep in a fine mesh most packets are down to one lane (on a million-
// triangle terrain more than half the node visits). The answer is the same either way: a lane's
// hit does not depend on the order its leaves come in (kMeshBoxSlack).
constexpr int kAloneLanes = 2;

// Lane k alone through the subtree of wide node `root` (closestInMesh: the single ray's walk
// and rule), from and back into its state in the packet's closest-hit walk: its triangles' end
// tTest, its boxes' end tMax, its best hit (out) and slot.
HWY_INLINE void closestAlone(const MeshData& m, std::uint32_t root, const ShadowPacket& p, int k,
                             float* tTest, float* tMax, MeshLaneHits& out, std::int32_t* slot,
                             std::uint32_t& found, TestCounter& counter) {
    MeshClosest c;
    c.t = out.t[k];
    c.b1 = out.b1[k];
    c.b2 = out.b2[k];
    c.slot = found >> k & 1u ? std::uint32_t(slot[k]) : MeshClosest::kNone;
    c.testMax = tTest[k];
    c.boxMax = tMax[k];
    closestInMesh(m, root, p.ray(k), Interval{0.0f, p.tMax[k]}, c, counter);
    if (c.slot == MeshClosest::kNone) return;
    out.t[k] = c.t;
    out.b1[k] = c.b1;
    out.b2[k] = c.b2;
    slot[k] = std::int32_t(c.slot);
    tTest[k] = c.testMax;
    tMax[k] = c.boxMax;
    found |= 1u << k;
}

}  // namespace

std::uint32_t OccludedMeshLanes(const MeshData& m, const ShadowPacket& p, std::uint32_t active,
                                TestCounter& counter) {
    const std::vector<Bvh4Node>& nodes = m.bvh.wideNodes();
    if (nodes.empty() || !active) return 0;
    const D d;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = groupBits(N);
    const Inverse l = inverseOf(p);
    LeafEntry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    std::uint32_t done = 0;
    alignas(64) float near[kShadowLanes];
    LeafEntry cur{0, 0, active, 0.0f, 0, 0};
    for (;;) {
        const std::uint32_t mask = cur.mask & ~done;
        if (mask) {
            if (cur.count > 0) {
                leafNear(nodes, cur, p, l, p.tMax, near);
                for (std::uint32_t s = cur.child; s < cur.child + cur.count; ++s) {
                    const std::uint32_t live = mask & ~done;
                    if (!live) break;
                    counter.tests += std::uint64_t(__builtin_popcount(live));
                    for (size_t g = 0; g < size_t(kShadowLanes); g += N) {
                        const std::uint32_t want = (live >> g) & group;
                        if (!want) continue;
                        const TriangleLanes h = triangleLanes(m.leaf, s, p, p.tMax, g);
                        const auto after = hn::Not(hn::Lt(hn::Mul(h.t, hn::Set(d, kMeshBoxSlack)),
                                                          hn::LoadU(d, near + g)));
                        done |= (bitsOf(d, hn::And(h.hit, after)) & want) << g;
                    }
                }
                if (done == active) return done;
            } else if (__builtin_popcount(mask) <= kAloneLanes) {
                for (std::uint32_t m2 = mask; m2; m2 &= m2 - 1) {
                    const int k = __builtin_ctz(m2);
                    if (occludedInMesh(m, cur.child, p.ray(k), Interval{0.0f, p.tMax[k]}, counter))
                        done |= 1u << k;
                }
                if (done == active) return done;
            } else {
                const Bvh4Node& n = nodes[cur.child];
                for (int c = 0; c < 4; ++c) {
                    if (!(n.used >> c & 1u)) continue;
                    float unused;
                    const std::uint32_t mc = boxLanes(n, c, p, l, p.tMax, mask, unused, false);
                    if (mc)
                        stack[top++] = LeafEntry{n.child[c], n.count[c], mc,
                                                 0.0f,       cur.child,  std::uint32_t(c)};
                }
            }
        }
        if (top == 0) return done;
        cur = stack[--top];
    }
}

std::uint32_t ClosestMeshLanes(const MeshData& m, const ShadowPacket& p, std::uint32_t active,
                               MeshLaneHits& out, TestCounter& counter) {
    const std::vector<Bvh4Node>& nodes = m.bvh.wideNodes();
    if (nodes.empty() || !active) return 0;
    const D d;
    const DI di;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = groupBits(N);
    const Inverse l = inverseOf(p);
    // Per lane, as intersectMesh keeps them: the triangles' interval end (the float above the
    // best distance once there is one, so that a triangle as near but of a lower slot can still
    // be taken), the boxes' (the best distance widened by kMeshBoxSlack), the best distance
    // and its slot.
    alignas(64) float tTest[kShadowLanes], tMax[kShadowLanes];
    alignas(64) std::int32_t slot[kShadowLanes];
    std::copy(p.tMax, p.tMax + kShadowLanes, tTest);
    std::copy(p.tMax, p.tMax + kShadowLanes, tMax);
    const V slack = hn::Set(d, kMeshBoxSlack);
    for (int k = 0; k < kShadowLanes; ++k) {
        out.t[k] = kInfinity;
        out.b1[k] = out.b2[k] = 0.0f;
        out.triangle[k] = 0;
        slot[k] = std::numeric_limits<std::int32_t>::max();
    }
    std::uint32_t found = 0, reachFound = ~0u;  // (reach is computed after the root)
    float reach = kInfinity;
    LeafEntry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    alignas(64) float near[kShadowLanes];
    LeafEntry cur{0, 0, active, 0.0f, 0, 0};
    for (;;) {
        if (cur.count > 0) {
            leafNear(nodes, cur, p, l, tMax, near);
            counter.tests += std::uint64_t(__builtin_popcount(cur.mask)) * cur.count;
            for (size_t g = 0; g < size_t(kShadowLanes); g += N) {
                const std::uint32_t want = (cur.mask >> g) & group;
                if (!want) continue;
                const auto lanes = ops::maskOf(d, want, 0);
                const V enterLeaf = hn::LoadU(d, near + g);
                for (std::uint32_t s = cur.child; s < cur.child + cur.count; ++s) {
                    const TriangleLanes h = triangleLanes(m.leaf, s, p, tTest, g);
                    // Nearer, or as near (tTest lets those in) and of a lower slot.
                    const V best = hn::LoadU(d, out.t + g);
                    const auto si = hn::Set(di, std::int32_t(s));
                    const auto lower = hn::RebindMask(d, hn::Lt(si, hn::LoadU(di, slot + g)));
                    const auto take =
                        hn::And(hn::And(hn::And(h.hit, lanes),
                                        hn::Not(hn::Lt(hn::Mul(h.t, slack), enterLeaf))),
                                hn::Or(hn::Lt(h.t, best), lower));
                    if (hn::AllFalse(d, take)) continue;
                    hn::StoreU(hn::IfThenElse(take, h.t, best), d, out.t + g);
                    hn::StoreU(hn::IfThenElse(take, h.u, hn::LoadU(d, out.b1 + g)), d, out.b1 + g);
                    hn::StoreU(hn::IfThenElse(take, h.v, hn::LoadU(d, out.b2 + g)), d, out.b2 + g);
                    const auto takeI = hn::RebindMask(di, take);
                    hn::StoreU(hn::IfThenElse(takeI, si, hn::LoadU(di, slot + g)), di, slot + g);
                    // The float above a positive distance: its bits plus one.
                    const V above =
                        hn::BitCast(d, hn::Add(hn::BitCast(di, h.t), hn::Set(di, std::int32_t(1))));
                    hn::StoreU(hn::IfThenElse(take, above, hn::LoadU(d, tTest + g)), d, tTest + g);
                    const V boxes = hn::Min(hn::LoadU(d, p.tMax + g), hn::Mul(h.t, slack));
                    hn::StoreU(hn::IfThenElse(take, boxes, hn::LoadU(d, tMax + g)), d, tMax + g);
                    found |= bitsOf(d, take) << g;
                }
            }
        } else if (__builtin_popcount(cur.mask) <= kAloneLanes) {
            for (std::uint32_t m2 = cur.mask; m2; m2 &= m2 - 1)
                closestAlone(m, cur.child, p, __builtin_ctz(m2), tTest, tMax, out, slot, found,
                             counter);
        } else {
            const Bvh4Node& n = nodes[cur.child];
            LeafEntry children[4];
            int hitCount = 0;
            for (int c = 0; c < 4; ++c) {
                if (!(n.used >> c & 1u)) continue;
                float enter;
                const std::uint32_t mc = boxLanes(n, c, p, l, tMax, cur.mask, enter, true);
                if (!mc) continue;
                // Nearest first: kept sorted by entry distance, farthest at the front.
                int j = hitCount++;
                for (; j > 0 && children[j - 1].enter < enter; --j) children[j] = children[j - 1];
                children[j] =
                    LeafEntry{n.child[c], n.count[c], mc, enter, cur.child, std::uint32_t(c)};
            }
            for (int j = 0; j < hitCount; ++j) stack[top++] = children[j];
        }
        // Entries that every lane's closest hit since has passed are skipped: those entered
        // beyond the farthest end of the packet's intervals (recomputed after a leaf takes a hit).
        if (found != reachFound) {
            reachFound = found;
            V most = hn::Zero(d);
            for (size_t g = 0; g < size_t(kShadowLanes); g += N)
                most = hn::Max(
                    most, hn::IfThenElseZero(ops::maskOf(d, active, g), hn::LoadU(d, tMax + g)));
            reach = hn::GetLane(hn::MaxOfLanes(d, most));
        }
        for (;;) {
            if (top == 0) {
                const std::vector<std::uint32_t>& order = m.bvh.indices();
                for (std::uint32_t f = found; f; f &= f - 1) {
                    const int k = __builtin_ctz(f);
                    out.triangle[k] = order[std::uint32_t(slot[k])];
                }
                return found;
            }
            cur = stack[--top];
            if (!(cur.enter > reach)) break;
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(OccludedMeshLanes);
HWY_EXPORT(ClosestMeshLanes);

std::uint32_t occludedMeshLanes(const MeshData& mesh, const ShadowPacket& packet,
                                std::uint32_t lanes, TestCounter& counter) {
    return HWY_DYNAMIC_DISPATCH(OccludedMeshLanes)(mesh, packet, lanes, counter);
}

std::uint32_t closestMeshLanes(const MeshData& mesh, const ShadowPacket& packet,
                               std::uint32_t lanes, MeshLaneHits& hits, TestCounter& counter) {
    return HWY_DYNAMIC_DISPATCH(ClosestMeshLanes)(mesh, packet, lanes, hits, counter);
}

}  // namespace paprsek
#endif  // HWY_ONCE
