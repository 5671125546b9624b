// The 8-bit conversion of a frame's colours (lanes/image_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/image_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "core/image.h"
#include "lanes/image_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void Rgba8Lanes(const Rgb* rgb, std::size_t count, std::uint32_t* out) {
    static_assert(sizeof(Rgb) == 3 * sizeof(float), "colours are packed floats");
    using DF = hn::ScalableTag<float>;
    const DF d;
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const std::size_t N = hn::Lanes(d);
    const float* in = reinterpret_cast<const float*>(rgb);
    const auto zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    const auto scale = hn::Set(d, 255.0f), half = hn::Set(d, 0.5f);
    // toByte: v * 255 + 0.5 truncated inside (0, 1); 0 unless above 0; 255 from 1 up. The
    // conversion of a value outside (0, 1) is replaced, so its range does not matter.
    auto byteOf = [&](hn::Vec<DF> v) {
        const auto inside = hn::And(hn::Gt(v, zero), hn::Lt(v, one));
        const auto rounded = hn::ConvertTo(di, hn::Add(hn::Mul(v, scale), half));
        const auto clamped =
            hn::IfThenElse(hn::RebindMask(di, hn::Ge(v, one)), hn::Set(di, 255), hn::Zero(di));
        return hn::BitCast(du, hn::IfThenElse(hn::RebindMask(di, inside), rounded, clamped));
    };
    auto finite = [&](hn::Vec<DF> v) { return hn::Eq(hn::Sub(v, v), zero); };
    std::size_t i = 0;
    for (; i + N <= count; i += N) {
        hn::Vec<DF> r, g, b;
        hn::LoadInterleaved3(d, in + 3 * i, r, g, b);
        const auto word = hn::Or(hn::Or(hn::Set(du, 0xff000000u), byteOf(r)),
                                 hn::Or(hn::ShiftLeft<8>(byteOf(g)), hn::ShiftLeft<16>(byteOf(b))));
        const auto ok = hn::And(hn::And(finite(r), finite(g)), finite(b));
        hn::StoreU(hn::IfThenElse(hn::RebindMask(du, ok), word, hn::Set(du, 0xffff00ffu)), du,
                   out + i);
    }
    for (; i < count; ++i) {
        const Rgb& c = rgb[i];
        out[i] = finiteRgb(c)
                     ? 0xff000000u | std::uint32_t(toByte(c.r)) | std::uint32_t(toByte(c.g)) << 8 |
                           std::uint32_t(toByte(c.b)) << 16
                     : 0xffff00ffu;
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(Rgba8Lanes);

void rgba8Lanes(const Rgb* rgb, std::size_t count, std::uint32_t* out) {
    HWY_DYNAMIC_DISPATCH(Rgba8Lanes)(rgb, count, out);
}

}  // namespace paprsek
#endif  // HWY_ONCE
