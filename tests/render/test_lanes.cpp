// The lane kernels (src/lanes) at every SIMD target this binary holds: the shadow packet's
// occlusion is the single ray's, lane for lane, on random scenes and rays made to hit the
// kernel's corner cases; the packets' rays are the camera's; every shipped scene renders at every
// target the bytes of the scalar shading (--no-shadow-packets: no lane code in the shading), and
// id-exact equals the trace at each.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

#include "core/image_compare.h"
#include "core/rng.h"
#include "frame/adaptive_grid.h"
#include "frame/frame_renderer.h"
#include "frame/proxy_plan.h"
#include "frame_test_util.h"
#include "lanes/fill_lanes.h"
#include "lanes/image_lanes.h"
#include "lanes/primary_lanes.h"
#include "lanes/shadow_packet.h"
#include "lanes/simd.h"
#include "lanes/surface_lanes.h"
#include "lanes/texture_lanes.h"
#include "scene/camera.h"
#include "scene/texture.h"
#include "simd_test_util.h"
#include "test_util.h"
#include "trace/tracer.h"

namespace paprsek {
namespace {

using test::AtTarget;
using test::targetNames;

std::string f3(float x, float y, float z) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", double(x), double(y), double(z));
    return buf;
}

// Spheres (some scaled by a transform, so not the kernel's lane spheres), boxes, a mesh, a CSG
// difference and a plane, in a 10-unit cube.
std::shared_ptr<const Scene> randomScene(
    std::uint64_t seed, const std::string& lights = R"([{"position": [0, 30, 0]}])") {
    Rng rng(seed);
    auto p = [&] { return f3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)); };
    std::string objects = R"({"type": "plane", "normal": [0, 1, 0], "offset": -4.5})";
    for (int i = 0; i < 60; ++i) {
        const float r = rng.uniform(0.05f, 1.2f);
        char rs[32];
        std::snprintf(rs, sizeof rs, "%.9g", double(r));
        const int kind = i % 6;
        if (kind < 3) {
            objects += R"(, {"type": "sphere", "center": )" + p() + R"(, "radius": )" + rs + "}";
        } else if (kind == 3) {
            objects += R"(, {"type": "sphere", "center": [0, 0, 0], "radius": )" + std::string(rs) +
                       R"(, "transform": {"translate": )" + p() + R"(, "scale": [1, 0.5, 2]}})";
        } else if (kind == 4) {
            objects += R"(, {"type": "box", "center": )" + p() + R"(, "size": [0.8, 0.3, 1.1])" +
                       (i % 12 == 4 ? R"(, "transform": {"rotate": [20, 35, 0]}})" : "}");
        } else {
            objects += R"(, {"type": "mesh", "vertices": [)" + p() + ", " + p() + ", " + p() +
                       R"(], "triangles": [[0, 1, 2]]})";
        }
    }
    // Two spheres alike: ties, which the lowest index wins.
    objects += R"(, {"type": "sphere", "center": [2, -1, 0.5], "radius": 0.7})";
    objects += R"(, {"type": "sphere", "center": [2, -1, 0.5], "radius": 0.7})";
    objects += R"(, {"type": "csg", "op": "difference", "children": [
        {"type": "sphere", "center": [1, 1, 1], "radius": 1.5},
        {"type": "box", "center": [1, 1, 1], "size": [0.5, 0.5, 4]}]})";
    return test::sceneFromText(R"({"camera": {"position": [0, 0, -20], "look_at": [0, 0, 0]},
      "lights": )" + lights + R"(, "objects": [)" +
                               objects + "]}");
}

TEST_P(AtTarget, ShadowPacketsOccludeExactlyAsSingleRays) {
    std::size_t rays = 0, occludedRays = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        auto scene = randomScene(seed);
        Tracer tracer(*scene, TraceOptions{});
        ShadowScene shadows(*scene);
        Tracer::State st = tracer.makeState();
        Rng rng(seed * 977);
        for (int n = 0; n < 400; ++n) {
            ShadowPacket packet{};  // value-initialised: every lane defined
            // Rays of one packet share a neighbourhood and a target, as a tile's do; some lanes
            // are empty, some axis-aligned (infinite reciprocals), some start on an object.
            const Vec3 base(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6));
            const Vec3 target(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-8, 8));
            for (int k = 0; k < kShadowLanes; ++k) {
                if (rng.uniform() < 0.15f) continue;
                Vec3 o = base + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                const float pick = rng.uniform();
                if (pick < 0.2f) {
                    const glm::vec4& s = shadows.spheres[1 + std::size_t(k) % 3];
                    if (s.w > 0.0f) o = Vec3(s) + Vec3(s.w, 0.0f, 0.0f);  // on a sphere
                }
                Vec3 d = target - o;
                if (pick > 0.9f) d = Vec3(0.0f, rng.uniform() < 0.5f ? 1.0f : -1.0f, 0.0f);
                if (glm::length(d) == 0.0f) continue;
                const float len = glm::length(d);
                d /= len;
                packet.set(k, Ray{o, d}, rng.uniform() < 0.2f ? kInfinity : len);
            }
            TestCounter counter;
            const std::uint32_t got = occludedPacket(shadows, packet, counter);
            for (int k = 0; k < kShadowLanes; ++k) {
                const bool active = packet.active >> k & 1u;
                const bool lane = got >> k & 1u;
                if (!active) {
                    EXPECT_FALSE(lane) << "an empty lane is never occluded";
                    continue;
                }
                const bool single = tracer.occluded(packet.ray(k), packet.tMax[k], -1, st);
                ++rays;
                occludedRays += single;
                ASSERT_EQ(lane, single) << "seed " << seed << ", packet " << n << ", lane " << k;
            }
        }
    }
    // Both answers are well represented.
    EXPECT_GT(occludedRays, rays / 10);
    EXPECT_LT(occludedRays, rays - rays / 10);
}

