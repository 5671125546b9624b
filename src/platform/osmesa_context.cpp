// OSMesa: Mesa's off-screen renderer, the fallback where EGL is missing. It renders into a
// buffer of ours; paprsek draws into its own framebuffer objects, so the buffer stays tiny.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <vector>

#include "core/error.h"
#include "platform/gl_context.h"

namespace paprsek {

namespace {

class OsMesaContext : public GlContext {
  public:
    explicit OsMesaContext(OSMesaContext ctx) : ctx_(ctx), buffer_(4 * kSize * kSize) {}
    ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
    void makeCurrent() override {
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize))
            throw Error("OSMesa: OSMesaMakeCurrent failed");
    }
    std::string name() const override { return "osmesa"; }
    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    }

  private:
    static constexpr int kSize = 16;
    OSMesaContext ctx_;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() {
    // Mesa 22's OSMesa crashes inside OSMesaCreateContextAttribs when GALLIUM_DRIVER names a
    // driver it does not have; refuse such a setting with a message instead.
    if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver && *driver) {
        static const char* const known[] = {"llvmpipe", "softpipe", "swr",
                                            "zink",     "virpipe",  "d3d12"};
        if (std::none_of(std::begin(known), std::end(known),
                         [&](const char* k) { return std::strcmp(k, driver) == 0; }))
            throw Error(std::string("OSMesa: GALLIUM_DRIVER=") + driver +
                        " is not a software driver");
    }
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw Error("OSMesa: no OpenGL 4.5 core context");
    auto context = std::make_unique<OsMesaContext>(ctx);
    context->makeCurrent();
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)))
        throw Error("OSMesa: cannot load OpenGL functions");
    return context;
}

}  // namespace paprsek
