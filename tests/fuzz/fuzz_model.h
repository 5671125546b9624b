// What the model-file fuzz targets share: the bytes written as a file of one format's extension
// and read through the path a user takes ("type": "mesh", "file": ...): assimp's reader for the
// format, paprsek's import and checks, the mesh BVH, then a small traced frame.
#pragma once

#include "core/error.h"
#include "fuzz_target.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace paprsek::fuzz {

inline int meshFile(const char* name, const std::uint8_t* data, std::size_t size) {
    if (size > 1 << 16) return 0;
    const std::string file = writeScratch(name, data, size);
    const std::string text = R"({"camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
        "lights": [{"position": [2, 5, 5]}],
        "objects": [{"type": "mesh", "file": ")" +
                             file + R"("}]})";
    std::shared_ptr<const Scene> scene;
    try {
        scene = std::make_shared<const Scene>(
            buildRenderableScene(parseSceneDesc(text, "fuzz.json", "")));
    } catch (const Error& e) {
        return refused(e);
    }
    traceSmallFrame(std::move(scene));
    return accepted();
}

}  // namespace paprsek::fuzz
