// `paprsek view`: the windowed demo (the thesis's appendix A). The same renderer as `render`:
// the GL ID pass, FrameRenderer (primary modes, adaptive grid) and the presenter, drawn into a
// GLFW window with an on-screen display. Scriptable for tests: --script names one key per frame,
// --frames stops, --screenshot saves the last frame.
#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/error.h"
#include "frame/sample_accumulator.h"
#include "frame/views.h"
#include "gl/gl_objects.h"
#include "gl/overlay.h"
#include "gl/presenter.h"
#include "pipeline/cli_range.h"
#include "pipeline/frame_pipeline.h"
#include "pipeline/mode_choice.h"
#include "platform/gl_context.h"
#include "scene/animation.h"
#include "scene/model_import.h"
#include "scene/scene_loader.h"
#include "scene/scene_watch.h"

namespace paprsek {

namespace {

struct ViewArgs {
    std::string scene;
    bool fullscreen = false;
    bool keys = false;  // --keys: print the keys and stop (no window)
    std::string script;
    int frames = 0;  // 0: until Esc or the window closes
    std::string screenshot;
    int leakCheck = 0;     // > 0: compare GL objects and memory at this frame and at the last
    std::string up = "y";  // how a model file given as the scene is read
    std::string state;     // --state: where to write the viewer's state as JSON at the end
    // Progressive refinement: while nothing changes, up to this many samples a pixel are
    // averaged (0: off). Off under --frames (which measures the interactive frame) unless given.
    int refine = 64;
    bool refineGiven = false;
    FrameSettings frame;  // the first frame's; the keys change it from there
    // Neither --primary nor --subsample given: each scene opens in the fastest mode that keeps
    // kModeMinPsnrDb, measured (pipeline/mode_choice.h).
    bool autoMode = false;
    ViewArgs() {
        frame.size = "640x480";  // the window's
        frame.subsample = "8";   // 8-pixel squares (80x60 at 640x480)
    }
};

// --script tokens that resize the window, or stand for the mouse, instead of pressing a key:
// the wheel one notch closer or farther, a drag of 100 pixels left, right, up or down (through
// the same orbit and dolly code as the mouse's).
constexpr int kScriptResize = -100;
constexpr int kScriptWheelUp = -101, kScriptWheelDown = -102;
constexpr int kScriptDragLeft = -103, kScriptDragRight = -104, kScriptDragUp = -105,
              kScriptDragDown = -106;

// Resident memory of this process in MiB.
double residentMiB() {
    long pages = 0, resident = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The thesis's scenes ship in the assets (assetDir: PAPRSEK_ASSETS, the install, the source).
std::string builtInScene(int n) {
    return assetDir() + "/scenes/scene" + std::to_string(n) + ".json";
}

// What the keys cycle through: the grid's squares in pixels (20x15 ... 160x120 at 640x480),
// minimum squares, primary modes, views, fills.
const int kGridSquares[] = {32, 16, 8, 4};
const int kMinSquares[] = {1, 2, 4};
const PrimaryMode kPrimaryModes[] = {PrimaryMode::Trace, PrimaryMode::IdRaw, PrimaryMode::IdExact};
const View kViews[] = {View::Shaded, View::Id, View::Normal, View::Depth, View::Cost};
const char* kViewNames[] = {"shaded", "id", "normal", "depth", "cost"};
const GridFill kFills[] = {GridFill::Gl, GridFill::Cpu, GridFill::Exact};

// The entry after `value` in a key's cycle (the first where value is not in it).
template <class T, std::size_t N>
T nextIn(const T (&cycle)[N], T value) {
    for (std::size_t i = 0; i < N; ++i)
        if (cycle[i] == value) return cycle[(i + 1) % N];
    return cycle[0];
}

const char* kHelp[] = {
    "Esc        quit",
    "H          this help",
    "O          on-screen display on/off",
    "1 2 3      thesis scenes 1, 2, 3",
    "T          textures on/off",
    "M          grid squares (32, 16, 8, 4 px)",
    "G          show the grid",
    "U          subsampling on/off",
    "N          minimum square (1, 2, 4)",
    "F          fill of uniform squares (gl, cpu, exact)",
    "I          primary rays (trace, id-raw, id-exact)",
    "+ -        tessellation (auto, levels 0-5)",
    "V          view (shaded, id, normal, depth, cost)",
    "Space      animation on/off",
    "Drag       orbit (mouse)",
    "Wheel      closer / farther",
    "W A S D    fly; Q E down/up",
    "R          reset the camera",
    "C          print the camera as scene JSON",
    "P          screenshot (paprsek-N.png)",
    "B          refine at rest (jittered samples averaged) on/off",
    "[ ]        previous / next scene file in the scene's folder",
    "Drop       open a scene file dropped on the window",
};

int keyFromToken(const std::string& t) {
    if (t == "resize") return kScriptResize;
    if (t == "wheel-up") return kScriptWheelUp;
    if (t == "wheel-down") return kScriptWheelDown;
    if (t == "drag-left") return kScriptDragLeft;
    if (t == "drag-right") return kScriptDragRight;
    if (t == "drag-up") return kScriptDragUp;
    if (t == "drag-down") return kScriptDragDown;
    if (t == "esc") return GLFW_KEY_ESCAPE;
    if (t == "space") return GLFW_KEY_SPACE;
    if (t == "plus" || t == "+") return GLFW_KEY_EQUAL;
    if (t == "minus" || t == "-") return GLFW_KEY_MINUS;
    if (t == "[") return GLFW_KEY_LEFT_BRACKET;
    if (t == "]") return GLFW_KEY_RIGHT_BRACKET;
    if (t.size() == 1 && std::isalpha(static_cast<unsigned char>(t[0])))
        return GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(t[0])) - 'a');
    if (t.size() == 1 && std::isdigit(static_cast<unsigned char>(t[0])))
        return GLFW_KEY_0 + (t[0] - '0');
    throw Error("view: unknown key \"" + t +
                "\" in --script (letters, digits, esc, space, +, -, [, ], resize, wheel-up, "
                "wheel-down, drag-left, drag-right, drag-up, drag-down)");
}

// v turned by angle about the unit axis k (Rodrigues).
Vec3 turn(const Vec3& v, const Vec3& k, float angle) {
    const float c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

// The + and - keys: impostor spheres below icosphere level 0, levels up to 5.
void stepTessellation(TessOptions& tess, int step, float errorPx) {
    const bool level = !tess.impostors && tess.errorPx == 0.0f &&
                       tess.sphere.kind == SphereTessellation::Kind::Icosphere;
    const int next = std::clamp((level ? tess.sphere.level : -1) + step, -1, 5);
    tess.impostors = next < 0;
    tess.errorPx = next < 0 ? errorPx : 0.0f;
    tess.sphere = SphereTessellation{};
    if (next >= 0) tess.sphere.level = next;
}

class Viewer {
  public:
    explicit Viewer(const ViewArgs& args) : args_(args) {
        std::istringstream script(args.script);
        for (std::string t; script >> t;) script_.push_back(keyFromToken(t));
    }
    int run();

  private:
    // --model-up reads the model files the viewer opens; scene files say their own.
    ModelOptions modelOptions(const std::string& path) const {
        return ModelOptions{modelUp_.zUp && isModelFile(path)};
    }
    void openScene(const std::string& path) {
        openScene(path, std::make_shared<Scene>(
                            buildRenderableScene(loadSceneOrDefault(path, modelOptions(path)))));
    }
    void openScene(const std::string& path, std::shared_ptr<Scene> scene);
    void setScene(std::shared_ptr<Scene> scene);
    // The scene's camera as the command line changes it (the start, and the R key's).
    void resetCamera() {
        camera_ = base_->cameraDesc;
        applyCamera(setup_.camera, camera_, "view", base_->bounds, base_->origin);
    }
    // The frame's setup at the window's size, with what the keys set.
    FrameSetup frameSetup(int width, int height) const;
    void checkReload();
    void key(int k);
    void frameKey(int k);
    void sceneKey(int k);
    int leakReport() const;
    void move(double dt);
    void open();
    void frame(double dt);
    // Progressive refinement's next sample, when nothing has changed since the last frame;
    // false when the frame must be rendered afresh (and the samples were let go).
    bool refineAtRest();
    void drawOsd();
    void screenshot(const std::string& path);
    // --state: what the keys, the mouse and the command line have set, as JSON.
    void writeState(const std::string& path) const;
    static void onKey(GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_PRESS)
            static_cast<Viewer*>(glfwGetWindowUserPointer(w))->keys_.push_back(key);
    }
    static void onScroll(GLFWwindow* w, double, double dy) {
        static_cast<Viewer*>(glfwGetWindowUserPointer(w))->scroll_ += dy;
    }
    static void onDrop(GLFWwindow* w, int count, const char** paths) {
        if (count > 0) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->dropped_ = paths[0];
    }
    // Opens `path`, or keeps the scene on screen and shows why not.
    void tryOpen(const std::string& path);
    // The scene file `step` places after the current one among its folder's .json and model
    // files.
    std::string sceneInFolder(int step) const;

    ViewArgs args_;
    ModelOptions modelUp_;  // --model-up, read
    std::unique_ptr<GlfwWindow> window_;
    std::unique_ptr<FramePipeline> pipeline_;
    std::unique_ptr<Overlay> overlay_;
    std::string glRenderer_;

    std::string path_, error_;
    std::string dropped_;  // a file dropped on the window, opened on the next frame
    std::unique_ptr<SceneFileWatcher> watcher_;
    std::shared_ptr<const Scene> base_;
    std::shared_ptr<Scene> scene_;  // the base, or its animated copy
    std::unique_ptr<SceneAnimation> animation_;
    std::vector<std::uint8_t> bounded_;  // per object: has bounds (the depth view's range)
    CameraDesc camera_;
    int width_ = 0, height_ = 0;
    GridMesh noMesh_;

    // What the keys set, from the command line's settings: the setup (primary mode, textures,
    // tessellation, the grid's minimum square and fill), the grid's squares and whether it is on.
    FrameSetup setup_;
    int gridSquare_ = 8, view_ = 0;
    bool subsample_ = true, showGrid_ = false, animate_ = false, help_ = false, osd_ = true;
    // Progressive refinement: what the shown frame depends on, as of the last frame; the
    // samples averaged since it last changed; the most to average (the B key: 0 or --refine).
    struct RestKey {
        FrameOptions frame;
        TessOptions tess;
        Vec3 position{0.0f}, lookAt{0.0f}, up{0.0f};
        float fovY = 0.0f;
        int view = 0;
        unsigned scene = 0;
        bool animate = false;
        bool operator==(const RestKey&) const = default;
    };
    RestKey restKey_;
    bool restKeyValid_ = false;
    unsigned sceneGeneration_ = 0;  // counts setScene (opened, reloaded, switched)
    SampleAccumulator refine_;
    int refineMax_ = 0;
    double time_ = 0.0;
    bool quit_ = false;
    int shots_ = 0;
    int resizes_ = 0, baseWidth_ = 0, baseHeight_ = 0;
    GlObjectCount glAtCheck_;
    double memAtCheck_ = 0.0;

    std::deque<int> keys_, script_;
    int heldThisFrame_ = -1;  // a scripted movement key counts as held for its frame
    double scroll_ = 0.0, lastX_ = 0.0, lastY_ = 0.0;
    double scriptDragX_ = 0.0, scriptDragY_ = 0.0;  // a scripted drag, applied by move()
    bool dragging_ = false;

    // The measured default mode: on until a key picks the primary mode or the grid; chosen
    // again for every scene opened or reloaded.
    bool autoMode_ = false, chooseMode_ = false;
    std::string modeSummary_;
    void chooseMode(const Camera& camera, int w, int h);
    // A key chose the primary mode or the grid: the user's choice stays, scene after scene.
    void keepMode() {
        autoMode_ = chooseMode_ = false;
        modeSummary_.clear();
    }

    // The camera whose ID pass the last frame queued (frames in flight), and whether it did.
    Camera queued_;
    bool queuedValid_ = false;
    bool finalFrame_ = false;  // the last of --frames: shown at its own camera
    bool softwareGl_ = false;  // the window's GL runs on the CPU (llvmpipe)
    // --frames-in-flight: on, or auto on a GPU (on a software GL it buys nothing for its frame of
    // latency).
    bool framesInFlight() const {
        const FramesInFlight m = setup_.framesInFlight;
        return m == FramesInFlight::On || (m == FramesInFlight::Auto && !softwareGl_);
    }

    // Timings of the last frame and the fps over the last second.
    double idMs_ = 0.0, traceMs_ = 0.0, presentMs_ = 0.0, fps_ = 0.0;
    std::deque<double> frameTimes_;
    std::vector<double> frameMs_;  // with --frames: each frame's time, for the median at the end
    std::vector<double> idMsAll_, traceMsAll_, presentMsAll_;  // and its phases
    FrameStats stats_;
};

void Viewer::openScene(const std::string& path, std::shared_ptr<Scene> scene) {
    watcher_ = std::make_unique<SceneFileWatcher>(path, modelOptions(path));
    path_ = path;
    setScene(scene);
    resetCamera();
}

void Viewer::tryOpen(const std::string& path) {
    try {
        openScene(path);
        std::fprintf(stderr, "view: opened %s\n", path.c_str());
    } catch (const Error& e) {
        error_ = e.what();
        std::fprintf(stderr, "paprsek: %s (keeping the last good scene)\n", e.what());
    }
}

std::string Viewer::sceneInFolder(int step) const {
    namespace fs = std::filesystem;
    // The built-in scene has no folder: the shipped scenes' is its.
    const fs::path current = path_.empty() || !fs::exists(path_) ? fs::path() : fs::path(path_);
    const fs::path folder =
        current.empty() ? fs::path(assetDir()) / "scenes" : current.parent_path();
    std::vector<fs::path> files;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder.empty() ? "." : folder, ec))
        if (e.is_regular_file(ec) &&
            (e.path().extension() == ".json" || isModelFile(e.path().string())))
            files.push_back(e.path());
    if (files.empty()) return "";
    std::sort(files.begin(), files.end());
    auto at = std::find_if(files.begin(), files.end(), [&](const fs::path& f) {
        return !current.empty() && fs::equivalent(f, current, ec);
    });
    const long n = long(files.size());
    const long i = at == files.end() ? (step > 0 ? -1 : 0) : long(at - files.begin());
    return files[size_t(((i + step) % n + n) % n)].string();
}

