// The image texture kernel (lanes/texture_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/texture_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

#include "lanes/texture_lanes.h"
#include "scene/texture.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;

using ops::bitsOf;

#if HWY_TARGET != HWY_SCALAR
// wrapCoord's repeat of a coordinate outside [0, size) with |x| < 1e12, its operations over
// double lanes (half a vector at a time): x - trunc(x / n) n in double, rounded to float, x's
// sign, then + size where negative.
HWY_INLINE VF repeatLanes(DF d, VF x, int size) {
    const hn::Half<DF> dh;
    const hn::Rebind<double, decltype(dh)> dd;
    const auto n = hn::Set(dd, double(size));
    auto wrapHalf = [&](hn::Vec<decltype(dh)> xh) {
        const auto xd = hn::PromoteTo(dd, xh);
        return hn::DemoteTo(dh, hn::Sub(xd, hn::Mul(hn::Trunc(hn::Div(xd, n)), n)));
    };
    const VF m = hn::CopySign(
        hn::Combine(d, wrapHalf(hn::UpperHalf(dh, x)), wrapHalf(hn::LowerHalf(dh, x))), x);
    return hn::IfThenElse(hn::Lt(m, hn::Zero(d)), hn::Add(m, hn::Set(d, float(size))), m);
}
#endif

// wrapCoord over lanes: the non-finite to 0, clamp, or repeat (over double lanes where the
// target has them); the lanes in *slow (repeat, outside, beyond 1e12 or on the scalar target)
// are left for wrapCoord.
HWY_INLINE VF wrapLanes(DF d, VF x, int size, bool clamp, std::uint32_t& slow) {
    const VF zero = hn::Zero(d);
    const auto finite = hn::IsFinite(x);
    if (clamp) {
        const VF hi = hn::Set(d, float(size - 1));
        // std::clamp(x, 0, size - 1): x < 0 ? 0 : (size - 1 < x ? size - 1 : x)
        const VF c = hn::IfThenElse(hn::Lt(x, zero), zero, hn::IfThenElse(hn::Lt(hi, x), hi, x));
        slow = 0;
        return hn::IfThenElse(finite, c, zero);
    }
    const auto inside = hn::And(hn::Ge(x, zero), hn::Lt(x, hn::Set(d, float(size))));
    const auto outside = hn::AndNot(inside, finite);
#if HWY_TARGET != HWY_SCALAR
    if (!hn::AllFalse(d, outside)) {
        const auto near = hn::Lt(hn::Abs(x), hn::Set(d, 1e12f));
        slow = bitsOf(d, hn::AndNot(near, outside));
        return hn::IfThenElse(
            finite, hn::IfThenElse(hn::And(outside, near), repeatLanes(d, x, size), x), zero);
    }
#endif
    slow = bitsOf(d, outside);
    return hn::IfThenElse(finite, x, zero);
}

}  // namespace

