// The Embree peer's packets (peer/embree_queries.h): rtcIntersect16 and rtcOccluded16, finished
// as its single rays are, give each lane what closestHit and occluded give its ray alone, so the
// bench's `embree` row, which shades through paprsek's lanes with them, renders what the peer's
// single rays render and differs from `trace` only in traversal.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>

#include "core/rng.h"
#include "peer/embree_queries.h"
#include "test_util.h"

namespace paprsek {
namespace {

std::string f3(float x, float y, float z) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", double(x), double(y), double(z));
    return buf;
}

TEST(EmbreePeer, PacketsFindWhatSingleRaysFind) {
    Rng rng(5);
    auto p = [&] { return f3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)); };
    std::string objects = R"({"type": "plane", "normal": [0, 1, 0], "offset": -4.5})";
    for (int i = 0; i < 40; ++i)
        objects += i % 2 ? R"(, {"type": "sphere", "center": )" + p() + R"(, "radius": 0.6})"
                         : R"(, {"type": "mesh", "vertices": [)" + p() + ", " + p() + ", " + p() +
                               R"(], "triangles": [[0, 1, 2]]})";
    objects += R"(, {"type": "box", "center": [0, 0, 0], "size": [1, 2, 1]})";
    auto scene = test::sceneFromText(R"({"camera": {"position": [0, 0, -20], "look_at": [0, 0, 0]},
      "lights": [{"position": [0, 30, 0]}], "objects": [)" +
                                     objects + "]}");
    EmbreeQueries q(*scene);
    std::size_t rays = 0, hits = 0, blocked = 0;
    for (int n = 0; n < 300; ++n) {
        ShadowPacket packet{};
        const Vec3 base(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-8, 8));
        for (int k = 0; k < kShadowLanes; ++k) {
            const Vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
            if (glm::length(d) == 0.0f || rng.uniform() < 0.1f) continue;
            packet.set(k, Ray{base, glm::normalize(d)}, rng.uniform() < 0.3f ? 6.0f : kInfinity);
        }
        TestCounter counter;
        Hit lanes[kShadowLanes];
        std::uint32_t objectsHit[kShadowLanes];
        const std::uint32_t met = q.closestLanes(packet, packet.active, lanes, objectsHit, counter);
        const std::uint32_t occ = q.occludedLanes(packet, packet.active, counter);
        for (int k = 0; k < kShadowLanes; ++k) {
            if (!(packet.active >> k & 1u)) {
                EXPECT_FALSE((met | occ) >> k & 1u);
                continue;
            }
            ++rays;
            const Interval iv{0.0f, packet.tMax[k]};
            Hit h;
            std::uint32_t object = 0;
            const bool single = q.closestHit(packet.ray(k), iv, h, object, counter);
            ASSERT_EQ((met >> k & 1u) != 0, single) << "packet " << n << ", lane " << k;
            EXPECT_EQ((occ >> k & 1u) != 0, q.occluded(packet.ray(k), iv, counter));
            blocked += occ >> k & 1u;
            if (!single) continue;
            ++hits;
            EXPECT_EQ(objectsHit[k], object);
            EXPECT_EQ(std::bit_cast<std::uint32_t>(lanes[k].t), std::bit_cast<std::uint32_t>(h.t));
            EXPECT_EQ(lanes[k].leaf, h.leaf);
            EXPECT_EQ(lanes[k].triangle, h.triangle);
        }
    }
    EXPECT_GT(hits, rays / 10);
    EXPECT_LT(hits, rays);
    EXPECT_GT(blocked, 0u);
}

}  // namespace
}  // namespace paprsek
