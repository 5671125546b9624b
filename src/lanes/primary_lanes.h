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

// A packet's ray directions over lanes (Tracer::PacketRays): lane k for pixel
// (x0 + k % 4, y0 + k / 4) of its 4x4 tile.
struct PrimaryPacketRays {
    alignas(64) float dx[kPrimaryLanes];
    alignas(64) float dy[kPrimaryLanes];
    alignas(64) float dz[kPrimaryLanes];
};

// A packet's closest hits so far, as Tracer::closestHitsPrimaryRays keeps them: per lane the
// object (kNoObject: none yet), its distance and tMax, the interval's end (nextUp of the
// distance; 0 for a lane without a ray, infinity before a hit).
// Where a lane's hit is a mesh's, taken by the mesh's packet walk (or a single ray), bit k of
// `meshHits` is set and triangle, b1 and b2 hold the rest of its Hit, so that its shading need
// not find it again (Tracer::addPrimaryHit); a later hit on a sphere or plane leaves them stale,
// and the lane's object then says they are not its.
struct alignas(64) PrimaryClosest {
    ObjectId objects[kPrimaryLanes];
    float t[kPrimaryLanes];
    float tMax[kPrimaryLanes];
    std::uint32_t triangle[kPrimaryLanes];
    float b1[kPrimaryLanes], b2[kPrimaryLanes];
    std::uint32_t meshHits = 0;
};
// No hit yet: objects kNoObject, t infinite, tMax infinite in the lanes of `active` and 0 in
// the others (full vector stores, which the take kernels' loads then read), no mesh hits.
void primaryClosestStart(PrimaryClosest& c, std::uint32_t active);
// primaryPlaneLanes and primarySphereLanes against tMax, each hit taken into `c` for object
// `id` as closestOver takes it (nearer, or as near and of a lower id), lane by lane.
void primaryPlaneTake(const Vec3& n, float numerator, const float dx[], const float dy[],
                      const float dz[], ObjectId id, PrimaryClosest& c);
void primarySphereTake(const Vec3& oc, float c, float radius, const float dx[], const float dy[],
                       const float dz[], ObjectId id, PrimaryClosest& closest);

// A tile of up to 4x4 complete primary packets (16x16 pixels) walked through the 4-wide BVH at
// once (Tracer::closestHitsPrimaryTile): a node is visited once for every packet of the tile
// that its frustum and farthest hit let in, instead of once a packet, so the levels the packets
// share are walked once (at a million 1-3-pixel spheres 2.6 times fewer visits than 16 walks;
// docs/performance.md). Packet p is the one at column p % 4 and row p / 4 of the tile.
constexpr int kTilePackets = 16;

// The sixteen side planes of the tile's packets, normals inwards: lanes 0-3 the left sides of
// the packets' columns 0-3, lanes 4-7 their right sides, 8-11 the top sides of rows 0-3 and 12-15
// their bottom sides. Each is the plane through the eye and the tile's rays along that column or
// row of pixel centres, so that packet (row i, column j) has the four planes of its own frustum.
struct alignas(64) PrimaryTilePlanes {
    float nx[kTilePackets], ny[kTilePackets], nz[kTilePackets];
};

struct Bvh4Node;
// What the walk reads of the scene: the wide nodes, and per slot of the BVH's leaf order its
// object, its radius (below 0 for an object that is not an untransformed sphere) and its
// primary constants (oc, c); other objects go to `other`, which tests the packet's rays against
// the object and takes the hits into `closest` (the callback runs only at such leaves).
struct PrimaryTileScene {
    const Bvh4Node* nodes = nullptr;
    const std::uint32_t* leafObjects = nullptr;
    const float* leafRadius = nullptr;
    const glm::vec4* leafPrimary = nullptr;
    Vec3 eye{0.0f};
    void (*other)(const void* context, std::uint32_t object, const PrimaryPacketRays& rays,
                  PrimaryClosest& closest) = nullptr;
    const void* context = nullptr;
};

// The walk of the packets in `packets` (bit p: packet p, all 16 lanes rays), whose directions are
// rays[p] and whose closest hits so far (the planes taken already) are closest[p]: every sphere a
// packet's frustum and farthest hit do not rule out is taken into it with primarySphereTake's
// operations, so each packet ends with the hits its own walk (Tracer::closestHitsPrimaryRays)
// finds, bit for bit. tests[p] counts its ray-sphere tests.
void primaryTileWalk(const PrimaryTileScene& scene, const PrimaryTilePlanes& planes,
                     const PrimaryPacketRays rays[], std::uint32_t packets,
                     PrimaryClosest closest[], std::uint64_t tests[]);

// `oc` (eye - centre) and `c` (|oc|^2 - r^2) are the sphere's per-frame constants; dx, dy, dz the
// rays' unit directions and tMax their intervals' ends (0 for a lane without a ray). Returns the
// lanes that hit within (0, tMax), their distances in t.
std::uint32_t primarySphereLanes(const Vec3& oc, float c, float radius, const float dx[],
                                 const float dy[], const float dz[], const float tMax[], float t[]);

}  // namespace paprsek
