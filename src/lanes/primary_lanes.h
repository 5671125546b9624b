// Primary packets (trace/primary_packet.cpp) over SIMD lanes: the kPrimaryLanes rays of a 4x4
// tile, which share their origin (the eye), made and tested against untransformed planes and
// spheres in the thesis's primary-ray form with its per-frame constants (sections 3.1.2.3 and
// 3.1.6).
//
// Lane for lane the operations of Camera::primaryRay, intersectPlaneWorld and
// intersectSpherePrimary, in their order, with no fused multiply-add, so that every lane's ray and
// distance is the single ray's bit for bit at every target (tests/render/test_render.cpp,
// PrimaryPacketsFindTheSingleRayHitsBitForBit, and tests/render/test_lanes.cpp at each target).
#pragma once

#include <cstdint>

#include "core/math.h"
#include "core/object_id.h"

namespace paprsek {

struct Camera;

constexpr int kPrimaryLanes = 16;

// The unit directions of the primary rays of the 4x4 tile at (x0, y0), lane k = row * 4 + column;
// lanes beyond the image repeat its last column or row.
void primaryRayLanes(const Camera& camera, int x0, int y0, float dx[], float dy[], float dz[]);

// An untransformed plane with normal n and numerator offset - dot(n, eye): the lanes that hit it
// within (0, tMax), their distances in t.
std::uint32_t primaryPlaneLanes(const Vec3& n, float numerator, const float dx[], const float dy[],
                                const float dz[], const float tMax[], float t[]);

// A packet's closest hits so far, as Tracer::closestHitsPrimaryRays keeps them: per lane the
// object (kNoObject: none yet), its distance and tMax, the interval's end (nextUp of the
// distance; 0 for a lane without a ray, infinity before a hit).
struct alignas(64) PrimaryClosest {
    ObjectId objects[kPrimaryLanes];
    float t[kPrimaryLanes];
    float tMax[kPrimaryLanes];
};
// No hit yet: objects kNoObject, t infinite, tMax infinite in the lanes of `active` and 0 in
// the others (full vector stores, which the take kernels' loads then read).
void primaryClosestStart(PrimaryClosest& c, std::uint32_t active);
// primaryPlaneLanes and primarySphereLanes against tMax, each hit taken into `c` for object
// `id` as closestOver takes it (nearer, or as near and of a lower id), lane by lane.
void primaryPlaneTake(const Vec3& n, float numerator, const float dx[], const float dy[],
                      const float dz[], ObjectId id, PrimaryClosest& c);
void primarySphereTake(const Vec3& oc, float c, float radius, const float dx[], const float dy[],
                       const float dz[], ObjectId id, PrimaryClosest& closest);

// `oc` (eye - centre) and `c` (|oc|^2 - r^2) are the sphere's per-frame constants; dx, dy, dz the
// rays' unit directions and tMax their intervals' ends (0 for a lane without a ray). Returns the
// lanes that hit within (0, tMax), their distances in t.
std::uint32_t primarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[], float t[]);

}  // namespace paprsek
