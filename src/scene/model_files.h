// What paprsek's model readers share (internal to src/scene): file names and extensions, the
// limits a file is refused beyond, and the words of their messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/model_import.h"

namespace paprsek {

// The common interchange formats, named first in help and errors; every other extension that
// assimp's readers claim is read too (model_files.cpp: assimpExtensions).
inline constexpr const char* kExtensions[] = {"obj", "gltf", "glb", "ply", "stl", "off",
                                              "3ds", "dae",  "fbx", "x3d", "lwo", "ase"};
// Beyond these a file is refused before it is read (a scene of a million triangles is ~40 MB
// of mesh in paprsek): one line instead of running out of memory.
inline constexpr std::size_t kMaxTriangles = std::size_t(1) << 26;
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(4) << 30;

std::string lower(std::string s);
// A file's extension, lower case, without the dot.
std::string extensionOf(const std::string& path);
// Whether a lower-case file name ends in ".EXT" (EXT lower case, perhaps of two parts: "mesh.xml").
bool namedWithExtension(const std::string& name, const std::string& ext);
// What a file's first bytes say it is, for the error on a file that is no model ("" if nothing).
std::string detectedType(const std::string& path);
// "3 points and 1 line", or only the kind there is.
std::string pointsAndLines(const ImportedModel& m);
// The first line of a message, without trailing blanks.
std::string firstLine(std::string s);

}  // namespace paprsek