void Viewer::setScene(std::shared_ptr<Scene> scene) {
    ++sceneGeneration_;
    chooseMode_ = autoMode_;
    base_ = std::make_shared<const Scene>(*scene);
    scene_ = std::move(scene);
    animation_ = std::make_unique<SceneAnimation>(*base_);
    bounded_ = boundedObjects(*base_);
    error_.clear();
    // GL objects are keyed by the scene's meshes: they start afresh.
    if (pipeline_) pipeline_->setScene(scene_);
}

FrameSetup Viewer::frameSetup(int width, int height) const {
    FrameSetup s = setup_;
    s.frame.width = width;
    s.frame.height = height;
    s.frame.viewData = needsViewData(kViews[view_]);  // the V key rebuilds the frame for it
    // Anti-aliased frames trace every sample: the grid stays off with them.
    const bool grid = subsample_ && s.frame.spp == 1;
    s.frame.grid.square = grid ? gridSquare_ : 0;
    if (grid) {
        s.frame.grid.minSquare = std::min(s.frame.grid.minSquare, gridSquare_);
        s.frame.pixelSize = 1;
    }
    return s;
}

// A changed scene file is loaded again; a bad one leaves the last good scene on screen with
// its error.
void Viewer::checkReload() {
    if (auto scene = watcher_->poll()) {
        setScene(std::move(scene));  // the camera stays where the user put it
        std::fprintf(stderr, "view: reloaded %s\n", path_.c_str());
    } else if (!watcher_->error().empty() && watcher_->error() != error_) {
        error_ = watcher_->error();
        std::fprintf(stderr, "paprsek: %s (keeping the last good scene)\n", error_.c_str());
    }
}

