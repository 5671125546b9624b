#include "core/image_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>

#include "core/error.h"

namespace paprsek {

namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

ImageFormat imageFormatOf(const std::string& path, const std::string& what) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".exr") return ImageFormat::Exr;
    throw Error(what + ": " + path + ": paprsek writes .png (8-bit) and .exr (32-bit float), not " +
                (ext.empty() ? std::string("a name without an extension") : "\"" + ext + "\""));
}

void writeImage(const std::string& path, const Image& linear) {
    switch (imageFormatOf(path)) {
        case ImageFormat::Png:
            writePng(path, toRgba8(linear));
            return;
        case ImageFormat::Exr:
            writeExr(path, linear);
            return;
    }
}

void writeExr(const std::string& path, const Image& linear) {
    const std::filesystem::path target(path);
    if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
    // The temporary file keeps the extension: OpenEXR does not care, a reader of the folder might.
    // (Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string.)
    std::string name = target.filename().string();
    name.insert(0, 1, '.');
    name += '.';
    name += std::to_string(::getpid());
    name += ".tmp.exr";
    const std::string temp = (target.parent_path() / name).string();
    const int w = linear.width(), h = linear.height();
    try {
        Imf::Header header(w, h);
        for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
        Imf::OutputFile file(temp.c_str(), header);
        Imf::FrameBuffer fb;
        char* base = reinterpret_cast<char*>(const_cast<Rgb*>(linear.pixels().data()));
        const size_t xs = sizeof(Rgb), ys = sizeof(Rgb) * size_t(w);
        fb.insert("R", Imf::Slice(Imf::FLOAT, base, xs, ys));
        fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xs, ys));
        fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xs, ys));
        file.setFrameBuffer(fb);
        file.writePixels(h);
    } catch (const std::exception& e) {
        std::filesystem::remove(temp);
        throw Error("exr: cannot write " + path + ": " + e.what());
    }
    std::error_code ec;
    std::filesystem::rename(temp, target, ec);
    if (ec) {
        std::filesystem::remove(temp);
        throw Error("output: cannot write " + path + ": " + ec.message());
    }
}

Image readExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i dw = file.header().dataWindow();
        const long long w = (long long)dw.max.x - dw.min.x + 1,
                        h = (long long)dw.max.y - dw.min.y + 1;
        if (std::string why = frameSizeProblem(w, h); !why.empty())
            throw Error("exr: " + path + ": " + std::to_string(w) + "x" + std::to_string(h) + " " +
                        why);
        Image img{int(w), int(h)};
        const size_t xs = sizeof(Rgb), ys = sizeof(Rgb) * size_t(w);
        // Slices are addressed from the data window's origin.
        char* base = reinterpret_cast<char*>(img.pixels().data()) -
                     ptrdiff_t(dw.min.x) * ptrdiff_t(xs) - ptrdiff_t(dw.min.y) * ptrdiff_t(ys);
        Imf::FrameBuffer fb;
        fb.insert("R", Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, 0.0));
        fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xs, ys, 1, 1, 0.0));
        fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xs, ys, 1, 1, 0.0));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        return img;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("exr: " + path + ": " + e.what());
    }
}

Rgba8Image readImageAs8(const std::string& path) {
    if (lowerExtension(path) == ".exr") return toRgba8(readExr(path));
    return readImage8(path);
}

}  // namespace paprsek
