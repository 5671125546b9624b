#include "scene/off_check.h"

#include <cstring>

namespace paprsek {

namespace {

bool space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// To the next token: white space, and '#' comments to the end of their line.
void skip(std::string_view bytes, std::size_t& pos) {
    for (;;) {
        while (pos < bytes.size() && space(bytes[pos])) ++pos;
        if (pos < bytes.size() && bytes[pos] == '#') {
            while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
            continue;
        }
        return;
    }
}

// The decimal digits at pos, as a value capped at 10^18; false where there are none.
bool readCount(std::string_view bytes, std::size_t& pos, std::uint64_t& n) {
    const std::size_t start = pos;
    n = 0;
    for (; pos < bytes.size() && bytes[pos] >= '0' && bytes[pos] <= '9'; ++pos)
        n = std::min<std::uint64_t>(n * 10 + std::uint64_t(bytes[pos] - '0'),
                                    1000000000000000000ull);
    return pos > start;
}

bool takes(std::string_view bytes, std::size_t& pos, const char* word) {
    const std::size_t n = std::strlen(word);
    if (bytes.substr(pos, n) != word) return false;
    pos += n;
    return true;
}

}  // namespace

std::string offProblem(std::string_view bytes) {
    // The header as assimp 5.2's reader takes it: the keyword's prefixes (ST, C, N, 4, n) and
    // OFF, with nothing required between the keyword and the first count ("OFF8 6 0" is read as
    // 8 vertices: found by fuzz_off, a count glued to OFF that the check had read past).
    std::size_t pos = 0;
    skip(bytes, pos);
    takes(bytes, pos, "ST");
    takes(bytes, pos, "C");
    takes(bytes, pos, "N");
    takes(bytes, pos, "4");
    const bool dimension = takes(bytes, pos, "n");
    takes(bytes, pos, "OFF");
    skip(bytes, pos);
    std::uint64_t perVertex = 3, vertices = 0, faces = 0;
    if (dimension) {  // nOFF: the dimension comes first (a vertex at least one number then)
        if (!readCount(bytes, pos, perVertex)) return "";
        perVertex = 1;
        skip(bytes, pos);
    }
    if (!readCount(bytes, pos, vertices)) return "";  // no counts: the reader's to refuse
    skip(bytes, pos);
    if (!readCount(bytes, pos, faces)) return "";
    const std::string declares = "it declares " + std::to_string(vertices) + " vertices and " +
                                 std::to_string(faces) + " faces";
    // assimp reads the counts as 32-bit numbers: past 4 billion one wraps to another size.
    if (vertices >= (std::uint64_t(1) << 32) || faces >= (std::uint64_t(1) << 32))
        return declares + ", more than 4 billion";
    // The edge count (often 0) follows; the bytes after the counts hold the rest. Each number
    // is a character and a separator at the least (the last needs none).
    const std::uint64_t left = bytes.size() - pos;
    const std::uint64_t numbers = perVertex * vertices + faces;
    if (numbers > 0 && 2 * numbers - 1 > left)
        return declares + ", more than its " + std::to_string(bytes.size()) + " bytes can hold";
    return "";
}

}  // namespace paprsek
