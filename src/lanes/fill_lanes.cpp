// The grid fill's kernels (lanes/fill_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/fill_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

#include "lanes/fill_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
}  // namespace

void FillPixelLanes(FillLanes& f, int first, int count, int width, int height) {
    const DF d;
    const DI di;
    const std::size_t N = hn::Lanes(d);
    // Lane k's pixel: first + min(k, count - 1 - first), from the first lane's row and column
    // by whole rows taken off while a column is past the row (at most 16 / width times).
    const int row0 = first / width, column0 = first % width, lastK = count - 1 - first;
    const auto w = hn::Set(di, width), h = hn::Set(di, height), one = hn::Set(di, 1);
    for (std::size_t g = 0; g < std::size_t(kFillLanes); g += N) {
        const auto k = hn::Min(hn::Iota(di, std::int32_t(g)), hn::Set(di, lastK));
        auto column = hn::Add(hn::Set(di, column0), k);
        auto row = hn::Set(di, row0);
        // (Highway here has no integer Ge: not less.)
        for (auto past = hn::Not(hn::Lt(column, w)); !hn::AllFalse(di, past);
             past = hn::Not(hn::Lt(column, w))) {
            column = hn::IfThenElse(past, hn::Sub(column, w), column);
            row = hn::IfThenElse(past, hn::Add(row, one), row);
        }
        hn::StoreU(column, di, f.column + g);
        hn::StoreU(row, di, f.row + g);
        hn::StoreU(hn::ConvertTo(d, column), d, f.u + g);
        hn::StoreU(hn::ConvertTo(d, row), d, f.v + g);
        // (2 column + 1) height >= (2 row + 1) width, in integers.
        const auto lhs = hn::Mul(hn::Add(hn::Add(column, column), one), h);
        const auto rhs = hn::Mul(hn::Add(hn::Add(row, row), one), w);
        hn::StoreU(hn::IfThenElseZero(hn::Not(hn::Lt(lhs, rhs)), hn::Set(di, -1)), di, f.upper + g);
    }
}

void FillTermLanes(FillLanes& f) {
    const DF d;
    const DI di;
    const std::size_t N = hn::Lanes(d);
    // The q terms: 11 (the surface's texture) and 14 (the first reflection's).
    constexpr int kQ[2] = {11, 14};
    f.valid[0] = f.valid[1] = 0;
    for (std::size_t g = 0; g < std::size_t(kFillLanes); g += N) {
        const VF u = hn::LoadU(d, f.u + g), v = hn::LoadU(d, f.v + g);
        const auto upper = hn::RebindMask(d, hn::Lt(hn::LoadU(di, f.upper + g), hn::Zero(di)));
        // SquareRamp::at: base + u * dx + v * dy, in that order, on the pixel's triangle.
        auto term = [&](int k) {
            const VF a =
                hn::Add(hn::Add(hn::Set(d, f.base[0][k]), hn::Mul(u, hn::Set(d, f.dx[0][k]))),
                        hn::Mul(v, hn::Set(d, f.dy[0][k])));
            const VF b =
                hn::Add(hn::Add(hn::Set(d, f.base[1][k]), hn::Mul(u, hn::Set(d, f.dx[1][k]))),
                        hn::Mul(v, hn::Set(d, f.dy[1][k])));
            return hn::IfThenElse(upper, a, b);
        };
        for (int c = 0; c < 3; ++c) {
            hn::StoreU(term(c), d, f.mod[c] + g);
            hn::StoreU(term(3 + c), d, f.add[c] + g);
            hn::StoreU(term(6 + c), d, f.reflMod[c] + g);
        }
        for (int unit = 0; unit < 2; ++unit) {
            const int q = kQ[unit];
            const VF qv = term(q);
            const auto positive = hn::Gt(qv, hn::Zero(d));
            // Vec2(u q, v q) / q: two divisions, 0 where q is not positive.
            hn::StoreU(hn::IfThenElseZero(positive, hn::Div(term(q - 2), qv)), d,
                       f.uv[unit][0] + g);
            hn::StoreU(hn::IfThenElseZero(positive, hn::Div(term(q - 1), qv)), d,
                       f.uv[unit][1] + g);
            f.valid[unit] |= ops::bitsOf(d, positive) << g;
        }
    }
}

void FillColourLanes(FillLanes& f) {
    const DF d;
    const std::size_t N = hn::Lanes(d);
    for (std::size_t g = 0; g < std::size_t(kFillLanes); g += N)
        for (int c = 0; c < 3; ++c) {
            // tex * mod + reflTex * reflMod + add, in that order.
            const VF lit = hn::Mul(hn::LoadU(d, f.texel[0][c] + g), hn::LoadU(d, f.mod[c] + g));
            const VF seen =
                hn::Mul(hn::LoadU(d, f.texel[1][c] + g), hn::LoadU(d, f.reflMod[c] + g));
            hn::StoreU(hn::Add(hn::Add(lit, seen), hn::LoadU(d, f.add[c] + g)), d, f.colour[c] + g);
        }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(FillPixelLanes);
HWY_EXPORT(FillTermLanes);
HWY_EXPORT(FillColourLanes);

void fillPixelLanes(FillLanes& f, int first, int count, int width, int height) {
    HWY_DYNAMIC_DISPATCH(FillPixelLanes)(f, first, count, width, height);
}
void fillTermLanes(FillLanes& f) {
    HWY_DYNAMIC_DISPATCH(FillTermLanes)(f);
}
void fillColourLanes(FillLanes& f) {
    HWY_DYNAMIC_DISPATCH(FillColourLanes)(f);
}

}  // namespace paprsek
#endif  // HWY_ONCE
