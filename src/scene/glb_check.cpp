#include "scene/glb_check.h"

#include <cstdint>
#include <cstring>

namespace paprsek {

namespace {

std::uint32_t little32(std::string_view b, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | std::uint8_t(b[at + std::size_t(i)]);
    return v;
}

}  // namespace

std::string glbProblem(std::string_view bytes) {
    if (bytes.size() < 12 || std::memcmp(bytes.data(), "glTF", 4) != 0)
        return "no 12-byte header opening with \"glTF\"";
    const std::uint32_t version = little32(bytes, 4), length = little32(bytes, 8);
    if (version != 2) return "version " + std::to_string(version) + " (paprsek reads glTF 2)";
    if (length < 20 || length > bytes.size())
        return "a stated length of " + std::to_string(length) + " bytes in a file of " +
               std::to_string(bytes.size());
    std::size_t at = 12;
    for (int chunk = 0; at < length; ++chunk) {
        if (chunk == 2) return "more than a JSON and a BIN chunk";
        if (length - at < 8) return "a chunk header cut off by the stated length";
        const std::uint32_t size = little32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        const char* name = chunk == 0 ? "JSON" : "BIN";
        if (type != (chunk == 0 ? std::string_view("JSON", 4) : std::string_view("BIN\0", 4)))
            return std::string("the ") + (chunk == 0 ? "first" : "second") +
                   " chunk is not of type " + name;
        if (size > length - at - 8)
            return std::string("the ") + name + " chunk runs past the stated length";
        at += 8 + std::size_t(size);
    }
    return "";
}

}  // namespace paprsek