// The shadow volume's lists (trace/occluder_lists.h): every object whose test succeeds for a
// shadow ray from a point of an object is on that object's list, and a packet of such rays
// through the lists is occluded lane for lane as single rays through the BVH are. Hit points
// on random objects of every kind, toward a far light and one among the objects.
TEST_P(AtTarget, OccluderListsHoldEveryOccluderAndChangeNoShadow) {
    std::size_t checked = 0, occluders = 0, listedLanes = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        auto scene =
            randomScene(seed, R"([{"position": [0, 30, 0]}, {"position": [0.3, 0.2, -0.4]}])");
        Tracer lists(*scene, TraceOptions{});
        TraceOptions plain;
        plain.occluderLists = false;
        Tracer bvh(*scene, plain);
        ASSERT_GT(lists.occluderLists().kept(), 0u);
        Tracer::State st = bvh.makeState();
        Rng rng(seed * 31);
        for (int n = 0; n < 300; ++n) {
            const std::size_t light = std::size_t(n % 2);
            const Vec3 lightPos = scene->lights[light].position;
            ShadowPacket packet{};
            std::uint32_t objects[kShadowLanes];
            for (int k = 0; k < kShadowLanes; ++k) {
                objects[k] = kNoObjectIndex;
                // A ray from outside at a random bounded object's box.
                const std::uint32_t target = scene->bounded[rng.next() % scene->bounded.size()];
                const Aabb& b = scene->objects[target].prim.bounds;
                const Vec3 to =
                    b.lo + (b.hi - b.lo) * Vec3(rng.uniform(), rng.uniform(), rng.uniform());
                const Vec3 from(rng.uniform(-12, 12), rng.uniform(-12, 12), rng.uniform(-12, 12));
                const Ray ray{from, glm::normalize(to - from)};
                Hit hit;
                std::uint32_t object = 0;
                TestCounter counter;
                if (!bvh.closestHit(ray, Interval{}, hit, object, counter)) continue;
                const SurfacePoint sp = surfaceAt(ray, hit, false);
                const bool outside = glm::dot(ray.dir, sp.ng) < 0.0f;
                LightRay lr;
                if (!lightRay(sp.p, sp.pError, outside ? sp.n : -sp.n, outside ? sp.ng : -sp.ng,
                              lightPos, scene->scale, lr))
                    continue;
                packet.set(k, lr.shadow, lr.maxT);
                objects[k] = object;
                const std::uint32_t *begin, *end;
                if (!lists.occluderLists().find(light, object, begin, end)) continue;
                ++listedLanes;
                for (std::uint32_t j : scene->bounded) {
                    if (!occluded(scene->objects[j].prim, lr.shadow, Interval{0.0f, lr.maxT},
                                  counter))
                        continue;
                    ++occluders;
                    EXPECT_NE(std::find(begin, end, j), end)
                        << "seed " << seed << ": object " << j << " occludes a ray from object "
                        << object << " toward light " << light << " but is not on its list";
                }
                ++checked;
            }
            TestCounter counter;
            const std::uint32_t got = lists.occludedLanes(packet, light, objects, counter);
            for (int k = 0; k < kShadowLanes; ++k) {
                if (!(packet.active >> k & 1u)) continue;
                ASSERT_EQ(got >> k & 1u,
                          bvh.occluded(packet.ray(k), packet.tMax[k], int(light), st) ? 1u : 0u)
                    << "seed " << seed << ", packet " << n << ", lane " << k;
            }
        }
    }
    // Lists were asked, and many of their rays were blocked.
    EXPECT_GT(checked, 5000u);
    EXPECT_GT(listedLanes, 5000u);
    EXPECT_GT(occluders, 500u);
}

// Planes a packet's points and the light lie clear of on one side are left out of its shadow
// test (Tracer::planesAside): never one that a ray of the packet meets. A room of six planes (two
// of them tilted) and spheres; tiles of points hovering from 1e-7 to 1 above a wall; lights
// inside, outside, and from 1e-6 to 0.1 off a wall on either side, at scales from 1e-3 to 1e4.
TEST_P(AtTarget, PlanesAsideOfAPacketOccludeNoneOfItsRays) {
    std::size_t rays = 0, occludedRays = 0, asidePlanes = 0, packets = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        Rng rng(seed * 7919);
        const float unit = std::pow(10.0f, float(seed % 8) - 3.0f);  // 1e-3 ... 1e4
        struct Wall {
            Vec3 n;
            float c;
        };
        std::vector<Wall> walls = {{{0, 1, 0}, -5},
                                   {{0, -1, 0}, -5},
                                   {{1, 0, 0}, -5},
                                   {{-1, 0, 0}, -5},
                                   {glm::normalize(Vec3(0.3f, 0, 1)), -5},
                                   {glm::normalize(Vec3(-0.2f, 0.1f, -1)), -5}};
        std::string objects, lights;
        for (Wall& w : walls) {
            w.c *= unit;
            objects += std::string(objects.empty() ? "" : ", ") +
                       R"({"type": "plane", "normal": )" + f3(w.n.x, w.n.y, w.n.z) +
                       R"(, "offset": )" + std::to_string(w.c) + "}";
        }
        for (int i = 0; i < 12; ++i)
            objects += R"(, {"type": "sphere", "center": )" +
                       f3(rng.uniform(-4, 4) * unit, rng.uniform(-4, 4) * unit,
                          rng.uniform(-4, 4) * unit) +
                       R"(, "radius": )" + std::to_string(rng.uniform(0.1f, 0.8f) * unit) + "}";
        std::vector<Vec3> lightPos;
        for (int i = 0; i < 6; ++i) {
            Vec3 l(rng.uniform(-4.5f, 4.5f), rng.uniform(-4.5f, 4.5f), rng.uniform(-4.5f, 4.5f));
            l *= unit;
            if (i >= 2) {  // just off a wall, on either side
                const Wall& w = walls[std::size_t(i) % walls.size()];
                const float off = std::pow(10.0f, rng.uniform(-6.0f, -1.0f)) * unit *
                                  (rng.uniform() < 0.5f ? -1.0f : 1.0f);
                l += (w.c + off - glm::dot(w.n, l)) * w.n;
            }
            if (i == 5) l = Vec3(0.0f, 9.0f, 0.0f) * unit;  // outside the room
            lightPos.push_back(l);
            lights += std::string(lights.empty() ? "" : ", ") + R"({"position": )" +
                      f3(l.x, l.y, l.z) + "}";
        }
        auto scene =
            test::sceneFromText(R"({"camera": {"position": [0, 0, -3], "look_at": [0, 0, 0]},
          "lights": [)" + lights +
                                R"(], "objects": [)" + objects + "]}");
        Tracer tracer(*scene, TraceOptions{});
        TraceOptions plain;
        plain.occluderLists = false;
        Tracer reference(*scene, plain);
        Tracer::State st = reference.makeState();
        for (int n = 0; n < 300; ++n) {
            const std::size_t light = std::size_t(n) % lightPos.size();
            const Wall& w = walls[rng.next() % walls.size()];
            // A tile's patch of one wall, lifted off it toward the room.
            const Vec3 u = glm::normalize(glm::cross(w.n, Vec3(0.3f, 0.5f, 0.7f)));
            const Vec3 v = glm::cross(w.n, u);
            const Vec3 at = w.c * w.n + (rng.uniform(-3, 3) * u + rng.uniform(-3, 3) * v) * unit;
            const float patch = std::pow(10.0f, rng.uniform(-4.0f, 0.0f)) * unit;
            ShadowPacket packet{};
            std::uint32_t objects[kShadowLanes];
            Aabb points;  // of the points with a ray
            for (int k = 0; k < kShadowLanes; ++k) {
                objects[k] = kNoObjectIndex;
                const float lift = std::pow(10.0f, rng.uniform(-7.0f, 0.0f)) * unit;
                const Vec3 p = at + patch * (rng.uniform() * u + rng.uniform() * v) + lift * w.n;
                LightRay lr;
                // Half the points at the largest offset lightRay makes (its cap), half at none.
                const float pError = rng.next() % 2 ? kInfinity : 0.0f;
                if (!lightRay(p, pError, w.n, w.n, lightPos[light], scene->scale, lr)) continue;
                packet.set(k, lr.shadow, lr.maxT);
                points.extend(p);
            }
            if (!packet.active) continue;
            ++packets;
            const std::uint64_t aside = tracer.planesAside(points, light);
            asidePlanes += std::size_t(std::popcount(aside));
            TestCounter counter;
            const std::uint32_t got = tracer.occludedLanes(packet, light, objects, counter, aside);
            for (int k = 0; k < kShadowLanes; ++k) {
                if (!(packet.active >> k & 1u)) continue;
                const bool single =
                    reference.occluded(packet.ray(k), packet.tMax[k], int(light), st);
                ++rays;
                occludedRays += single;
                ASSERT_EQ((got >> k & 1u) != 0, single)
                    << "seed " << seed << ", packet " << n << ", lane " << k;
            }
        }
    }
    // Most packets leave most walls out, and both answers are well represented.
    EXPECT_GT(asidePlanes, packets * 3);
    EXPECT_GT(occludedRays, rays / 10);
    EXPECT_LT(occludedRays, rays - rays / 10);
}

