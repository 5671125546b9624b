// The primary packets' kernels (lanes/primary_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/primary_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

#include "core/object_id.h"
#include "geometry/bvh.h"
#include "geometry/shapes.h"
#include "lanes/primary_lanes.h"
#include "scene/camera.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using ops::bitsOf;

void PrimaryRayLanes(const Camera& cam, int x0, int y0, float dxOut[], float dyOut[],
                     float dzOut[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const int nx = std::min(4, cam.width - x0), ny = std::min(4, cam.height - y0);
    alignas(64) float px[kPrimaryLanes], py[kPrimaryLanes];
    for (int k = 0; k < kPrimaryLanes; ++k) {
        px[k] = float(x0 + std::min(k % 4, nx - 1)) + 0.5f;
        py[k] = float(y0 + std::min(k / 4, ny - 1)) + 0.5f;
    }
    // Camera::rayDirection's operations, then glm::normalize's v * (1 / sqrt(dot(v, v))).
    const float aspect = float(cam.width) / float(cam.height);
    const auto two = hn::Set(d, 2.0f), one = hn::Set(d, 1.0f);
    const auto w = hn::Set(d, float(cam.width)), h = hn::Set(d, float(cam.height));
    const auto tanHalf = hn::Set(d, cam.tanHalfFovY), asp = hn::Set(d, aspect);
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        const auto sx = hn::Mul(
            hn::Mul(hn::Sub(hn::Div(hn::Mul(two, hn::Load(d, px + g)), w), one), tanHalf), asp);
        const auto sy =
            hn::Mul(hn::Sub(one, hn::Div(hn::Mul(two, hn::Load(d, py + g)), h)), tanHalf);
        auto axis = [&](int a) {
            return hn::Add(
                hn::Add(hn::Set(d, cam.forward[a]), hn::Mul(sx, hn::Set(d, cam.right[a]))),
                hn::Mul(sy, hn::Set(d, cam.up[a])));
        };
        const auto vx = axis(0), vy = axis(1), vz = axis(2);
        const auto len2 = hn::Add(hn::Add(hn::Mul(vx, vx), hn::Mul(vy, vy)), hn::Mul(vz, vz));
        const auto inv = hn::Div(one, hn::Sqrt(len2));
        hn::StoreU(hn::Mul(vx, inv), d, dxOut + g);
        hn::StoreU(hn::Mul(vy, inv), d, dyOut + g);
        hn::StoreU(hn::Mul(vz, inv), d, dzOut + g);
    }
}

// intersectPlaneWorld for one group of lanes: den = dot(n, dir); a zero den misses; t = num / den.
template <class D, class V>
HWY_INLINE auto planeGroup(D d, V nx, V ny, V nz, V num, const float dx[], const float dy[],
                           const float dz[], const float tMax[], size_t g, V& t) {
    const V zero = hn::Zero(d);
    const V den =
        hn::Add(hn::Add(hn::Mul(nx, hn::LoadU(d, dx + g)), hn::Mul(ny, hn::LoadU(d, dy + g))),
                hn::Mul(nz, hn::LoadU(d, dz + g)));
    t = hn::Div(num, den);
    return hn::And(hn::Not(hn::Eq(den, zero)),
                   hn::And(hn::Gt(t, zero), hn::Lt(t, hn::LoadU(d, tMax + g))));
}

