// Object IDs: the handles that link the ID buffer, the GL pass and the scene.
//
// Two spaces, and only these conversions between them:
//   ObjectIndex  0-based position in Scene::objects (file order of the top-level "objects"
//                array): what the tracer, the BVH and per-object tables index with;
//   ObjectId     index + 1, with kNoObject (0) for "nothing": what crosses a seam where nothing
//                must be representable (the GL ID pass writes it as-is to GL_R32UI, the ID
//                buffer, primary packets and the CPU ID source, the shadow cache, the frame's
//                per-pixel IDs, the bench's Embree packets).
// IDs are stable for a given scene file. Children of a CSG node share the node's ID: the ID names
// what the user placed in the scene, not its parts.
#pragma once

#include <cstdint>

namespace paprsek {

using ObjectIndex = std::uint32_t;
using ObjectId = std::uint32_t;
constexpr ObjectId kNoObject = 0;
// Where an index is optional (the object a shadow ray leaves, when the caller knows it).
constexpr ObjectIndex kNoObjectIndex = ~ObjectIndex(0);

constexpr ObjectId objectIdFromIndex(ObjectIndex index) {
    return index + 1;
}
// Not for kNoObject.
constexpr ObjectIndex indexFromObjectId(ObjectId id) {
    return id - 1;
}

}  // namespace paprsek
