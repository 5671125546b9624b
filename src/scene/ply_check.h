// A PLY file checked before the model reader (assimp's) is given it: Debian's assimp 5.2 reads
// past its buffer on headers it does not understand and on bodies shorter than their header says
// (found by fuzz_ply). The check walks the header (the format line, elements, scalar and list
// properties of the types the format names, end_header) and then the body, ASCII tokens or binary
// records, so that every element the header declares is there in full.
#pragma once

#include <string>
#include <string_view>

namespace paprsek {

// Empty where the bytes are a PLY file whose body holds what its header declares; else why not,
// in a few words ("the body ends inside face 12", "unknown property type \"floax\"").
std::string plyProblem(std::string_view bytes);

}  // namespace paprsek