TEST_P(AtTarget, ClosestPacketsHitExactlyAsSingleRays) {
    std::size_t rays = 0, hitRays = 0, laneObjects = 0;
    // Hits per object kind, in world space [0] and under a transform [1].
    std::size_t kindHits[std::variant_size_v<Shape>][2] = {};
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        auto scene = randomScene(seed);
        Tracer tracer(*scene, TraceOptions{});
        ShadowScene packets(*scene);
        Rng rng(seed * 1013);
        for (int n = 0; n < 400; ++n) {
            // Mirror rays of a tile: nearby origins, spread directions; some lanes empty, some
            // along an axis, some from a point on a sphere.
            ShadowPacket packet{};
            const Vec3 base(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6));
            for (int k = 0; k < kShadowLanes; ++k) {
                if (rng.uniform() < 0.15f) continue;
                Vec3 o = base + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                const float pick = rng.uniform();
                if (pick < 0.2f) {
                    const glm::vec4& s = packets.spheres[1 + std::size_t(k) % 3];
                    if (s.w > 0.0f) o = Vec3(s) + Vec3(0.0f, s.w, 0.0f);
                }
                Vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                if (pick > 0.9f) d = Vec3(rng.uniform() < 0.5f ? 1.0f : -1.0f, 0.0f, 0.0f);
                if (pick > 0.8f && pick <= 0.9f) d = Vec3(2, -1, 0.5f) - o;  // at the twins
                if (glm::length(d) == 0.0f) continue;
                packet.set(k, Ray{o, glm::normalize(d)}, kInfinity);
            }
            Hit hits[kShadowLanes];
            std::uint32_t objects[kShadowLanes];
            TestCounter counter;
            ShadowPacket traced = packet;
            const std::uint32_t met = closestPacket(packets, traced, hits, objects, counter);
            for (int k = 0; k < kShadowLanes; ++k) {
                const bool lane = met >> k & 1u;
                if (!(packet.active >> k & 1u)) {
                    EXPECT_FALSE(lane) << "an empty lane never hits";
                    continue;
                }
                Hit h;
                std::uint32_t object = 0;
                const bool single =
                    tracer.closestHit(packet.ray(k), Interval{}, h, object, counter);
                ++rays;
                ASSERT_EQ(lane, single) << "seed " << seed << ", packet " << n << ", lane " << k;
                if (!single) continue;
                ++hitRays;
                laneObjects += packets.spheres[object].w >= 0.0f;
                const Primitive& hitObject = scene->objects[object].prim;  // (a CSG node's leaf
                ++kindHits[std::size_t(shapeKind(hitObject.shape))]        //  is its own kind)
                          [hitObject.worldFromObject.isIdentity() ? 0 : 1];
                ASSERT_EQ(objects[k], object) << "seed " << seed << ", packet " << n;
                EXPECT_EQ(std::bit_cast<std::uint32_t>(hits[k].t),
                          std::bit_cast<std::uint32_t>(h.t));
                EXPECT_EQ(hits[k].leaf, h.leaf);
                EXPECT_EQ(hits[k].triangle, h.triangle);
                EXPECT_EQ(hits[k].b1, h.b1);
                EXPECT_EQ(hits[k].b2, h.b2);
                EXPECT_EQ(hits[k].flip, h.flip);
            }
        }
    }
    // Every shape kind was hit (and the spheres and boxes also under a transform): the lanes
    // are held to the single rays on each kind, so a kind added to Shape must join randomScene.
    for (std::size_t k = 0; k < std::variant_size_v<Shape>; ++k) {
        const ShapeKind kind = ShapeKind(k);
        EXPECT_GT(kindHits[k][0], 0u) << shapeKindName(kind);
        if (kind == ShapeKind::Sphere || kind == ShapeKind::Box) {
            EXPECT_GT(kindHits[k][1], 0u) << "transformed " << shapeKindName(kind);
        }
    }
    // Hits and misses, lane spheres and the other kinds all represented.
    EXPECT_GT(hitRays, rays / 10);
    EXPECT_LT(hitRays, rays - rays / 10);
    EXPECT_GT(laneObjects, hitRays / 10);
    EXPECT_LT(laneObjects, hitRays - hitRays / 10);
}

// A camera `reach` units before the random scenes' cube (inside it when small), looking at a
// point near its middle.
CameraDesc randomView(Rng& rng, float reach, float fovY) {
    CameraDesc desc;
    desc.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), -1.0f) * reach;
    desc.lookAt = Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    desc.fovY = fovY;
    return desc;
}

// visit(tracer, tx, ty, whole) for each 16x16 tile of a w x h view of `scene`, with the tile's
// whole packets (Tracer::wholeTilePackets).
template <class Visit>
void eachViewTile(const Scene& scene, const CameraDesc& desc, int w, int h, Visit&& visit) {
    Tracer tracer(scene, TraceOptions{});
    tracer.setCamera(Camera::fromDesc(desc, w, h));
    for (int ty = 0; ty < h; ty += 16)
        for (int tx = 0; tx < w; tx += 16)
            visit(tracer, tx, ty, tracer.wholeTilePackets(tx, ty, w, h));
}

