// `paprsek sweep`: accuracy against speed as the ID pass's tessellation changes (the thesis's
// figure 3.9: a sphere of 80 triangles against one of 1260, measured). For each level and primary
// mode it renders N frames and writes a row as soon as it is measured, so an interrupted sweep
// keeps what it measured and --resume continues it.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "frame/cpu_id_source.h"
#include "pipeline/cli_range.h"
#include "pipeline/frame_pipeline.h"
#include "report/sweep_data.h"
#include "report/sweep_plot.h"
#include "scene/scene_loader.h"

namespace paprsek {

namespace {

struct SweepArgs {
    std::string scene;
    std::string up = "y";  // --model-up
    std::string levels = "20,80,320,1280,5120,uv:8x6,uv:30x22,4px,2px,1px,0.5px,0.25px";
    std::string modes = "id-raw,id-fallback,id-exact,trace";
    int frames = 3;
    std::string output;
    bool resume = false;
    bool images = false;
    FrameSettings frame;  // every row's; the levels and modes replace --tess and --primary
    const CLI::App* settingsCommand = nullptr;  // the parsed command line, for sweepSettings
};

struct Level {
    std::string name;  // as given: "80", "uv:8x6", "1px"
    TessOptions tess;
};

// A level in --tess's words (frame_settings.h): "80" (an icosphere's triangles, or "2", its
// level), "uv:SxT", "0.5px" (per-object levels within that silhouette error), "impostor",
// "auto" (within --tess-error).
Level parseLevel(const std::string& s, float tessError) {
    try {
        return Level{s, parseTess(s, tessError, ProxyFit::Inscribed)};
    } catch (const Error& e) {
        throw Error("sweep: level \"" + s + "\": " + e.what());
    }
}

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

using Row = SweepRow;

// The render with every pixel whose buffered ID is wrong in magenta.
void writeWrongIdImage(const std::string& path, const Image& render, const IdBuffer& ids,
                       const IdBuffer& exact) {
    Rgba8Image img = toRgba8(render);
    for (size_t i = 0; i < exact.ids.size(); ++i)
        if (ids.ids[i] != exact.ids[i]) {
            img.bytes[4 * i] = 255;
            img.bytes[4 * i + 1] = 0;
            img.bytes[4 * i + 2] = 255;
        }
    writePng(path, img);
}

// A finished row as the sweep reports it on stderr, with the seconds since the sweep began.
std::string rowNote(const Row& r, double seconds) {
    char psnr[32];
    std::snprintf(psnr, sizeof psnr, "%.2f dB", r.psnr);
    char line[512];
    std::snprintf(line, sizeof line, "sweep: %s %s: %.1f ms, %zu wrong IDs, PSNR %s (%.1f s)",
                  r.level.c_str(), r.mode.c_str(), r.totalMs, r.wrongIds,
                  std::isinf(r.psnr) ? "inf" : psnr, seconds);
    return line;
}

// The sweep's state: what is measured against, and where rows go.
class Sweep {
  public:
    Sweep(const SweepArgs& args, std::shared_ptr<const Scene> scene, const FrameSetup& base,
          GlContext& context, std::vector<Level> levels, std::vector<PrimaryMode> modes);
    // Every row: the reference trace (if trace is a mode), then each level in each ID mode.
    void run();

