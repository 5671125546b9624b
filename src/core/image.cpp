#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace paprsek {

std::uint8_t toByte(float v) {
    if (!(v > 0.0f)) return 0;  // also catches NaN, which toRgba8 reports separately
    if (v >= 1.0f) return 255;
    return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

Rgba8Image toRgba8(const Image& image) {
    Rgba8Image out{image.width(), image.height(), {}};
    out.bytes.resize(size_t(image.width()) * size_t(image.height()) * 4);
    std::uint8_t* dst = out.bytes.data();
    for (const Rgb& c : image.pixels()) {
        if (finiteRgb(c)) {
            dst[0] = toByte(c.r);
            dst[1] = toByte(c.g);
            dst[2] = toByte(c.b);
        } else {
            dst[0] = 255;
            dst[1] = 0;
            dst[2] = 255;
        }
        dst[3] = 255;
        dst += 4;
    }
    return out;
}

void writeFileAtomic(const std::string& path, const std::string& bytes) {
    namespace fs = std::filesystem;
    fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) {
        fs::create_directories(target.parent_path(), ec);
        if (ec)
            throw Error("output: cannot create folder " + target.parent_path().string() + ": " +
                        ec.message());
    }
    fs::path tmp = target;
    tmp += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw Error("output: cannot write " + path + ": " + std::strerror(errno));
        f.write(bytes.data(), std::streamsize(bytes.size()));
        f.flush();
        if (!f) {
            f.close();
            fs::remove(tmp, ec);
            throw Error("output: failed writing " + path);
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw Error("output: cannot write " + path + ": " + ec.message());
    }
}

void writePng(const std::string& path, const Rgba8Image& image) {
    std::string encoded;
    auto sink = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(sink, &encoded, image.width, image.height, 4, image.bytes.data(),
                                image.width * 4))
        throw Error("png: cannot encode " + path);
    writeFileAtomic(path, encoded);
}

Rgba8Image readImage8(const std::string& path) {
    int w = 0, h = 0, n = 0;
    if (!stbi_info(path.c_str(), &w, &h, &n)) {
        const char* why = stbi_failure_reason();
        throw Error("image: " + path + ": " + (why ? why : "cannot read"));
    }
    // Refused before decoding: a tiny file can claim a huge size.
    constexpr long long kMaxPixels = 1LL << 26;
    if ((long long)w * (long long)h > kMaxPixels)
        throw Error("image: " + path + ": " + std::to_string(w) + "x" + std::to_string(h) +
                    " is too large (at most 64 Mpixels)");
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        throw Error("image: " + path + ": " + (why ? why : "cannot decode"));
    }
    Rgba8Image out{w, h, std::vector<std::uint8_t>(data, data + size_t(w) * size_t(h) * 4)};
    stbi_image_free(data);
    return out;
}

Image readImageFloat(const std::string& path) {
    Rgba8Image bytes = readImage8(path);
    Image out(bytes.width, bytes.height);
    for (size_t i = 0; i < out.pixels().size(); ++i) {
        const std::uint8_t* p = &bytes.bytes[i * 4];
        out.pixels()[i] = Rgb(p[0], p[1], p[2]) / 255.0f;
    }
    return out;
}

}  // namespace paprsek
