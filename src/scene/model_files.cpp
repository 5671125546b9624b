// Model files by name: the extensions paprsek reads through assimp, what a file that is none
// looks like, and where a model's textures are found.
#include "scene/model_files.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace paprsek {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string extensionOf(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    return lower(e.empty() ? e : e.substr(1));
}

// Whether a lower-case file name ends in ".EXT" (EXT lower case, perhaps of two parts: "mesh.xml").
bool namedWithExtension(const std::string& name, const std::string& ext) {
    return name.size() > ext.size() + 1 &&
           name.compare(name.size() - ext.size(), ext.size(), ext) == 0 &&
           name[name.size() - ext.size() - 1] == '.';
}

namespace {

// Every extension one of assimp's readers claims, lower case, without the dot ("3mf", "blend",
// "mesh.xml"), as assimp itself lists them (Importer::GetExtensionList).
const std::vector<std::string>& assimpExtensions() {
    static const std::vector<std::string> list = [] {
        std::string text;
        Assimp::Importer().GetExtensionList(text);  // "*.3d;*.3ds;...;*.zgl"
        std::vector<std::string> out;
        std::size_t start = 0;
        while (start < text.size()) {
            std::size_t end = text.find(';', start);
            if (end == std::string::npos) end = text.size();
            std::string e = text.substr(start, end - start);
            if (e.rfind("*.", 0) == 0) e = e.substr(2);
            e = lower(e);
            if (!e.empty() && e != "json") out.push_back(e);
            start = end + 1;
        }
        return out;
    }();
    return list;
}

}  // namespace

// What a file's first bytes say it is, for the error on a file that is no model.
std::string detectedType(const std::string& path) {
    unsigned char b[8] = {};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return "";
    const std::size_t n = std::fread(b, 1, sizeof b, f);
    std::fclose(f);
    auto starts = [&](std::initializer_list<unsigned> magic) {
        std::size_t i = 0;
        for (unsigned m : magic)
            if (i >= n || b[i++] != m) return false;
        return true;
    };
    if (n == 0) return "an empty file";
    if (starts({0x89, 'P', 'N', 'G'})) return "a PNG image";
    if (starts({0xff, 0xd8, 0xff})) return "a JPEG image";
    if (starts({'G', 'I', 'F'})) return "a GIF image";
    if (starts({0x1f, 0x8b})) return "gzip-compressed data";
    if (starts({'P', 'K', 3, 4})) return "a zip archive";
    if (starts({'%', 'P', 'D', 'F'})) return "a PDF document";
    if (starts({0x7f, 'E', 'L', 'F'})) return "a program (ELF)";
    if (starts({0xff, 0xfe}) || starts({0xfe, 0xff}))
        return "UTF-16 text (save it as UTF-8 or ASCII)";
    if (starts({'{'})) return "JSON text";
    return "";
}

namespace {

std::string count(std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

// "3 points and 1 line", or only the kind there is.
std::string pointsAndLines(const ImportedModel& m) {
    if (m.points == 0) return count(m.lines, "line");
    if (m.lines == 0) return count(m.points, "point");
    return count(m.points, "point") + " and " + count(m.lines, "line");
}

std::string firstLine(std::string s) {
    const std::size_t nl = s.find_first_of("\r\n");
    if (nl != std::string::npos) s.resize(nl);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

namespace {

// Whether two file names are the same but for case (ASCII).
bool sameButCase(const std::string& a, const std::string& b) {
    return a.size() == b.size() && lower(a) == lower(b);
}

}  // namespace

std::string findModelTexture(const std::filesystem::path& dir, const std::string& written) {
    namespace fs = std::filesystem;
    std::error_code ec;
    auto isFile = [&](const fs::path& p) { return fs::is_regular_file(p, ec); };
    std::string name = written;
    std::replace(name.begin(), name.end(), '\\', '/');
    // A "file://" URI or a drive letter ("D:/textures/x.jpg") names no path here.
    if (name.rfind("file://", 0) == 0) name = name.substr(7);
    const bool drive =
        name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':';
    if (!drive && !name.empty()) {
        const fs::path asWritten = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
        if (isFile(asWritten)) return asWritten.lexically_normal().string();
    }
    const std::string bare = fs::path(name).filename().string();
    if (bare.empty() || bare == "." || bare == "..") return "";
    // The bare name beside the model, then in the model folder's immediate subfolders (sorted,
    // so that the same file is found on every machine), then both again ignoring case.
    std::vector<fs::path> folders{dir};
    std::vector<fs::path> subfolders;
    for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
         it.increment(ec))
        if (it->is_directory(ec)) subfolders.push_back(it->path());
    std::sort(subfolders.begin(), subfolders.end());
    folders.insert(folders.end(), subfolders.begin(), subfolders.end());
    for (const fs::path& f : folders)
        if (isFile(f / bare)) return (f / bare).string();
    // The written path's tail under a folder above the model's ("D:\\models\\OBJ\\wood.jpg" from
    // models/FBX/spider.fbx finds models/OBJ/wood.jpg), the longest tail first, three levels up.
    std::vector<std::string> parts;
    for (const fs::path& p : fs::path(name).relative_path())
        if (p != "." && p != ".." && !p.empty()) parts.push_back(p.string());
    fs::path above = fs::absolute(dir.empty() ? fs::path(".") : dir, ec).lexically_normal();
    for (int level = 0; level < 3 && above.has_parent_path() && above != above.parent_path();
         ++level) {
        above = above.parent_path();
        for (std::size_t from = 0; from + 1 < parts.size(); ++from) {
            fs::path candidate = above;
            for (std::size_t k = from; k < parts.size(); ++k) candidate /= parts[k];
            if (isFile(candidate)) return candidate.lexically_normal().string();
        }
    }
    for (const fs::path& f : folders) {
        std::vector<fs::path> matches;
        for (fs::directory_iterator it(f.empty() ? fs::path(".") : f, ec), end; !ec && it != end;
             it.increment(ec))
            if (sameButCase(it->path().filename().string(), bare) && it->is_regular_file(ec))
                matches.push_back(it->path());
        std::sort(matches.begin(), matches.end());
        if (!matches.empty()) return matches.front().string();
    }
    return "";
}

bool isModelFile(const std::string& path) {
    // By the whole file name, for the extensions of two parts ("mesh.xml").
    const std::string name = lower(std::filesystem::path(path).filename().string());
    const std::vector<std::string>& all = assimpExtensions();
    return std::any_of(all.begin(), all.end(),
                       [&](const std::string& e) { return namedWithExtension(name, e); });
}

const std::string& modelExtensions() {
    static const std::string list = [] {
        std::string l;
        for (const char* e : kExtensions)
            l += (l.empty() ? "." : ", .") + std::string(e) +
                 (std::string(e) == "obj" ? " (with .mtl)" : "");
        return l + " and the " +
               std::to_string(allModelExtensions().size() - std::size(kExtensions)) +
               " other formats assimp reads; paprsek info lists them";
    }();
    return list;
}

const std::vector<std::string>& allModelExtensions() {
    return assimpExtensions();
}

}  // namespace paprsek
