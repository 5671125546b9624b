#include "scene/off_check.h"

#include <cctype>
#include <charconv>

namespace paprsek {

namespace {

bool space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// The next word, skipping white space and '#' comments to the end of their line.
std::string_view nextWord(std::string_view bytes, std::size_t& pos) {
    for (;;) {
        while (pos < bytes.size() && space(bytes[pos])) ++pos;
        if (pos < bytes.size() && bytes[pos] == '#') {
            while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
            continue;
        }
        break;
    }
    const std::size_t start = pos;
    while (pos < bytes.size() && !space(bytes[pos]) && bytes[pos] != '#') ++pos;
    return bytes.substr(start, pos - start);
}

bool readCount(std::string_view s, std::uint64_t& n) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::string offProblem(std::string_view bytes) {
    std::size_t pos = 0;
    std::string_view word = nextWord(bytes, pos);
    // The keyword: OFF with its prefixes (ST, C, N, 4, n) where there is one.
    if (!word.empty() && std::isalpha(static_cast<unsigned char>(word[0]))) {
        if (word.find("OFF") == std::string_view::npos) return "";
        word = nextWord(bytes, pos);
    }
    std::uint64_t vertices = 0, faces = 0;
    if (!readCount(word, vertices) || !readCount(nextWord(bytes, pos), faces)) return "";
    // The edge count (often 0) follows on the same line; the bytes after the counts hold the
    // rest. Each number is a character and a separator at the least (the last needs none).
    const std::uint64_t left = bytes.size() - pos;
    const std::uint64_t limit = std::uint64_t(1) << 40;
    if (vertices > limit || faces > limit)
        return "it declares " + std::to_string(vertices) + " vertices and " +
               std::to_string(faces) + " faces, more than any file can hold";
    const std::uint64_t numbers = 3 * vertices + faces;
    if (numbers > 0 && 2 * numbers - 1 > left)
        return "it declares " + std::to_string(vertices) + " vertices and " +
               std::to_string(faces) + " faces, more than its " + std::to_string(bytes.size()) +
               " bytes can hold";
    return "";
}

}  // namespace paprsek
