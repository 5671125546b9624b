// The direct-light kernel (lanes/phong_lanes.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/phong_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"

#include <cmath>

#include "lanes/phong_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// offsetRayOrigin(p, pError, ng, dir, scale) over one group of lanes: spawnOffset's
// eps = min(kSpawnMargin (pError + u |p|_inf), c1 scale + c2 |p|_inf), to the side of dir.
template <class D, class V>
HWY_INLINE void offsetOriginLanes(D d, V px, V py, V pz, V err, V gx, V gy, V gz, V dx, V dy, V dz,
                                  V offScale, V offRel, V& ox, V& oy, V& oz) {
    const V m = hn::Max(hn::Max(hn::Abs(px), hn::Abs(py)), hn::Abs(pz));
    const V bound =
        hn::Mul(hn::Set(d, kSpawnMargin), hn::Add(err, hn::Mul(hn::Set(d, 0x1p-24f), m)));
    const V cap = hn::Add(offScale, hn::Mul(offRel, m));
    // std::min(bound, cap): cap only where cap < bound
    const V eps = hn::IfThenElse(hn::Lt(cap, bound), cap, bound);
    const auto ahead = hn::Ge(ops::dot3(dx, dy, dz, gx, gy, gz), hn::Zero(d));
    ox = hn::IfThenElse(ahead, hn::Add(px, hn::Mul(eps, gx)), hn::Sub(px, hn::Mul(eps, gx)));
    oy = hn::IfThenElse(ahead, hn::Add(py, hn::Mul(eps, gy)), hn::Sub(py, hn::Mul(eps, gy)));
    oz = hn::IfThenElse(ahead, hn::Add(pz, hn::Mul(eps, gz)), hn::Sub(pz, hn::Mul(eps, gz)));
}

