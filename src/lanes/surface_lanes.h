// The surface at the hits of a packet over SIMD lanes, for the two shapes that fill the thesis's
// scenes: world-space spheres and planes (no transform, no CSG flip; a sphere's texture frame is
// the caller's, Tracer::shadeLanes's laneUv). Lane for
// lane the operations of surfaceAt (geometry/shapes.h) in its order, with no fused multiply-add:
// the point o + t d, the sphere's normal (p - c) / r made unit by its length, the point put back
// on the surface (c + r n; a plane's p less its distance along the normal) with the bound of its
// error, the plane's normal and planar texture coordinates. Then the shading's view of the point
// (Tracer::shadeLanes): the side seen (dot(d, ng) < 0), the normals turned toward it and the
// direction to the eye. So every lane is the scalar surface bit for bit, at every target
// (tests/render/test_lanes.cpp).
#pragma once

#include <cstdint>

#include "lanes/phong_lanes.h"

namespace paprsek {

struct alignas(64) SurfaceLanes {
    // In, per lane: the ray and the hit's distance along it.
    float ox[kPhongLanes], oy[kPhongLanes], oz[kPhongLanes];
    float dx[kPhongLanes], dy[kPhongLanes], dz[kPhongLanes];
    float t[kPhongLanes];
    // A sphere's centre and radius (the lanes of `spheres`), or a plane's normal in c (the lanes
    // of `planes`) with its texture axes and scale.
    float cx[kPhongLanes], cy[kPhongLanes], cz[kPhongLanes], r[kPhongLanes];
    float ux[kPhongLanes], uy[kPhongLanes], uz[kPhongLanes];
    float vx[kPhongLanes], vy[kPhongLanes], vz[kPhongLanes];
    float uvScale[kPhongLanes];
    float w[kPhongLanes];  // a plane's offset
    std::uint32_t spheres = 0, planes = 0;
    // Out, per lane of either: the unit normal as surfaceAt gives it (outward of the solid), the
    // planes' texture coordinates, and bit k where lane k sees the outside (dot(d, n) < 0).
    float nx[kPhongLanes], ny[kPhongLanes], nz[kPhongLanes];
    float u[kPhongLanes], v[kPhongLanes];
    std::uint32_t outside = 0;
};

// For the lanes of s.spheres | s.planes: fills s's outputs, and in p the point and its error, the
// shading and geometric normals of the side seen and the direction to the eye (-d). The other lanes
// of each group of vector lanes that holds one of them are overwritten too (with values of no
// meaning): the caller fills its other lanes after this. Groups without one are left as they are.
void surfaceLanes(SurfaceLanes& s, PhongLanes& p);

}  // namespace paprsek
