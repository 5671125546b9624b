// Fuzz target: texture files (any format stb_image reads), through the loader's size checks,
// then bilinear lookups with repeat and clamp wrapping at points on and far off the image.
#include "core/error.h"
#include "fuzz_target.h"
#include "scene/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace paprsek;
    if (size > 1 << 20) return 0;
    const std::string path = fuzz::writeScratch("texture.img", data, size);
    Image image;
    try {
        image = readImageFloat(path);
    } catch (const Error& e) {
        return fuzz::refused(e);
    }
    if (image.width() <= 0 || image.height() <= 0) fuzz::fail("an image without pixels");
    for (bool clamp : {false, true}) {
        const Texture t = Texture::bitmap(image, clamp);
        for (const Vec2 uv : {Vec2(0.0f), Vec2(0.5f), Vec2(0.999f, 1.0f), Vec2(-3.25f, 7.5f),
                              Vec2(1e7f, -1e7f), Vec2(1e30f, 0.1f)}) {
            const Rgb c = t.eval(uv, Vec3(0.0f));
            if (!finiteRgb(c) || c.r < 0.0f || c.r > 1.0f || c.g < 0.0f || c.g > 1.0f ||
                c.b < 0.0f || c.b > 1.0f)
                fuzz::fail("a texel outside [0, 1]");
        }
    }
    return fuzz::accepted();
}
