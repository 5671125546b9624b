// The surface kernel (lanes/surface_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/surface_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

#include "lanes/surface_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void SurfaceLanesKernel(SurfaceLanes& s, PhongLanes& p) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const std::uint32_t lanes = s.spheres | s.planes;
    const V zero = hn::Zero(d);
    std::uint32_t outside = 0;
    for (size_t g = 0; g < size_t(kPhongLanes); g += N) {
        if (!((lanes >> g) & group)) continue;
        // Lanes of neither kind read zeros; their outputs are written, and mean nothing. (Whole
        // vectors: a masked store is slow on some CPUs, AMD's among them.)
        const auto any = ops::maskOf(d, lanes, g), sphere = ops::maskOf(d, s.spheres, g),
                   plane = ops::maskOf(d, s.planes, g);
        const V dx = hn::MaskedLoad(any, d, s.dx + g), dy = hn::MaskedLoad(any, d, s.dy + g),
                dz = hn::MaskedLoad(any, d, s.dz + g), t = hn::MaskedLoad(any, d, s.t + g);
        // p = origin + t * dir
        const V px = hn::Add(hn::MaskedLoad(any, d, s.ox + g), hn::Mul(t, dx)),
                py = hn::Add(hn::MaskedLoad(any, d, s.oy + g), hn::Mul(t, dy)),
                pz = hn::Add(hn::MaskedLoad(any, d, s.oz + g), hn::Mul(t, dz));
        const V cx = hn::MaskedLoad(any, d, s.cx + g), cy = hn::MaskedLoad(any, d, s.cy + g),
                cz = hn::MaskedLoad(any, d, s.cz + g);
        // A sphere's normal: (p - c) / r, divided by its length where that is positive. A plane
        // lane divides by 1 and keeps its normal below.
        const V r = hn::IfThenElse(sphere, hn::MaskedLoad(sphere, d, s.r + g), hn::Set(d, 1.0f));
        const V qx = hn::Div(hn::Sub(px, cx), r), qy = hn::Div(hn::Sub(py, cy), r),
                qz = hn::Div(hn::Sub(pz, cz), r);
        const V len = hn::Sqrt(ops::dot3(qx, qy, qz, qx, qy, qz));
        const auto unit = hn::And(sphere, hn::Gt(len, zero));
        const V lenOr1 = hn::IfThenElse(unit, len, hn::Set(d, 1.0f));
        const V nx = hn::IfThenElse(sphere, hn::IfThenElse(unit, hn::Div(qx, lenOr1), qx), cx),
                ny = hn::IfThenElse(sphere, hn::IfThenElse(unit, hn::Div(qy, lenOr1), qy), cy),
                nz = hn::IfThenElse(sphere, hn::IfThenElse(unit, hn::Div(qz, lenOr1), qz), cz);
        // Back on the surface, and the bound of the error left (surfaceAt): a sphere's c + r n,
        // within gamma(6) (|c|_inf + r); a plane's p - dist n for dist = dot(n, p) - w, within
        // gamma(8) (3 |p|_inf + |w|).
        // Each kind's part only where the group holds one (a tile on a sphere has no plane).
        const bool groupSpheres = (s.spheres >> g) & group, groupPlanes = (s.planes >> g) & group;
        V qpx = px, qpy = py, qpz = pz, err = zero;
        if (groupSpheres) {  // (a sphere lane whose p is its centre keeps p)
            qpx = hn::IfThenElse(unit, hn::Add(cx, hn::Mul(r, nx)), px);
            qpy = hn::IfThenElse(unit, hn::Add(cy, hn::Mul(r, ny)), py);
            qpz = hn::IfThenElse(unit, hn::Add(cz, hn::Mul(r, nz)), pz);
            err = hn::Mul(hn::Set(d, gammaBound(6)),
                          hn::Add(hn::Max(hn::Max(hn::Abs(cx), hn::Abs(cy)), hn::Abs(cz)), r));
        }
        if (groupPlanes) {
            const V w = hn::MaskedLoad(plane, d, s.w + g);
            const V dist = hn::Sub(ops::dot3(cx, cy, cz, px, py, pz), w);
            const V planeErr =
                hn::Mul(hn::Set(d, gammaBound(8)),
                        hn::Add(hn::Mul(hn::Set(d, 3.0f),
                                        hn::Max(hn::Max(hn::Abs(px), hn::Abs(py)), hn::Abs(pz))),
                                hn::Abs(w)));
            qpx = hn::IfThenElse(plane, hn::Sub(px, hn::Mul(dist, cx)), qpx);
            qpy = hn::IfThenElse(plane, hn::Sub(py, hn::Mul(dist, cy)), qpy);
            qpz = hn::IfThenElse(plane, hn::Sub(pz, hn::Mul(dist, cz)), qpz);
            err = hn::IfThenElse(plane, planeErr, err);
        }
        // A plane's coordinates: (dot(p, u), dot(p, v)) / scale.
        if (groupPlanes) {
            const V scale =
                hn::IfThenElse(plane, hn::MaskedLoad(plane, d, s.uvScale + g), hn::Set(d, 1.0f));
            const V u = hn::Div(
                ops::dot3(qpx, qpy, qpz, hn::MaskedLoad(plane, d, s.ux + g),
                          hn::MaskedLoad(plane, d, s.uy + g), hn::MaskedLoad(plane, d, s.uz + g)),
                scale);
            const V v = hn::Div(
                ops::dot3(qpx, qpy, qpz, hn::MaskedLoad(plane, d, s.vx + g),
                          hn::MaskedLoad(plane, d, s.vy + g), hn::MaskedLoad(plane, d, s.vz + g)),
                scale);
            hn::StoreU(u, d, s.u + g);
            hn::StoreU(v, d, s.v + g);
        }
        // The side seen: outside where dot(dir, ng) < 0 (ng = n for both shapes).
        const auto out = hn::And(any, hn::Lt(ops::dot3(dx, dy, dz, nx, ny, nz), zero));
        outside |= ops::bitsOf(d, out) << g;
        const V sx = hn::IfThenElse(out, nx, hn::Neg(nx)),
                sy = hn::IfThenElse(out, ny, hn::Neg(ny)),
                sz = hn::IfThenElse(out, nz, hn::Neg(nz));
        hn::StoreU(nx, d, s.nx + g);
        hn::StoreU(ny, d, s.ny + g);
        hn::StoreU(nz, d, s.nz + g);
        hn::StoreU(qpx, d, p.px + g);
        hn::StoreU(qpy, d, p.py + g);
        hn::StoreU(qpz, d, p.pz + g);
        hn::StoreU(err, d, p.perr + g);
        hn::StoreU(sx, d, p.nx + g);
        hn::StoreU(sy, d, p.ny + g);
        hn::StoreU(sz, d, p.nz + g);
        hn::StoreU(sx, d, p.gx + g);
        hn::StoreU(sy, d, p.gy + g);
        hn::StoreU(sz, d, p.gz + g);
        hn::StoreU(hn::Neg(dx), d, p.ex + g);
        hn::StoreU(hn::Neg(dy), d, p.ey + g);
        hn::StoreU(hn::Neg(dz), d, p.ez + g);
    }
    s.outside = outside;
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(SurfaceLanesKernel);

void surfaceLanes(SurfaceLanes& s, PhongLanes& p) {
    HWY_DYNAMIC_DISPATCH(SurfaceLanesKernel)(s, p);
}

}  // namespace paprsek
#endif  // HWY_ONCE
