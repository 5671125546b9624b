// Loads a scene file (JSON, documented in docs/scene-format.md) into a SceneDesc. Every error is
// a SceneError naming file:line:column; paths inside the scene resolve against the scene's folder.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "scene/model_import.h"
#include "scene/scene_desc.h"

namespace paprsek {

// Reads and parses a scene file. Throws SceneError (bad content) or Error (unreadable file).
// A model file (model_import.h) is read as a scene of its own, with `model`'s options (which a
// scene file refuses: its mesh objects say "up" themselves).
SceneDesc loadSceneDesc(const std::string& path, const ModelOptions& model = {});
// Parses scene text; `file` names it in errors and `baseDir` resolves relative paths.
SceneDesc parseSceneDesc(const std::string& text, const std::string& file,
                         const std::string& baseDir);
// The same over text of which `readable` bytes may be read (64 past its end spare a copy).
SceneDesc parseSceneDesc(std::string_view text, std::size_t readable, const std::string& file,
                         const std::string& baseDir);

// Takes every texture out of the scene (--no-textures): its materials keep their plain colours
// and no texture file is read when the scene is built.
void dropTextures(SceneDesc& desc);

// Edit distance, for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);

}  // namespace paprsek