// intersectSpherePrimary for one group of lanes (the sphere's constants set once per call).
struct SphereConstants {
    float ocx, ocy, ocz, c, rr, limit;
};
template <class D, class V>
HWY_INLINE auto sphereGroup(D d, const SphereConstants& k, const float dx[], const float dy[],
                            const float dz[], const float tMax[], size_t g, V& t) {
    const V ocx = hn::Set(d, k.ocx), ocy = hn::Set(d, k.ocy), ocz = hn::Set(d, k.ocz);
    const V cc = hn::Set(d, k.c), zero = hn::Zero(d), two = hn::Set(d, 2.0f);
    const V rr = hn::Set(d, k.rr), limit = hn::Set(d, k.limit);
    const V slack = hn::Set(d, -kSphereRejectSlack);
    const V ddx = hn::LoadU(d, dx + g), ddy = hn::LoadU(d, dy + g), ddz = hn::LoadU(d, dz + g),
            tm = hn::LoadU(d, tMax + g);
    // b = dot(oc, dir), as glm sums: (x + y) + z.
    const V b = hn::Add(hn::Add(hn::Mul(ocx, ddx), hn::Mul(ocy, ddy)), hn::Mul(ocz, ddz));
    const V bb = hn::Mul(b, b);
    const V disc = hn::Sub(bb, cc);
    // Rejected where disc < -slack (b^2 + |c|).
    const auto thesisHit = hn::Not(hn::Lt(disc, hn::Mul(slack, hn::Add(bb, hn::Abs(cc)))));
    const V fx = hn::Sub(ocx, hn::Mul(b, ddx)), fy = hn::Sub(ocy, hn::Mul(b, ddy)),
            fz = hn::Sub(ocz, hn::Mul(b, ddz));
    const V ff = hn::Add(hn::Add(hn::Mul(fx, fx), hn::Mul(fy, fy)), hn::Mul(fz, fz));
    const V h = hn::Sub(rr, ff);
    const auto meets = hn::And(thesisHit, hn::Not(hn::Lt(h, zero)));
    if (hn::AllFalse(d, meets)) {
        t = zero;
        return meets;
    }
    const V s = hn::Sqrt(h);  // NaN where h < 0: those lanes are out already
    const V nb = hn::Neg(b);
    t = hn::Sub(nb, s);
    t = hn::IfThenElse(hn::Gt(t, zero), t, hn::Add(nb, s));
    const V qx = hn::Add(ocx, hn::Mul(t, ddx)), qy = hn::Add(ocy, hn::Mul(t, ddy)),
            qz = hn::Add(ocz, hn::Mul(t, ddz));
    const V qq = hn::Add(hn::Add(hn::Mul(qx, qx), hn::Mul(qy, qy)), hn::Mul(qz, qz));
    const V qd = hn::Add(hn::Add(hn::Mul(qx, ddx), hn::Mul(qy, ddy)), hn::Mul(qz, ddz));
    const V step = hn::Div(hn::Sub(qq, rr), hn::Mul(two, qd));
    t = hn::IfThenElse(hn::Le(hn::Abs(step), limit), hn::Sub(t, step), t);
    return hn::And(meets, hn::And(hn::Gt(t, zero), hn::Lt(t, tm)));
}

SphereConstants sphereConstants(const Vec3& oc, float c, float radius) {
    return SphereConstants{oc.x, oc.y, oc.z, c, radius * radius, 1e-3f * radius};
}

// The hits of one group taken into the closest-hit state as closestOver takes them: where none
// is held yet, nearer, or as near (tMax is open to the held distance) and of a lower or equal id.
template <class D, class V, class M>
HWY_INLINE void takeGroup(D d, M hit, V tv, ObjectId id, PrimaryClosest& c, size_t g) {
    const hn::RebindToSigned<D> di;
    using VI = hn::Vec<decltype(di)>;
    const V held = hn::LoadU(d, c.t + g);
    const VI object = hn::LoadU(di, reinterpret_cast<const std::int32_t*>(c.objects) + g);
    const VI idV = hn::Set(di, std::int32_t(id));  // ids fit: fewer than 2^31 objects
    const auto none = hn::RebindMask(d, hn::Eq(object, hn::Zero(di)));
    const auto lower = hn::RebindMask(d, hn::Not(hn::Lt(object, idV)));
    const auto take = hn::And(hit, hn::Or(none, hn::Or(hn::Lt(tv, held), lower)));
    if (hn::AllFalse(d, take)) return;
    hn::StoreU(hn::IfThenElse(take, tv, held), d, c.t + g);
    hn::StoreU(hn::IfThenElse(hn::RebindMask(di, take), idV, object), di,
               reinterpret_cast<std::int32_t*>(c.objects) + g);
    const V up = hn::BitCast(d, hn::Add(hn::BitCast(di, tv), hn::Set(di, 1)));  // nextUp
    hn::StoreU(hn::IfThenElse(take, up, hn::LoadU(d, c.tMax + g)), d, c.tMax + g);
}

