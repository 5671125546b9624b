#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "frame/frame_renderer.h"
#include "fuzz_target.h"

namespace paprsek::fuzz {

std::string& outcome() {
    static std::string last;
    return last;
}

std::string writeScratch(const char* name, const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path dir = [] {
        // The process id at a fixed width: the scene text that names the file is then as long
        // on every run, and so are the loops that read it (libFuzzer counts their iterations).
        char name[32];
        std::snprintf(name, sizeof name, "paprsek-fuzz-%010d", int(::getpid()));
        auto d = std::filesystem::temp_directory_path() / name;
        std::filesystem::create_directories(d);
        return d;
    }();
    const std::filesystem::path p = dir / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) fail("cannot write the scratch file " + p.string());
    return p.string();
}

void traceSmallFrame(std::shared_ptr<const Scene> scene) {
    FrameOptions opt;
    opt.width = 12;
    opt.height = 9;
    opt.threads = 1;
    FrameRenderer renderer(std::move(scene), opt);
    for (const Rgb& c : renderer.render().color.pixels())
        if (!finiteRgb(c)) fail("a pixel is not finite");
}

}  // namespace paprsek::fuzz
