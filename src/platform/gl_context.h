// GL contexts behind one small interface: headless EGL (a device, then Mesa's surfaceless
// platform), OSMesa, and a GLFW window (the viewer's; it needs a display). Code that renders
// assumes a current context and never creates one; only apps/ chooses a backend.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;  // GLFW's own, declared at global scope

namespace paprsek {

enum class GlBackend { Auto, Egl, OsMesa };

class GlContext {
  public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    // A GL function of this context (what glad loads from).
    virtual void* procAddress(const char* name) const = 0;
    // The default framebuffer's size in pixels: a window's; 0 x 0 for headless contexts, which
    // draw into framebuffer objects.
    virtual void size(int& width, int& height) const {
        width = 0;
        height = 0;
    }
    // Which backend and platform this is, e.g. "egl (device)" or "osmesa".
    virtual std::string name() const = 0;
};

// The viewer's window: a GlContext with its GLFW handle (for input) and buffer swaps.
class GlfwWindow : public GlContext {
  public:
    virtual GLFWwindow* handle() const = 0;
    virtual void swapBuffers() = 0;
};

// Creates a headless GL 4.5 core context, makes it current and loads GL. Throws Error with the
// backend's prefix ("EGL: ...", "OSMesa: ...") when it cannot.
std::unique_ptr<GlContext> createEglContext();
std::unique_ptr<GlContext> createOsMesaContext();
// A GLFW window of that size with a GL 4.5 core context, current and loaded; needs a DISPLAY.
std::unique_ptr<GlContext> createGlfwContext(int width, int height, bool visible);
// The same as a window for the viewer; fullscreen takes the primary monitor at its mode.
std::unique_ptr<GlfwWindow> createGlfwWindow(int width, int height, bool visible, bool fullscreen);
// Auto tries EGL, then OSMesa; the error of the last failure names both reasons.
std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend);
GlBackend parseGlBackend(const std::string& name);

// GL_VENDOR, GL_RENDERER, GL_VERSION of the current context.
struct GlInfo {
    std::string vendor, renderer, version;
};
GlInfo currentGlInfo();
// Whether a GL_RENDERER string names a software rasterizer (Mesa's llvmpipe, softpipe and swrast,
// SwiftShader): its drawing runs on the same CPU cores as the tracer.
bool softwareRenderer(const std::string& renderer);

}  // namespace paprsek
