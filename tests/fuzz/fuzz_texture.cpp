// Fuzz target: texture files (any format stb_image reads), through the loader's size checks,
// then bilinear lookups with repeat and clamp wrapping at points on and far off the image.
#include "core/error.h"
#include "core/image.h"
#include "fuzz_target.h"
#include "scene/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace paprsek;
    if (size > 1 << 20) return 0;
    const std::string path = fuzz::writeScratch("texture.img", data, size);
    // Images that would be decoded at more than 4 Mpixels are left alone: each takes seconds
    // under ASan in the same loops as a small image's, and mutations of a 65480x256 PNG of
    // zeros made one run of 20,000 inputs take over ten minutes. What a header may claim is
    // still read and refused below (the header's checks throw, and the loader throws the same).
    try {
        const ImageHeader header = checkImageHeader(path);
        if ((long long)header.width * (long long)header.height > (1LL << 22))
            return fuzz::skipped("decoded above 4 Mpixels");
    } catch (const Error&) {
    }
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
