// The mesh packet kernels (lanes/mesh_lanes.h) at every SIMD target: a packet's lanes find what
// the single ray's intersectMesh and occludedMesh find, bit for bit -- the hit or not, its
// distance, triangle and barycentrics -- on triangle soups of every scale (slivers, degenerate
// triangles, far from the origin) and on a height field whose triangles share edges and
// vertices, with rays at corners, edges, inside and anywhere, from one eye or from scattered
// points, some lanes empty, some intervals cut short; of triangles at one distance (a triangle
// twice, rays through shared edges) both take the one of the lowest leaf slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "core/rng.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "lanes/mesh_lanes.h"
#include "simd_test_util.h"
#include "test_util.h"

namespace paprsek {
namespace {

using test::AtTarget;

// An n x n height field over [-scale, scale]^2 (y up), two triangles a cell, sharing edges and
// vertices.
std::shared_ptr<MeshData> heightField(Rng& rng, float scale, int n) {
    auto m = std::make_shared<MeshData>();
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m->positions.push_back(Vec3(scale * (2.0f * float(i) / float(n) - 1.0f),
                                        0.1f * scale * rng.uniform(-1, 1),
                                        scale * (2.0f * float(j) / float(n) - 1.0f)));
    const auto at = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m->indices.insert(m->indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                                 at(i + 1, j + 1), at(i, j + 1)});
    m->finalize();
    return m;
}

struct Tally {
    std::size_t rays = 0, hits = 0, edges = 0, ties = 0, occluded = 0;
};

// One packet against the mesh, each lane checked against the single-ray tests.
void checkPacket(const MeshData& m, const Primitive& prim, const ShadowPacket& packet,
                 std::uint32_t lanes, Tally& tally) {
    TestCounter counter;
    MeshLaneHits hits;
    const std::uint32_t met = closestMeshLanes(m, packet, lanes, hits, counter);
    const std::uint32_t blocked = occludedMeshLanes(m, packet, lanes, counter);
    for (int k = 0; k < kShadowLanes; ++k) {
        if (!(lanes >> k & 1u)) {
            EXPECT_FALSE(met >> k & 1u) << "a lane outside the mask never hits";
            EXPECT_FALSE(blocked >> k & 1u) << "a lane outside the mask is never occluded";
            continue;
        }
        const Ray ray = packet.ray(k);
        const Interval iv{0.0f, packet.tMax[k]};
        Hit h;
        const bool single = intersectMesh(m, &prim, ray, iv, h, counter);
        ++tally.rays;
        ASSERT_EQ((met >> k & 1u) != 0, single) << "lane " << k;
        ASSERT_EQ((blocked >> k & 1u) != 0, occludedMesh(m, ray, iv, counter)) << "lane " << k;
        tally.occluded += blocked >> k & 1u;
        if (!single) continue;
        ++tally.hits;
        EXPECT_EQ(std::bit_cast<std::uint32_t>(hits.t[k]), std::bit_cast<std::uint32_t>(h.t));
        EXPECT_EQ(hits.triangle[k], h.triangle);
        EXPECT_EQ(std::bit_cast<std::uint32_t>(hits.b1[k]), std::bit_cast<std::uint32_t>(h.b1));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(hits.b2[k]), std::bit_cast<std::uint32_t>(h.b2));
        tally.edges += h.b1 == 0.0f || h.b2 == 0.0f || h.b1 + h.b2 == 1.0f;
        // Another triangle at the same distance: a tie, which the lowest slot wins.
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            const std::uint32_t* ix = &m.indices[3 * t];
            float tt, b1, b2;
            if (t != h.triangle &&
                intersectTriangle(m.positions[ix[0]], m.positions[ix[1]], m.positions[ix[2]], ray,
                                  iv, tt, b1, b2) &&
                tt == h.t) {
                ++tally.ties;
                break;
            }
        }
    }
}

