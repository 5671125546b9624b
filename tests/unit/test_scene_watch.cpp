// The viewer's scene services without a window: reloading a changed file (a bad edit keeps the
// last good scene and says why), and the animation that moves spheres and rebuilds the BVH.
#include <gtest/gtest.h>

#include <chrono>

#include <fstream>

#include "scene/animation.h"
#include "scene/scene_watch.h"
#include "test_util.h"

namespace paprsek {
namespace {

void writeFile(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

TEST(SceneFileWatcher, ReloadsOnChangeAndReportsABadEditInOneLine) {
    auto dir = test::tempDir("watch");
    auto file = dir / "s.json";
    writeFile(file, R"({"lights": [{"position": [0, 5, 5]}], "objects": [{"type": "sphere"}]})");
    SceneFileWatcher w(file.string());
    EXPECT_EQ(w.poll(), nullptr) << "nothing changed yet";

    writeFile(file, "{\"objects\": [\n  {\"type\": \"sphere\", \"radius\": -1}]}");
    EXPECT_EQ(w.poll(), nullptr);
    EXPECT_NE(w.error().find("s.json:2:32: scene: \"radius\" must be > 0"), std::string::npos)
        << w.error();
    EXPECT_EQ(w.poll(), nullptr) << "the same bad file is not read again";

    writeFile(file, R"({"lights": [{"position": [0, 5, 5]}],
                       "objects": [{"type": "sphere"}, {"type": "box"}]})");
    auto scene = w.poll();
    ASSERT_NE(scene, nullptr);
    EXPECT_EQ(scene->objects.size(), 2u);
    EXPECT_TRUE(w.error().empty());
    // An edit of the same size (a digit changed): only the modification time tells it apart,
    // set here a second on, as an editor saving within the same second would not.
    const auto before = std::filesystem::file_size(file);
    writeFile(file, R"({"lights": [{"position": [0, 5, 7]}],
                       "objects": [{"type": "sphere"}, {"type": "box"}]})");
    ASSERT_EQ(std::filesystem::file_size(file), before);
    std::filesystem::last_write_time(
        file, std::filesystem::last_write_time(file) + std::chrono::seconds(1));
    scene = w.poll();
    ASSERT_NE(scene, nullptr) << "a same-size edit is seen";
    EXPECT_EQ(scene->lights[0].position.z, 7.0f);
    EXPECT_EQ(w.poll(), nullptr) << "and read once";
    std::filesystem::remove(file);
    EXPECT_EQ(w.poll(), nullptr);
    EXPECT_FALSE(w.error().empty()) << "a deleted file is an error, the scene stays";
    std::filesystem::remove_all(dir);
}

TEST(SceneAnimation, MovesWorldSpheresAlongClosedPathsAndKeepsTheBvhRight) {
    auto base = test::sceneFromText(R"({
      "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0},
                  {"type": "sphere", "center": [0, 1, 0], "radius": 1},
                  {"type": "sphere", "center": [4, 1, 0], "radius": 0.5},
                  {"type": "box", "center": [-4, 1, 0], "size": [1, 1, 1]}]})");
    SceneAnimation anim(*base);
    EXPECT_EQ(anim.moving(), 2u);
    Scene s = *base;
    anim.apply(0.7, s);
    for (std::uint32_t i : {1u, 2u}) {
        const Sphere& now = std::get<Sphere>(s.objects[i].prim.shape);
        const Sphere& rest = std::get<Sphere>(base->objects[i].prim.shape);
        EXPECT_GT(glm::length(now.center - rest.center), 1e-3f);
        EXPECT_LE(glm::length(now.center - rest.center), 1.5f * rest.radius);
        EXPECT_GE(now.center.y, rest.center.y - 1e-6f) << "spheres hop above their rest";
        // The BVH finds the moved sphere where it now is.
        bool found = false;
        s.bvh.overlapping(Aabb{now.center, now.center},
                          [&](std::uint32_t k) { found = found || s.bounded[k] == i; });
        EXPECT_TRUE(found);
    }
    EXPECT_EQ(s.objects[3].prim.bounds.lo, base->objects[3].prim.bounds.lo) << "boxes stay";
    // The paths are closed: a whole turn (2 pi / 1.3 s) later every sphere is where it was.
    Scene start = *base, back = *base;
    anim.apply(0.0, start);
    anim.apply(2.0 * 3.14159265358979 / 1.3, back);
    for (std::uint32_t i : {1u, 2u})
        EXPECT_NEAR(glm::length(std::get<Sphere>(back.objects[i].prim.shape).center -
                                std::get<Sphere>(start.objects[i].prim.shape).center),
                    0.0f, 1e-4f);
}

}  // namespace
}  // namespace paprsek
