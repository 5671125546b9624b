// Helpers shared by paprsek's tests.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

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

// A fresh, empty folder for one test.
inline std::filesystem::path tempDir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() /
               ("paprsek-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace paprsek::test
