#include "apps/app_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/error.h"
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

namespace {
constexpr long long kMaxPixels = 1LL << 26;  // 64 Mpixels: ~2.4 GB of frame buffers
}

void parseSize(const std::string& command, const std::string& s, int& w, int& h) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') ||
        a <= 0 || b <= 0)
        throw Error(command + ": --size must be WIDTHxHEIGHT, e.g. 640x480 (got \"" + s + "\")");
    if ((long long)a * b > kMaxPixels || a > 65536 || b > 65536)
        throw Error(command + ": --size " + s + " is too large: it would need " +
                    std::to_string((long long)a * b * 36 / (1 << 20)) +
                    " MiB of frame buffers (at most 64 Mpixels)");
    w = a;
    h = b;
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
