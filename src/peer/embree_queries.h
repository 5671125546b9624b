// The Embree 3 peer of `paprsek bench`: the scene's world-space spheres as Embree's analytic
// sphere primitive and its meshes as Embree triangles; planes, boxes, CSG and transformed shapes
// are tested by paprsek's own code beside Embree's result. Plugged into the tracer as its
// RayQueries, it renders the same image with the same shading, so that paprsek's BVH and Embree
// are compared side by side. Optional at build time (PAPRSEK_HAVE_EMBREE).
#pragma once

#include <cstdint>
#include <vector>

#include "core/thread_pool.h"
#include "lanes/shadow_packet.h"
#include "scene/scene.h"
#include "trace/tracer.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace paprsek {

class EmbreeQueries : public RayQueries {
  public:
    explicit EmbreeQueries(const Scene& scene);
    ~EmbreeQueries() override;
    EmbreeQueries(const EmbreeQueries&) = delete;
    EmbreeQueries& operator=(const EmbreeQueries&) = delete;

    bool closestHit(const Ray& ray, const Interval& iv, Hit& hit, std::uint32_t& object,
                    TestCounter& counter) const override;
    bool occluded(const Ray& ray, const Interval& iv, TestCounter& counter) const override;

    // Primary rays only, in packets of 16 (4x4 pixels), Embree's fastest path: the ObjectId per
    // pixel (kNoObject: nothing), row 0 at the top. Objects beside Embree are not tested here.
    void primaryPackets(const Camera& camera, int width, int height, ThreadPool& pool,
                        std::vector<std::uint32_t>& objects) const;

    // Shadow rays in packets of 16 (rtcOccluded16), the objects beside Embree tested per lane
    // by paprsek's code: the mask of lanes occluded, as lanes/shadow_packet.h's occludedPacket.
    std::uint32_t occludedLanes(const ShadowPacket& packet, std::uint32_t lanes,
                                TestCounter& counter) const override;
    // Closest hits in packets of 16 (rtcIntersect16), finished as closestHit finishes one ray's
    // (paprsek's sphere test on the sphere Embree found, the objects beside Embree per lane).
    std::uint32_t closestLanes(const ShadowPacket& packet, std::uint32_t lanes, Hit hits[],
                               std::uint32_t objects[], TestCounter& counter) const override;

    std::size_t spheres() const { return sphereObject_.size(); }
    std::size_t meshes() const { return meshObject_.size(); }
    std::size_t beside() const { return beside_.size(); }

  private:
    // One ray's Embree hit (geomID, primID, u, v at tfar) made paprsek's, then the objects
    // beside Embree tested within it.
    bool finishHit(const Ray& ray, const Interval& iv, unsigned geomID, unsigned primID, float u,
                   float v, float tfar, Hit& hit, std::uint32_t& object,
                   TestCounter& counter) const;
    const Scene& scene_;
    RTCDeviceTy* device_ = nullptr;
    RTCSceneTy* rtc_ = nullptr;
    unsigned sphereGeom_ = ~0u;
    std::vector<std::uint32_t> sphereObject_;  // primID of the sphere geometry -> object
    std::vector<std::uint32_t> meshObject_;    // geomID -> object (meshes)
    std::vector<std::uint32_t> beside_;        // objects paprsek tests itself
};

}  // namespace paprsek
