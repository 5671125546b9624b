// An OFF file's declared counts checked against its size before the model reader (assimp's) is
// given it: assimp 5.2 reserves and fills what the header declares, so a 309-byte file that
// declares 3.5e11 vertices ran for ~56 s and ~15 GB before failing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace paprsek {

// Empty where the counts of an OFF file (after its optional keyword, "OFF", "COFF", "NOFF",
// "nOFF" with its dimension, ..., as assimp's reader parses it, and '#' comments) declare no
// more vertices and faces than the bytes after them can hold, each vertex at least three numbers
// and each face at least one, every number at least a character and a separator, and no count
// past 4 billion (the reader's 32 bits); else why not, in a few words. Text it cannot read as an
// OFF header is left to the reader (empty): only sizes are judged here.
std::string offProblem(std::string_view bytes);

}  // namespace paprsek
