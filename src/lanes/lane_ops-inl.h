// Small operations every lane kernel uses, compiled once per SIMD target: include this after
// <hwy/highway.h> in a kernel's .cpp (Highway's per-target include guard below lets
// foreach_target.h compile it again for each target).
#if defined(PAPRSEK_LANES_LANE_OPS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef PAPRSEK_LANES_LANE_OPS_INL_H_
#undef PAPRSEK_LANES_LANE_OPS_INL_H_
#else
#define PAPRSEK_LANES_LANE_OPS_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace ops {
namespace hn = hwy::HWY_NAMESPACE;

// The bits of a vector mask, lane 0 lowest (AVX-512's mask registers hold them as they are).
template <class D, class M>
HWY_INLINE std::uint32_t bitsOf(D d, M m) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
    if constexpr (sizeof(m.raw) <= 4 && hn::MaxLanes(d) == 16) return std::uint32_t(m.raw);
#endif
    alignas(64) std::uint8_t bytes[8] = {};
    hn::StoreMaskBits(d, m, bytes);
    std::uint32_t b = 0;
    for (int i = 0; i < 4; ++i) b |= std::uint32_t(bytes[i]) << (8 * i);
    return b;
}

// The vector mask of lanes g, g + 1, ... of a lane bit set (bit k: lane k).
template <class D>
HWY_INLINE auto maskOf(D d, std::uint32_t bits, std::size_t g) {
    alignas(64) std::uint8_t bytes[8] = {};
    const std::uint32_t b = bits >> g;
    for (int i = 0; i < 4; ++i) bytes[i] = std::uint8_t(b >> (8 * i));
    return hn::LoadMaskBits(d, bytes);
}

// glm's dot of three: the products summed left to right, no fused multiply-add.
template <class V>
HWY_INLINE V dot3(V ax, V ay, V az, V bx, V by, V bz) {
    return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

}  // namespace ops
}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