  private:
    // One row: `level` null is the reference trace. Rows already in `done` are skipped.
    void measure(const Level* level, PrimaryMode mode);
    void finish();
    void openCsv();
    const SweepArgs& args_;
    const std::vector<Level> levels_;
    const std::vector<PrimaryMode> modes_;
    std::shared_ptr<const Scene> scene_;
    FrameSetup base_;
    GlContext& context_;
    std::filesystem::path dir_;
    std::vector<Row> rows_;
    std::set<std::pair<std::string, std::string>> done_;
    std::ofstream out_;
    Rgba8Image ref_;
    IdBuffer exact_;  // the exact first-hit IDs
    // The shared progress line (when stderr is a terminal), over rows and their frames; the
    // rows' notes above it.
    std::atomic<double> progressed_{0.0};  // rows done, and the fraction of the current one
    const std::size_t steps_;
    ProgressLine progress_;
    const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::size_t step_ = 0;
    // The mode whose frames show each level's wrong IDs: the least exact measured (the contact
    // sheet picks the same).
    PrimaryMode imageMode_ = PrimaryMode::IdRaw;
};

bool hasMode(const std::vector<PrimaryMode>& modes, PrimaryMode m) {
    return std::find(modes.begin(), modes.end(), m) != modes.end();
}

// The rows a sweep measures: a level per ID mode, and the reference if trace is asked for.
std::size_t rowCount(std::size_t levels, const std::vector<PrimaryMode>& modes) {
    const auto idModes = std::count_if(modes.begin(), modes.end(),
                                       [](PrimaryMode m) { return m != PrimaryMode::Trace; });
    return levels * std::size_t(idModes) + (hasMode(modes, PrimaryMode::Trace) ? 1 : 0);
}

Sweep::Sweep(const SweepArgs& args, std::shared_ptr<const Scene> scene, const FrameSetup& base,
             GlContext& context, std::vector<Level> levels, std::vector<PrimaryMode> modes)
    : args_(args),
      levels_(std::move(levels)),
      modes_(std::move(modes)),
      scene_(std::move(scene)),
      base_(base),
      context_(context),
      dir_(args.output),
      steps_(std::max<std::size_t>(1, rowCount(levels_.size(), modes_))),
      progress_("sweep", progressWanted("auto"),
                [this] { return progressed_.load(std::memory_order_relaxed) / double(steps_); }) {
    for (PrimaryMode m : {PrimaryMode::IdExact, PrimaryMode::IdFallback, PrimaryMode::IdRaw})
        if (hasMode(modes_, m)) imageMode_ = m;
    openCsv();
    FrameRenderer reference(scene_, referenceOptions(base_.frame));
    ref_ = toRgba8(reference.render().color);
    CpuIdSource cpu(*scene_, reference.pool());
    cpu.render(reference.tracer().camera(), ProxyPlan{}, exact_);
}

// What a sweep's rows depend on besides their level and mode, which a resumed sweep must match:
// every option of the command line, with its value or its default (CLI11's config listing), but
// those that choose only which rows (--levels, --modes, which replace --primary and --tess), where
// they go (--output) or what else is written (--images, --resume); then the frame size as resolved
// (a scene's own, where --size is not given). One "key=value" a line; a new option is compared
// without a change here.
std::string sweepSettings(const CLI::App& cmd, const FrameSetup& base) {
    static const std::set<std::string> rowsOnly = {"levels", "modes",   "output", "images",
                                                   "resume", "primary", "tess"};
    std::istringstream all(cmd.config_to_str(true, false));
    std::ostringstream kept;
    for (std::string line; std::getline(all, line);) {
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos || line[0] == '#' || line[0] == '[') continue;
        std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        while (!key.empty() && key.back() == ' ') key.pop_back();
        while (!value.empty() && value.front() == ' ') value.erase(0, 1);
        if (rowsOnly.count(key)) continue;
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
            value = value.substr(1, value.size() - 2);
        kept << key << "=" << value << "\n";
    }
    kept << "frame=" << base.frame.width << "x" << base.frame.height << "\n";
    return kept.str();
}

// The lines of `now` that differ from `before`'s, as "key=was, not key=is" (comma-separated).
std::string settingsChanges(const std::string& before, const std::string& now) {
    auto parse = [](const std::string& text) {
        std::map<std::string, std::string> m;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            const std::size_t eq = line.find('=');
            if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 1);
        }
        return m;
    };
    const auto was = parse(before), is = parse(now);
    std::set<std::string> keys;
    for (const auto& [k, v] : was) keys.insert(k);
    for (const auto& [k, v] : is) keys.insert(k);
    std::string out;
    for (const std::string& k : keys) {
        const auto a = was.find(k), b = is.find(k);
        auto shown = [](const std::string& v) { return v.empty() ? "(default)" : v; };
        const std::string va = a == was.end() ? "(none)" : shown(a->second),
                          vb = b == is.end() ? "(none)" : shown(b->second);
        if (va == vb) continue;
        out += (out.empty() ? "" : ", ") + k + "=" + va + ", not " + k + "=" + vb;
    }
    return out;
}

