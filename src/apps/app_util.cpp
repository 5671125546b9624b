#include "apps/app_util.h"

#include <algorithm>
#include <cctype>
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

std::string fileSafe(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    return s;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace paprsek