void ImageTexelLanes(const Texture& texture, const float u[], const float v[], std::uint32_t lanes,
                     float rOut[], float gOut[], float bOut[]) {
    const DF d;
    const DI di;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const Image& image = texture.image();
    const int w = image.width(), h = image.height();
    const bool clamp = texture.clamp();
    const float* texels = &image.pixels()[0].x;  // RGB floats, row-major
    const std::int32_t* packed =
        texture.packed().empty() ? nullptr
                                 : reinterpret_cast<const std::int32_t*>(texture.packed().data());
    const VF one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
    const VF fw = hn::Set(d, float(w)), fh = hn::Set(d, float(h));
    const VI wi = hn::Set(di, w), hi = hn::Set(di, h), onei = hn::Set(di, 1), zeroi = hn::Zero(di);
    const VI lastX = hn::Set(di, w - 1), lastY = hn::Set(di, h - 1), three = hn::Set(di, 3);
    for (size_t g = 0; g < size_t(kTextureLanes); g += N) {
        const std::uint32_t live = (lanes >> g) & group;
        if (!live) continue;
        const VF uu = hn::LoadU(d, u + g), vv = hn::LoadU(d, v + g);
        // eval: a non-finite coordinate reads the first texel.
        const std::uint32_t bad = ~bitsOf(d, hn::And(hn::IsFinite(uu), hn::IsFinite(vv))) & live;
        std::uint32_t slowX = 0, slowY = 0;
        VF x = wrapLanes(d, hn::Sub(hn::Mul(uu, fw), half), w, clamp, slowX);
        VF y = wrapLanes(d, hn::Sub(hn::Mul(vv, fh), half), h, clamp, slowY);
        if ((slowX | slowY) & live) {
            alignas(64) float xs[kTextureLanes], ys[kTextureLanes];
            hn::Store(x, d, xs);
            hn::Store(y, d, ys);
            const VF rawX = hn::Sub(hn::Mul(uu, fw), half), rawY = hn::Sub(hn::Mul(vv, fh), half);
            alignas(64) float rx[kTextureLanes], ry[kTextureLanes];
            hn::Store(rawX, d, rx);
            hn::Store(rawY, d, ry);
            for (std::uint32_t m = slowX & live; m; m &= m - 1) {
                const int k = __builtin_ctz(m);
                xs[k] = wrapCoord(rx[k], w, false);
            }
            for (std::uint32_t m = slowY & live; m; m &= m - 1) {
                const int k = __builtin_ctz(m);
                ys[k] = wrapCoord(ry[k], h, false);
            }
            x = hn::Load(d, xs);
            y = hn::Load(d, ys);
        }
        // Only the lanes asked for are read and written: the others may hold any coordinate
        // (another texture's) and keep their output.
        alignas(64) std::uint8_t liveBytes[8] = {std::uint8_t(live), std::uint8_t(live >> 8)};
        const auto write = hn::LoadMaskBits(d, liveBytes);
        x = hn::IfThenElseZero(write, x);
        y = hn::IfThenElseZero(write, y);
        // x0 = min(int(x), w - 1), fx = x - x0; the next texel wraps or clamps past the last.
        const VI x0 = hn::Min(hn::ConvertTo(di, x), lastX);
        const VI y0 = hn::Min(hn::ConvertTo(di, y), lastY);
        const VF fx = hn::Sub(x, hn::ConvertTo(d, x0)), fy = hn::Sub(y, hn::ConvertTo(d, y0));
        const VI x1n = hn::Add(x0, onei), y1n = hn::Add(y0, onei);
        const VI x1 = hn::IfThenElse(hn::Lt(x1n, wi), x1n, clamp ? lastX : zeroi);
        const VI y1 = hn::IfThenElse(hn::Lt(y1n, hi), y1n, clamp ? lastY : zeroi);
        const VI row0 = hn::Mul(y0, wi), row1 = hn::Mul(y1, wi);
        const VF gx = hn::Sub(one, fx), gy = hn::Sub(one, fy);
        float* outs[3] = {rOut, gOut, bOut};
        // Four texels a lane: gathered as one word each where the image is packed (each channel
        // its byte over 255, readImageFloat's division), else one float a channel.
        VI a = zeroi, b = zeroi, p = zeroi, q = zeroi;
        VI i00 = zeroi, i10 = zeroi, i01 = zeroi, i11 = zeroi;
        if (packed) {
            a = hn::GatherIndex(di, packed, hn::Add(row0, x0));
            b = hn::GatherIndex(di, packed, hn::Add(row0, x1));
            p = hn::GatherIndex(di, packed, hn::Add(row1, x0));
            q = hn::GatherIndex(di, packed, hn::Add(row1, x1));
        } else {
            i00 = hn::Mul(hn::Add(row0, x0), three), i10 = hn::Mul(hn::Add(row0, x1), three);
            i01 = hn::Mul(hn::Add(row1, x0), three), i11 = hn::Mul(hn::Add(row1, x1), three);
        }
        const VI byte = hn::Set(di, 0xff);
        const VF v255 = hn::Set(d, 255.0f);
        auto channel = [&](VI word, int c) {
            return hn::Div(hn::ConvertTo(d, hn::And(hn::ShiftRightSame(word, 8 * c), byte)), v255);
        };
        for (int c = 0; c < 3; ++c) {
            VF ac, bc, pc, qc;
            if (packed) {
                ac = channel(a, c), bc = channel(b, c), pc = channel(p, c), qc = channel(q, c);
            } else {
                const VI ci = hn::Set(di, c);
                ac = hn::GatherIndex(d, texels, hn::Add(i00, ci));
                bc = hn::GatherIndex(d, texels, hn::Add(i10, ci));
                pc = hn::GatherIndex(d, texels, hn::Add(i01, ci));
                qc = hn::GatherIndex(d, texels, hn::Add(i11, ci));
            }
            // glm::mix(a, b, t) = a (1 - t) + b t: the rows, then between them.
            const VF top = hn::Add(hn::Mul(ac, gx), hn::Mul(bc, fx));
            const VF bottom = hn::Add(hn::Mul(pc, gx), hn::Mul(qc, fx));
            const VF texel = hn::Add(hn::Mul(top, gy), hn::Mul(bottom, fy));
            hn::StoreU(hn::IfThenElse(write, texel, hn::LoadU(d, outs[c] + g)), d, outs[c] + g);
        }
        for (std::uint32_t m = bad; m; m &= m - 1) {
            const int k = int(g) + __builtin_ctz(m);
            const Rgb& first = image.at(0, 0);
            rOut[k] = first.r;
            gOut[k] = first.g;
            bOut[k] = first.b;
        }
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(ImageTexelLanes);

void imageTexelLanes(const Texture& texture, const float u[], const float v[], std::uint32_t lanes,
                     float r[], float g[], float b[]) {
    HWY_DYNAMIC_DISPATCH(ImageTexelLanes)(texture, u, v, lanes, r, g, b);
}

}  // namespace paprsek
#endif  // HWY_ONCE