void Viewer::key(int k) {
    switch (k) {
        case kScriptResize: {
            // In halves of the opening size: wider, taller, then back to where it began.
            static const int kHalves[3][2] = {{3, 2}, {2, 3}, {2, 2}};
            const int* f = kHalves[resizes_++ % 3];
            glfwSetWindowSize(window_->handle(), baseWidth_ * f[0] / 2, baseHeight_ * f[1] / 2);
            break;
        }
        case kScriptWheelUp:
        case kScriptWheelDown:
            scroll_ += k == kScriptWheelUp ? 1.0 : -1.0;
            break;
        case kScriptDragLeft:
        case kScriptDragRight:
        case kScriptDragUp:
        case kScriptDragDown:
            scriptDragX_ += k == kScriptDragLeft ? -100.0 : k == kScriptDragRight ? 100.0 : 0.0;
            scriptDragY_ += k == kScriptDragUp ? -100.0 : k == kScriptDragDown ? 100.0 : 0.0;
            break;
        case GLFW_KEY_ESCAPE:
            quit_ = true;
            break;
        case GLFW_KEY_H:
            help_ = !help_;
            break;
        case GLFW_KEY_O:
            osd_ = !osd_;
            break;
        case GLFW_KEY_1:
        case GLFW_KEY_2:
        case GLFW_KEY_3:
            tryOpen(builtInScene(k - GLFW_KEY_0));
            break;
        case GLFW_KEY_LEFT_BRACKET:
        case GLFW_KEY_RIGHT_BRACKET: {
            const std::string next = sceneInFolder(k == GLFW_KEY_RIGHT_BRACKET ? 1 : -1);
            if (!next.empty()) tryOpen(next);
            break;
        }
        default:
            frameKey(k);
            break;
    }
}

