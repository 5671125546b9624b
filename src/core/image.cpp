#include "core/image.h"

#include <png.h>
#include <stb_image.h>

#include <unistd.h>
#include <algorithm>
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

std::string frameSizeProblem(long long width, long long height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width > 65536 || height > 65536)
        return size + " is too large: at most 65536 pixels on a side";
    if (width * height <= kMaxFramePixels) return "";
    return size + " is too large: it would need " + std::to_string(width * height * 36 >> 20) +
           " MiB of frame buffers (at most 64 Mpixels)";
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

namespace {

// libpng's writes into a string.
void appendPng(png_structp png, png_bytep data, png_size_t size) {
    static_cast<std::string*>(png_get_io_ptr(png))
        ->append(reinterpret_cast<const char*>(data), size_t(size));
}
void flushPng(png_structp) {}

// The image as a PNG (8-bit RGBA) into `out`; false where libpng fails. libpng reports errors
// by longjmp: nothing with a destructor lives in this frame after the setjmp.
bool encodePng(const Rgba8Image& image, std::string* out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_set_write_fn(png, out, appendPng, flushPng);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    // zlib level 2 with libpng's adaptive filters: a 640x480 frame in ~25 ms at ~19% fewer bytes
    // than stb_image_write's default in ~68 (docs/performance.md).
    png_set_compression_level(png, 2);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
    png_write_info(png, info);
    const size_t stride = size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        png_write_row(png, const_cast<png_bytep>(image.bytes.data() + size_t(y) * stride));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

void writePng(const std::string& path, const Rgba8Image& image) {
    std::string encoded;
    if (image.width <= 0 || image.height <= 0 ||
        image.bytes.size() != size_t(image.width) * size_t(image.height) * 4 ||
        !encodePng(image, &encoded))
        throw Error("png: cannot encode " + path);
    writeFileAtomic(path, encoded);
}

namespace {

// The size a PNG file's header claims, read directly: stb_image refuses claims beyond 2^30 bytes
// as "unknown image type", which would hide why.
bool pngClaimedSize(const std::string& path, long long& w, long long& h) {
    std::ifstream f(path, std::ios::binary);
    unsigned char b[24] = {};
    if (!f.read(reinterpret_cast<char*>(b), sizeof b)) return false;
    static const unsigned char sig[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (std::memcmp(b, sig, sizeof sig) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return false;
    auto be32 = [&](int i) {
        return (long long)b[i] << 24 | (long long)b[i + 1] << 16 | (long long)b[i + 2] << 8 |
               (long long)b[i + 3];
    };
    w = be32(16);
    h = be32(20);
    return true;
}

// The maximum sample value in a binary PNM header (P5, P6), or -1 if the file is not one. Debian's
// stb_image (2.27) converts a 16-bit PNM (maxval above 255) as if it were 8-bit and then reads
// twice the buffer it made (found by fuzz_texture: a heap overread), so paprsek refuses those.
long pnmMaxValue(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    char magic[2] = {};
    if (!f.read(magic, 2) || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '6')) return -1;
    long values[3] = {};
    for (long& v : values) {
        int c = f.get();
        for (;;) {  // whitespace and comments, as stb_image skips them
            if (c == '#') {
                while (c != EOF && c != '\n' && c != '\r') c = f.get();
            } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
                c = f.get();
            } else {
                break;
            }
        }
        if (c < '0' || c > '9') return -1;  // stb_image rejects it itself
        for (; c >= '0' && c <= '9'; c = f.get()) v = std::min(v * 10 + (c - '0'), 1L << 40);
    }
    return values[2];
}

// stb_image's terse failure reasons, said for a user.
std::string failureText(const char* why, const char* fallback) {
    const std::string r = why ? why : fallback;
    if (r == "outofdata") return "truncated (the file ends early)";
    if (r == "can't fopen") return std::string("cannot open: ") + std::strerror(errno);
    if (r == "unknown image type")
        return "not an image (PNG, JPEG, BMP, TGA, GIF, PSD, HDR or PNM)";
    return r;
}

}  // namespace

ImageHeader checkImageHeader(const std::string& path) {
    // Refused before decoding: a tiny file can claim a huge size.
    constexpr long long kMaxPixels = 1LL << 26;
    auto tooLarge = [&](long long w, long long h) {
        return Error("image: " + path + ": " + std::to_string(w) + "x" + std::to_string(h) +
                     " is too large (at most 64 Mpixels)");
    };
    long long cw = 0, ch = 0;
    if (pngClaimedSize(path, cw, ch) && cw > kMaxPixels / std::max(ch, 1LL)) throw tooLarge(cw, ch);
    if (const long maxValue = pnmMaxValue(path); maxValue > 255)
        throw Error("image: " + path + ": a 16-bit PNM (maximum value " + std::to_string(maxValue) +
                    "); paprsek reads 8-bit PNM only");
    int w = 0, h = 0, n = 0;
    if (!stbi_info(path.c_str(), &w, &h, &n)) {
        throw Error("image: " + path + ": " + failureText(stbi_failure_reason(), "cannot read"));
    }
    if ((long long)w * (long long)h > kMaxPixels) throw tooLarge(w, h);
    if (w <= 0 || h <= 0)
        throw Error("image: " + path + ": " + std::to_string(w) + "x" + std::to_string(h) +
                    " has no pixels");
    // No format paprsek reads packs more than 4096 bytes of pixels into one byte of file (LZW,
    // deflate and JPEG stay far below): a larger claim is a truncated or forged header, which
    // stb_image would otherwise fill with zeros at the full claimed size.
    std::error_code ec;
    const auto fileBytes = (long long)std::filesystem::file_size(path, ec);
    if (!ec && (long long)w * h * std::max(n, 1) > 4096LL * fileBytes + 4096)
        throw Error("image: " + path + ": claims " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels, more than its " + std::to_string(fileBytes) +
                    " bytes can hold (truncated?)");
    return ImageHeader{w, h, n};
}

Rgba8Image readImage8(const std::string& path) {
    const ImageHeader header = checkImageHeader(path);
    int w = header.width, h = header.height, n = header.channels;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) {
        throw Error("image: " + path + ": " + failureText(stbi_failure_reason(), "cannot decode"));
    }
    if (w <= 0 || h <= 0) {  // the decoder may disagree with the header it was asked about
        stbi_image_free(data);
        throw Error("image: " + path + ": it has no pixels");
    }
    Rgba8Image out{w, h, std::vector<std::uint8_t>(data, data + size_t(w) * size_t(h) * 4)};
    stbi_image_free(data);
    return out;
}

namespace {

// 8-bit RGBA as linear floats in [0, 1], each byte over 255 (alpha dropped).
Image floatFromRgba8(const std::uint8_t* rgba, int w, int h) {
    Image out(w, h);
    for (size_t i = 0; i < out.pixels().size(); ++i) {
        const std::uint8_t* p = &rgba[i * 4];
        out.pixels()[i] = Rgb(p[0], p[1], p[2]) / 255.0f;
    }
    return out;
}

}  // namespace

Image decodeImageFloat(const std::uint8_t* bytes, std::size_t size, const std::string& what) {
    // What glTF embeds: PNG and JPEG, checked as readImage8 checks files before decoding.
    const bool png = size >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N';
    const bool jpeg = size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
    if (!png && !jpeg) throw Error("image: " + what + ": not a PNG or JPEG image");
    if (size > std::size_t(INT32_MAX)) throw Error("image: " + what + ": larger than 2 GiB");
    int w = 0, h = 0, n = 0;
    if (!stbi_info_from_memory(bytes, int(size), &w, &h, &n))
        throw Error("image: " + what + ": " + failureText(stbi_failure_reason(), "cannot read"));
    if (w <= 0 || h <= 0 || (long long)w * h > (1LL << 26) ||
        (long long)w * h * std::max(n, 1) > 4096LL * (long long)size + 4096)
        throw Error("image: " + what + ": claims " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels (at most 64 Mpixels, and what its " + std::to_string(size) +
                    " bytes can hold)");
    unsigned char* data = stbi_load_from_memory(bytes, int(size), &w, &h, &n, 4);
    if (!data || w <= 0 || h <= 0) {
        if (data) stbi_image_free(data);
        throw Error("image: " + what + ": " + failureText(stbi_failure_reason(), "cannot decode"));
    }
    Image out = floatFromRgba8(data, w, h);
    stbi_image_free(data);
    return out;
}

Image readImageFloat(const std::string& path) {
    const Rgba8Image bytes = readImage8(path);
    return floatFromRgba8(bytes.bytes.data(), bytes.width, bytes.height);
}

}  // namespace paprsek
