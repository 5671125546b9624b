// Pieces the subcommands share: medians, the scene file or the built-in one, JSON text.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace paprsek {

// s with every character but letters, digits, "." and "-" as "_" (a file name).
std::string fileSafe(std::string s);

double median(std::vector<double> v);

// The scene file at `path`, or the built-in default scene when path is empty.
SceneDesc loadSceneOrDefault(const std::string& path);

// JSON text: a number (null where it is not finite) and a quoted string.
std::string jsonNumber(double v);
std::string jsonString(const std::string& s);

}  // namespace paprsek