void PrimaryClosestStart(PrimaryClosest& c, std::uint32_t active) {
    const hn::ScalableTag<float> d;
    const hn::RebindToSigned<decltype(d)> di;
    const size_t N = hn::Lanes(d);
    const auto inf = hn::Set(d, kInfinity);
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        hn::StoreU(hn::Zero(di), di, reinterpret_cast<std::int32_t*>(c.objects) + g);
        hn::StoreU(inf, d, c.t + g);
        hn::StoreU(hn::IfThenElseZero(ops::maskOf(d, active, g), inf), d, c.tMax + g);
    }
    c.meshHits = 0;
}

std::uint32_t PrimaryPlaneLanes(const Vec3& n, float numerator, const float dx[], const float dy[],
                                const float dz[], const float tMax[], float tOut[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto nx = hn::Set(d, n.x), ny = hn::Set(d, n.y), nz = hn::Set(d, n.z);
    const auto num = hn::Set(d, numerator);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        hn::Vec<decltype(d)> t;
        const auto hit = planeGroup(d, nx, ny, nz, num, dx, dy, dz, tMax, g, t);
        const std::uint32_t m = bitsOf(d, hit);
        if (!m) continue;
        hn::StoreU(t, d, tOut + g);
        out |= m << g;
    }
    return out;
}

void PrimaryPlaneTake(const Vec3& n, float numerator, const float dx[], const float dy[],
                      const float dz[], ObjectId id, PrimaryClosest& c) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto nx = hn::Set(d, n.x), ny = hn::Set(d, n.y), nz = hn::Set(d, n.z);
    const auto num = hn::Set(d, numerator);
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        hn::Vec<decltype(d)> t;
        const auto hit = planeGroup(d, nx, ny, nz, num, dx, dy, dz, c.tMax, g, t);
        takeGroup(d, hit, t, id, c, g);
    }
}

std::uint32_t PrimarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[],
                                 float tOut[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const SphereConstants k = sphereConstants(oc, c, radius);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        hn::Vec<decltype(d)> t;
        const auto hit = sphereGroup(d, k, dx, dy, dz, tMax, g, t);
        const std::uint32_t m = bitsOf(d, hit);
        if (!m) continue;
        hn::StoreU(t, d, tOut + g);
        out |= m << g;
    }
    return out;
}

void PrimarySphereTake(const Vec3& oc, float c, float radius, const float dx[], const float dy[],
                       const float dz[], ObjectId id, PrimaryClosest& closest) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const SphereConstants k = sphereConstants(oc, c, radius);
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        hn::Vec<decltype(d)> t;
        const auto hit = sphereGroup(d, k, dx, dy, dz, closest.tMax, g, t);
        takeGroup(d, hit, t, id, closest, g);
    }
}

// Packet p's farthest interval end (0 for none): what its walk culls the boxes by.
HWY_INLINE float farthestEnd(const PrimaryClosest& c) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    auto m = hn::LoadU(d, c.tMax);
    for (size_t g = N; g < size_t(kPrimaryLanes); g += N) m = hn::Max(m, hn::LoadU(d, c.tMax + g));
    return std::max(0.0f, hn::GetLane(hn::MaxOfLanes(d, m)));
}

// The packets (bits) whose farthest end reaches a box entered at squared distance `enter` from
// the eye: not (enter > reach * reach), the single packet's cull.
HWY_INLINE std::uint32_t packetsReaching(const float reach[], float enter) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto e = hn::Set(d, enter);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kTilePackets); g += N) {
        const auto r = hn::Load(d, reach + g);
        out |= bitsOf(d, hn::Not(hn::Gt(e, hn::Mul(r, r)))) << g;
    }
    return out;
}

