// `paprsek view`: the windowed demo (the thesis's appendix A). The same renderer as `render`:
// the GL ID pass, FrameRenderer (primary modes, adaptive grid) and the presenter, drawn into a
// GLFW window with an on-screen display. Scriptable for tests: --script names one key per frame,
// --frames stops, --screenshot saves the last frame.
#include "apps/viewer/viewer.h"
#include "core/clock.h"

#include <chrono>
#include <cstdio>

namespace paprsek {

namespace viewer {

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
    auto firstScene = paprsek::openScene(first, args_.scene.empty() ? ModelOptions{} : modelUp_);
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
        input();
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
            frameMs_.push_back(msSince(frameStart));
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
    return finish();
}

void Viewer::input() {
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
}

int Viewer::finish() {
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

}  // namespace viewer

Command addViewCommand(CLI::App& app) {
    auto args = std::make_shared<viewer::ViewArgs>();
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
            for (const char* line : viewer::helpLines()) std::printf("%s\n", line);
            return kExitOk;
        }
        // No mode asked for (--primary auto is the same): measured at each scene.
        args->autoMode = args->frame.primary == "auto" && cmd->count("--subsample") == 0;
        viewer::Viewer viewer(*args);
        return viewer.run();
    };
}

}  // namespace paprsek