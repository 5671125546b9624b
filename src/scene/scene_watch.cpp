#include "scene/scene_watch.h"

#include "core/error.h"
#include "scene/scene_loader.h"

namespace paprsek {

SceneFileWatcher::SceneFileWatcher(std::string path, ModelOptions model)
    : path_(std::move(path)), model_(model), seen_(stamp()) {}

SceneFileWatcher::Stamp SceneFileWatcher::stamp() const {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path_, ec);
    if (!ec) s.size = std::filesystem::file_size(path_, ec);
    return s;
}

std::shared_ptr<Scene> SceneFileWatcher::poll() {
    const Stamp now = stamp();
    if (now == seen_) return nullptr;
    seen_ = now;
    try {
        auto scene = std::make_shared<Scene>(buildRenderableScene(loadSceneDesc(path_, model_)));
        error_.clear();
        return scene;
    } catch (const Error& e) {
        error_ = e.what();
        return nullptr;
    }
}

}  // namespace paprsek
