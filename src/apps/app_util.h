// Pieces the subcommands share: image sizes, the headless GL context, medians.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/gl_context.h"
#include "scene/scene_desc.h"

namespace paprsek {

// "640x480" into w and h; `command` names the subcommand in the error. Refuses sizes whose frame
// buffers could not be allocated, saying how much they would need.
void parseSize(const std::string& command, const std::string& s, int& w, int& h);

// A headless GL context of the named backend (auto, egl, osmesa). A forced backend that fails
// is an error; auto falls back to no context (nullptr), saying so on stderr, unless `required`
// names why GL is needed, which makes it an error too.
std::unique_ptr<GlContext> makeHeadlessContext(const std::string& backend,
                                               const std::string& required = "");

double median(std::vector<double> v);

// The scene file at `path`, or the built-in default scene when path is empty.
SceneDesc loadSceneOrDefault(const std::string& path);

// JSON text: a number (null where it is not finite) and a quoted string.
std::string jsonNumber(double v);
std::string jsonString(const std::string& s);

}  // namespace paprsek