void PhongLanesKernel(const PhongLanes& p, std::uint32_t lanes, Rgb color[]) {
    const hn::ScalableTag<float> d;
    const hn::RebindToSigned<decltype(d)> di;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V zero = hn::Zero(d), two = hn::Set(d, 2.0f);
    for (size_t g = 0; g < size_t(kPhongLanes); g += N) {
        if (!((lanes >> g) & group)) continue;
        const V tr = hn::LoadU(d, p.texR + g), tg = hn::LoadU(d, p.texG + g),
                tb = hn::LoadU(d, p.texB + g);
        // color = ambient * mat.ambient * tex
        V cr = hn::Mul(hn::LoadU(d, p.ambR + g), tr), cg = hn::Mul(hn::LoadU(d, p.ambG + g), tg),
          cb = hn::Mul(hn::LoadU(d, p.ambB + g), tb);
        // mat.diffuse * tex, the left end of the diffuse product
        const V dtr = hn::Mul(hn::LoadU(d, p.difR + g), tr),
                dtg = hn::Mul(hn::LoadU(d, p.difG + g), tg),
                dtb = hn::Mul(hn::LoadU(d, p.difB + g), tb);
        const V nx = hn::LoadU(d, p.nx + g), ny = hn::LoadU(d, p.ny + g),
                nz = hn::LoadU(d, p.nz + g);
        const V ex = hn::LoadU(d, p.ex + g), ey = hn::LoadU(d, p.ey + g),
                ez = hn::LoadU(d, p.ez + g);
        const V shin = hn::LoadU(d, p.shininess + g);
        for (int i = 0; i < p.lights; ++i) {
            const std::uint32_t litBits = p.lit[i] & lanes;
            if (!((litBits >> g) & group)) continue;
            const auto lit = ops::maskOf(d, litBits, g);
            const Rgb& lc = p.lightColor[i];
            const V nDotL = hn::LoadU(d, p.nDotL[i] + g);
            // color += mat.diffuse * tex * light.color * nDotL
            cr = hn::IfThenElse(lit, hn::Add(cr, hn::Mul(hn::Mul(dtr, hn::Set(d, lc.r)), nDotL)),
                                cr);
            cg = hn::IfThenElse(lit, hn::Add(cg, hn::Mul(hn::Mul(dtg, hn::Set(d, lc.g)), nDotL)),
                                cg);
            cb = hn::IfThenElse(lit, hn::Add(cb, hn::Mul(hn::Mul(dtb, hn::Set(d, lc.b)), nDotL)),
                                cb);
            const std::uint32_t specBits = litBits & p.specular;
            if (!((specBits >> g) & group)) continue;
            // rDotV = dot(reflect(-l, n), toEye), reflect(v, n) = v - 2 dot(v, n) n
            const V vx = hn::Neg(hn::LoadU(d, p.lx[i] + g)),
                    vy = hn::Neg(hn::LoadU(d, p.ly[i] + g)),
                    vz = hn::Neg(hn::LoadU(d, p.lz[i] + g));
            const V k = hn::Mul(two, ops::dot3(vx, vy, vz, nx, ny, nz));
            const V rx = hn::Sub(vx, hn::Mul(k, nx)), ry = hn::Sub(vy, hn::Mul(k, ny)),
                    rz = hn::Sub(vz, hn::Mul(k, nz));
            const V rDotV = ops::dot3(rx, ry, rz, ex, ey, ez);
            const auto shiny = hn::And(ops::maskOf(d, specBits, g), hn::Gt(rDotV, zero));
            if (hn::AllFalse(d, shiny)) continue;
            // specularPower per lane (core/math.h): binary powering over lanes for integral
            // exponents, std::pow for a lane with any other.
            alignas(64) float power[kPhongLanes];
            const auto binary =
                hn::And(hn::And(hn::Ge(shin, hn::Set(d, 1.0f)), hn::Le(shin, hn::Set(d, 65535.0f))),
                        hn::Eq(shin, hn::ConvertTo(d, hn::ConvertTo(di, shin))));
            {
                const auto n =
                    hn::IfThenElseZero(hn::RebindMask(di, binary), hn::ConvertTo(di, shin));
                V r = hn::Set(d, 1.0f), b = rDotV;
                for (int bit = 0;; ++bit) {
                    const auto set = hn::RebindMask(d, hn::TestBit(n, hn::Set(di, 1 << bit)));
                    r = hn::IfThenElse(set, hn::Mul(r, b), r);
                    if (bit == 16 ||
                        hn::AllTrue(di, hn::Eq(hn::ShiftRightSame(n, bit + 1), hn::Zero(di))))
                        break;
                    b = hn::Mul(b, b);
                }
                hn::Store(r, d, power);
            }
            const auto other = hn::AndNot(binary, shiny);
            if (!hn::AllFalse(d, other)) {
                alignas(64) float base[kPhongLanes], exponent[kPhongLanes];
                hn::Store(rDotV, d, base);
                hn::Store(shin, d, exponent);
                const std::uint32_t otherBits = ops::bitsOf(d, other);
                for (size_t j = 0; j < N; ++j)
                    if (otherBits >> j & 1u) power[j] = std::pow(base[j], exponent[j]);
            }
            const V pw = hn::Load(d, power);
            // color += mat.specular * light.color * pow(rDotV, shininess)
            cr = hn::IfThenElse(
                shiny,
                hn::Add(cr, hn::Mul(hn::Mul(hn::LoadU(d, p.speR + g), hn::Set(d, lc.r)), pw)), cr);
            cg = hn::IfThenElse(
                shiny,
                hn::Add(cg, hn::Mul(hn::Mul(hn::LoadU(d, p.speG + g), hn::Set(d, lc.g)), pw)), cg);
            cb = hn::IfThenElse(
                shiny,
                hn::Add(cb, hn::Mul(hn::Mul(hn::LoadU(d, p.speB + g), hn::Set(d, lc.b)), pw)), cb);
        }
        // Rgb is three floats: the lanes' colours interleaved are the array's.
        static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb packs three floats");
        hn::StoreInterleaved3(cr, cg, cb, d, reinterpret_cast<float*>(color) + 3 * g);
    }
}

