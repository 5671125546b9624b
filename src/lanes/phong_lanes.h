// The direct light of up to kPhongLanes shaded points over SIMD lanes: ambient, then per light
// Lambert's diffuse and Phong's specular term (thesis chapter 2), for points whose shadow rays
// are already traced (Tracer::shadePrimaryPacket). Lane for lane the operations of
// Tracer::shadeSurface's direct part, in its order and with no fused multiply-add; the specular
// power is specularPower's (core/math.h) over lanes. So every lane's colour is the
// scalar shading's bit for bit, at every target (tests/render/test_lanes.cpp).
#pragma once

#include <cstdint>

#include "core/math.h"
#include "core/rgb.h"
#include "lanes/shadow_packet.h"

namespace paprsek {

constexpr int kPhongLanes = 16;
constexpr int kPhongLights = 8;  // more lights: the scalar shading

struct alignas(64) PhongLanes {
    // Per lane: the side seen's shading normal, the unit direction to the eye, the texel (1 where
    // none), scene ambient x material ambient, the material's diffuse and specular colours and
    // shininess; specular: bit k where lane k's specular colour is not black.
    float nx[kPhongLanes], ny[kPhongLanes], nz[kPhongLanes];
    float px[kPhongLanes], py[kPhongLanes], pz[kPhongLanes];  // the point
    float perr[kPhongLanes];  // its error bound, SurfacePoint::pError
    float gx[kPhongLanes], gy[kPhongLanes], gz[kPhongLanes];  // the side seen's geometric normal
    float ex[kPhongLanes], ey[kPhongLanes], ez[kPhongLanes];
    float texR[kPhongLanes], texG[kPhongLanes], texB[kPhongLanes];
    float ambR[kPhongLanes], ambG[kPhongLanes], ambB[kPhongLanes];
    float difR[kPhongLanes], difG[kPhongLanes], difB[kPhongLanes];
    float speR[kPhongLanes], speG[kPhongLanes], speB[kPhongLanes];
    float shininess[kPhongLanes];
    std::uint32_t specular = 0;
    // Per light: the unit direction to it and dot(n, l) per lane, and the lanes it lights (its
    // shadow ray unoccluded, the light in front of the side seen).
    float lx[kPhongLights][kPhongLanes], ly[kPhongLights][kPhongLanes],
        lz[kPhongLights][kPhongLanes], nDotL[kPhongLights][kPhongLanes];
    std::uint32_t lit[kPhongLights] = {};
    Rgb lightColor[kPhongLights];
    int lights = 0;
};

// Writes color[k] for the lanes in `lanes` (and values that mean nothing to the other lanes of a
// SIMD group with one of them: color has kPhongLanes entries).
void phongLanes(const PhongLanes& p, std::uint32_t lanes, Rgb color[]);

// The shadow rays toward light `light` at `position` of the points in `lanes`, as lightRay
// (trace/tracer.h) makes them, lane for lane bit for bit: the lanes where the light is in front
// of the side seen get their ray in `packet` and their l and dot(n, l) in p.
void lightRayLanes(PhongLanes& p, int light, const Vec3& position, float sceneScale,
                   std::uint32_t lanes, ShadowPacket& packet);

// The mirror rays of the lanes in `lanes`, as secondaryRays (trace/tracer.cpp) makes them, lane
// for lane bit for bit: glm::normalize(reflect(dir, n)) from offsetRayOrigin(p, ng, mirror),
// with dir = -e and n, ng the side seen's normals. Other lanes of a group with one of `lanes`
// get values that mean nothing.
struct alignas(64) MirrorRays {
    float ox[kPhongLanes], oy[kPhongLanes], oz[kPhongLanes];
    float dx[kPhongLanes], dy[kPhongLanes], dz[kPhongLanes];
};
void mirrorRayLanes(const PhongLanes& p, std::uint32_t lanes, float sceneScale, MirrorRays& out);

// The box of the points (px, py, pz) of the lanes in `lanes`; an empty box (lo above hi) where
// there are none. A NaN coordinate is left out (its point makes no shadow
// ray).
void pointBoxLanes(const PhongLanes& p, std::uint32_t lanes, float lo[3], float hi[3]);

}  // namespace paprsek
