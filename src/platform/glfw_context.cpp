// A GLFW window as a GL context: the viewer's, and `info`'s probe of the window system. GLFW
// 3.3 has no headless platform, so this needs a display (X11 or Xvfb); headless rendering never
// comes here.
#include <glad/gl.h>

#include <GLFW/glfw3.h>

#include <cstdlib>

#include "core/error.h"
#include "platform/gl_context.h"

namespace paprsek {

namespace {

std::string glfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown error";
}

class GlfwContext : public GlfwWindow {
  public:
    explicit GlfwContext(GLFWwindow* window) : window_(window) {}
    ~GlfwContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    std::string name() const override { return "glfw"; }
    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(glfwGetProcAddress(name));
    }
    void size(int& width, int& height) const override {
        glfwGetFramebufferSize(window_, &width, &height);
    }
    GLFWwindow* handle() const override { return window_; }
    void swapBuffers() override { glfwSwapBuffers(window_); }

  private:
    GLFWwindow* window_;
};

}  // namespace

std::unique_ptr<GlContext> createGlfwContext(int width, int height, bool visible) {
    return createGlfwWindow(width, height, visible, false);
}

std::unique_ptr<GlfwWindow> createGlfwWindow(int width, int height, bool visible, bool fullscreen) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) throw Error("GLFW: no DISPLAY (a window needs X11 or Xvfb)");
    if (!glfwInit()) throw Error("GLFW: " + glfwError());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWmonitor* monitor = fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    if (monitor) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        width = mode->width;
        height = mode->height;
    }
    GLFWwindow* window = glfwCreateWindow(width, height, "paprsek", monitor, nullptr);
    if (!window) {
        std::string why = glfwError();
        glfwTerminate();
        throw Error("GLFW: no OpenGL 4.5 core window (" + why + ")");
    }
    auto context = std::make_unique<GlfwContext>(window);
    context->makeCurrent();
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)))
        throw Error("GLFW: cannot load OpenGL functions");
    return context;
}

}  // namespace paprsek
