// Headless EGL: EGL_EXT_platform_device first (the way to a real GPU), then
// EGL_MESA_platform_surfaceless. No DISPLAY is ever needed; no window surface is created.
#include <glad/egl.h>
#include <glad/gl.h>

#include <cstdio>

#include "core/error.h"
#include "platform/gl_context.h"

namespace paprsek {

namespace {

class EglContext : public GlContext {
  public:
    EglContext(EGLDisplay display, EGLContext context, std::string platform)
        : display_(display), context_(context), platform_(std::move(platform)) {}
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw Error("EGL: eglMakeCurrent failed");
    }
    std::string name() const override { return "egl (" + platform_ + ")"; }
    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(eglGetProcAddress(name));
    }

  private:
    EGLDisplay display_;
    EGLContext context_;
    std::string platform_;
};

std::string eglErrorName(EGLint e) {
    switch (e) {
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        default:
            return "error 0x" + [&] {
                char buf[16];
                std::snprintf(buf, sizeof buf, "%x", unsigned(e));
                return std::string(buf);
            }();
    }
}

// Tries one display: initialise, create a 4.5 core context without a config, make it current.
std::unique_ptr<GlContext> tryDisplay(EGLDisplay dpy, const std::string& platform,
                                      std::string& why) {
    if (dpy == EGL_NO_DISPLAY) {
        why = platform + ": no display";
        return nullptr;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        why = platform + ": eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
        return nullptr;
    }
    if (!gladLoaderLoadEGL(dpy) || !GLAD_EGL_KHR_no_config_context ||
        !GLAD_EGL_KHR_surfaceless_context) {
        why = platform + ": needs EGL_KHR_no_config_context and EGL_KHR_surfaceless_context";
        eglTerminate(dpy);
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = platform + ": OpenGL API not supported";
        eglTerminate(dpy);
        return nullptr;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              4,
                              EGL_CONTEXT_MINOR_VERSION,
                              5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) {
        why = platform + ": no OpenGL 4.5 core context (" + eglErrorName(eglGetError()) + ")";
        eglTerminate(dpy);
        return nullptr;
    }
    auto context = std::make_unique<EglContext>(dpy, ctx, platform);
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        why = platform + ": eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")";
        return nullptr;
    }
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) {
        why = platform + ": cannot load OpenGL functions";
        return nullptr;
    }
    return context;
}

}  // namespace

std::unique_ptr<GlContext> createEglContext() {
    if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) throw Error("EGL: libEGL not found");
    std::string why =
        "neither EGL_EXT_platform_device nor EGL_MESA_platform_surfaceless is available";
    if (GLAD_EGL_EXT_platform_device && GLAD_EGL_EXT_device_enumeration) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay dpy =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (auto c = tryDisplay(dpy, "device", why)) return c;
            }
        }
    }
    if (GLAD_EGL_MESA_platform_surfaceless) {
        EGLDisplay dpy =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (auto c = tryDisplay(dpy, "surfaceless", why)) return c;
    }
    throw Error("EGL: " + why);
}

}  // namespace paprsek
