// The primary packets' kernels (lanes/primary_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/primary_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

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

std::uint32_t PrimaryPlaneLanes(const Vec3& n, float numerator, const float dx[], const float dy[],
                                const float dz[], const float tMax[], float tOut[]) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    const auto nx = hn::Set(d, n.x), ny = hn::Set(d, n.y), nz = hn::Set(d, n.z);
    const auto num = hn::Set(d, numerator), zero = hn::Zero(d);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kPrimaryLanes); g += N) {
        // intersectPlaneWorld: den = dot(n, dir); a zero den misses; t = num / den.
        const auto den =
            hn::Add(hn::Add(hn::Mul(nx, hn::LoadU(d, dx + g)), hn::Mul(ny, hn::LoadU(d, dy + g))),
                    hn::Mul(nz, hn::LoadU(d, dz + g)));
        const auto t = hn::Div(num, den);
        const auto hit = hn::And(hn::Not(hn::Eq(den, zero)),
                                 hn::And(hn::Gt(t, zero), hn::Lt(t, hn::LoadU(d, tMax + g))));
        const std::uint32_t m = bitsOf(d, hit);
        if (!m) continue;
        hn::StoreU(t, d, tOut + g);
        out |= m << g;
    }
    return out;
}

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
        const std::uint32_t m = bitsOf(d, hit);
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

HWY_EXPORT(PrimaryRayLanes);
HWY_EXPORT(PrimaryPlaneLanes);
HWY_EXPORT(PrimarySphereLanes);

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