// The keys that change the frame's setup.
void Viewer::frameKey(int k) {
    switch (k) {
        case GLFW_KEY_T:
            setup_.frame.trace.textures = !setup_.frame.trace.textures;
            break;
        case GLFW_KEY_M:
            gridSquare_ = nextIn(kGridSquares, gridSquare_);
            keepMode();
            break;
        case GLFW_KEY_G:
            showGrid_ = !showGrid_;
            break;
        case GLFW_KEY_U:
            subsample_ = !subsample_;
            keepMode();
            break;
        case GLFW_KEY_N:
            setup_.frame.grid.minSquare = nextIn(kMinSquares, setup_.frame.grid.minSquare);
            break;
        case GLFW_KEY_F:
            setup_.frame.grid.fill = nextIn(kFills, setup_.frame.grid.fill);
            break;
        case GLFW_KEY_I:
            setup_.frame.primary = setup_.frame.primary == PrimaryMode::IdFallback
                                       ? PrimaryMode::IdExact
                                       : nextIn(kPrimaryModes, setup_.frame.primary);
            keepMode();
            break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD:
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT:
            stepTessellation(setup_.tess, k == GLFW_KEY_EQUAL || k == GLFW_KEY_KP_ADD ? 1 : -1,
                             args_.frame.tessError);
            break;
        case GLFW_KEY_V:
            view_ = (view_ + 1) % 5;
            break;
        default:
            sceneKey(k);
            break;
    }
}

// The keys of the scene and the camera: animation, reset, print, screenshot.
void Viewer::sceneKey(int k) {
    switch (k) {
        case GLFW_KEY_SPACE:
            animate_ = !animate_;
            if (!animate_) {  // back to the resting scene
                *scene_ = *base_;
                if (pipeline_) pipeline_->sceneChanged();
            }
            break;
        case GLFW_KEY_R:
            resetCamera();
            break;
        case GLFW_KEY_B:
            refineMax_ = refineMax_ > 0 ? 0 : args_.refine > 0 ? args_.refine : 64;
            break;
        case GLFW_KEY_C: {
            // In the file's coordinates (SceneDesc::origin), to paste into the scene file.
            const CameraDesc& c = camera_;
            const glm::dvec3 at = glm::dvec3(c.position) + base_->origin,
                             look = glm::dvec3(c.lookAt) + base_->origin;
            // (Far from the origin with every digit that matters; near it as floats print.)
            const char* format =
                base_->origin == glm::dvec3(0.0)
                    ? "\"camera\": {\"position\": [%g, %g, %g], \"look_at\": [%g, %g, %g], "
                      "\"up\": [%g, %g, %g], \"fov\": %g}\n"
                    : "\"camera\": {\"position\": [%.9g, %.9g, %.9g], \"look_at\": [%.9g, %.9g, "
                      "%.9g], \"up\": [%g, %g, %g], \"fov\": %g}\n";
            std::printf(format, at.x, at.y, at.z, look.x, look.y, look.z, c.up.x, c.up.y, c.up.z,
                        c.fovY);
            std::fflush(stdout);
            break;
        }
        case GLFW_KEY_P: {
            std::string name = "paprsek-" + std::to_string(++shots_) + ".png";
            screenshot(name);
            std::printf("view: screenshot %s\n", name.c_str());
            std::fflush(stdout);
            break;
        }
        default:
            break;
    }
}