void LightRayLanes(PhongLanes& p, int light, const Vec3& position, float sceneScale,
                   std::uint32_t lanes, ShadowPacket& packet) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V zero = hn::Zero(d);
    const V Lx = hn::Set(d, position.x), Ly = hn::Set(d, position.y), Lz = hn::Set(d, position.z);
    const V offScale = hn::Set(d, kRayOffsetScale * sceneScale),
            offRel = hn::Set(d, kRayOffsetRelative);
    std::uint32_t active = 0;
    for (size_t g = 0; g < size_t(kPhongLanes); g += N) {
        if (!((lanes >> g) & group)) continue;
        const V px = hn::LoadU(d, p.px + g), py = hn::LoadU(d, p.py + g),
                pz = hn::LoadU(d, p.pz + g);
        const V gx = hn::LoadU(d, p.gx + g), gy = hn::LoadU(d, p.gy + g),
                gz = hn::LoadU(d, p.gz + g);
        // toLight, its length, l = toLight / dist
        const V tx = hn::Sub(Lx, px), ty = hn::Sub(Ly, py), tz = hn::Sub(Lz, pz);
        const V dist = hn::Sqrt(ops::dot3(tx, ty, tz, tx, ty, tz));
        const V lx = hn::Div(tx, dist), ly = hn::Div(ty, dist), lz = hn::Div(tz, dist);
        const V nDotL = ops::dot3(hn::LoadU(d, p.nx + g), hn::LoadU(d, p.ny + g),
                                  hn::LoadU(d, p.nz + g), lx, ly, lz);
        const V gDotL = ops::dot3(gx, gy, gz, lx, ly, lz);
        // dist > 0, and neither nDotL <= 0 nor dot(ng, l) <= 0 (NaN passes, as in lightRay)
        const auto ok = hn::And(hn::Gt(dist, zero), hn::And(hn::Not(hn::Le(nDotL, zero)),
                                                            hn::Not(hn::Le(gDotL, zero))));
        const std::uint32_t okBits = (ops::bitsOf(d, ok) << g) & lanes;
        if (!okBits) continue;
        active |= okBits;
        V ox, oy, oz;
        offsetOriginLanes(d, px, py, pz, hn::LoadU(d, p.perr + g), gx, gy, gz, lx, ly, lz, offScale,
                          offRel, ox, oy, oz);
        const V rx = hn::Sub(Lx, ox), ry = hn::Sub(Ly, oy), rz = hn::Sub(Lz, oz);
        const V maxT = hn::Sqrt(ops::dot3(rx, ry, rz, rx, ry, rz));
        hn::StoreU(ox, d, packet.ox + g);
        hn::StoreU(oy, d, packet.oy + g);
        hn::StoreU(oz, d, packet.oz + g);
        hn::StoreU(lx, d, packet.dx + g);
        hn::StoreU(ly, d, packet.dy + g);
        hn::StoreU(lz, d, packet.dz + g);
        hn::StoreU(maxT, d, packet.tMax + g);
        hn::StoreU(lx, d, p.lx[light] + g);
        hn::StoreU(ly, d, p.ly[light] + g);
        hn::StoreU(lz, d, p.lz[light] + g);
        hn::StoreU(nDotL, d, p.nDotL[light] + g);
    }
    packet.active = active;
}

