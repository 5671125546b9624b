// Triangle meshes against packets of rays over SIMD lanes: up to kShadowLanes rays, each with its
// own origin, direction and end (a ShadowPacket: shadow rays, or a tile's primary rays from the
// eye), share one walk of the mesh's 4-wide BVH, each node's boxes tested against every ray at
// once; at a leaf each triangle is tested against all the rays still in it at once (the thesis's
// "4 rays x 1 object", section 3.1.6, made 16 and applied to triangles).
//
// Exact by construction: a lane's box tests are those of Bvh::traverseLeaves's single ray
// (lanes/packet_ops-inl.h), and its triangle test is intersectTriangle's operations in their
// order (no fused multiply-add), and the leaf rule is MeshClosest's (geometry/mesh.h), whose
// answer does not depend on the order the leaves come in; so a lane finds what intersectMesh and
// occludedMesh find for its ray, bit for bit, on every target (tests/render/test_mesh_lanes.cpp):
// occluded or not; the nearest triangle, of several at one distance the one of the lowest leaf
// slot, with its distance and barycentrics.
#pragma once

#include <cstdint>

#include "lanes/shadow_packet.h"

namespace paprsek {

struct MeshData;
struct TestCounter;

// The closest hits of a packet's lanes on a mesh: per lane the distance, the barycentrics and
// the triangle (an index into MeshData::indices / 3, as Hit::triangle).
struct alignas(64) MeshLaneHits {
    float t[kShadowLanes], b1[kShadowLanes], b2[kShadowLanes];
    std::uint32_t triangle[kShadowLanes];
};

// The lanes of `lanes` whose ray meets a triangle of the mesh in (0, tMax).
std::uint32_t occludedMeshLanes(const MeshData& mesh, const ShadowPacket& packet,
                                std::uint32_t lanes, TestCounter& counter);
// The lanes of `lanes` whose ray meets a triangle of the mesh in (0, tMax), with each one's
// closest hit in `hits` (intersectMesh's for the lane's ray over (0, tMax)).
std::uint32_t closestMeshLanes(const MeshData& mesh, const ShadowPacket& packet,
                               std::uint32_t lanes, MeshLaneHits& hits, TestCounter& counter);

}  // namespace paprsek
