// Pieces the subcommands share: medians, the scene file or the built-in one, JSON text.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/clock.h"
#include "report/bench_data.h"
#include "report/text_out.h"
#include "scene/model_import.h"
#include "scene/scene_desc.h"

namespace CLI {
class App;
}

namespace paprsek {

class GlContext;
struct Scene;

// The scene file at `path`, or the built-in default scene when path is empty; the loader's notes
// on stderr. `model` is how a model file given as the scene is read.
SceneDesc loadSceneOrDefault(const std::string& path, const ModelOptions& model = {});
// --model-up for the commands that take a model file as the scene, and its word read.
// (`several`: the command takes several scenes, and --model-up reads the model files among them.)
void addUpOption(CLI::App* cmd, std::string& up, bool several = false);
ModelOptions parseModelUp(const std::string& up);
// How a command reads a model file: --model-up's word, and whether its textures are read
// (--no-textures: none).
ModelOptions modelOptions(const std::string& up, bool noTextures);

// A scene as every command opens it: read (loadSceneOrDefault), built and checked
// (buildRenderableScene). `times`, where given, receives the read's milliseconds (parse, of
// which model import) and the whole load's.
struct SceneOpenTimes {
    double parseMs = 0.0, importMs = 0.0, loadMs = 0.0;
};
std::shared_ptr<Scene> openScene(const std::string& path, const ModelOptions& model,
                                 SceneOpenTimes* times = nullptr);

// A progress line on stderr for long work: after a second, "render: [#####     ] 42%"
// rewritten in place every tenth of a second from `fraction` (0 to 1, read on its own thread),
// and blanked when the work ends (the destructor), so that the report after it starts on a clean
// line. `enabled` false: no line (notes are still printed).
class ProgressLine {
  public:
    ProgressLine(std::string what, bool enabled, std::function<double()> fraction);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;
    // A line of its own on stderr above the progress line (which is blanked first and drawn
    // again at the next tick): what a long run reports as it goes (the sweep's rows).
    void note(const std::string& line);

  private:
    void blank();  // with mutex_ held
    std::string what_;
    std::function<double()> fraction_;
    std::atomic<bool> stop_{false};
    std::mutex mutex_;    // stderr's line between the thread and note()
    bool shown_ = false;  // the line is on screen (under mutex_)
    std::thread thread_;
};

// Whether a progress line is wanted: "always", "never", or "auto" (stderr is a terminal).
bool progressWanted(const std::string& mode);

// Where the shipped scenes, textures and meshes are: $PAPRSEK_ASSETS where set, else
// share/paprsek beside an installed executable (BIN/../share/paprsek), else the source tree's
// assets/ (a build that was not installed).
std::string assetDir();

// The machine the measurements ran on: CPU, threads, SIMD target in use, the GL renderer of
// `context` (none: "none") and the Embree peer.
BenchMachine probeMachine(unsigned threads, const GlContext* context);

// The command line as a shell would take it back ("paprsek bench ... --json 'a b.json'"): main
// records it, and the outputs that say how they were made print it.
void setCommandLine(int argc, char** argv);
const std::string& commandLine();

}  // namespace paprsek
