// The viewer's state: scenes opened, reloaded and switched, the frame's setup from what the
// keys set, --state and the leak check.
#include "apps/viewer/viewer.h"

namespace paprsek::viewer {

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

}  // namespace paprsek::viewer
