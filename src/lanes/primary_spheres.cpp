// The primary packets' sphere test (lanes/primary_spheres.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/primary_spheres.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "geometry/shapes.h"
#include "lanes/primary_spheres.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

std::uint32_t PrimarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[],
                                 float tOut[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto ocx = hn::Set(d, oc.x), ocy = hn::Set(d, oc.y), ocz = hn::Set(d, oc.z);
    const auto cc = hn::Set(d, c), zero = hn::Zero(d), two = hn::Set(d, 2.0f);
    const auto rr = hn::Set(d, radius * radius), limit = hn::Set(d, 1e-3f * radius);
    const auto slack = hn::Set(d, -kSphereRejectSlack);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        const auto ddx = hn::LoadU(d, dx + g), ddy = hn::LoadU(d, dy + g),
                   ddz = hn::LoadU(d, dz + g), tm = hn::LoadU(d, tMax + g);
        // b = dot(oc, dir), as glm sums: (x + y) + z.
        const auto b = hn::Add(hn::Add(hn::Mul(ocx, ddx), hn::Mul(ocy, ddy)), hn::Mul(ocz, ddz));
        const auto bb = hn::Mul(b, b);
        const auto disc = hn::Sub(bb, cc);
        // Rejected where disc < -slack (b^2 + |c|).
        const auto thesisHit = hn::Not(hn::Lt(disc, hn::Mul(slack, hn::Add(bb, hn::Abs(cc)))));
        const auto fx = hn::Sub(ocx, hn::Mul(b, ddx)), fy = hn::Sub(ocy, hn::Mul(b, ddy)),
                   fz = hn::Sub(ocz, hn::Mul(b, ddz));
        const auto ff = hn::Add(hn::Add(hn::Mul(fx, fx), hn::Mul(fy, fy)), hn::Mul(fz, fz));
        const auto h = hn::Sub(rr, ff);
        const auto meets = hn::And(thesisHit, hn::Not(hn::Lt(h, zero)));
        if (hn::AllFalse(d, meets)) continue;
        const auto s = hn::Sqrt(h);  // NaN where h < 0: those lanes are out already
        const auto nb = hn::Neg(b);
        auto t = hn::Sub(nb, s);
        t = hn::IfThenElse(hn::Gt(t, zero), t, hn::Add(nb, s));
        const auto qx = hn::Add(ocx, hn::Mul(t, ddx)), qy = hn::Add(ocy, hn::Mul(t, ddy)),
                   qz = hn::Add(ocz, hn::Mul(t, ddz));
        const auto qq = hn::Add(hn::Add(hn::Mul(qx, qx), hn::Mul(qy, qy)), hn::Mul(qz, qz));
        const auto qd = hn::Add(hn::Add(hn::Mul(qx, ddx), hn::Mul(qy, ddy)), hn::Mul(qz, ddz));
        const auto step = hn::Div(hn::Sub(qq, rr), hn::Mul(two, qd));
        t = hn::IfThenElse(hn::Le(hn::Abs(step), limit), hn::Sub(t, step), t);
        const auto hit = hn::And(meets, hn::And(hn::Gt(t, zero), hn::Lt(t, tm)));
        std::uint8_t bits[8] = {};
        hn::StoreMaskBits(d, hit, bits);
        const std::uint32_t m = std::uint32_t(bits[0]) | std::uint32_t(bits[1]) << 8;
        if (!m) continue;
        hn::StoreU(t, d, tOut + g);
        out |= m << g;
    }
    return out;
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(PrimarySphereLanes);

std::uint32_t primarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[],
                                 float t[]) {
    return HWY_DYNAMIC_DISPATCH(PrimarySphereLanes)(oc, c, radius, dx, dy, dz, tMax, t);
}

}  // namespace paprsek
#endif  // HWY_ONCE
