// Fuzz target: OBJ files, through the scene path a user takes ("type": "mesh", "file": ...):
// assimp's OBJ reader, paprsek's import and checks, the mesh BVH, then a small traced frame.
#include "core/error.h"
#include "fuzz_target.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace paprsek;
    if (size > 1 << 16) return 0;
    const std::string obj = fuzz::writeScratch("mesh.obj", data, size);
    const std::string text = R"({"camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
        "lights": [{"position": [2, 5, 5]}],
        "objects": [{"type": "mesh", "file": ")" +
                             obj + R"("}]})";
    std::shared_ptr<const Scene> scene;
    try {
        scene = std::make_shared<const Scene>(
            buildRenderableScene(parseSceneDesc(text, "fuzz.json", "")));
    } catch (const Error&) {
        return 0;
    }
    fuzz::traceSmallFrame(std::move(scene));
    return 0;
}
