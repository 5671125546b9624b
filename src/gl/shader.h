// GLSL programs. The sources are embedded in the binary at build time (a run never depends on
// the working directory); a development override reads them from a folder instead. Compile and
// link errors name the shader. Assumes a current GL context.
#pragma once

#include <string>

namespace paprsek {

// The source of shaders/NAME: from `overrideDir` when it is set, else the embedded copy.
std::string shaderSource(const std::string& name, const std::string& overrideDir);
// Compiles and links; throws Error("GL: shader NAME: <log>") on failure. Returns the program.
unsigned compileProgram(const std::string& vertexName, const std::string& fragmentName,
                        const std::string& overrideDir);

}  // namespace paprsek
