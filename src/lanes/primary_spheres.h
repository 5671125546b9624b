// The leaf test of primary packets (trace/primary_packet.cpp) over SIMD lanes: one untransformed
// sphere against the kPrimaryLanes rays of a tile, which share their origin (the eye), in the
// thesis's primary-ray form with its per-frame constants (sections 3.1.2.3 and 3.1.6).
//
// Lane for lane the operations of intersectSpherePrimary (geometry/shapes.h), in its order, with
// no fused multiply-add, so that every lane's distance is the single ray's bit for bit at every
// target (tests/render/test_render.cpp, PrimaryPacketsFindTheSingleRayHitsBitForBit, and
// tests/render/test_lanes.cpp at each target).
#pragma once

#include <cstdint>

#include "core/math.h"

namespace paprsek {

constexpr int kPrimaryLanes = 16;

// `oc` (eye - centre) and `c` (|oc|^2 - r^2) are the sphere's per-frame constants; dx, dy, dz the
// rays' unit directions and tMax their intervals' ends (0 for a lane without a ray). Returns the
// lanes that hit within (0, tMax), their distances in t.
std::uint32_t primarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[], float t[]);

}  // namespace paprsek
