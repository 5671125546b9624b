// Proxy meshes: triangle counts, vertices on the sphere, outward faces, and the inradius that
// bounds the silhouette error (thesis figure 3.9 compares 80 and 1260 triangles).
#include <gtest/gtest.h>

#include "frame/proxy_plan.h"
#include "geometry/tessellate.h"
#include "test_util.h"

namespace paprsek {
namespace {

void expectClosedOutwardUnitSphere(const ProxyMesh& m) {
    for (const Vec3& p : m.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-5f);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
             c = m.positions[m.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "face " << t / 3;
    }
}

TEST(Tessellate, IcosphereLevelsHaveTwentyTimesFourToTheLevelTriangles) {
    for (int level = 0; level <= 5; ++level) {
        ProxyMesh m = icosphere(level);
        EXPECT_EQ(m.triangleCount(), size_t(20) << (2 * level));
        SphereTessellation t;
        t.level = level;
        EXPECT_EQ(t.triangles(), m.triangleCount());
        if (level <= 3) expectClosedOutwardUnitSphere(m);
    }
    EXPECT_EQ(icosphere(5).triangleCount(), 20480u);
}

TEST(Tessellate, UvSpheresMatchTheThesisCounts) {
    EXPECT_EQ(uvSphere(8, 6).triangleCount(), 80u);
    EXPECT_EQ(uvSphere(30, 22).triangleCount(), 1260u);
    expectClosedOutwardUnitSphere(uvSphere(8, 6));
    EXPECT_EQ(parseSphereTessellation("uv:30x22").triangles(), 1260u);
}

TEST(Tessellate, InradiusGrowsTowardsOneAndFollowsTheSilhouetteBound) {
    // The icosahedron's inradius is 0.7947 of its circumradius.
    EXPECT_NEAR(proxyInradius(icosphere(0)), 0.79465f, 1e-4f);
    float previous = 0.0f;
    for (int level = 0; level <= 5; ++level) {
        float d = proxyInradius(icosphere(level));
        EXPECT_GT(d, previous);
        previous = d;
        // The gap 1 - d shrinks about fourfold per level, like 1 / T.
        float gap = 1.0f - d, t = float(20 << (2 * level));
        EXPECT_LT(gap * t, 6.0f) << level;
        EXPECT_GT(gap * t, 2.0f) << level;
    }
}

TEST(Tessellate, CubeIsClosedAndOutward) {
    ProxyMesh m = unitCube();
    EXPECT_EQ(m.triangleCount(), 12u);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
             c = m.positions[m.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "face " << t / 3;
    }
}

TEST(ProxyPlan, ErrorBoundPicksFinerLevelsForNearerSpheres) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 45, "resolution": [640, 480]},
      "objects": [{"type": "sphere", "center": [0, 0, -6], "radius": 1},
                  {"type": "sphere", "center": [0, 0, 40], "radius": 1},
                  {"type": "plane", "normal": [0, 1, 0], "offset": -2}]})");
    TessOptions opt;
    opt.errorPx = 0.5f;
    ProxyPlan plan;
    planProxies(*scene, scene->camera(), opt, plan);
    ASSERT_EQ(plan.parts.size(), 3u);
    EXPECT_GT(plan.parts[0].tess.level, plan.parts[1].tess.level);
    EXPECT_LE(plan.errorPx[0], 0.5f);
    EXPECT_LE(plan.errorPx[1], 0.5f);
    EXPECT_EQ(plan.errorPx[2], 0.0f);  // planes are drawn exactly
    // A fixed coarse level has a large error for the near sphere.
    TessOptions coarse;
    coarse.sphere.level = 0;
    planProxies(*scene, scene->camera(), coarse, plan);
    EXPECT_GT(plan.errorPx[0], 10.0f);
    EXPECT_FLOAT_EQ(plan.maxErrorPx, plan.errorPx[0]);
    // Circumscribed proxies contain their spheres: no silhouette falls short.
    coarse.fit = ProxyFit::Circumscribed;
    planProxies(*scene, scene->camera(), coarse, plan);
    EXPECT_EQ(plan.maxErrorPx, 0.0f);
}

}  // namespace
}  // namespace paprsek