// A tile's packets walked together find each ray's single-ray hit bit for bit (ties, the lane
// spheres and the other kinds included) from cameras outside, at the edge of and inside the
// random scenes' cube, at sizes with partial tiles on the right and bottom.
TEST_P(AtTarget, PrimaryTilesHitExactlyAsSingleRays) {
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    std::size_t rays = 0, hitRays = 0, otherKinds = 0, tiles = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        auto scene = randomScene(seed);
        Rng rng(seed * 7919);
        ShadowScene lanes(*scene);
        for (int view = 0; view < 3; ++view) {
            const float reach = view == 0 ? 20.0f : view == 1 ? 7.0f : 3.0f;
            const CameraDesc desc = randomView(rng, reach, view == 2 ? 100.0f : 50.0f);
            const int w = 100 + 13 * view, h = 75 + 6 * view;
            TestCounter counter;
            Tracer::PrimaryTile tile;
            eachViewTile(
                *scene, desc, w, h, [&](const Tracer& tracer, int tx, int ty, std::uint32_t whole) {
                    for (int p = 0; p < kTilePackets; ++p) {
                        const int bx = tx + 4 * (p % 4), by = ty + 4 * (p / 4);
                        EXPECT_EQ(whole >> p & 1u, std::uint32_t(bx + 4 <= w && by + 4 <= h))
                            << "the whole packets, and only they";
                    }
                    if (!whole) return;
                    ++tiles;
                    ASSERT_TRUE(tracer.closestHitsPrimaryTile(tx, ty, whole, tile, counter));
                    for (std::uint32_t m = whole; m; m &= m - 1) {
                        const int p = std::countr_zero(m);
                        EXPECT_GT(tile.tests[p], 0u);
                        for (int k = 0; k < kLanes; ++k) {
                            const int x = tx + 4 * (p % 4) + k % 4, y = ty + 4 * (p / 4) + k / 4;
                            const Ray ray = tracer.camera().primaryRay(x, y);
                            ASSERT_EQ(std::bit_cast<std::uint32_t>(tile.rays[p].dx[k]),
                                      std::bit_cast<std::uint32_t>(ray.dir.x));
                            ASSERT_EQ(std::bit_cast<std::uint32_t>(tile.rays[p].dz[k]),
                                      std::bit_cast<std::uint32_t>(ray.dir.z));
                            Hit hit;
                            std::uint32_t object = 0;
                            const bool single = tracer.closestHitPrimary(ray, hit, object, counter);
                            ++rays;
                            const ObjectId id = single ? objectIdFromIndex(object) : kNoObject;
                            ASSERT_EQ(tile.hits[p].objects[k], id)
                                << "seed " << seed << ", view " << view << ", pixel " << x << ","
                                << y;
                            if (!single) continue;
                            ++hitRays;
                            otherKinds += !(lanes.spheres[object].w >= 0.0f);
                            ASSERT_EQ(std::bit_cast<std::uint32_t>(tile.hits[p].t[k]),
                                      std::bit_cast<std::uint32_t>(hit.t))
                                << "seed " << seed << ", view " << view;
                        }
                    }
                });
        }
    }
    EXPECT_GT(tiles, 100u);
    EXPECT_GT(hitRays, rays / 4);
    EXPECT_LT(hitRays, rays - rays / 20);
    EXPECT_GT(otherKinds, hitRays / 20) << "boxes, meshes, CSG and scaled spheres are hit too";
}

// The same for rays through any point of their pixels (supersampling's jittered samples, the
// pixels' corners and edges included): the planes through the packets' outer pixel edges cull
// none of their hits.
TEST_P(AtTarget, PrimaryTilesThroughAnyPointOfThePixelsHitAsSingleRays) {
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    std::size_t rays = 0, hitRays = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        auto scene = randomScene(seed);
        Rng rng(seed * 104729);
        for (int view = 0; view < 2; ++view) {
            const CameraDesc desc = randomView(rng, view == 0 ? 16.0f : 4.0f, 45.0f);
            TestCounter counter;
            Tracer::PrimaryTile tile;
            eachViewTile(
                *scene, desc, 96, 64,
                [&](const Tracer& tracer, int tx, int ty, std::uint32_t whole) {
                    Ray sample[kTilePackets][kLanes];
                    for (int p = 0; p < kTilePackets; ++p)
                        for (int k = 0; k < kLanes; ++k) {
                            const int x = tx + 4 * (p % 4) + k % 4, y = ty + 4 * (p / 4) + k / 4;
                            // Corners and edges of the pixel, and points inside it.
                            const float pick = rng.uniform();
                            const float u = pick < 0.2f ? 0.0f : pick < 0.4f ? 1.0f : rng.uniform();
                            const float v = pick < 0.1f || pick > 0.9f ? 1.0f - u : rng.uniform();
                            sample[p][k] = tracer.camera().rayThrough(float(x) + u, float(y) + v);
                            tile.rays[p].dx[k] = sample[p][k].dir.x;
                            tile.rays[p].dy[k] = sample[p][k].dir.y;
                            tile.rays[p].dz[k] = sample[p][k].dir.z;
                        }
                    ASSERT_TRUE(tracer.closestHitsPrimaryTileThrough(tx, ty, whole, tile, counter));
                    for (std::uint32_t m = whole; m; m &= m - 1) {
                        const int p = std::countr_zero(m);
                        for (int k = 0; k < kLanes; ++k) {
                            Hit hit;
                            std::uint32_t object = 0;
                            const bool single =
                                tracer.closestHitPrimary(sample[p][k], hit, object, counter);
                            ++rays;
                            hitRays += single;
                            ASSERT_EQ(tile.hits[p].objects[k],
                                      single ? objectIdFromIndex(object) : kNoObject)
                                << "seed " << seed << ", view " << view;
                            if (single) {
                                ASSERT_EQ(std::bit_cast<std::uint32_t>(tile.hits[p].t[k]),
                                          std::bit_cast<std::uint32_t>(hit.t));
                            }
                        }
                    }
                });
        }
    }
    EXPECT_GT(hitRays, rays / 4);
    EXPECT_LT(hitRays, rays - rays / 20);
}

