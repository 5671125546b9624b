// Snell's law, total internal reflection, Schlick's Fresnel term and Phong shading against
// hand-computed values.
#include <gtest/gtest.h>

#include "test_util.h"
#include "trace/tracer.h"

namespace paprsek {
namespace {

TEST(Refraction, ObeysSnellsLaw) {
    Vec3 n(0, 1, 0);
    for (float angle : {0.0f, 10.0f, 30.0f, 45.0f, 60.0f, 80.0f}) {
        float a = angle * kPi / 180.0f;
        Vec3 d(std::sin(a), -std::cos(a), 0);
        Vec3 t;
        ASSERT_TRUE(refractDir(d, n, 1.0f / 1.5f, t));
        float sinT = std::sqrt(t.x * t.x + t.z * t.z);
        EXPECT_NEAR(1.0f * std::sin(a), 1.5f * sinT, 1e-5f) << angle;
        EXPECT_LT(t.y, 0.0f);  // it goes through
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
    }
}

TEST(Refraction, TotalInternalReflectionBeyondTheCriticalAngle) {
    Vec3 n(0, 1, 0);  // facing the incoming ray, inside glass
    float critical = std::asin(1.0f / 1.5f);
    Vec3 t;
    float below = critical - 0.01f, above = critical + 0.01f;
    EXPECT_TRUE(refractDir(Vec3(std::sin(below), -std::cos(below), 0), n, 1.5f, t));
    EXPECT_FALSE(refractDir(Vec3(std::sin(above), -std::cos(above), 0), n, 1.5f, t));
}

TEST(Fresnel, SchlickAtNormalAndGrazingIncidence) {
    EXPECT_NEAR(schlick(1.0f, 1.0f, 1.5f), 0.04f, 1e-6f);  // ((1 - 1.5) / 2.5)^2
    EXPECT_NEAR(schlick(0.0f, 1.0f, 1.5f), 1.0f, 1e-6f);
    EXPECT_NEAR(schlick(0.5f, 1.0f, 1.5f), 0.04f + 0.96f * std::pow(0.5f, 5.0f), 1e-6f);
}

// One sphere, one light, known geometry: the pixel at the image centre sees the sphere's nearest
// point; its colour is ambient + diffuse * cos + specular * cos^n, computed by hand.
TEST(Phong, CentrePixelMatchesHandComputedTerms) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "fov": 30, "resolution": [101, 101]},
      "ambient": [0.1, 0.2, 0.3],
      "lights": [{"position": [0, 4, -4], "color": [1, 0.5, 0.25], "intensity": 2}],
      "materials": {"m": {"diffuse": [0.5, 0.6, 0.7], "ambient": [1, 1, 1],
                          "specular": [0.3, 0.3, 0.3], "shininess": 10}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
    Tracer tracer(*scene, TraceOptions{});
    Tracer::State st = tracer.makeState();
    PixelSample s = tracer.tracePixel(50, 50, st);
    ASSERT_EQ(s.id, objectIdFromIndex(0));
    EXPECT_NEAR(s.depth, 4.0f, 1e-5f);
    // Hit point p = (0, 0, -1), n = (0, 0, -1); to the light (0, 4, -3) / 5.
    float nDotL = 3.0f / 5.0f;
    Vec3 l(0, 0.8f, -0.6f), n(0, 0, -1), v(0, 0, -1);
    Vec3 r = 2.0f * glm::dot(n, l) * n - l;
    float spec = std::pow(glm::dot(r, v), 10.0f);
    Rgb light = Rgb(1, 0.5f, 0.25f) * 2.0f;
    Rgb expected =
        Rgb(0.1f, 0.2f, 0.3f) + Rgb(0.5f, 0.6f, 0.7f) * light * nDotL + Rgb(0.3f) * light * spec;
    EXPECT_NEAR(s.color.r, expected.r, 1e-5f);
    EXPECT_NEAR(s.color.g, expected.g, 1e-5f);
    EXPECT_NEAR(s.color.b, expected.b, 1e-5f);
}

TEST(Shadows, AnOccluderBetweenPointAndLightLeavesOnlyAmbient) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 5, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 10,
                 "resolution": [11, 11]},
      "ambient": 0.25,
      "lights": [{"position": [0, 10, 0]}],
      "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0},
                  {"type": "sphere", "center": [0, 8, 0], "radius": 0.5}]})");
    Tracer tracer(*scene, TraceOptions{});
    Tracer::State st = tracer.makeState();
    PixelSample s = tracer.tracePixel(5, 5, st);
    ASSERT_EQ(s.id, objectIdFromIndex(0));
    EXPECT_NEAR(s.color.r, 0.25f * 0.8f, 1e-6f);  // ambient * default diffuse, no direct light
}

TEST(Mirror, ReflectsTheBackgroundWithItsReflectivity) {
    // A mirror plane facing the camera reflects the ray straight back into the background.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "fov": 10, "resolution": [11, 11]},
      "background": [0.2, 0.4, 0.6], "ambient": 0,
      "materials": {"mirror": {"diffuse": 0, "reflect": 0.5}},
      "objects": [{"type": "plane", "normal": [0, 0, -1], "offset": 0, "material": "mirror"}]})");
    Tracer tracer(*scene, TraceOptions{});
    Tracer::State st = tracer.makeState();
    PixelSample s = tracer.tracePixel(5, 5, st);
    EXPECT_NEAR(s.color.g, 0.5f * 0.4f, 1e-6f);
    EXPECT_EQ(st.stats.reflection, 1u);
}

TEST(Glass, ASlabAtNormalIncidenceTransmitsOneMinusR0Twice) {
    // A glass box seen head-on: Fresnel at each face lets (1 - R0) through, and the ray exits
    // into the background; the reflected parts return into the background too.
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "fov": 5, "resolution": [11, 11]},
      "background": 1, "ambient": 0, "max_depth": 2,
      "materials": {"glass": {"diffuse": 0, "transparency": 1, "ior": 1.5}},
      "objects": [{"type": "box", "size": [4, 4, 1], "material": "glass"}]})");
    Tracer tracer(*scene, TraceOptions{});
    Tracer::State st = tracer.makeState();
    PixelSample s = tracer.tracePixel(5, 5, st);
    // Front face (depth 0): R0 * background + (1 - R0) * back face. Back face (depth 1):
    // (1 - R0) * background + R0 * the front face seen from inside at the depth limit, which
    // has no light and no ambient: black.
    float r0 = 0.04f;
    float expected = r0 * 1.0f + (1.0f - r0) * ((1.0f - r0) * 1.0f + r0 * 0.0f);
    EXPECT_NEAR(s.color.r, expected, 2e-3f);
}

}  // namespace
}  // namespace paprsek