// Packet bits of a tile's columns (bit j of `columns`) and rows (bit i of `rows`).
constexpr std::uint32_t columnPackets(std::uint32_t columns) {
    return columns * 0x1111u;
}
constexpr std::uint32_t rowPackets(std::uint32_t rows) {
    return (rows & 1u ? 0x000Fu : 0u) | (rows & 2u ? 0x00F0u : 0u) | (rows & 4u ? 0x0F00u : 0u) |
           (rows & 8u ? 0xF000u : 0u);
}

// The packets whose frustum the box [lo, hi] (relative to the eye) may meet: for each of the
// sixteen planes the box's corner farthest along its normal, outside if even that is behind it
// by more than the rounding of the sum -- the single packet's plane test, plane by plane.
HWY_INLINE std::uint32_t packetsMeeting(const PrimaryTilePlanes& pl, const float lo[3],
                                        const float hi[3]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto zero = hn::Zero(d), slackScale = hn::Set(d, -1e-5f);
    const float* n[3] = {pl.nx, pl.ny, pl.nz};
    std::uint32_t bits = 0;
    for (size_t g = 0; g < size_t(kTilePackets); g += N) {
        auto v = zero, size = zero;
        for (int a = 0; a < 3; ++a) {
            const auto na = hn::Load(d, n[a] + g);
            const auto sel = hn::IfThenElse(hn::Ge(na, zero), hn::Set(d, hi[a]), hn::Set(d, lo[a]));
            const auto term = hn::Mul(na, sel);
            v = hn::Add(v, term);
            size = hn::Add(size, hn::Abs(term));
        }
        bits |= bitsOf(d, hn::Ge(v, hn::Mul(size, slackScale))) << g;
    }
    const std::uint32_t columns = bits & (bits >> 4) & 0xFu;
    const std::uint32_t rows = (bits >> 8) & (bits >> 12) & 0xFu;
    return columnPackets(columns) & rowPackets(rows);
}