TEST_P(AtTarget, PrimaryRayLanesAreTheCamerasRaysBitForBit) {
    CameraDesc desc;
    desc.position = Vec3(0.3f, 1.7f, -9.1f);
    desc.lookAt = Vec3(0.2f, -0.4f, 2.0f);
    desc.fovY = 53.0f;
    for (auto [w, h] : {std::pair{642, 481}, std::pair{37, 5}}) {
        const Camera cam = Camera::fromDesc(desc, w, h);
        std::size_t differing = 0;
        for (int y0 = 0; y0 < h; y0 += 4)
            for (int x0 = 0; x0 < w; x0 += 4) {
                alignas(64) float dx[kPrimaryLanes], dy[kPrimaryLanes], dz[kPrimaryLanes];
                primaryRayLanes(cam, x0, y0, dx, dy, dz);
                for (int k = 0; k < kPrimaryLanes; ++k) {
                    const int x = std::min(x0 + k % 4, w - 1), y = std::min(y0 + k / 4, h - 1);
                    const Vec3 d = cam.primaryRay(x, y).dir;
                    differing += !(d.x == dx[k] && d.y == dy[k] && d.z == dz[k]);
                }
            }
        EXPECT_EQ(differing, 0u) << w << "x" << h;
    }
}

// The surface kernel against surfaceAt and shadeLanes's scalar view of the point, bit for bit
// (the point put back on its surface and its error bound among them), on random spheres and planes,
// rays from either side, hits at the centre (a zero normal) and lanes of neither kind in between.
TEST_P(AtTarget, SurfaceLanesAreSurfaceAtBitForBit) {
    Rng rng(77);
    const auto same = [](float a, float b) {
        return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
    };
    const auto unit = [&] {
        const Vec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        return glm::length(v) > 1e-3f ? glm::normalize(v) : Vec3(0, 1, 0);
    };
    std::size_t checked = 0, differing = 0, insides = 0;
    for (int packet = 0; packet < 3000; ++packet) {
        SurfaceLanes sl;
        PhongLanes ph;
        Primitive prims[kPhongLanes];
        Ray rays[kPhongLanes];
        float t[kPhongLanes];
        for (int k = 0; k < kPhongLanes; ++k) {
            const int kind = int(rng.uniform(0, 3));  // sphere, plane, neither
            const Vec3 c(rng.uniform(-50, 50), rng.uniform(-5, 5), rng.uniform(-50, 50));
            rays[k] = Ray{Vec3(rng.uniform(-60, 60), rng.uniform(-9, 9), rng.uniform(-60, 60)),
                          unit() * rng.uniform(0.5f, 2.0f)};
            t[k] = rng.uniform(0.0f, 80.0f);
            if (kind == 0) {
                const float r = rng.uniform(0.01f, 9.0f);
                prims[k].shape = Sphere(c, r);
                // Every 16th sphere lane is hit at its centre: no length to divide by.
                if (packet % 16 == k) {
                    rays[k].origin = c;
                    t[k] = 0.0f;
                }
                sl.cx[k] = c.x, sl.cy[k] = c.y, sl.cz[k] = c.z, sl.r[k] = r;
                sl.spheres |= 1u << k;
            } else if (kind == 1) {
                Plane pl;
                pl.normal = unit();
                pl.uAxis = unit();
                pl.vAxis = glm::cross(pl.normal, pl.uAxis);
                pl.uvScale = rng.uniform(0.1f, 8.0f);
                pl.offset = rng.uniform(-20.0f, 20.0f);
                prims[k].shape = pl;
                sl.cx[k] = pl.normal.x, sl.cy[k] = pl.normal.y, sl.cz[k] = pl.normal.z;
                sl.ux[k] = pl.uAxis.x, sl.uy[k] = pl.uAxis.y, sl.uz[k] = pl.uAxis.z;
                sl.vx[k] = pl.vAxis.x, sl.vy[k] = pl.vAxis.y, sl.vz[k] = pl.vAxis.z;
                sl.uvScale[k] = pl.uvScale;
                sl.w[k] = pl.offset;
                sl.planes |= 1u << k;
            } else {
                continue;
            }
            sl.ox[k] = rays[k].origin.x, sl.oy[k] = rays[k].origin.y, sl.oz[k] = rays[k].origin.z;
            sl.dx[k] = rays[k].dir.x, sl.dy[k] = rays[k].dir.y, sl.dz[k] = rays[k].dir.z;
            sl.t[k] = t[k];
        }
        surfaceLanes(sl, ph);
        for (int k = 0; k < kPhongLanes; ++k) {
            if (!((sl.spheres | sl.planes) >> k & 1u)) continue;
            Hit hit;
            hit.t = t[k];
            hit.leaf = &prims[k];
            const SurfacePoint sp = surfaceAt(rays[k], hit, false);
            const bool outside = glm::dot(rays[k].dir, sp.ng) < 0.0f;
            insides += !outside;
            const Vec3 n = outside ? sp.n : -sp.n, e = -rays[k].dir;
            bool ok = (sl.outside >> k & 1u) == unsigned(outside) && same(ph.perr[k], sp.pError);
            for (int a = 0; a < 3; ++a) {
                const float* lanesP[3] = {ph.px, ph.py, ph.pz};
                const float* lanesN[3] = {sl.nx, sl.ny, sl.nz};
                const float* lanesS[3] = {ph.nx, ph.ny, ph.nz};
                const float* lanesG[3] = {ph.gx, ph.gy, ph.gz};
                const float* lanesE[3] = {ph.ex, ph.ey, ph.ez};
                ok = ok && same(lanesP[a][k], sp.p[a]) && same(lanesN[a][k], sp.n[a]) &&
                     same(lanesS[a][k], n[a]) && same(lanesG[a][k], n[a]) &&
                     same(lanesE[a][k], e[a]);
            }
            if (sl.planes >> k & 1u) ok = ok && same(sl.u[k], sp.uv.x) && same(sl.v[k], sp.uv.y);
            differing += !ok;
            ++checked;
        }
    }
    EXPECT_EQ(differing, 0u) << "of " << checked << " lanes";
    EXPECT_GT(checked, 25000u);
    EXPECT_GT(insides, checked / 4);  // both sides seen
}

