#include "scene/ply_check.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

namespace paprsek {

namespace {

// The size in bytes of a PLY scalar type, 0 for an unknown name; `integer` says whether it is one.
int typeSize(std::string_view t, bool& integer) {
    struct Type {
        const char* name;
        int size;
        bool integer;
    };
    static const Type types[] = {
        {"char", 1, true},   {"uchar", 1, true},    {"int8", 1, true},    {"uint8", 1, true},
        {"short", 2, true},  {"ushort", 2, true},   {"int16", 2, true},   {"uint16", 2, true},
        {"int", 4, true},    {"uint", 4, true},     {"int32", 4, true},   {"uint32", 4, true},
        {"float", 4, false}, {"float32", 4, false}, {"double", 8, false}, {"float64", 8, false}};
    for (const Type& type : types)
        if (t == type.name) {
            integer = type.integer;
            return type.size;
        }
    return 0;
}

struct Property {
    int size = 0;       // of the scalar, or of a list's items
    int countSize = 0;  // of a list's count; 0 for a scalar
    bool signedCount = false;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool readCount(std::string_view s, std::uint64_t& n) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A binary list count of `size` bytes (either byte order), as a signed 64-bit value.
std::int64_t binaryCount(const unsigned char* p, int size, bool big, bool isSigned) {
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) v |= std::uint64_t(p[big ? size - 1 - i : i]) << (8 * i);
    if (isSigned && size < 8 && (v >> (8 * size - 1) & 1u)) return -1;  // negative
    return std::int64_t(v);
}

// The body after the header (from pos): every declared element in full, as assimp's reader
// would read it; "" if it holds them.
std::string bodyProblem(std::string_view bytes, std::size_t pos,
                        const std::vector<Element>& elements, bool ascii, bool big) {
    // The body: every declared element in full.
    for (const Element& e : elements) {
        const std::string ends = "the body ends inside the " + e.name + " elements";
        // A face listing no vertex: assimp's PLY reader frees memory it does not own on one.
        const bool face = e.name == "face";
        const char* emptyFace = "a face with no vertex indices";
        // ASCII: one record a line, as assimp's reader reads them (it takes a line for each
        // record: a record whose values ran on into the next line made it read a list count
        // of that line's, 4999...9, and ask for 32 GB; found by fuzz_ply).
        const std::string shortLine =
            "a line of the " + e.name + " elements holds fewer values than the header declares";
        for (std::uint64_t n = 0; n < e.count; ++n) {
            if (ascii) {  // to the record's line: past the line break and blank lines
                while (pos < bytes.size() && std::strchr(" \t\r\n", bytes[pos]) &&
                       bytes[pos] != '\0')
                    ++pos;
                if (pos >= bytes.size()) return ends;
            }
            for (const Property& p : e.properties) {
                if (ascii) {
                    // A token: the next run of non-space characters on the record's line.
                    auto token = [&](std::string_view& t) {
                        while (pos < bytes.size() &&
                               (bytes[pos] == ' ' || bytes[pos] == '\t' || bytes[pos] == '\r'))
                            ++pos;
                        const std::size_t start = pos;
                        while (pos < bytes.size() && !std::strchr(" \t\r\n", bytes[pos])) ++pos;
                        t = bytes.substr(start, pos - start);
                        return !t.empty();
                    };
                    std::string_view t;
                    if (!token(t)) return pos >= bytes.size() ? ends : shortLine;
                    if (!p.countSize) continue;
                    std::uint64_t items = 0;
                    if (!readCount(t, items) || items > (1u << 20))
                        return "a list count \"" + std::string(t.substr(0, 12)) + "\" in the " +
                               e.name + " elements";
                    if (items == 0 && face) return emptyFace;
                    for (std::uint64_t i = 0; i < items; ++i)
                        if (!token(t)) return pos >= bytes.size() ? ends : shortLine;
                } else if (p.countSize) {
                    if (bytes.size() - pos < std::size_t(p.countSize)) return ends;
                    const std::int64_t items =
                        binaryCount(reinterpret_cast<const unsigned char*>(bytes.data() + pos),
                                    p.countSize, big, p.signedCount);
                    pos += std::size_t(p.countSize);
                    if (items < 0 || items > (1 << 20))
                        return "a list count out of range in the " + e.name + " elements";
                    if (items == 0 && face) return emptyFace;
                    if (std::uint64_t(bytes.size() - pos) <
                        std::uint64_t(items) * std::uint64_t(p.size))
                        return ends;
                    pos += std::size_t(items) * std::size_t(p.size);
                } else {
                    if (bytes.size() - pos < std::size_t(p.size)) return ends;
                    pos += std::size_t(p.size);
                }
            }
            // What else the record's line holds is not read, as the reader leaves it.
            if (ascii)
                while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
        }
    }
    return "";
}

}  // namespace

std::string plyProblem(std::string_view bytes) {
    // The header, line by line.
    std::size_t pos = 0;
    auto nextLine = [&](std::string_view& line) {
        if (pos >= bytes.size()) return false;
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string_view::npos) end = bytes.size();
        line = bytes.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        // A last line without a line break ends at the end: the body then starts there, not
        // one past it (the binary reads below take `bytes.size() - pos` as what is left).
        pos = end == bytes.size() ? end : end + 1;
        return true;
    };
    std::string_view line;
    if (!nextLine(line) || line != "ply") return "no \"ply\" line first";
    if (!nextLine(line)) return "no format line";
    const std::vector<std::string_view> format = words(line);
    if (format.size() != 3 || format[0] != "format" ||
        (format[1] != "ascii" && format[1] != "binary_little_endian" &&
         format[1] != "binary_big_endian"))
        return "the second line is not \"format ascii|binary_little_endian|binary_big_endian\"";
    const bool ascii = format[1] == "ascii", big = format[1] == "binary_big_endian";
    std::vector<Element> elements;
    bool ended = false;
    // assimp 5.2's reader reads an element's properties up to the first line that is not a
    // property, a comment among them (a comment between "property float x" and "property float
    // y" leaves it a vertex of x alone), and skips property lines after that: a file whose
    // property lines do not all directly follow their element is one paprsek and the reader would
    // read differently, a binary body at another stride (found by fuzz_ply: a list property
    // after a stray line, and a heap the reader corrupted).
    bool propertiesEnded = false;
    while (!ended && nextLine(line)) {
        const std::vector<std::string_view> w = words(line);
        if (w.empty() || (w[0] != "end_header" && w[0] != "element" && w[0] != "property")) {
            // Comments, blank lines, obj_info and lines of no known kind ("Created by Blender3D
            // 247 - www.blender.org", written without "comment"): skipped, as assimp skips
            // them, where no property line follows before the next element.
            propertiesEnded = true;
            continue;
        }
        if (w[0] == "end_header") {
            ended = true;
        } else if (w[0] == "element") {
            propertiesEnded = false;
            Element e;
            if (w.size() != 3 || !readCount(w[2], e.count) || e.count > (std::uint64_t(1) << 32))
                return "an element line is not \"element NAME COUNT\"";
            e.name = std::string(w[1]);
            // assimp's reader takes the count of an element it does not know from where its
            // name starts: a name of digits ("element 9999...face 2") became a count past 4
            // billion and a 100 GB allocation (found by fuzz_ply).
            if (!std::isalpha(static_cast<unsigned char>(e.name[0])) && e.name[0] != '_')
                return "an element's name \"" + e.name.substr(0, 20) +
                       "\" does not start with a letter";
            elements.push_back(std::move(e));
        } else if (w[0] == "property") {
            if (elements.empty()) return "a property before any element";
            if (propertiesEnded)
                return "a property line after a comment or other line inside its element (the "
                       "reader would leave it out)";
            Property p;
            bool integer = false;
            if (w.size() == 5 && w[1] == "list") {
                p.countSize = typeSize(w[2], integer);
                if (!p.countSize || !integer)
                    return "a list's count type \"" + std::string(w[2]) + "\" is no integer type";
                p.signedCount = w[2][0] != 'u';
                p.size = typeSize(w[3], integer);
                if (!p.size) return "unknown property type \"" + std::string(w[3]) + "\"";
            } else if (w.size() == 3) {
                p.size = typeSize(w[1], integer);
                if (!p.size) return "unknown property type \"" + std::string(w[1]) + "\"";
            } else {
                return "a property line is not \"property TYPE NAME\" or a list";
            }
            elements.back().properties.push_back(p);
        }
    }
    if (!ended) return "no end_header";
    // assimp 5.2's reader knows five element names; for any other it takes the count from where
    // the name starts (0 for a name of letters) and reads none of its records, so that an
    // element after one would be read at the wrong place.
    auto known = [](const std::string& n) {
        return n == "vertex" || n == "face" || n == "tristrips" || n == "edge" || n == "material";
    };
    for (std::size_t i = 0; i + 1 < elements.size(); ++i)
        if (!known(elements[i].name) && elements[i].count > 0)
            return "the element \"" + elements[i].name.substr(0, 20) +
                   "\", of a kind the reader skips, comes before others";
    // An element of no properties holds nothing, and assimp's reader came to a double free on
    // one (a face element whose property line was misspelt, found by fuzz_ply).
    for (const Element& e : elements)
        if (e.properties.empty() && e.count > 0)
            return "the element \"" + e.name.substr(0, 20) + "\" has no properties";
    return bodyProblem(bytes, pos, elements, ascii, big);
}

}  // namespace paprsek
