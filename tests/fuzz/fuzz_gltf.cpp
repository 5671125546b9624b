// Fuzz target: glTF 2.0 files as the scene itself (`paprsek render model.glb`): binary .glb where
// the bytes start with its magic, JSON .gltf otherwise; assimp's reader, the node hierarchy,
// cameras, lights and materials made into a scene, then a small traced frame.
#include <cstring>

#include "core/error.h"
#include "fuzz_target.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace paprsek;
    if (size > 1 << 16) return 0;
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string file = fuzz::writeScratch(binary ? "scene.glb" : "scene.gltf", data, size);
    std::shared_ptr<const Scene> scene;
    try {
        scene = std::make_shared<const Scene>(buildRenderableScene(loadSceneDesc(file)));
    } catch (const Error& e) {
        return fuzz::refused(e);
    }
    fuzz::traceSmallFrame(std::move(scene));
    return fuzz::accepted();
}