// Orbit with the mouse, fly with WASD/QE, dolly with the wheel.
void Viewer::move(double dt) {
    GLFWwindow* w = window_->handle();
    Vec3 offset = camera_.position - camera_.lookAt;
    const float dist = glm::length(offset);
    const Vec3 up = glm::normalize(camera_.up);
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    const bool down = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    double dx = down && dragging_ ? x - lastX_ : 0.0, dy = down && dragging_ ? y - lastY_ : 0.0;
    dx += scriptDragX_;
    dy += scriptDragY_;
    scriptDragX_ = scriptDragY_ = 0.0;
    if (dx != 0.0 || dy != 0.0) {
        const float yaw = float(dx) * -0.005f, pitch = float(dy) * -0.005f;
        offset = turn(offset, up, yaw);
        const Vec3 right = glm::normalize(glm::cross(offset, up));
        Vec3 tilted = turn(offset, right, pitch);
        if (std::abs(glm::dot(glm::normalize(tilted), up)) < 0.98f) offset = tilted;
    }
    dragging_ = down;
    lastX_ = x;
    lastY_ = y;
    if (scroll_ != 0.0) offset *= float(std::pow(0.9, scroll_));
    scroll_ = 0.0;
    camera_.position = camera_.lookAt + offset;

    auto held = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS || heldThisFrame_ == k; };
    const Vec3 forward = -glm::normalize(offset), right = glm::normalize(glm::cross(forward, up));
    Vec3 step(0.0f);
    if (held(GLFW_KEY_W)) step += forward;
    if (held(GLFW_KEY_S)) step -= forward;
    if (held(GLFW_KEY_D)) step -= right;  // right-handed: cross(forward, up) points left
    if (held(GLFW_KEY_A)) step += right;
    if (held(GLFW_KEY_E)) step += up;
    if (held(GLFW_KEY_Q)) step -= up;
    const Vec3 delta = step * (0.6f * dist * float(dt));
    camera_.position += delta;
    camera_.lookAt += delta;
}