// The fill's pixels in lanes: each lane's column, row, u, v and triangle as the square's
// row-major walk and SquareRamp::upper give them, for squares of every shape the grid makes
// (powers of two, clipped at the image's edge to any width, one pixel wide) and chunks that
// end inside the lanes.
TEST_P(AtTarget, FillPixelLanesWalkTheSquareRowByRow) {
    std::size_t checked = 0;
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1},
                                                               {1, 7},
                                                               {2, 2},
                                                               {3, 5},
                                                               {4, 4},
                                                               {8, 8},
                                                               {16, 16},
                                                               {32, 32},
                                                               {5, 32},
                                                               {1000, 3}}) {
        const GridSquare sq{0, 0, std::max(w, h)};
        GridSample corners[4];
        const GridSample* c[4] = {&corners[0], &corners[1], &corners[2], &corners[3]};
        const SquareRamp ramp(sq, c, w, h);  // the image's edge clips the square to w x h
        ASSERT_EQ(ramp.xe - ramp.xs, w);
        ASSERT_EQ(ramp.ye - ramp.ys, h);
        const int count = w * h;
        for (int first = 0; first < count; first += kFillLanes) {
            FillLanes f;
            fillPixelLanes(f, first, count, w, h);
            for (int k = 0; k < kFillLanes; ++k) {
                const int i = first + std::min(k, count - 1 - first);
                const int column = i % w, row = i / w;
                EXPECT_EQ(f.column[k], column) << w << "x" << h << " pixel " << i;
                EXPECT_EQ(f.row[k], row) << w << "x" << h << " pixel " << i;
                EXPECT_EQ(f.u[k], float(column));
                EXPECT_EQ(f.v[k], float(row));
                EXPECT_EQ(f.upper[k], ramp.upper(column, row) ? -1 : 0) << w << "x" << h;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 3000u);
}

TEST_P(AtTarget, FillLanesAreTheScalarInterpolationBitForBit) {
    // Random corner terms (q of either sign, so some lanes have no texture coordinates), squares
    // of 1 to 8 pixels, every pixel: the lanes' terms, coordinates and colour against
    // SquareRamp::at and gridColor's arithmetic.
    Rng rng(31);
    std::size_t differing = 0, checked = 0, noUv = 0;
    for (int n = 0; n < 400; ++n) {
        GridSample corners[4];
        for (GridSample& c : corners) {
            ShadeSplit& s = c.split;
            s.mod = Rgb(rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(0, 2));
            s.add = Rgb(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
            s.reflMod = Rgb(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
            s.uv = Vec2(rng.uniform(-9, 9), rng.uniform(-9, 9));
            s.reflUv = Vec2(rng.uniform(-9, 9), rng.uniform(-9, 9));
            s.q = rng.uniform(-0.2f, 1.0f);
            s.reflQ = rng.uniform(-0.2f, 1.0f);
        }
        const GridSample* c[4] = {&corners[0], &corners[1], &corners[2], &corners[3]};
        const int size = 1 << int(rng.uniform(0, 3.99f));
        const GridSquare sq{int(rng.uniform(0, 50)), int(rng.uniform(0, 50)), size};
        const SquareRamp ramp(sq, c, 64, 64);
        FillLanes f;
        ramp.planes(f.base, f.dx, f.dy);
        int px[kFillLanes], py[kFillLanes];
        for (int k = 0; k < kFillLanes; ++k) {
            px[k] = ramp.xs + int(rng.uniform(0, float(ramp.xe - ramp.xs) - 0.01f));
            py[k] = ramp.ys + int(rng.uniform(0, float(ramp.ye - ramp.ys) - 0.01f));
            f.u[k] = float(px[k]) - float(sq.x);
            f.v[k] = float(py[k]) - float(sq.y);
            f.upper[k] = ramp.upper(px[k], py[k]) ? -1 : 0;
        }
        fillTermLanes(f);
        for (int unit = 0; unit < 2; ++unit)
            for (int ch = 0; ch < 3; ++ch)
                for (int k = 0; k < kFillLanes; ++k) f.texel[unit][ch][k] = rng.uniform(0, 1);
        fillColourLanes(f);
        for (int k = 0; k < kFillLanes; ++k) {
            const GridTerms t = ramp.at(px[k], py[k]);
            bool same = true;
            for (int ch = 0; ch < 3; ++ch)
                same = same && f.mod[ch][k] == t[size_t(ch)] && f.add[ch][k] == t[size_t(3 + ch)] &&
                       f.reflMod[ch][k] == t[size_t(6 + ch)];
            for (int unit = 0; unit < 2; ++unit) {
                const size_t q = unit == 0 ? 11 : 14;
                const bool valid = t[q] > 0.0f;
                const Vec2 uv = valid ? Vec2(t[q - 2], t[q - 1]) / t[q] : Vec2(0.0f);
                same = same && (f.valid[unit] >> k & 1u) == std::uint32_t(valid) &&
                       f.uv[unit][0][k] == uv.x && f.uv[unit][1][k] == uv.y;
                noUv += !valid;
            }
            const Rgb tex(f.texel[0][0][k], f.texel[0][1][k], f.texel[0][2][k]);
            const Rgb refl(f.texel[1][0][k], f.texel[1][1][k], f.texel[1][2][k]);
            const Rgb colour =
                tex * Rgb(t[0], t[1], t[2]) + refl * Rgb(t[6], t[7], t[8]) + Rgb(t[3], t[4], t[5]);
            same = same && colour == Rgb(f.colour[0][k], f.colour[1][k], f.colour[2][k]);
            differing += !same;
            ++checked;
        }
    }
    EXPECT_EQ(differing, 0u) << "of " << checked << " lanes";
    EXPECT_GT(noUv, checked / 20);  // the q <= 0 lanes are exercised
}

TEST_P(AtTarget, ImageTexelLanesAreTextureEvalBitForBit) {
    // Any floats, and bytes over 255 (as 8-bit files load: the packed texels' path).
    Image img(37, 11), bytes(37, 11);
    Rng fill(5);
    for (Rgb& c : img.pixels()) c = Rgb(fill.uniform(), fill.uniform(), fill.uniform());
    for (Rgb& c : bytes.pixels())
        c = Rgb(float(int(fill.uniform(0, 255.99f))), float(int(fill.uniform(0, 255.99f))),
                float(int(fill.uniform(0, 255.99f)))) /
            255.0f;
    ASSERT_TRUE(Texture::bitmap(img, false).packed().empty());
    ASSERT_FALSE(Texture::bitmap(bytes, false).packed().empty());
    const float inf = std::numeric_limits<float>::infinity();
    const float odd[] = {0.0f,  1.0f,  -1.0f, 0.5f / 37.0f, 1e-30f, -1e-30f,      7.999f,
                         1e13f, -1e9f, 3e38f, inf,          -inf,   std::nanf("")};
    for (int variant = 0; variant < 4; ++variant) {
        const bool clamp = variant & 1;
        const Texture tex = Texture::bitmap(variant < 2 ? img : bytes, clamp);
        Rng rng(11 + std::uint64_t(variant));
        std::size_t differing = 0;
        for (int n = 0; n < 2000; ++n) {
            alignas(64) float u[kTextureLanes], v[kTextureLanes], r[kTextureLanes],
                g[kTextureLanes], b[kTextureLanes];
            std::uint32_t lanes = 0;
            for (int k = 0; k < kTextureLanes; ++k) {
                const float pick = rng.uniform();
                u[k] = pick < 0.1f ? odd[n % 13] : rng.uniform(-40.0f, 40.0f);
                v[k] = pick > 0.9f ? odd[(n + k) % 13] : rng.uniform(-3.0f, 3.0f);
                r[k] = g[k] = b[k] = -7.0f;  // a lane not asked for keeps it
                if (rng.uniform() < 0.8f) lanes |= 1u << k;
            }
            imageTexelLanes(tex, u, v, lanes, r, g, b);
            for (int k = 0; k < kTextureLanes; ++k) {
                if (!(lanes >> k & 1u)) {
                    differing += !(r[k] == -7.0f && g[k] == -7.0f && b[k] == -7.0f);
                    continue;
                }
                const Rgb e = tex.eval(Vec2(u[k], v[k]), Vec3(0.0f));
                differing += !(e.r == r[k] && e.g == g[k] && e.b == b[k]);
            }
        }
        EXPECT_EQ(differing, 0u) << (clamp ? "clamp" : "repeat") << (variant < 2 ? "" : ", packed");
    }
}

// Shipped scenes at 160x120: the scalar target's trace is the reference.
std::vector<std::string> shippedScenes() {
    std::vector<std::string> out;
    for (const char* n : {"default", "scene1", "scene2", "scene3", "csg", "glass"})
        out.push_back(test::sourcePath(std::string("assets/scenes/") + n + ".json"));
    out.push_back(std::string(PAPRSEK_BUILD_DIR) + "/scenes/spheres10000.json");
    return out;
}

// An ID buffer without GL (exact IDs) and the impostor plan id-exact's band is drawn from.
struct ExactIdPass {
    IdBuffer ids;
    ProxyPlan plan;
};
ExactIdPass exactIdPass(const Scene& scene, const FrameOptions& opt) {
    ExactIdPass pass;
    const Camera cam = scene.camera(opt.width, opt.height);
    pass.ids = test::exactIds(scene, cam);
    TessOptions tess;
    tess.impostors = true;
    planProxies(scene, cam, tess, pass.plan);
    return pass;
}

FrameBuffers renderAt(const std::shared_ptr<const Scene>& scene, PrimaryMode mode,
                      bool shadowPackets) {
    FrameOptions opt;
    opt.width = 160;
    opt.height = 120;
    opt.threads = 2;
    opt.primary = mode;
    opt.trace.shadowPackets = shadowPackets;
    FrameRenderer r(scene, opt);
    if (mode == PrimaryMode::Trace) return test::finite(r.render());
    const ExactIdPass pass = exactIdPass(*scene, opt);
    return test::finite(r.render(&pass.ids, &pass.plan));
}

std::size_t differing(const FrameBuffers& a, const FrameBuffers& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.color.pixels().size(); ++i)
        n += !(a.color.pixels()[i] == b.color.pixels()[i]) || a.ids[i] != b.ids[i];
    return n;
}

// The window's bytes are the PNG's: rgba8Lanes rounds every channel as toRgba8 does, at every
// target and count (the lanes' groups and the tail), over values below 0, around each rounding
// step's half, at and above 1, and not finite (magenta).
TEST_P(AtTarget, WindowBytesAreThePngsBytes) {
    std::vector<Rgb> colours;
    Rng rng(36);
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float odd[] = {-1.0f, -0.0f, 0.0f,  1e-9f, 0.5f / 255.0f, 0.5f, 1.0f - 1e-7f,
                         1.0f,  1.5f,  1e30f, inf,   -inf,          nan};
    for (float a : odd)
        for (float b : {0.25f, a}) colours.push_back(Rgb(a, b, 0.75f));
    for (int k = 0; k < 2000; ++k) {
        // Near a step's half (k + 0.5) / 255, where the rounding decides.
        const float step = (float(rng.next() % 256u) + 0.5f) / 255.0f;
        const float near = step + (rng.uniform() - 0.5f) * 1e-6f;
        colours.push_back(Rgb(near, rng.uniform() * 1.2f - 0.1f, rng.uniform()));
    }
    for (size_t count : {colours.size(), size_t(1), size_t(15), size_t(17), size_t(31)}) {
        Image img(int(count), 1);
        std::copy_n(colours.begin(), count, img.pixels().begin());
        const Rgba8Image expected = toRgba8(img);
        std::vector<std::uint32_t> words(count);
        rgba8Lanes(img.pixels().data(), count, words.data());
        std::vector<std::uint8_t> bytes(count * 4);
        for (size_t i = 0; i < count; ++i)
            for (int c = 0; c < 4; ++c)
                bytes[4 * i + size_t(c)] = std::uint8_t(words[i] >> (8 * c));
        EXPECT_EQ(bytes, expected.bytes) << count << " pixels";
    }
}

TEST_P(AtTarget, EveryShippedSceneIsTheScalarTargetsTraceBitForBitAndIdExactEqualsIt) {
    for (const std::string& path : shippedScenes()) {
        SCOPED_TRACE(path);
        auto scene = test::cachedScene(path);
        selectSimd("scalar");
        const FrameBuffers reference = renderAt(scene, PrimaryMode::Trace, false);
        selectSimd(GetParam());
        EXPECT_EQ(differing(renderAt(scene, PrimaryMode::Trace, true), reference), 0u) << "trace";
        EXPECT_EQ(differing(renderAt(scene, PrimaryMode::IdExact, true), reference), 0u)
            << "id-exact";
    }
}

// Mirrors reflecting mirrors (the lanes' level-by-level reflections), a glass sphere inside a
// mirror room (the single ray tree of a refracting lane), shininess that is not integral (the
// power's std::pow lanes), a transformed plane: at each target the scalar shading's bytes.
TEST_P(AtTarget, MirrorsGlassAndOddShininessAreTheScalarTargetsBitForBit) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 1.5, -5], "look_at": [0, 0.8, 0], "fov": 60},
      "max_depth": 6,
      "lights": [{"position": [0, 3.5, -1]}, {"position": [-2, 2, -3], "intensity": 0.4}],
      "materials": {
        "mirror": {"diffuse": 0.1, "specular": 0.7, "shininess": 37.5, "reflect": 0.85},
        "wall": {"diffuse": [0.6, 0.5, 0.4], "specular": 0.3, "shininess": 12.25, "reflect": 0.3},
        "glass": {"diffuse": 0, "ambient": 0, "specular": 0.9, "shininess": 200,
                  "transparency": 0.9, "ior": 1.5},
        "matte": {"diffuse": [0.2, 0.7, 0.3], "specular": 0.5, "shininess": 3}
      },
      "objects": [
        {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "wall"},
        {"type": "plane", "normal": [0, 0, -1], "offset": -4, "material": "mirror"},
        {"type": "plane", "normal": [1, 0, 0], "offset": -3, "material": "mirror"},
        {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "matte",
         "transform": {"translate": [0, 4, 0], "rotate": [180, 0, 0]}},
        {"type": "sphere", "center": [-1, 1, 0.5], "radius": 0.9, "material": "mirror"},
        {"type": "sphere", "center": [1.2, 0.7, -0.5], "radius": 0.7, "material": "glass"},
        {"type": "sphere", "center": [0.5, 0.4, 1.5], "radius": 0.4, "material": "matte"},
        {"type": "box", "center": [1.8, 0.3, 1.5], "size": [0.6, 0.6, 0.6], "material": "mirror"}
      ]})");
    selectSimd("scalar");
    const FrameBuffers reference = renderAt(scene, PrimaryMode::Trace, false);
    selectSimd(GetParam());
    EXPECT_EQ(differing(renderAt(scene, PrimaryMode::Trace, true), reference), 0u) << "trace";
    EXPECT_EQ(differing(renderAt(scene, PrimaryMode::IdExact, true), reference), 0u) << "id-exact";
}

