// Image files by extension: .png (8 bits per channel, clamped to [0, 1]) and .exr (OpenEXR,
// 32-bit float RGB, the linear values as rendered). Any other extension is refused with one line
// before anything is rendered; every writer is atomic (temporary file, then rename).
#pragma once

#include <string>

#include "core/image.h"

namespace paprsek {

enum class ImageFormat : std::uint8_t { Png, Exr };

// The format of a file name by its extension (case-insensitive). Throws Error("<what>: ...")
// naming the extensions paprsek writes.
ImageFormat imageFormatOf(const std::string& path, const std::string& what = "output");

// Writes a linear image in the format its name says; creates missing parent folders.
void writeImage(const std::string& path, const Image& linear);
// Writes an OpenEXR file of 32-bit float R, G, B. Throws Error("exr: ...").
void writeExr(const std::string& path, const Image& linear);
// Reads an OpenEXR file's R, G, B as linear floats (missing channels read as 0).
Image readExr(const std::string& path);
// An image file as 8-bit RGBA the way paprsek would have written it as PNG (an .exr is clamped
// and rounded like toRgba8): what --compare compares.
Rgba8Image readImageAs8(const std::string& path);

}  // namespace paprsek