void Viewer::frame(double dt) {
    int w = 0, h = 0;
    window_->size(w, h);
    if (w <= 0 || h <= 0) return;  // minimised
    width_ = w;
    height_ = h;
    if (!pipeline_)
        pipeline_ = std::make_unique<FramePipeline>(scene_, frameSetup(w, h), true, glRenderer_,
                                                    Present::Window);
    else
        pipeline_->reconfigure(frameSetup(w, h));
    if (animate_) {
        time_ += dt;
        animation_->apply(time_, *scene_);
        pipeline_->sceneChanged();
    }
    // Frames in flight: a frame shows the camera of the loop before, whose ID pass was queued
    // then, and queues the pass of the camera now (one frame of latency); the last frame of
    // --frames shows its own camera, and an animated scene draws each frame's pass in the frame
    // (the scene moves in place between frames). At rest the two cameras are one.
    const Camera now = Camera::fromDesc(camera_, w, h);
    const bool inFlight = framesInFlight() && !animate_ && !finalFrame_;
    if (chooseMode_) {
        chooseMode(now, w, h);
        queuedValid_ = false;
    }
    const bool delayed = inFlight && queuedValid_ && queued_.width == w && queued_.height == h;
    pipeline_->setCamera(delayed ? queued_ : now);
    const bool refined = refineAtRest();
    if (!refined) {
        pipeline_->render(inFlight ? &now : nullptr);
        queued_ = now;
        queuedValid_ = inFlight;
        stats_ = pipeline_->stats();
        idMs_ = pipeline_->times().idMs + pipeline_->times().readbackMs;
        traceMs_ = pipeline_->times().traceMs;
    }
    const FrameBuffers& b = pipeline_->buffers();
    const GridOptions& grid = pipeline_->setup().frame.grid;

    auto start = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const View view = kViews[view_];
    GlPresenter& presenter = *pipeline_->presenter();
    overlay_->clear();
    if (showGrid_ && grid.enabled())
        for (const GridSquare& sq : pipeline_->renderer().gridSquares()) {
            if (sq.size < 4) continue;
            const Rgb c(0.0f, 1.0f, 1.0f);
            overlay_->rect(float(sq.x), float(sq.y), float(sq.size), 1.0f, c, 0.8f);
            overlay_->rect(float(sq.x), float(sq.y), 1.0f, float(sq.size), c, 0.8f);
        }
    if (osd_) drawOsd();
    // The display goes with the frame's bytes where GL draws nothing over them (no gl fill).
    bool shown = false;
    ThreadPool* pool = &pipeline_->renderer().pool();
    if (refined)
        shown = presenter.present(refine_.mean(), noMesh_, overlay_.get(), pool);
    else if (view == View::Shaded)
        shown = presenter.present(b.color,
                                  pipeline_->glFill() ? pipeline_->renderer().gridMesh() : noMesh_,
                                  overlay_.get(), pool);
    else
        shown = presenter.present(makeViewImage(b, view, nullptr, &bounded_), noMesh_,
                                  overlay_.get(), pool);
    if (!shown) overlay_->draw(w, h);
    glFinish();
    presentMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The scene's fastest mode within the quality bound, measured at the camera now (five frames
// each of the trace, id-exact and the grid over it), with the frames in flight the frames will
// have; the HUD and stdout say what was measured.
void Viewer::chooseMode(const Camera& camera, int w, int h) {
    chooseMode_ = false;
    pipeline_->setCamera(camera);
    FrameSetup chosen;
    const ModeChoice c =
        chooseFastestMode(*pipeline_, frameSetup(w, h), gridSquare_, 5, framesInFlight(), chosen);
    setup_.frame.primary = chosen.frame.primary;
    subsample_ = chosen.frame.grid.enabled();
    modeSummary_ = c.summary();
    std::printf("view: the fastest mode within %.0f dB of the trace, measured: %s\n",
                kModeMinPsnrDb, modeSummary_.c_str());
}

bool Viewer::refineAtRest() {
    const FrameSetup& setup = pipeline_->setup();
    RestKey key{setup.frame,  setup.tess, camera_.position, camera_.lookAt, camera_.up,
                camera_.fovY, view_,      sceneGeneration_, animate_};
    const bool rest = restKeyValid_ && key == restKey_;
    restKey_ = key;
    restKeyValid_ = true;
    // The shaded view only, of a scene at rest; an animated one never rests.
    if (!rest || refineMax_ == 0 || kViews[view_] != View::Shaded || animate_) {
        refine_.clear();
        return false;
    }
    if (refine_.count() == 0) refine_.reset(setup.frame.width, setup.frame.height);
    if (refine_.count() >= refineMax_) {  // converged: shown again, nothing traced
        idMs_ = traceMs_ = 0.0;
        return true;
    }
    FrameRenderer& renderer = pipeline_->renderer();
    refine_.add(renderer.renderSample(unsigned(refine_.count())).color);
    stats_ = renderer.stats();
    idMs_ = 0.0;
    traceMs_ = stats_.traceMs;
    return true;
}

void Viewer::drawOsd() {
    const float s = width_ >= 1000 ? 2.0f : width_ >= 600 ? 1.5f : 1.0f;
    const float lh = overlay_->lineHeight(s), pad = 6.0f;
    const Rgb text(1.0f, 1.0f, 0.25f), dim(0.0f);

    std::vector<std::string> lines;
    const GridOptions& g = pipeline_->setup().frame.grid;
    lines.push_back(std::filesystem::path(path_).filename().string() + ": " +
                    std::to_string(scene_->objects.size()) + " objects, " +
                    std::to_string(scene_->lights.size()) + " lights");
    if (g.enabled())
        lines.push_back("grid " + std::to_string(g.square) + " px squares, subdivision to " +
                        std::to_string(g.minSquare) + " px, fill " + gridFillName(g.fill));
    else
        lines.push_back("subsampling off");
    lines.push_back("frame " + fixedNumber(idMs_ + traceMs_ + presentMs_, 1) + " ms: id pass " +
                    fixedNumber(idMs_, 1) + (pipeline_->times().inFlight ? " in flight" : "") +
                    ", trace " + fixedNumber(traceMs_, 1) + ", present " +
                    fixedNumber(presentMs_, 1));
    const double mrays = traceMs_ > 0 ? double(stats_.rays.total()) / (traceMs_ * 1000.0) : 0.0;
    lines.push_back(fixedNumber(mrays, 2) + " Mrays/s, " + std::to_string(stats_.rays.total()) +
                    " rays, " + std::to_string(stats_.rays.tests) + " tests");
    if (!modeSummary_.empty())
        lines.push_back("fastest within " + fixedNumber(kModeMinPsnrDb, 0) +
                        " dB: " + modeSummary_);
    lines.push_back(std::string("primary ") + primaryModeName(pipeline_->setup().frame.primary) +
                    ", tessellation " + tessName(pipeline_->setup().tess) + ", " +
                    std::to_string(pipeline_->plan().triangles) + " triangles");
    lines.push_back(std::string("view ") + kViewNames[view_] + ", textures " +
                    (setup_.frame.trace.textures ? "on" : "off") + ", animation " +
                    (animate_ ? "on" : "off"));
    if (refineMax_ == 0)
        lines.push_back("refine at rest: off (B)");
    else if (refine_.count() == 0)
        lines.push_back("refine at rest: up to " + std::to_string(refineMax_) +
                        " samples a pixel once nothing moves (B)");
    else
        lines.push_back("refine at rest: " + std::to_string(refine_.count()) + " of " +
                        std::to_string(refineMax_) + " samples a pixel" +
                        (refine_.count() >= refineMax_ ? ", done" : "") + " (B)");
    lines.push_back("GL: " + glRenderer_);
    lines.push_back("H: help, O: hide this");
    if (help_)
        for (const char* l : kHelp) lines.push_back(std::string("  ") + l);
    float wmax = 0.0f;
    for (const std::string& l : lines) wmax = std::max(wmax, overlay_->textWidth(l, s));
    const float panelH = float(lines.size()) * lh + 2 * pad + (error_.empty() ? 0.0f : lh);
    overlay_->rect(0.0f, 0.0f, wmax + 2 * pad, panelH, dim, 0.55f);
    float y = pad;
    for (const std::string& l : lines) {
        overlay_->text(pad, y, l, text, s);
        y += lh;
    }
    if (!error_.empty()) {
        const float ew = overlay_->textWidth(error_, s);
        overlay_->rect(0.0f, y - 2.0f, ew + 2 * pad, lh + 2.0f, dim, 0.8f);
        overlay_->text(pad, y, error_, Rgb(1.0f, 0.3f, 0.3f), s);
    }
    // Top right, over everything: the average fps.
    const std::string fps = fixedNumber(fps_, 1) + " fps";
    const float fw = overlay_->textWidth(fps, s);
    overlay_->rect(float(width_) - fw - 2 * pad, 0.0f, fw + 2 * pad, lh + pad, dim, 0.8f);
    overlay_->text(float(width_) - fw - pad, pad, fps, text, s);
}

void Viewer::screenshot(const std::string& path) {
    int w = 0, h = 0;
    window_->size(w, h);
    std::vector<std::uint8_t> rows(size_t(w) * size_t(h) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    Rgba8Image img{w, h, std::vector<std::uint8_t>(rows.size())};
    const size_t stride = size_t(w) * 4;
    for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom one
        std::copy_n(&rows[size_t(h - 1 - y) * stride], stride, &img.bytes[size_t(y) * stride]);
    for (size_t i = 3; i < img.bytes.size(); i += 4) img.bytes[i] = 255;
    writePng(path, img);
}

void Viewer::writeState(const std::string& path) const {
    const FrameSetup& setup = pipeline_ ? pipeline_->setup() : setup_;
    auto vec = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
    // A point in the file's coordinates (SceneDesc::origin).
    auto worldPoint = [&](const Vec3& p) { return glm::dvec3(p) + base_->origin; };
    nlohmann::json j = {{"scene", path_},
                        {"window", {width_, height_}},
                        {"view", kViewNames[view_]},
                        {"primary", primaryModeName(setup_.frame.primary)},
                        {"subsample", subsample_},
                        {"auto_mode", autoMode_},
                        {"mode_choice", modeSummary_},
                        {"grid_square", gridSquare_},
                        {"min_square", setup_.frame.grid.minSquare},
                        {"fill", gridFillName(setup_.frame.grid.fill)},
                        {"grid_in_use", setup.frame.grid.enabled() ? setup.frame.grid.square : 0},
                        {"textures", setup_.frame.trace.textures},
                        {"tessellation", tessName(setup_.tess)},
                        {"animation", animate_},
                        {"time", time_},
                        {"show_grid", showGrid_},
                        {"osd", osd_},
                        {"help", help_},
                        {"refine", refineMax_},
                        {"refined", refine_.count()},
                        {"screenshots", shots_},
                        {"camera",
                         {{"position", vec(worldPoint(camera_.position))},
                          {"look_at", vec(worldPoint(camera_.lookAt))},
                          {"up", vec(camera_.up)},
                          {"fov", camera_.fovY}}}};
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) throw Error("view: --state: cannot write " + path);
}

// --leak-check: GL objects and resident memory at the check's frame and now; 3 if GL objects grew.
int Viewer::leakReport() const {
    const GlObjectCount gl = liveGlObjects();
    const double mem = residentMiB();
    std::printf(
        "view: leak check: frame %d to the last: %d -> %d GL objects (%d textures, %d "
        "buffers, %d vertex arrays, %d framebuffers, %d renderbuffers, %d programs), "
        "resident %.1f -> %.1f MiB\n",
        args_.leakCheck, glAtCheck_.total(), gl.total(), gl.textures, gl.buffers, gl.vertexArrays,
        gl.framebuffers, gl.renderbuffers, gl.programs, memAtCheck_, mem);
    return gl.total() > glAtCheck_.total() ? kExitCompareFailed : kExitOk;
}

// The settings of the first frame, then the window, its callbacks, the overlay and the scene.
void Viewer::open() {
    refineMax_ = args_.frames > 0 && !args_.refineGiven ? 0 : args_.refine;
    setup_ = resolve(args_.frame, "view", 640, 480);
    const int w = setup_.frame.width, h = setup_.frame.height;
    if (w < 64 || h < 48 || w > 8192 || h > 8192)
        throw Error("view: --size must be between 64x48 and 8192x8192 (got \"" + args_.frame.size +
                    "\")");
    if (args_.frame.gl != "auto")
        throw Error("view: --gl: the viewer draws through its window's context (GLFW)");
    const bool fillAuto = setup_.fillAuto;
    setup_.fillAuto = false;
    subsample_ = setup_.frame.grid.enabled();
    if (subsample_) gridSquare_ = setup_.frame.grid.square;
    autoMode_ = args_.autoMode && setup_.frame.spp == 1 && setup_.frame.pixelSize == 1;
    const std::string first = args_.scene.empty() ? builtInScene(1) : args_.scene;
    // The scene is read before the window opens: a bad one is a plain one-line error.
    modelUp_ = parseModelUp(args_.up);
    // The first scene is the one --model-up names: a scene file refuses it.
    auto firstScene = std::make_shared<Scene>(buildRenderableScene(
        loadSceneOrDefault(first, args_.scene.empty() ? ModelOptions{} : modelUp_)));
    window_ = createGlfwWindow(w, h, true, args_.fullscreen);
    baseWidth_ = w;
    baseHeight_ = h;
    glfwSetWindowUserPointer(window_->handle(), this);
    glfwSetKeyCallback(window_->handle(), onKey);
    glfwSetScrollCallback(window_->handle(), onScroll);
    glfwSetDropCallback(window_->handle(), onDrop);
    glfwSwapInterval(0);
    glRenderer_ = currentGlInfo().renderer;
    softwareGl_ = softwareRenderer(glRenderer_);
    // The auto fill: gl on a GPU, the CPU's lane fill where GL itself runs on the CPU.
    if (fillAuto) setup_.frame.grid.fill = softwareGl_ ? GridFill::Cpu : GridFill::Gl;
    overlay_ = std::make_unique<Overlay>(setup_.shaderDir);
    openScene(first, std::move(firstScene));
}

int Viewer::run() {
    open();
    if (args_.frames > 0) {  // no allocation in the loop
        for (std::vector<double>* v : {&frameMs_, &idMsAll_, &traceMsAll_, &presentMsAll_})
            v->reserve(std::size_t(args_.frames));
    }
    auto last = std::chrono::steady_clock::now();
    auto lastReload = last;
    for (int n = 0; !quit_ && !glfwWindowShouldClose(window_->handle()); ++n) {
        glfwPollEvents();
        heldThisFrame_ = -1;
        if (!script_.empty()) {
            // One scripted key per frame: pressed, and held for this frame's movement.
            heldThisFrame_ = script_.front();
            keys_.push_back(script_.front());
            script_.pop_front();
        }
        while (!keys_.empty() && !quit_) {
            key(keys_.front());
            keys_.pop_front();
        }
        if (!dropped_.empty()) {
            tryOpen(dropped_);
            dropped_.clear();
        }
        if (quit_) break;
        auto now = std::chrono::steady_clock::now();
        // Scripted runs advance by a fixed step, so that they do the same on any machine.
        const double dt = args_.script.empty() && args_.frames == 0
                              ? std::chrono::duration<double>(now - last).count()
                              : 1.0 / 30.0;
        last = now;
        if (now - lastReload > std::chrono::milliseconds(500)) {
            checkReload();
            lastReload = now;
        }
        move(dt);
        const auto frameStart = std::chrono::steady_clock::now();
        finalFrame_ = args_.frames > 0 && n + 1 >= args_.frames;
        frame(dt);
        if (args_.frames > 0) {
            frameMs_.push_back(std::chrono::duration<double, std::milli>(
                                   std::chrono::steady_clock::now() - frameStart)
                                   .count());
            idMsAll_.push_back(idMs_);
            traceMsAll_.push_back(traceMs_);
            presentMsAll_.push_back(presentMs_);
        }
        frameTimes_.push_back(std::chrono::duration<double>(now.time_since_epoch()).count());
        while (frameTimes_.size() > 2 && frameTimes_.back() - frameTimes_.front() > 1.0)
            frameTimes_.pop_front();
        if (frameTimes_.size() > 1)
            fps_ = double(frameTimes_.size() - 1) / (frameTimes_.back() - frameTimes_.front());
        const bool last_frame = args_.frames > 0 && n + 1 >= args_.frames;
        if (args_.leakCheck > 0 && n + 1 == args_.leakCheck) {
            glAtCheck_ = liveGlObjects();
            memAtCheck_ = residentMiB();
        }
        if (last_frame && !args_.screenshot.empty()) screenshot(args_.screenshot);
        window_->swapBuffers();
        if (last_frame) break;
    }
    if (args_.frames == 0 && !args_.screenshot.empty()) screenshot(args_.screenshot);
    // --frames means what it means to render and sweep: this many frames, and their median.
    if (!frameMs_.empty()) {
        const double ms = median(frameMs_);
        const double present = median(presentMsAll_);
        std::printf(
            "view: %zu frames at %dx%d, median %.2f ms a frame (%.1f fps): id pass %.2f, trace "
            "%.2f, present %.2f ms (%.0f%% of the frame; medians)\n",
            frameMs_.size(), setup_.frame.width, setup_.frame.height, ms,
            ms > 0 ? 1000.0 / ms : 0.0, median(idMsAll_), median(traceMsAll_), present,
            ms > 0 ? 100.0 * present / ms : 0.0);
        if (refineMax_ > 0)
            std::printf(
                "view: the last frame averages %d of up to %d samples a pixel (refined "
                "at rest)\n",
                refine_.count(), refineMax_);
    }
    if (!args_.state.empty()) writeState(args_.state);
    const int rc = args_.leakCheck > 0 ? leakReport() : kExitOk;
    // GL objects go before the window's context.
    pipeline_.reset();
    overlay_.reset();
    window_.reset();
    return rc;
}

}  // namespace

