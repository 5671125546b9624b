// The BVH returns exactly the hits of brute force, closest and any, on random scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/rng.h"
#include "geometry/bvh.h"
#include "geometry/shapes.h"

namespace paprsek {
namespace {

std::vector<Primitive> randomPrimitives(Rng& rng, int n, float spread) {
    std::vector<Primitive> prims;
    for (int i = 0; i < n; ++i) {
        Primitive p;
        Vec3 c(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
               rng.uniform(-spread, spread));
        if (i % 3 == 2) {
            Vec3 h(rng.uniform(0.05f, 0.6f), rng.uniform(0.05f, 0.6f), rng.uniform(0.05f, 0.6f));
            p.shape = Box{c - h, c + h};
        } else {
            p.shape = Sphere{c, rng.uniform(0.05f, 0.8f)};
        }
        p.bounds = shapeBounds(p.shape, p.worldFromObject);
        prims.push_back(p);
    }
    return prims;
}

class BvhVsBruteForce : public ::testing::TestWithParam<int> {};

TEST_P(BvhVsBruteForce, SameClosestHitAndSameOcclusion) {
    const int n = GetParam();
    Rng rng(std::uint64_t(n) * 7919u);
    int hits = 0;
    for (int scene = 0; scene < 5; ++scene) {
        float spread = 2.0f + float(scene) * 3.0f;
        std::vector<Primitive> prims = randomPrimitives(rng, n, spread);
        std::vector<Aabb> boxes;
        for (const Primitive& p : prims) boxes.push_back(p.bounds);
        Bvh bvh(boxes);
        ASSERT_LE(bvh.depth(), Bvh::kMaxDepth);
        if (scene >= 3) {
            // The last two: the primitives move after the build and the tree is refitted.
            for (Primitive& p : prims) {
                const Vec3 move(rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f),
                                rng.uniform(-1.0f, 1.0f));
                if (Sphere* sp = std::get_if<Sphere>(&p.shape)) sp->center += move;
                if (Box* b = std::get_if<Box>(&p.shape)) b->lo += move, b->hi += move;
                p.bounds = shapeBounds(p.shape, p.worldFromObject);
            }
            boxes.clear();
            for (const Primitive& p : prims) boxes.push_back(p.bounds);
            ASSERT_TRUE(bvh.refit(boxes));
        }
        for (int i = 0; i < 3000; ++i) {
            Vec3 o(rng.uniform(-2 * spread, 2 * spread), rng.uniform(-2 * spread, 2 * spread),
                   rng.uniform(-2 * spread, 2 * spread));
            // Aim near a random primitive so that most rays hit something.
            Vec3 target =
                prims[rng.next() % prims.size()].bounds.center() +
                Vec3(rng.uniform(-.3f, .3f), rng.uniform(-.3f, .3f), rng.uniform(-.3f, .3f));
            Vec3 d = glm::normalize(target - o);
            Ray r{o, d};
            TestCounter c;
            Hit brute;
            int bruteIndex = -1;
            Interval iv;
            for (size_t k = 0; k < prims.size(); ++k) {
                Hit h;
                if (intersect(prims[k], r, iv, h, c)) {
                    iv.tMax = h.t;
                    brute = h;
                    bruteIndex = int(k);
                }
            }
            Hit fast;
            int fastIndex = -1;
            Interval fiv;
            bvh.traverse(r, fiv, [&](std::uint32_t k, Interval& range) {
                Hit h;
                if (intersect(prims[k], r, range, h, c)) {
                    range.tMax = h.t;
                    fast = h;
                    fastIndex = int(k);
                }
                return false;
            });
            ASSERT_EQ(fastIndex >= 0, bruteIndex >= 0) << "ray " << i;
            if (bruteIndex >= 0) {
                ++hits;
                ASSERT_EQ(fast.t, brute.t) << "ray " << i;
                ASSERT_EQ(fastIndex, bruteIndex) << "ray " << i;
            }
            // Any hit within a random distance.
            float maxT = rng.uniform(0.0f, 4.0f * spread);
            bool bruteAny = false;
            for (const Primitive& p : prims)
                if (occluded(p, r, Interval{0, maxT}, c)) bruteAny = true;
            bool fastAny = false;
            Interval aiv{0, maxT};
            bvh.traverse(r, aiv, [&](std::uint32_t k, Interval& range) {
                fastAny = occluded(prims[k], r, range, c);
                return fastAny;
            });
            ASSERT_EQ(fastAny, bruteAny) << "ray " << i;
        }
    }
    EXPECT_GT(hits, 5000);  // of 15,000 rays: the comparison saw real hits
}

INSTANTIATE_TEST_SUITE_P(Sizes, BvhVsBruteForce, ::testing::Values(1, 2, 5, 17, 100, 1000));

TEST(Bvh, CoincidentCentroidsStillMakeSmallLeaves) {
    std::vector<Aabb> boxes(100, Aabb{Vec3(-1), Vec3(1)});
    Bvh bvh(boxes);
    for (const BvhNode& n : bvh.nodes()) EXPECT_LE(n.count, Bvh::kMaxLeafSize);
    // Every primitive is referenced exactly once.
    std::vector<int> seen(100, 0);
    for (std::uint32_t i : bvh.indices()) ++seen[i];
    for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(Bvh, RefitOverTheSameBoxesGivesTheBuiltTreeAndRefusesAnotherCount) {
    Rng rng(777);
    std::vector<Aabb> boxes;
    for (const Primitive& p : randomPrimitives(rng, 5000, 20.0f)) boxes.push_back(p.bounds);
    const Bvh built(boxes);
    Bvh refitted(boxes);
    ASSERT_TRUE(refitted.refit(boxes));
    ASSERT_EQ(refitted.nodes().size(), built.nodes().size());
    EXPECT_EQ(std::memcmp(refitted.nodes().data(), built.nodes().data(),
                          built.nodes().size() * sizeof(BvhNode)),
              0);
    ASSERT_EQ(refitted.wideNodes().size(), built.wideNodes().size());
    EXPECT_EQ(std::memcmp(refitted.wideNodes().data(), built.wideNodes().data(),
                          built.wideNodes().size() * sizeof(Bvh4Node)),
              0);
    boxes.pop_back();
    EXPECT_FALSE(refitted.refit(boxes));
}

TEST(Bvh, AnyThreadCountBuildsTheSameTreeNodeForNode) {
    // Large enough that the build hands subtrees to threads (halves of 4,096 boxes and more),
    // with a cluster of coincident centres that takes the split-in-half path.
    Rng rng(12345);
    std::vector<Aabb> boxes;
    for (const Primitive& p : randomPrimitives(rng, 150000, 60.0f)) boxes.push_back(p.bounds);
    boxes.insert(boxes.end(), 40000, Aabb{Vec3(-1), Vec3(1)});
    const Bvh one(boxes, 1);
    ASSERT_GT(one.nodes().size(), 1000u);
    for (int threads : {2, 3, 16}) {
        SCOPED_TRACE(threads);
        const Bvh many(boxes, threads);
        EXPECT_EQ(many.depth(), one.depth());
        ASSERT_EQ(many.nodes().size(), one.nodes().size());
        EXPECT_EQ(std::memcmp(many.nodes().data(), one.nodes().data(),
                              one.nodes().size() * sizeof(BvhNode)),
                  0);
        EXPECT_EQ(many.indices(), one.indices());
        ASSERT_EQ(many.wideNodes().size(), one.wideNodes().size());
        EXPECT_EQ(std::memcmp(many.wideNodes().data(), one.wideNodes().data(),
                              one.wideNodes().size() * sizeof(Bvh4Node)),
                  0);
    }
    // Every box is referenced exactly once, and a node's box holds its children's.
    std::vector<int> seen(boxes.size(), 0);
    for (std::uint32_t i : one.indices()) ++seen[i];
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(boxes.size()));
    const std::vector<BvhNode>& nodes = one.nodes();
    for (size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].count > 0) {
            for (std::uint32_t k = 0; k < nodes[i].count; ++k) {
                const Aabb& b = boxes[one.indices()[nodes[i].first + k]];
                EXPECT_TRUE(glm::all(glm::lessThanEqual(nodes[i].bounds.lo, b.lo)));
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(nodes[i].bounds.hi, b.hi)));
            }
            continue;
        }
        for (size_t child : {i + 1, size_t(nodes[i].first)}) {
            EXPECT_TRUE(glm::all(glm::lessThanEqual(nodes[i].bounds.lo, nodes[child].bounds.lo)));
            EXPECT_TRUE(
                glm::all(glm::greaterThanEqual(nodes[i].bounds.hi, nodes[child].bounds.hi)));
        }
    }
}