void MirrorRayLanes(const PhongLanes& p, std::uint32_t lanes, float sceneScale, MirrorRays& out) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f);
    const V offScale = hn::Set(d, kRayOffsetScale * sceneScale),
            offRel = hn::Set(d, kRayOffsetRelative);
    for (size_t g = 0; g < size_t(kPhongLanes); g += N) {
        if (!((lanes >> g) & group)) continue;
        const V dx = hn::Neg(hn::LoadU(d, p.ex + g)), dy = hn::Neg(hn::LoadU(d, p.ey + g)),
                dz = hn::Neg(hn::LoadU(d, p.ez + g));
        const V nx = hn::LoadU(d, p.nx + g), ny = hn::LoadU(d, p.ny + g),
                nz = hn::LoadU(d, p.nz + g);
        // reflect: d - (2 dot(d, n)) n, then v * (1 / sqrt(dot(v, v)))
        const V k = hn::Mul(two, ops::dot3(dx, dy, dz, nx, ny, nz));
        const V vx = hn::Sub(dx, hn::Mul(k, nx)), vy = hn::Sub(dy, hn::Mul(k, ny)),
                vz = hn::Sub(dz, hn::Mul(k, nz));
        const V inv = hn::Div(one, hn::Sqrt(ops::dot3(vx, vy, vz, vx, vy, vz)));
        const V mx = hn::Mul(vx, inv), my = hn::Mul(vy, inv), mz = hn::Mul(vz, inv);
        // offsetRayOrigin(p, pError, ng, mirror, scale)
        const V px = hn::LoadU(d, p.px + g), py = hn::LoadU(d, p.py + g),
                pz = hn::LoadU(d, p.pz + g);
        const V gx = hn::LoadU(d, p.gx + g), gy = hn::LoadU(d, p.gy + g),
                gz = hn::LoadU(d, p.gz + g);
        V ox, oy, oz;
        offsetOriginLanes(d, px, py, pz, hn::LoadU(d, p.perr + g), gx, gy, gz, mx, my, mz, offScale,
                          offRel, ox, oy, oz);
        hn::StoreU(ox, d, out.ox + g);
        hn::StoreU(oy, d, out.oy + g);
        hn::StoreU(oz, d, out.oz + g);
        hn::StoreU(mx, d, out.dx + g);
        hn::StoreU(my, d, out.dy + g);
        hn::StoreU(mz, d, out.dz + g);
    }
}

void PointBoxLanes(const PhongLanes& p, std::uint32_t lanes, float lo[3], float hi[3]) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V inf = hn::Set(d, kInfinity), ninf = hn::Set(d, -kInfinity);
    V l[3] = {inf, inf, inf}, h[3] = {ninf, ninf, ninf};
    const float* c[3] = {p.px, p.py, p.pz};
    for (size_t g = 0; g < size_t(kPhongLanes); g += N) {
        if (!((lanes >> g) & group)) continue;
        const auto m = ops::maskOf(d, lanes, g);
        for (int a = 0; a < 3; ++a) {
            const V x = hn::LoadU(d, c[a] + g);
            const auto in = hn::AndNot(hn::IsNaN(x), m);  // (min and max would drop others)
            l[a] = hn::Min(l[a], hn::IfThenElse(in, x, inf));
            h[a] = hn::Max(h[a], hn::IfThenElse(in, x, ninf));
        }
    }
    for (int a = 0; a < 3; ++a) {
        lo[a] = hn::GetLane(hn::MinOfLanes(d, l[a]));
        hi[a] = hn::GetLane(hn::MaxOfLanes(d, h[a]));
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(PhongLanesKernel);
HWY_EXPORT(LightRayLanes);
HWY_EXPORT(PointBoxLanes);
HWY_EXPORT(MirrorRayLanes);

void mirrorRayLanes(const PhongLanes& p, std::uint32_t lanes, float sceneScale, MirrorRays& out) {
    HWY_DYNAMIC_DISPATCH(MirrorRayLanes)(p, lanes, sceneScale, out);
}

void pointBoxLanes(const PhongLanes& p, std::uint32_t lanes, float lo[3], float hi[3]) {
    HWY_DYNAMIC_DISPATCH(PointBoxLanes)(p, lanes, lo, hi);
}

void lightRayLanes(PhongLanes& p, int light, const Vec3& position, float sceneScale,
                   std::uint32_t lanes, ShadowPacket& packet) {
    HWY_DYNAMIC_DISPATCH(LightRayLanes)(p, light, position, sceneScale, lanes, packet);
}

void phongLanes(const PhongLanes& p, std::uint32_t lanes, Rgb color[]) {
    HWY_DYNAMIC_DISPATCH(PhongLanesKernel)(p, lanes, color);
}

}  // namespace paprsek
#endif  // HWY_ONCE
