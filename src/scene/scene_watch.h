// Reloading a scene file when it changes (the viewer's live editing): poll() loads the file again
// once its modification time or size changes; a bad file leaves the error to show and the caller
// keeps its last good scene.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "scene/model_import.h"

#include "scene/scene.h"

namespace paprsek {

class SceneFileWatcher {
  public:
    // Remembers the file's current state: only later changes count.
    explicit SceneFileWatcher(std::string path, ModelOptions model = {});
    // The scene as the file now holds it, if the file changed since the last call; nullptr if it
    // did not change or does not load (then error() says why, in one line).
    std::shared_ptr<Scene> poll();
    const std::string& error() const { return error_; }
    const std::string& path() const { return path_; }

  private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp& o) const { return time == o.time && size == o.size; }
    };
    Stamp stamp() const;

    std::string path_, error_;
    ModelOptions model_;
    Stamp seen_;
};

}  // namespace paprsek
