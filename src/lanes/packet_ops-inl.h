// What the kernels that walk a BVH with a packet of rays (lanes/shadow_packet.cpp,
// lanes/mesh_lanes.cpp) share, compiled once per SIMD target: include this after
// <hwy/highway.h> and lanes/lane_ops-inl.h in a kernel's .cpp (the per-target include guard
// below lets foreach_target.h compile it again for each target).
#if defined(PAPRSEK_LANES_PACKET_OPS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PAPRSEK_LANES_PACKET_OPS_INL_H_
#undef PAPRSEK_LANES_PACKET_OPS_INL_H_
#else
#define PAPRSEK_LANES_PACKET_OPS_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "core/math.h"
#include "lanes/shadow_packet.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace ops {
namespace hn = hwy::HWY_NAMESPACE;

using PD = hn::ScalableTag<float>;
using PV = hn::Vec<PD>;

// a < b ? a : b and a > b ? a : b, as SSE's minps/maxps (and glm::min/max) decide them, NaN
// included: the second operand where the comparison fails. On x86 Highway's Min and Max are
// those instructions (minps, vminps: the same rule), one operation instead of two.
#if HWY_ARCH_X86 && HWY_TARGET != HWY_EMU128 && HWY_TARGET != HWY_SCALAR
HWY_INLINE PV minLike(PV a, PV b) {
    return hn::Min(a, b);
}
HWY_INLINE PV maxLike(PV a, PV b) {
    return hn::Max(a, b);
}
#else
HWY_INLINE PV minLike(PV a, PV b) {
    return hn::IfThenElse(hn::Lt(a, b), a, b);
}
HWY_INLINE PV maxLike(PV a, PV b) {
    return hn::IfThenElse(hn::Gt(a, b), a, b);
}
#endif

// The bits of one SIMD group of lanes (all of them where the group is 32 or wider).
HWY_INLINE std::uint32_t groupBits(std::size_t lanes) {
    return lanes >= 32 ? ~0u : (1u << lanes) - 1u;
}

// The reciprocal directions of a packet's rays, lane by lane (WideRay's 1 / dir).
struct Inverse {
    alignas(64) float ix[kShadowLanes], iy[kShadowLanes], iz[kShadowLanes];
};
HWY_INLINE Inverse inverseOf(const ShadowPacket& p) {
    Inverse l;
    const PD d;
    const PV one = hn::Set(d, 1.0f);
    for (std::size_t g = 0; g < std::size_t(kShadowLanes); g += hn::Lanes(d)) {
        hn::Store(hn::Div(one, hn::LoadU(d, p.dx + g)), d, l.ix + g);
        hn::Store(hn::Div(one, hn::LoadU(d, p.dy + g)), d, l.iy + g);
        hn::Store(hn::Div(one, hn::LoadU(d, p.dz + g)), d, l.iz + g);
    }
    return l;
}

// The box [boxLo, boxHi] against the lanes in `mask` over (0, tMax[k]): hitsBoxes4's slab test,
// lane by lane (the same operations in its order, NaN cases included), so a lane reaches the
// boxes its single ray reaches. kEnter: `enter` receives the least distance at which a lane that
// hits enters the box (the order and culling of the closest-hit walks). nearOut, where given,
// receives every lane's entry distance (hitsBoxes4's tNear) of the groups tested.
template <bool kEnter>
HWY_INLINE std::uint32_t slabMask(const float boxLo[3], const float boxHi[3], const ShadowPacket& p,
                                  const Inverse& l, const float* tMax, std::uint32_t mask,
                                  float& enter, float* nearOut = nullptr) {
    const PD d;
    const std::size_t N = hn::Lanes(d);
    const std::uint32_t group = groupBits(N);
    const PV widen = hn::Set(d, kBoxExitWiden);
    const PV lo[3] = {hn::Set(d, boxLo[0]), hn::Set(d, boxLo[1]), hn::Set(d, boxLo[2])};
    const PV hi[3] = {hn::Set(d, boxHi[0]), hn::Set(d, boxHi[1]), hn::Set(d, boxHi[2])};
    const float* o[3] = {p.ox, p.oy, p.oz};
    const float* inv[3] = {l.ix, l.iy, l.iz};
    std::uint32_t out = 0;
    PV least = hn::Set(d, kInfinity);
    for (std::size_t g = 0; g < std::size_t(kShadowLanes); g += N) {
        const std::uint32_t want = (mask >> g) & group;
        if (!want) continue;
        PV tNear = hn::Zero(d);  // the interval's start, 0
        PV tFar = hn::LoadU(d, tMax + g);
        for (int a = 0; a < 3; ++a) {
            const PV org = hn::LoadU(d, o[a] + g), id = hn::LoadU(d, inv[a] + g);
            const PV t0 = hn::Mul(hn::Sub(lo[a], org), id);
            const PV t1 = hn::Mul(hn::Sub(hi[a], org), id);
            const PV near = minLike(t1, t0), far = hn::Mul(maxLike(t1, t0), widen);
            tNear = maxLike(near, tNear);
            tFar = minLike(far, tFar);
        }
        if (nearOut) hn::StoreU(tNear, d, nearOut + g);
        const auto hit = hn::Le(tNear, tFar);
        const std::uint32_t bits = bitsOf(d, hit) & want;
        if (!bits) continue;
        out |= bits << g;
        if (kEnter) least = hn::Min(least, hn::IfThenElse(hit, tNear, hn::Set(d, kInfinity)));
    }
    if (kEnter) enter = hn::GetLane(hn::MinOfLanes(d, least));
    return out;
}

}  // namespace ops
}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
