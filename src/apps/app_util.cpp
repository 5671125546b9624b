#include "apps/app_util.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <unistd.h>

#ifdef PAPRSEK_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "lanes/simd.h"
#include "platform/gl_context.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace paprsek::embedded {
extern const std::string_view default_scene;
}

namespace paprsek {

ModelOptions parseModelUp(const std::string& up) {
    if (up != "y" && up != "z") throw Error("--model-up must be y or z");
    return ModelOptions{up == "z"};
}

SceneDesc loadSceneOrDefault(const std::string& path, const ModelOptions& model) {
    if (path.empty() && model.zUp)
        throw Error("--model-up z reads a model file given as the scene");
    SceneDesc desc = path.empty()
                         ? parseSceneDesc(std::string(embedded::default_scene), "<built-in>", "")
                         : loadSceneDesc(path, model);
    for (const std::string& note : desc.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
    for (const std::string& w : desc.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!model.textures) dropTextures(desc);
    return desc;
}

void addUpOption(CLI::App* cmd, std::string& up, bool several) {
    cmd->add_option("--model-up", up,
                    std::string(several ? "The model files among the scenes are"
                                        : "A model file given as the scene is") +
                        " y-up (glTF's rule) or z-up (many CAD, STL and PLY exports: turned to "
                        "stand up)" +
                        (several ? "; scene files say their own" : ""));
}

ModelOptions modelOptions(const std::string& up, bool noTextures) {
    ModelOptions model = parseModelUp(up);
    model.textures = !noTextures;  // --no-textures: none is read
    return model;
}

std::shared_ptr<Scene> openScene(const std::string& path, const ModelOptions& model,
                                 SceneOpenTimes* times) {
    const auto start = std::chrono::steady_clock::now();
    SceneDesc desc = loadSceneOrDefault(path, model);
    if (times) {
        times->parseMs = msSince(start);
        times->importMs = desc.importMs;
    }
    auto scene = std::make_shared<Scene>(buildRenderableScene(std::move(desc)));
    if (times) times->loadMs = msSince(start);
    return scene;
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
            const std::lock_guard<std::mutex> lock(mutex_);
            std::fprintf(stderr, "\r%s: [%s%s] %3d%%", what_.c_str(),
                         std::string(size_t(filled), '#').c_str(),
                         std::string(size_t(kWidth - filled), ' ').c_str(), int(f * 100.0));
            std::fflush(stderr);
            shown_ = true;
        }
    });
}

void ProgressLine::blank() {
    if (!shown_) return;
    std::fprintf(stderr, "\r%s\r", std::string(what_.size() + 40, ' ').c_str());
    shown_ = false;
}

void ProgressLine::note(const std::string& line) {
    const std::lock_guard<std::mutex> lock(mutex_);
    blank();
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
}

ProgressLine::~ProgressLine() {
    if (!thread_.joinable()) return;
    stop_.store(true, std::memory_order_relaxed);
    thread_.join();
    blank();
    std::fflush(stderr);
}

bool progressWanted(const std::string& mode) {
    if (mode == "always") return true;
    if (mode == "never") return false;
    if (mode == "auto") return isatty(STDERR_FILENO) != 0;
    throw Error("--progress must be auto, always or never, not \"" + mode + "\"");
}

BenchMachine probeMachine(unsigned threads, const GlContext* context) {
    BenchMachine m;
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
        if (line.rfind("model name", 0) == 0) {
            m.cpu = line.substr(line.find(':') + 2);
            break;
        }
    if (m.cpu.empty()) m.cpu = "unknown CPU";
    m.simd = simdInUseName();
    for (const SimdTarget& t : simdTargets())
        if (t.name == m.simd) m.lanes = t.floatLanes;
    m.threads = threads;
    m.gl = context ? currentGlInfo().renderer : "none";
#ifdef PAPRSEK_HAVE_EMBREE
    m.embree = "Embree " + std::to_string(RTC_VERSION_MAJOR) + "." +
               std::to_string(RTC_VERSION_MINOR) + "." + std::to_string(RTC_VERSION_PATCH);
    // The packet widths Embree's kernels run natively on this CPU (16: its AVX-512 kernels, 8:
    // AVX/AVX2, 4: SSE), so that a reader of its rows knows what it ran.
    if (RTCDevice device = rtcNewDevice(nullptr)) {
        std::string widths;
        const std::pair<RTCDeviceProperty, const char*> kWidths[] = {
            {RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED, "4"},
            {RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED, "8"},
            {RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED, "16"}};
        for (const auto& [property, name] : kWidths)
            if (rtcGetDeviceProperty(device, property))
                widths += (widths.empty() ? "" : ", ") + std::string(name);
        rtcReleaseDevice(device);
        m.embree += " (native packets of " + (widths.empty() ? std::string("1") : widths) + ")";
    }
#else
    m.embree = "missing";
#endif
    return m;
}

std::string assetDir() {
    const char* env = std::getenv("PAPRSEK_ASSETS");
    if (env && *env) return env;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path installed =
            exe.parent_path().parent_path() / "share" / "paprsek";
        if (std::filesystem::is_directory(installed / "scenes", ec)) return installed.string();
    }
    return PAPRSEK_ASSET_DIR;
}

namespace {
std::string& commandLineText() {
    static std::string text;
    return text;
}
}  // namespace

void setCommandLine(int argc, char** argv) {
    std::string& text = commandLineText();
    text.clear();
    for (int i = 0; i < argc; ++i) {
        std::string a = i == 0 ? "paprsek" : argv[i];
        const bool plain =
            !a.empty() && a.find_first_of(" \t'\"\\$`!*?;&|<>()") == std::string::npos;
        if (!plain) {
            std::string q = "'";
            for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
            a = q + "'";
        }
        text += (i ? " " : "") + a;
    }
}

const std::string& commandLine() {
    return commandLineText();
}

}  // namespace paprsek
