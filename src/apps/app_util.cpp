#include "apps/app_util.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <unistd.h>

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

ProgressLine::ProgressLine(std::string what, bool enabled, std::function<double()> fraction)
    : what_(std::move(what)), fraction_(std::move(fraction)) {
    if (!enabled) return;
    thread_ = std::thread([this] {
        const auto start = std::chrono::steady_clock::now();
        while (!stop_.load(std::memory_order_relaxed)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (stop_.load(std::memory_order_relaxed) ||
                std::chrono::steady_clock::now() - start < std::chrono::seconds(1))
                continue;
            const double f = std::clamp(fraction_(), 0.0, 1.0);
            constexpr int kWidth = 30;
            const int filled = int(f * kWidth);
            std::fprintf(stderr, "\r%s: [%s%s] %3d%%", what_.c_str(),
                         std::string(size_t(filled), '#').c_str(),
                         std::string(size_t(kWidth - filled), ' ').c_str(), int(f * 100.0));
            std::fflush(stderr);
            shown_ = true;
        }
    });
}

ProgressLine::~ProgressLine() {
    if (!thread_.joinable()) return;
    stop_.store(true, std::memory_order_relaxed);
    thread_.join();
    if (shown_) {
        std::fprintf(stderr, "\r%s\r", std::string(what_.size() + 40, ' ').c_str());
        std::fflush(stderr);
    }
}

bool progressWanted(const std::string& mode) {
    if (mode == "always") return true;
    if (mode == "never") return false;
    if (mode == "auto") return isatty(STDERR_FILENO) != 0;
    throw Error("--progress must be auto, always or never, not \"" + mode + "\"");
}

}  // namespace paprsek
