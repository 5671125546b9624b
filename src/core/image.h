// Images in memory and on disk: linear RGB float images, 8-bit RGBA pixels for PNG files, and the
// atomic PNG writer (temporary file, then rename: an error never leaves a half-written PNG).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rgb.h"

namespace paprsek {

class Image {
  public:
    Image() = default;
    Image(int width, int height, Rgb fill = Rgb(0.0f))
        : width_(width), height_(height), pixels_(size_t(width) * size_t(height), fill) {}
    int width() const { return width_; }
    int height() const { return height_; }
    // Row 0 is the top row of the picture.
    Rgb& at(int x, int y) { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }
    const Rgb& at(int x, int y) const { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }
    std::vector<Rgb>& pixels() { return pixels_; }
    const std::vector<Rgb>& pixels() const { return pixels_; }

  private:
    int width_ = 0;
    int height_ = 0;
    std::vector<Rgb> pixels_;
};

// 8 bits per channel, 4 channels, row 0 at the top: the layout of a PNG file.
struct Rgba8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> bytes;  // width * height * 4
};

// Clamps to [0, 1] and rounds to 8 bits. Non-finite values become magenta, so that a bug shows.
Rgba8Image toRgba8(const Image& image);
std::uint8_t toByte(float v);

// Writes a PNG atomically; creates missing parent folders. Throws Error("png: ...").
void writePng(const std::string& path, const Rgba8Image& image);
// Reads any image stb_image reads as 8-bit RGBA. Throws Error("image: <path>: <reason>").
Rgba8Image readImage8(const std::string& path);
// Reads an image as linear floats in [0, 1] (for textures).
Image readImageFloat(const std::string& path);
// What an image file's header gives, checked as readImage8 checks it before decoding (too
// large, no pixels, more than the file can hold, a format it does not read: an Error naming the
// file). readImage8 decodes only what passes.
struct ImageHeader {
    int width = 0, height = 0, channels = 0;
};
ImageHeader checkImageHeader(const std::string& path);
// Decodes a PNG or JPEG held in memory (a model file's embedded texture) as readImageFloat
// does; `what` names it in errors.
Image decodeImageFloat(const std::uint8_t* bytes, std::size_t size, const std::string& what);

// The largest frame paprsek renders: 64 Mpixels, about 2.3 GiB of frame buffers (36 bytes a
// pixel: colour, IDs, depth, readback and PNG). Larger sizes are refused before anything is
// allocated. Returns "" for a size that fits, else what it would need, for the error message.
constexpr long long kMaxFramePixels = 1LL << 26;
std::string frameSizeProblem(long long width, long long height);

// Writes bytes to path through a temporary file in the same folder and a rename.
void writeFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace paprsek
