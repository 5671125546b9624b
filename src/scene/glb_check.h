// A binary glTF (.glb) container checked before the model reader (assimp's) is given it: on a
// chunk length past the file's end Debian's assimp 5.2 gives up on the glTF reader and tries the
// file on its other readers, one of which then spent 7 s and 2.6 GB on a 1.7 KB file (found by
// fuzz_gltf). The check reads the 12-byte header (magic "glTF", version 2, total length) and the
// chunk headers: a JSON chunk first, then at most a BIN chunk, each inside the stated length.
#pragma once

#include <string>
#include <string_view>

namespace paprsek {

// Empty where the bytes are a GLB container whose chunks lie within it; else why not, in a few
// words ("the JSON chunk runs past the file's end").
std::string glbProblem(std::string_view bytes);

}  // namespace paprsek