bool sameSplit(const ShadeSplit& a, const ShadeSplit& b) {
    return a.lights == b.lights && a.secondary == b.secondary && a.mod == b.mod && a.add == b.add &&
           a.reflMod == b.reflMod && a.uv == b.uv && a.reflUv == b.reflUv && a.q == b.q &&
           a.reflQ == b.reflQ && a.hitDist == b.hitDist && a.reflDist == b.reflDist &&
           a.texture == b.texture && a.reflTexture == b.reflTexture && a.material == b.material;
}

// The grid's corners go as packets of scattered pixels, shaded over lanes with their splits
// (the probe: light keys, the secondary key through every level of reflection, the first
// reflection's own split): each corner is the scalar tracePixel's sample and split, bit for bit,
// and the subsampled frame the scalar shading's, in the trace and id-exact modes.
TEST_P(AtTarget, GridCornersAreTheScalarProbesSamplesAndSplitsBitForBit) {
    std::vector<std::string> paths = shippedScenes();
    paths.pop_back();  // the sphere field's corners are the same code as scene1's
    for (const std::string& path : paths) {
        SCOPED_TRACE(path);
        auto scene = test::cachedScene(path);
        for (PrimaryMode mode : {PrimaryMode::Trace, PrimaryMode::IdExact}) {
            FrameOptions opt;
            opt.width = 160;
            opt.height = 120;
            opt.threads = 2;
            opt.primary = mode;
            opt.grid.square = 8;
            opt.grid.fill = GridFill::Cpu;
            FrameRenderer r(scene, opt);
            const ExactIdPass pass = exactIdPass(*scene, opt);
            const FrameBuffers& frame = test::finite(r.render(&pass.ids, &pass.plan));

            TraceOptions scalar = opt.trace;
            scalar.shadowPackets = false;
            Tracer tracer(*scene, scalar);
            tracer.setCamera(scene->camera(opt.width, opt.height));
            Tracer::State st = tracer.makeState();
            std::size_t corners = 0, wrongSample = 0, wrongSplit = 0;
            for (const GridSquare& sq : r.gridSquares())
                for (int k = 0; k < 4; ++k) {
                    const int x = sq.x + (k & 1) * sq.size, y = sq.y + (k >> 1) * sq.size;
                    const GridSample& g = r.gridSample(x, y);
                    ShadeSplit split;
                    const PixelSample s =
                        tracer.tracePixel(std::min(x, opt.width - 1), std::min(y, opt.height - 1),
                                          st, kAllLights, &split);
                    ++corners;
                    wrongSample += !(s.color == g.pixel.color) || s.id != g.pixel.id;
                    wrongSplit += !sameSplit(split, g.split);
                }
            EXPECT_GT(corners, 4u * 300u);
            EXPECT_EQ(wrongSample, 0u) << primaryModeName(mode);
            EXPECT_EQ(wrongSplit, 0u) << primaryModeName(mode);

            selectSimd("scalar");
            opt.trace.shadowPackets = false;
            FrameRenderer reference(scene, opt);
            const FrameBuffers& expected = test::finite(reference.render(&pass.ids, &pass.plan));
            selectSimd(GetParam());
            EXPECT_EQ(differing(frame, expected), 0u) << primaryModeName(mode);
        }
    }
}