// The CSV is rewritten from what --resume keeps, then grows a row at a time. --resume keeps the
// rows of the levels and modes still asked for, and only from a sweep of the same settings
// (sweep.settings beside the CSV); other rows are dropped, other settings refused.
void Sweep::openCsv() {
    std::filesystem::create_directories(dir_);
    const std::string csv = (dir_ / "sweep.csv").string();
    const std::string settingsFile = (dir_ / "sweep.settings").string();
    const std::string settings = sweepSettings(*args_.settingsCommand, base_);
    if (args_.resume && std::filesystem::exists(csv)) {
        std::ifstream in(settingsFile);
        const std::string before((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
        if (before != settings) {
            const std::string changes = settingsChanges(before, settings);
            throw Error("sweep: --resume: " + csv + " was measured with " +
                        (changes.empty() ? "other settings" : changes) +
                        " (sweep without --resume, or into another folder)");
        }
        std::set<std::pair<std::string, std::string>> wanted;
        for (PrimaryMode m : modes_)
            for (const Level& l : levels_)
                wanted.insert({m == PrimaryMode::Trace ? "reference" : l.name, primaryModeName(m)});
        for (const Row& r : readSweepCsv(csv))
            if (wanted.count({r.level, r.mode}) && !done_.count({r.level, r.mode})) {
                rows_.push_back(r);
                done_.insert({r.level, r.mode});
            }
    }
    writeFileAtomic(settingsFile, settings);
    {
        std::ofstream out(csv, std::ios::trunc);
        if (!out) throw Error("sweep: cannot write " + csv);
        out << kSweepCsvHeader << "\n";
        for (const Row& r : rows_) out << sweepCsvLine(r) << "\n";
    }
    out_.open(csv, std::ios::app);
}

void Sweep::measure(const Level* level, PrimaryMode mode) {
    Row r;
    r.level = level ? level->name : "reference";
    r.mode = primaryModeName(mode);
    if (done_.count({r.level, r.mode})) {
        ++step_;
        return;
    }
    FrameSetup setup = base_;
    setup.frame.primary = mode;
    setup.frame.viewData = false;  // its rows and images read colours and IDs only
    if (level) {
        setup.tess = level->tess;
        setup.tess.fit = setup.frame.fit;
    }
    FramePipeline pipeline(scene_, setup, true, context_.name());
    std::vector<double> idMs, readMs, cpuMs, totalMs;
    // Frame 0 warms up (shader compilation, mesh uploads) and is not counted. Each frame draws
    // its own ID pass (no frames in flight): the sweep measures what the pass costs by level.
    for (int f = 0; f <= args_.frames; ++f) {
        progressed_.store(double(step_) + double(f) / double(args_.frames + 1),
                          std::memory_order_relaxed);
        pipeline.render();
        if (f == 0) continue;
        const FrameTimes& t = pipeline.times();
        idMs.push_back(t.idMs);
        readMs.push_back(t.readbackMs);
        cpuMs.push_back(t.traceMs);
        totalMs.push_back(t.idMs + t.readbackMs + t.traceMs);
    }
    r.triangles = pipeline.plan().triangles;
    r.idMs = median(idMs);
    r.readbackMs = median(readMs);
    r.cpuMs = median(cpuMs);
    r.totalMs = median(totalMs);
    if (pipeline.hasIds())
        for (size_t i = 0; i < exact_.ids.size(); ++i)
            r.wrongIds += pipeline.ids().ids[i] != exact_.ids[i];
    r.fallback = pipeline.stats().primary.fallback;
    r.retraced = pipeline.stats().primary.retraced;
    const Rgba8Image image = toRgba8(pipeline.image());
    const ImageDiff d = compareImages(image, ref_);
    r.psnr = d.psnr;
    r.maxError = d.maxAbs;
    const std::string tag = fileSafe(r.level) + "-" + r.mode;
    if (level && mode == imageMode_ && pipeline.hasIds())
        writeWrongIdImage((dir_ / ("wrong-ids-" + fileSafe(level->name) + ".png")).string(),
                          pipeline.image(), pipeline.ids(), exact_);
    if (args_.images) writePng((dir_ / ("render-" + tag + ".png")).string(), image);
    out_ << sweepCsvLine(r) << "\n";
    out_.flush();
    rows_.push_back(r);
    progress_.note(rowNote(r, msSince(start_) / 1000.0));
    ++step_;
}

void Sweep::run() {
    if (hasMode(modes_, PrimaryMode::Trace)) measure(nullptr, PrimaryMode::Trace);
    for (const Level& l : levels_)
        for (PrimaryMode m : modes_)
            if (m != PrimaryMode::Trace) measure(&l, m);
    finish();
}

void Sweep::finish() {
    SweepInfo info;
    info.scene = args_.scene.empty() ? "<built-in>" : args_.scene;
    info.machine =
        probeMachine(std::max(1u, std::thread::hardware_concurrency()), &context_).line();
    info.command = commandLine();
    info.width = base_.frame.width;
    info.height = base_.frame.height;
    info.frames = args_.frames;
    writeFileAtomic((dir_ / "sweep.json").string(), sweepJson(info, rows_));
    const std::string problem = writeSweepPlot(dir_.string(), info, rows_);
    if (!problem.empty())
        std::fprintf(stderr, "sweep: gnuplot failed (%s); no sweep.png\n", problem.c_str());
    const int sheet = writeContactSheet(dir_.string(), info, rows_);
    std::printf(
        "sweep: %zu levels x %zu modes at %dx%d, %d frames each -> %s/sweep.csv, sweep.json%s%s\n",
        levels_.size(), modes_.size(), base_.frame.width, base_.frame.height, args_.frames,
        dir_.string().c_str(), problem.empty() ? ", sweep.png" : "",
        sheet > 0 ? ", contact-sheet.png" : "");
}

int run(const SweepArgs& args) {
    if (args.output.empty()) throw Error("sweep: -o DIR is required");
    std::shared_ptr<const Scene> scene =
        openScene(args.scene, modelOptions(args.up, args.frame.noTextures));
    const FrameSetup base =
        resolve(args.frame, "sweep", scene->cameraDesc.width, scene->cameraDesc.height);
    scene = withCamera(scene, base, "sweep");
    // The sweep measures the ID pass, which frames of several samples a pixel do not use.
    if (base.frame.spp > 1) throw Error("sweep: --spp: the sweep measures one sample a pixel");
    std::vector<Level> levels;
    for (const std::string& s : splitList(args.levels))
        levels.push_back(parseLevel(s, args.frame.tessError));
    std::vector<PrimaryMode> modes;
    for (const std::string& s : splitList(args.modes)) modes.push_back(parsePrimaryMode(s));
    if (levels.empty() || modes.empty()) throw Error("sweep: no levels or no modes to measure");

    auto context = makeHeadlessContext(base.gl, "the sweep measures the GL ID pass");
    Sweep(args, scene, base, *context, std::move(levels), std::move(modes)).run();
    return kExitOk;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
    auto args = std::make_shared<SweepArgs>();
    CLI::App* cmd = app.add_subcommand(
        "sweep", "Accuracy against speed over tessellation levels and primary modes");
    cmd->add_option("scene", args->scene,
                    "Scene file (JSON) or model file (.gltf, .glb, .obj, .ply, .stl, ...); the "
                    "built-in default scene if omitted");
    cmd->add_option("--levels", args->levels,
                    "Comma-separated, in --tess's words: icosphere triangles (20, 80, ...) or "
                    "levels (0..7), uv:SxT, per-object levels within a pixel error (1px), "
                    "impostor, auto")
        ->capture_default_str();
    cmd->add_option("--modes", args->modes, "Comma-separated primary modes")->capture_default_str();
    cmd->add_option("--frames", args->frames, "Frames per level and mode (the median is kept)")
        ->capture_default_str()
        ->check(cliRange(1, 10000));
    cmd->add_option("-o,--output", args->output,
                    "Folder for sweep.csv, sweep.json, sweep.png (and its gnuplot script), "
                    "contact-sheet.png and each level's wrong-ID image")
        ->required();
    cmd->add_flag("--resume", args->resume,
                  "Keep the rows of an earlier sweep.csv and measure "
                  "only the missing ones");
    cmd->add_flag("--images", args->images, "Also write each row's render (render-LEVEL-MODE.png)");
    addUpOption(cmd, args->up);
    bindFrameSettings(*cmd, args->frame);
    return [args, cmd] {
        args->settingsCommand = cmd;
        return run(*args);
    };
}

}  // namespace paprsek