// A packet of rays at points of the mesh's triangles (corners, edge middles, insides) or
// anywhere near it: from one eye (a tile's primary rays) or from scattered points (shadow and
// reflection rays), ~15% of the lanes left out, some intervals ending before the mesh.
void randomPackets(const MeshData& m, Rng& rng, float scale, const Vec3& centre, int packets,
                   Tally& tally) {
    Primitive prim;
    prim.shape = Mesh{std::shared_ptr<const MeshData>(&m, [](const MeshData*) {})};
    const std::size_t n = m.triangleCount();
    for (int p = 0; p < packets; ++p) {
        ShadowPacket packet{};
        std::uint32_t lanes = 0;
        const bool oneEye = p % 2 == 0;
        const Vec3 eye = centre + scale * Vec3(rng.uniform(-2, 2), rng.uniform(0.5f, 3), -3.0f);
        for (int k = 0; k < kShadowLanes; ++k) {
            const std::size_t tri = std::size_t(rng.uniform() * float(n)) % n;
            const Vec3& p0 = m.positions[m.indices[3 * tri]];
            const Vec3& p1 = m.positions[m.indices[3 * tri + 1]];
            const Vec3& p2 = m.positions[m.indices[3 * tri + 2]];
            const float pick = rng.uniform();
            const Vec3 target = pick < 0.25f  ? p0
                                : pick < 0.5f ? 0.5f * (p1 + p2)
                                : pick < 0.8f
                                    ? (p0 + p1 + p2) / 3.0f
                                    : centre + scale * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                            rng.uniform(-1, 1));
            Vec3 origin = oneEye ? eye
                                 : centre + scale * Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3),
                                                         rng.uniform(-3, 3));
            if (!oneEye && k % 7 == 3) origin = target + Vec3(scale, 0.0f, 0.0f);  // along x
            const Vec3 d = target - origin;
            if (glm::length(d) == 0.0f) continue;
            const float end = rng.uniform() < 0.2f ? 0.7f * glm::length(d) : kInfinity;
            packet.set(k, Ray{origin, glm::normalize(d)}, end);
            if (rng.uniform() < 0.85f) lanes |= 1u << k;
        }
        checkPacket(m, prim, packet, lanes, tally);
        if (::testing::Test::HasFatalFailure()) return;
    }
}

TEST_P(AtTarget, MeshPacketsHitAndOccludeExactlyAsSingleRays) {
    // PAPRSEK_MESH_LANE_ROUNDS=N runs N rounds instead of 12 (a longer search by hand).
    const char* env = std::getenv("PAPRSEK_MESH_LANE_ROUNDS");
    const int rounds = env ? std::max(1, std::atoi(env)) : 12;
    Rng rng(7);
    Tally soup, field;
    for (int round = 0; round < rounds; ++round) {
        const float scale = std::pow(10.0f, rng.uniform(-3.0f, 4.0f));
        const Vec3 centre = round % 4 == 3 ? Vec3(1e5f, -3e4f, 2e5f) : Vec3(0.0f);
        const auto m = test::triangleSoup(rng, centre, scale, 40 + 23 * (round % 12), true);
        randomPackets(*m, rng, scale, centre, 60, soup);
        ASSERT_FALSE(HasFatalFailure()) << "soup round " << round;
        const auto f = heightField(rng, scale, 6 + round % 12);
        randomPackets(*f, rng, scale, Vec3(0.0f), 60, field);
        ASSERT_FALSE(HasFatalFailure()) << "field round " << round;
    }
    // Hits and misses, rays through edges and corners, and ties all seen.
    for (const Tally* t : {&soup, &field}) {
        EXPECT_GT(t->hits, t->rays / 5);
        EXPECT_LT(t->hits, t->rays);
        EXPECT_GT(t->edges, 20u);
        EXPECT_GT(t->ties, 20u);
        EXPECT_GT(t->occluded, t->hits / 2);
    }
}

// Rays straight down through the height field's shared vertices and edge middles (inside it)
// meet a triangle: no ray slips between two triangles that share the point.
TEST_P(AtTarget, MeshPacketsFindNoGapAtSharedEdgesAndVertices) {
    Rng rng(11);
    for (int n : {4, 9, 16}) {
        const auto f = heightField(rng, 10.0f, n);
        Primitive prim;
        prim.shape = Mesh{f};
        std::size_t rays = 0, missed = 0;
        ShadowPacket packet{};
        int k = 0;
        auto flush = [&] {
            const std::uint32_t lanes =
                k == kShadowLanes ? ~0u >> (32 - kShadowLanes) : (1u << k) - 1u;
            TestCounter counter;
            MeshLaneHits hits;
            const std::uint32_t met = closestMeshLanes(*f, packet, lanes, hits, counter);
            rays += std::size_t(k);
            missed += std::size_t(k - __builtin_popcount(met));
            packet = ShadowPacket{};
            k = 0;
        };
        for (int j = 1; j < 2 * n; ++j)
            for (int i = 1; i < 2 * n; ++i) {
                // Grid points at half steps: vertices, edge middles and cell middles.
                const float x = 10.0f * (float(i) / float(n) - 1.0f);
                const float z = 10.0f * (float(j) / float(n) - 1.0f);
                packet.set(k++, Ray{Vec3(x, 50.0f, z), Vec3(0.0f, -1.0f, 0.0f)}, kInfinity);
                if (k == kShadowLanes) flush();
            }
        if (k) flush();
        EXPECT_EQ(missed, 0u) << n << "x" << n << ": " << missed << " of " << rays;
    }
}

}  // namespace
}  // namespace paprsek
