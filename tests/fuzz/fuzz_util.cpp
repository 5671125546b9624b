#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace paprsek::fuzz {

std::string writeScratch(const char* name, const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path dir = [] {
        auto d =
            std::filesystem::temp_directory_path() / ("paprsek-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    const std::filesystem::path p = dir / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) fail("cannot write the scratch file " + p.string());
    return p.string();
}

}  // namespace paprsek::fuzz
