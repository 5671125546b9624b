// The viewer (`paprsek view`) in rooms: the class and what its rooms share. The rooms:
// apps/viewer/input.cpp (keys, the mouse, the script), display.cpp (a frame drawn: the pipeline,
// the presenter and the on-screen display), refine.cpp (progressive refinement at rest and the
// measured default mode), state.cpp (scenes opened, reloaded and switched; --state, the leak
// check); apps/view_cmd.cpp is the wiring (the command line, the window, the loop).
#pragma once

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

namespace paprsek::viewer {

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
double residentMiB();
// The thesis's scene n as shipped in the assets.
std::string builtInScene(int n);
// The keys' lines (what H shows, and `view --keys`).
const std::vector<const char*>& helpLines();
// A --script token's key (throws Error on an unknown token).
int keyFromToken(const std::string& t);

// What the keys cycle through: the grid's squares in pixels (20x15 ... 160x120 at 640x480),
// minimum squares, primary modes, views, fills.
inline constexpr int kGridSquares[] = {32, 16, 8, 4};
inline constexpr int kMinSquares[] = {1, 2, 4};
inline constexpr PrimaryMode kPrimaryModes[] = {PrimaryMode::Trace, PrimaryMode::IdRaw,
                                                PrimaryMode::IdExact};
inline constexpr View kViews[] = {View::Shaded, View::Id, View::Normal, View::Depth, View::Cost};
inline constexpr const char* kViewNames[] = {"shaded", "id", "normal", "depth", "cost"};
inline constexpr GridFill kFills[] = {GridFill::Gl, GridFill::Cpu, GridFill::Exact};

// The entry after `value` in a key's cycle (the first where value is not in it).
template <class T, std::size_t N>
T nextIn(const T (&cycle)[N], T value) {
    for (std::size_t i = 0; i < N; ++i)
        if (cycle[i] == value) return cycle[(i + 1) % N];
    return cycle[0];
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
        openScene(path, paprsek::openScene(path, modelOptions(path)));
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
    // A frame's input: the window's events, the script's key, the keys pressed, a dropped file.
    void input();
    // After the loop: --frames's medians, --state, the leak check; GL objects let go before the
    // window. The exit code.
    int finish();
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

}  // namespace paprsek::viewer
