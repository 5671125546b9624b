#include "apps/app_util.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/image.h"
#include "scene/scene_loader.h"

namespace paprsek::embedded {
extern const std::string_view default_scene;
}

namespace paprsek {

SceneDesc loadSceneOrDefault(const std::string& path) {
    return path.empty() ? parseSceneDesc(std::string(embedded::default_scene), "<built-in>", "")
                        : loadSceneDesc(path);
}

std::string jsonNumber(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

void parseSize(const std::string& command, const std::string& s, int& w, int& h) {
    // WIDTHxHEIGHT, digits only: no sign, no spaces, no overflow (from_chars reports it).
    long long a = 0, b = 0;
    const char* end = s.data() + s.size();
    auto [p, e1] = std::from_chars(s.data(), end, a);
    bool ok = e1 == std::errc() && p != s.data() && p < end && (*p == 'x' || *p == 'X');
    if (ok) {
        const char* q = p + 1;
        auto [r, e2] = std::from_chars(q, end, b);
        ok = e2 == std::errc() && r == end && r != q && std::isdigit((unsigned char)*q) &&
             std::isdigit((unsigned char)s[0]);
    }
    if (!ok || a <= 0 || b <= 0)
        throw Error(command + ": --size must be WIDTHxHEIGHT, e.g. 640x480 (got \"" + s + "\")");
    if (std::string why = frameSizeProblem(a, b); !why.empty())
        throw Error(command + ": --size " + why);
    w = int(a);
    h = int(b);
}

std::unique_ptr<GlContext> makeHeadlessContext(const std::string& name,
                                               const std::string& required) {
    GlBackend backend = parseGlBackend(name);
    try {
        return createHeadlessContext(backend);
    } catch (const Error& e) {
        if (backend != GlBackend::Auto) throw;
        if (!required.empty()) throw Error(std::string(e.what()) + " (" + required + ")");
        std::fprintf(stderr, "paprsek: %s; using the CPU ID source and fill\n", e.what());
        return nullptr;
    }
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace paprsek
