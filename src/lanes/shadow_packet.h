// Shadow rays as packets: up to kShadowLanes any-hit rays, each with its own origin, direction
// and end, share one traversal of the 4-wide BVH; every node's four boxes are tested against all
// the packet's rays at once, over the SIMD lanes of the target in use (src/lanes/simd.h).
//
// Exact by construction: a lane's box tests are those of Bvh::traverse's single ray (the same
// operations in the same order, NaN cases included), so it reaches the same leaves; untransformed
// spheres are tested over lanes with sphereRootsUnit's operations (no fused multiply-add: the
// project builds with -ffp-contract=off and the kernel calls no MulAdd), untransformed meshes with
// their own packet walk (lanes/mesh_lanes.h), every other object with the single-ray
// occluded(). So a lane is occluded exactly when Tracer::occluded says so for its
// ray, on every target; only the count of tests differs (no shadow cache, other order).
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"

namespace paprsek {

struct Hit;
struct MeshData;
struct Scene;
struct TestCounter;

constexpr int kShadowLanes = 16;

// The kernel reads whole SIMD groups of lanes: a group with an active lane must have all its
// lanes defined (value-initialise the packet, `ShadowPacket p{}`, or write whole groups, as
// lightRayLanes does); a group without one is not read.
struct alignas(64) ShadowPacket {
    float ox[kShadowLanes], oy[kShadowLanes], oz[kShadowLanes];
    float dx[kShadowLanes], dy[kShadowLanes], dz[kShadowLanes];
    float tMax[kShadowLanes];  // each ray's interval is (0, tMax)
    std::uint32_t active = 0;  // bit k: lane k holds a ray
    void set(int k, const Ray& r, float maxT) {
        ox[k] = r.origin.x;
        oy[k] = r.origin.y;
        oz[k] = r.origin.z;
        dx[k] = r.dir.x;
        dy[k] = r.dir.y;
        dz[k] = r.dir.z;
        tMax[k] = maxT;
        active |= 1u << k;
    }
    Ray ray(int k) const { return Ray{Vec3(ox[k], oy[k], oz[k]), Vec3(dx[k], dy[k], dz[k])}; }
};

// What the kernels read of a scene: the objects, and per object its centre and radius when it is
// an untransformed sphere (w < 0 otherwise), kept apart from the 200-byte objects so that the
// leaves' tests touch 16 bytes an object; per entry of Scene::planes its normal and offset when
// it is untransformed (planeLanes bit i), so that planes are tested over lanes too.
struct ShadowScene {
    const Scene* scene = nullptr;
    std::vector<glm::vec4> spheres;
    // Per object its triangles where it is an untransformed mesh (null otherwise), walked with the
    // packet's rays together (lanes/mesh_lanes.h).
    std::vector<const MeshData*> meshes;
    std::vector<glm::vec4> planes;         // xyz: normal, w: offset
    std::vector<std::uint8_t> planeLanes;  // per plane: 1 where `planes` holds it
    // Per slot of the BVH's leaf order (Bvh::indices): the object and its `spheres` entry, so
    // that a leaf's tests read contiguous memory instead of three arrays at random (at 100,000
    // spheres those misses were a third of the frame). Built with the BVH; rebuild after it.
    std::vector<std::uint32_t> leafObjects;
    std::vector<glm::vec4> leafSpheres;
    explicit ShadowScene(const Scene& s);
};

// The mask of active lanes whose ray meets an object in (0, tMax); of `lanes` only, where given.
// Bit i of `skipPlanes` leaves out plane i of `planes` (the first 64), for a caller that knows
// it cannot occlude any of the lanes (Tracer::planesAside).
std::uint32_t occludedPacket(const ShadowScene& scene, const ShadowPacket& packet,
                             std::uint32_t lanes, std::uint64_t skipPlanes, TestCounter& counter);
inline std::uint32_t occludedPacket(const ShadowScene& scene, const ShadowPacket& packet,
                                    TestCounter& counter) {
    return occludedPacket(scene, packet, packet.active, 0, counter);
}
// The same where only the planes and `objects[0..count)` (Scene::objects indices of bounded
// objects: an occluder list, trace/occluder_lists.h) can occlude the lanes of `lanes`: each
// listed object tested over the lanes not yet occluded, in the list's order.
std::uint32_t occludedListed(const ShadowScene& scene, const ShadowPacket& packet,
                             std::uint32_t lanes, const std::uint32_t* objects, std::uint32_t count,
                             std::uint64_t skipPlanes, TestCounter& counter);

// One light's sides of the planes of ShadowScene::planes (the first 64), over lanes: each plane's
// normal and offset, the side the light is on (+1 or -1; 0: near the plane, or a plane that is
// not ShadowScene's lane plane) and the margin the points must keep on that side
// (Tracer::planesAside). Padded with side-0 planes to a whole number of kPlaneGroup.
constexpr std::size_t kPlaneGroup = 16;
struct LightPlaneSides {
    std::vector<float> nx, ny, nz, c, side, margin;
};
// Bit j where every point of the box [lo, hi] lies on plane j's light side, at least
// margin + grow from it.
std::uint64_t planesAsideLanes(const LightPlaneSides& sides, const float lo[3], const float hi[3],
                               float grow);

// The closest hits of the active lanes' rays in (0, tMax) (reflection and refraction rays): the
// mask of lanes that hit, with hits[k] and objects[k] (the top-level object) of each, bit for
// bit Tracer::closestHit's for the lane's ray, ties included (of objects at one distance the
// lowest index wins). The packet's tMax of a lane that hits becomes the float above its distance.
std::uint32_t closestPacket(const ShadowScene& scene, ShadowPacket& packet, Hit hits[],
                            std::uint32_t objects[], TestCounter& counter);

}  // namespace paprsek