TEST(SpecularPower, BinaryPoweringIsCloseToTheExactPowerAndOtherExponentsArePows) {
    Rng rng(3);
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
        const float x = rng.uniform(0.05f, 1.0f);
        const float s = float(1 + n % 400);
        ASSERT_TRUE(binaryPowerExponent(s));
        const double exact = std::pow(double(x), double(s));
        const float got = specularPower(x, s);
        // In units of s float roundings: each squaring doubles the relative error before it.
        if (exact > 1e-30)
            worst = std::max(worst, std::abs(double(got) - exact) / exact / (double(s) * 0x1p-24));
    }
    // At most s roundings of 2^-24, as multiplying x by itself s times would give: for s up to
    // 400, under 1/100 of an 8-bit step at full intensity.
    EXPECT_LT(worst, 1.0);
    EXPECT_GT(worst, 0.0);
    EXPECT_EQ(specularPower(0.5f, 1.0f), 0.5f);
    EXPECT_EQ(specularPower(0.5f, 3.0f), 0.125f);
    for (float s : {0.5f, 37.5f, 70000.0f, 1e30f}) {
        EXPECT_FALSE(binaryPowerExponent(s)) << s;
        EXPECT_EQ(specularPower(0.7f, s), std::pow(0.7f, s)) << s;
    }
    EXPECT_FALSE(binaryPowerExponent(std::nanf("")));
}

INSTANTIATE_TEST_SUITE_P(Simd, AtTarget, ::testing::ValuesIn(targetNames()),
                         [](const auto& info) { return info.param; });

TEST(Simd, TargetsAreListedAndUnknownOnesRefused) {
    const std::vector<SimdTarget> targets = simdTargets();
    ASSERT_FALSE(targets.empty());
    EXPECT_TRUE(std::any_of(targets.begin(), targets.end(),
                            [](const SimdTarget& t) { return t.supported; }));
    EXPECT_EQ(simdNames().front(), "auto");
    EXPECT_THROW(selectSimd("mmx"), Error);
    selectSimd("auto");
    // auto picks the widest supported target.
    for (const SimdTarget& t : targets)
        if (t.supported) {
            EXPECT_EQ(simdInUseName(), t.name);
            break;
        }
}

}  // namespace
}  // namespace paprsek