Command addViewCommand(CLI::App& app) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand("view", "The windowed demo (needs a display: X11 or Xvfb)");
    cmd->add_option("scene", args->scene,
                    "Scene file (JSON) or model file (.gltf, .glb, .obj, .ply, .stl, ...); thesis "
                    "scene 1 if omitted");
    addUpOption(cmd, args->up);
    cmd->add_flag("--fullscreen", args->fullscreen, "Full screen on the primary monitor");
    cmd->add_flag("--keys", args->keys,
                  "Print the viewer's keys (what H shows in the window) and stop; no display "
                  "needed");
    cmd->add_option(
        "--script", args->script,
        "Keys to press, one per frame, e.g. \"2 g m p\" (letters, digits, esc, space, resize, "
        "+, -)");
    cmd->add_option("--frames", args->frames,
                    "Render this many frames, then stop and report the median (0: run until "
                    "Esc)")
        ->capture_default_str()
        ->check(cliRange(0, 10000000));
    cmd->add_option("--screenshot", args->screenshot, "Save the last frame as a PNG");
    cmd->add_option("--state", args->state,
                    "At the end, write what the keys and the mouse have set (view, modes, grid, "
                    "camera, ...) as JSON to this file");
    cmd->add_option("--refine", args->refine,
                    "While nothing moves, average up to N jittered samples a pixel, traced, "
                    "shown as they come (progressive refinement; 0: off; off with --frames "
                    "unless given)")
        ->capture_default_str()
        ->check(cliRange(0, 4096))
        ->each([args](const std::string&) { args->refineGiven = true; });
    cmd->add_option("--leak-check", args->leakCheck,
                    "Count GL objects and resident memory at this frame and at the last; exit 3 "
                    "if GL objects grew (with --frames and a --script that ends where it began)")
        ->check(cliRange(0, 10000000));
    bindFrameSettings(*cmd, args->frame);
    return [args, cmd] {
        if (args->keys) {
            for (const char* line : kHelp) std::printf("%s\n", line);
            return kExitOk;
        }
        args->autoMode = cmd->count("--primary") == 0 && cmd->count("--subsample") == 0;
        Viewer viewer(*args);
        return viewer.run();
    };
}

}  // namespace paprsek
