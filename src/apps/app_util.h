// Pieces the subcommands share: image sizes, the headless GL context, medians.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/gl_context.h"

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

}  // namespace paprsek