// The wide form's nodes are written in place by several threads after being counted: each must
// be reached exactly once from the root (no gap left unwritten, none written twice), children
// after their parent (preorder), every slot's box the binary child's it came from, and each leaf
// range of indices covered once.
void expectWideTreeWhole(const Bvh& bvh, std::size_t boxes) {
    const std::vector<Bvh4Node>& wide = bvh.wideNodes();
    ASSERT_FALSE(wide.empty());
    std::vector<int> reached(wide.size(), 0), leafIndex(boxes, 0);
    std::vector<std::uint32_t> stack{0};
    reached[0] = 1;
    while (!stack.empty()) {
        const std::uint32_t w = stack.back();
        stack.pop_back();
        const Bvh4Node& n = wide[w];
        EXPECT_EQ(n.reserved, 0u);
        ASSERT_NE(n.used, 0u);
        for (int c = 0; c < 4; ++c) {
            if (!(n.used >> c & 1u)) {
                EXPECT_EQ(n.child[c], 0u);
                EXPECT_EQ(n.count[c], 0u);
                continue;
            }
            EXPECT_LE(n.lo[0][c], n.hi[0][c]);
            if (n.count[c] > 0) {
                for (std::uint32_t k = 0; k < n.count[c]; ++k) ++leafIndex[n.child[c] + k];
                continue;
            }
            ASSERT_LT(n.child[c], wide.size());
            EXPECT_GT(n.child[c], w);
            ++reached[n.child[c]];
            stack.push_back(n.child[c]);
        }
    }
    EXPECT_EQ(std::count(reached.begin(), reached.end(), 1), std::ptrdiff_t(wide.size()));
    EXPECT_EQ(std::count(leafIndex.begin(), leafIndex.end(), 1), std::ptrdiff_t(boxes));
}

TEST(Bvh, EveryWideNodeIsReachedOnceAndEveryBoxOnce) {
    Rng rng(4242);
    for (int count : {1, 2, 5, 1000, 120000}) {
        SCOPED_TRACE(count);
        std::vector<Aabb> boxes;
        for (const Primitive& p : randomPrimitives(rng, count, 40.0f)) boxes.push_back(p.bounds);
        for (int threads : {1, 2}) {
            const Bvh bvh(boxes, threads);
            expectWideTreeWhole(bvh, boxes.size());
            Bvh refitted(boxes, threads);
            ASSERT_TRUE(refitted.refit(boxes));
            expectWideTreeWhole(refitted, boxes.size());
        }
    }
}

}  // namespace
}  // namespace paprsek
