// Helpers shared by paprsek's tests.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/rng.h"
#include "geometry/mesh.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace paprsek::test {

inline std::string sourcePath(const std::string& rel) {
    return std::string(PAPRSEK_SOURCE_DIR) + "/" + rel;
}

// A scene from JSON text; relative paths resolve against the source tree's assets/scenes.
inline std::shared_ptr<const Scene> sceneFromText(const std::string& json) {
    return std::make_shared<const Scene>(
        buildScene(parseSceneDesc(json, "test.json", sourcePath("assets/scenes"))));
}

// A scene file, loaded once per test binary (the 100,000-sphere file takes a second).
inline std::shared_ptr<const Scene> cachedScene(const std::string& path) {
    static std::map<std::string, std::shared_ptr<const Scene>> cache;
    auto it = cache.find(path);
    if (it != cache.end()) return it->second;
    return cache[path] = loadScene(path);
}

// Random triangles around `centre` at `scale` (three rng points each), with slivers and
// degenerate ones; with `ties`, every fifth one listed twice (exact ties between slots).
inline std::shared_ptr<MeshData> triangleSoup(Rng& rng, const Vec3& centre, float scale, int count,
                                              bool ties) {
    auto m = std::make_shared<MeshData>();
    auto point = [&] {
        return centre + scale * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    };
    for (int t = 0; t < count; ++t) {
        const std::uint32_t base = std::uint32_t(m->positions.size());
        Vec3 a = point(), b = point(), c = point();
        if (t % 13 == 5) c = a + 1e-7f * (b - a);  // a sliver
        if (t % 17 == 3) c = b;                    // degenerate: never hit
        m->positions.insert(m->positions.end(), {a, b, c});
        m->indices.insert(m->indices.end(), {base, base + 1, base + 2});
        if (ties && t % 5 == 0) m->indices.insert(m->indices.end(), {base, base + 1, base + 2});
    }
    m->finalize();
    return m;
}

// A fresh, empty folder for one test.
inline std::filesystem::path tempDir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() /
               ("paprsek-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace paprsek::test
