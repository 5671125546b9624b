// Fuzz target: scene text. First the JSON: where the fast path (simdjson) accepts the text, the
// careful path (nlohmann) must accept it too and build the same tree, locations included. Then
// parses it as a scene file next to the shipped scenes (so that their textures and meshes
// resolve), builds and checks it as `render` does, traces it small and requires every pixel to be
// finite.
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "fuzz_target.h"
#include "scene/json_value.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace paprsek;
    if (size > 1 << 16) return 0;  // the loader is linear; long inputs only slow the search
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (JsonValue fast; parseJsonFast(text, text.capacity(), "fuzz.json", fast)) {
        try {
            if (!(fast == parseJsonCarefully(text, "fuzz.json"))) {
                std::fprintf(stderr, "the fast and careful JSON paths built different trees\n");
                std::abort();
            }
        } catch (const Error& e) {
            std::fprintf(stderr, "the fast JSON path accepted what the careful one refuses: %s\n",
                         e.what());
            std::abort();
        }
    }
    std::shared_ptr<const Scene> scene;
    try {
        SceneDesc desc = parseSceneDesc(text, "fuzz.json", PAPRSEK_SOURCE_DIR "/assets/scenes");
        scene = std::make_shared<const Scene>(buildRenderableScene(desc));
    } catch (const Error& e) {
        return fuzz::refused(e);  // refused with a message: what a user sees
    }
    fuzz::traceSmallFrame(std::move(scene));
    return fuzz::accepted();
}