void PrimaryTileWalk(const PrimaryTileScene& s, const PrimaryTilePlanes& pl,
                     const PrimaryPacketRays rays[], std::uint32_t packets,
                     PrimaryClosest closest[], std::uint64_t tests[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    alignas(64) float reach[kTilePackets];
    for (int p = 0; p < kTilePackets; ++p)
        reach[p] = packets >> p & 1u ? farthestEnd(closest[p]) : 0.0f;
    struct Entry {
        std::uint32_t child, count, packets;
        float enter;  // the squared distance from the eye to the box
    };
    Entry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    stack[top++] = Entry{0, 0, packets, 0.0f};
    const Vec3 eye = s.eye;
    while (top > 0) {
        const Entry e = stack[--top];
        const std::uint32_t live = e.packets & packetsReaching(reach, e.enter);
        if (!live) continue;
        if (e.count > 0) {
            for (std::uint32_t i = 0; i < e.count; ++i) {
                const std::uint32_t slot = e.child + i;
                const std::uint32_t object = s.leafObjects[slot];
                const float radius = s.leafRadius[slot];
                if (radius >= 0.0f) {
                    const glm::vec4& kc = s.leafPrimary[slot];
                    const SphereConstants k = sphereConstants(Vec3(kc), kc.w, radius);
                    const ObjectId id = objectIdFromIndex(object);
                    for (std::uint32_t m = live; m; m &= m - 1) {
                        const int p = __builtin_ctz(m);
                        const PrimaryPacketRays& r = rays[p];
                        for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
                            hn::Vec<decltype(d)> t;
                            const auto hit =
                                sphereGroup(d, k, r.dx, r.dy, r.dz, closest[p].tMax, g, t);
                            takeGroup(d, hit, t, id, closest[p], g);
                        }
                        tests[p] += std::uint64_t(kPrimaryLanes);
                    }
                } else {
                    for (std::uint32_t m = live; m; m &= m - 1) {
                        const int p = __builtin_ctz(m);
                        s.other(s.context, object, rays[p], closest[p]);
                    }
                }
            }
            for (std::uint32_t m = live; m; m &= m - 1) {
                const int p = __builtin_ctz(m);
                reach[p] = farthestEnd(closest[p]);
            }
            continue;
        }
        const Bvh4Node& n = s.nodes[e.child];
        // The children, nearest last, as pushNearestLast orders a packet's.
        Entry kids[4];
        int count = 0;
        for (std::uint32_t used = n.used; used; used &= used - 1) {
            const int c = __builtin_ctz(used);
            float lo[3], hi[3], d2 = 0.0f;
            for (int a = 0; a < 3; ++a) {
                lo[a] = n.lo[a][c] - eye[a];
                hi[a] = n.hi[a][c] - eye[a];
                const float gap = std::max(std::max(lo[a], -hi[a]), 0.0f);
                d2 += gap * gap;
            }
            std::uint32_t m = live & packetsReaching(reach, d2);
            if (!m) continue;
            m &= packetsMeeting(pl, lo, hi);
            if (!m) continue;
            const Entry x{n.child[c], n.count[c], m, d2};
            int j = count++;
            while (j > 0 && kids[j - 1].enter < x.enter) {
                kids[j] = kids[j - 1];
                --j;
            }
            kids[j] = x;
        }
        // The children's data fetched ahead (at a million spheres the walk otherwise waits on
        // a node's two cache lines and a leaf's constants for a third of its time).
        for (int j = 0; j < count; ++j) {
            const Entry& k = kids[j];
            if (k.count > 0) {
                __builtin_prefetch(s.leafPrimary + k.child);
                __builtin_prefetch(s.leafRadius + k.child);
                __builtin_prefetch(s.leafObjects + k.child);
            } else {
                const char* node = reinterpret_cast<const char*>(s.nodes + k.child);
                __builtin_prefetch(node);
                __builtin_prefetch(node + 64);
            }
            stack[top++] = k;
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(PrimaryRayLanes);
HWY_EXPORT(PrimaryPlaneLanes);
HWY_EXPORT(PrimarySphereLanes);
HWY_EXPORT(PrimaryClosestStart);
HWY_EXPORT(PrimaryPlaneTake);
HWY_EXPORT(PrimarySphereTake);
HWY_EXPORT(PrimaryTileWalk);

void primaryTileWalk(const PrimaryTileScene& scene, const PrimaryTilePlanes& planes,
                     const PrimaryPacketRays rays[], std::uint32_t packets,
                     PrimaryClosest closest[], std::uint64_t tests[]) {
    HWY_DYNAMIC_DISPATCH(PrimaryTileWalk)(scene, planes, rays, packets, closest, tests);
}

void primaryClosestStart(PrimaryClosest& c, std::uint32_t active) {
    HWY_DYNAMIC_DISPATCH(PrimaryClosestStart)(c, active);
}

void primaryPlaneTake(const Vec3& n, float numerator, const float dx[], const float dy[],
                      const float dz[], ObjectId id, PrimaryClosest& c) {
    HWY_DYNAMIC_DISPATCH(PrimaryPlaneTake)(n, numerator, dx, dy, dz, id, c);
}

void primarySphereTake(const Vec3& oc, float c, float radius, const float dx[], const float dy[],
                       const float dz[], ObjectId id, PrimaryClosest& closest) {
    HWY_DYNAMIC_DISPATCH(PrimarySphereTake)(oc, c, radius, dx, dy, dz, id, closest);
}

void primaryRayLanes(const Camera& camera, int x0, int y0, float dx[], float dy[], float dz[]) {
    HWY_DYNAMIC_DISPATCH(PrimaryRayLanes)(camera, x0, y0, dx, dy, dz);
}

std::uint32_t primaryPlaneLanes(const Vec3& n, float numerator, const float dx[], const float dy[],
                                const float dz[], const float tMax[], float t[]) {
    return HWY_DYNAMIC_DISPATCH(PrimaryPlaneLanes)(n, numerator, dx, dy, dz, tMax, t);
}

std::uint32_t primarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[],
                                 float t[]) {
    return HWY_DYNAMIC_DISPATCH(PrimarySphereLanes)(oc, c, radius, dx, dy, dz, tMax, t);
}

}  // namespace paprsek
#endif  // HWY_ONCE
