#include "platform/gl_context.h"

#include <glad/gl.h>

#include <cctype>

#include "core/error.h"

namespace paprsek {

GlBackend parseGlBackend(const std::string& name) {
    if (name == "auto") return GlBackend::Auto;
    if (name == "egl") return GlBackend::Egl;
    if (name == "osmesa") return GlBackend::OsMesa;
    throw Error("GL: unknown backend \"" + name + "\" (auto, egl, osmesa)");
}

std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend) {
    if (backend == GlBackend::Egl) return createEglContext();
    if (backend == GlBackend::OsMesa) return createOsMesaContext();
    std::string eglWhy;
    try {
        return createEglContext();
    } catch (const Error& e) {
        eglWhy = e.what();
    }
    try {
        return createOsMesaContext();
    } catch (const Error& e) {
        throw Error("GL: no headless context (" + eglWhy + "; " + e.what() + ")");
    }
}

GlInfo currentGlInfo() {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return GlInfo{str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION)};
}

bool softwareRenderer(const std::string& renderer) {
    std::string r = renderer;
    for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "swiftshader"})
        if (r.find(name) != std::string::npos) return true;
    return false;
}

}  // namespace paprsek
