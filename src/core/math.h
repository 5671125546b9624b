// Math vocabulary of paprsek on top of GLM: vectors, rays, parameter intervals and boxes.
// Floats throughout (as Embree and pbrt): the hot paths and, later, SIMD lanes want 32-bit values.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

// A function the hot paths want inlined wherever it is called (GCC and Clang): the shape
// dispatch and the phases of one kernel, which the compiler would otherwise call.
#define PAPRSEK_ALWAYS_INLINE inline __attribute__((always_inline))

namespace paprsek {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kPi = 3.14159265358979323846f;

// A ray o + t d. World-space rays always carry a unit direction (the sphere kernels rely on it).
struct Ray {
    Vec3 origin{0.0f};
    Vec3 dir{0.0f, 0.0f, 1.0f};
    Vec3 at(float t) const { return origin + t * dir; }
};

// An open parameter interval (tMin, tMax) along a ray.
struct Interval {
    float tMin = 0.0f;
    float tMax = kInfinity;
    bool contains(float t) const { return t > tMin && t < tMax; }
};

struct Aabb {
    Vec3 lo{kInfinity};
    Vec3 hi{-kInfinity};
    void extend(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void extend(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    // Widens the box by a relative margin, so that rounded hit points on the primitive inside
    // still lie within it.
    Aabb padded() const {
        Vec3 m = 1e-6f * (glm::abs(lo) + glm::abs(hi) + (hi - lo)) + Vec3(1e-30f);
        return Aabb{lo - m, hi + m};
    }
    Vec3 center() const { return 0.5f * (lo + hi); }
    Vec3 extent() const { return hi - lo; }
    float area() const {
        if (empty()) return 0.0f;
        Vec3 e = extent();
        return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
};

// x^s for Phong's specular lobe. An integral s in [1, 65535] (every shipped material's) by
// binary powering, the exponent's bits from the lowest: r *= b where a bit is set, then b *= b
// while bits remain; any other s through std::pow. Defined here rather than left to libm, whose
// powf is picked per CPU at load time (an FMA build on some machines): this one gives the same
// bits on every x86-64, and the lane kernels (lanes/phong_lanes.cpp) run it over 8-16 lanes.
inline bool binaryPowerExponent(float s) {
    return s >= 1.0f && s <= 65535.0f && s == float(int(s));
}
inline float specularPower(float x, float s) {
    if (!binaryPowerExponent(s)) return std::pow(x, s);
    unsigned n = unsigned(s);
    float r = 1.0f, b = x;
    for (;;) {
        if (n & 1u) r *= b;
        n >>= 1;
        if (!n) return r;
        b *= b;
    }
}

// The next float above a positive finite x (std::nextafter(x, inf) without the library call
// and its special cases, for the hot paths).
inline float nextUp(float x) {
    return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) + 1u);
}

// A double rounded to float, past float's range to an infinity of its sign, as float arithmetic
// would give (the plain conversion is undefined there): differences of far coordinates in double.
inline float narrowToFloat(double d) {
    if (std::abs(d) > double(std::numeric_limits<float>::max()))
        return d > 0.0 ? std::numeric_limits<float>::infinity()
                       : -std::numeric_limits<float>::infinity();
    return float(d);
}
inline Vec3 narrowToFloat(const glm::dvec3& p) {
    return Vec3(narrowToFloat(p.x), narrowToFloat(p.y), narrowToFloat(p.z));
}

inline float maxAbs(const Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Slab test of a ray against a box. invDir = 1 / dir (infinities allowed). Conservative: the
// exit distance is widened by the rounding bound of its computation (3 operations, as pbrt's
// gamma(3)), so a grazing ray that hits a primitive is never culled by the box around it. The
// optimised paths test primitives in other orders than the BVH, and only a conservative box
// test lets every one of them see the same hits.
constexpr float kBoxExitWiden =
    1.0f + 2.0f * 3.0f * 0.5f * std::numeric_limits<float>::epsilon() /
               (1.0f - 3.0f * 0.5f * std::numeric_limits<float>::epsilon());
inline bool hitsBox(const Aabb& b, const Vec3& origin, const Vec3& invDir, Interval iv) {
    Vec3 t0 = (b.lo - origin) * invDir;
    Vec3 t1 = (b.hi - origin) * invDir;
    Vec3 tNear = glm::min(t0, t1);
    Vec3 tFar = glm::max(t0, t1) * kBoxExitWiden;
    float enter = std::max({tNear.x, tNear.y, tNear.z, iv.tMin});
    float exit = std::min({tFar.x, tFar.y, tFar.z, iv.tMax});
    return enter <= exit;
}

// The rounding bound of n float operations in a row, as pbrt's gamma(n): n u / (1 - n u) for the
// unit roundoff u = 2^-24.
constexpr float gammaBound(int n) {
    return float(n) * 0x1p-24f / (1.0f - float(n) * 0x1p-24f);
}

// The one place where secondary rays leave a surface. surfaceAt puts a hit point on its surface
// and bounds its error (SurfacePoint::pError, per axis); the new ray starts beyond that bound
// along the geometric normal, to the side it travels into, so that its own surface lies behind
// it (docs/architecture.md, "Rays leaving surfaces"). The distance is
//   eps = kSpawnMargin (pError + u |p|_inf),
// the second term the rounding of p + eps ng itself, and kSpawnMargin = 4 > 2 sqrt(3) leaves the
// origin at least sqrt(3) (pError + u |p|_inf) from the surface along ng with any error vector
// within the bound; that clearance exceeds the rounding of each shape's own test on the new ray
// (shapes.cpp). It never exceeds the earlier fixed offset, kRayOffsetScale scale +
// kRayOffsetRelative |p|_inf, which the proofs of the occluder lists and of the planes aside
// assume (trace/tracer.cpp, trace/occluder_lists.cpp); that cap is far above every bound a
// shape gives at a scene's own scale.
constexpr float kSpawnMargin = 4.0f;
constexpr float kRayOffsetScale = 1.0e-5f;
constexpr float kRayOffsetRelative = 4.0e-6f;
inline float spawnOffset(const Vec3& p, float pError, float sceneScale) {
    const float m = maxAbs(p);
    return std::min(kSpawnMargin * (pError + 0x1p-24f * m),
                    kRayOffsetScale * sceneScale + kRayOffsetRelative * m);
}
inline Vec3 offsetRayOrigin(const Vec3& p, float pError, const Vec3& geometricNormal,
                            const Vec3& dir, float sceneScale) {
    const float eps = spawnOffset(p, pError, sceneScale);
    return glm::dot(dir, geometricNormal) >= 0.0f ? p + eps * geometricNormal
                                                  : p - eps * geometricNormal;
}

inline Vec3 reflect(const Vec3& d, const Vec3& n) {
    return d - 2.0f * glm::dot(d, n) * n;
}

}  // namespace paprsek
