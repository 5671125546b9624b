// Object IDs: the handles that link the ID buffer, the GL pass and the scene.
//
// An ObjectId is a 32-bit value written to GL as-is (GL_R32UI). kNoObject (0) is the background.
// Object i of Scene::objects() (0-based, in file order of the top-level "objects" array) has
// ID i + 1, so IDs are stable for a given scene file. Children of a CSG node share the node's ID:
// the ID names what the user placed in the scene, not its parts.
#pragma once

#include <cstdint>

namespace paprsek {

using ObjectId = std::uint32_t;
constexpr ObjectId kNoObject = 0;

constexpr ObjectId objectIdFromIndex(std::uint32_t index) {
    return index + 1;
}
constexpr std::uint32_t indexFromObjectId(ObjectId id) {
    return id - 1;
}

}  // namespace paprsek
