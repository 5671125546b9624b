// `paprsek bench`: what the thesis measured, one reproducible command. Per scene and
// configuration: fps, ms per phase, Mrays/s by ray kind and the image's PSNR against the
// reference, with the machine printed first. Configurations are named as on the render command
// line ("trace --no-shadow-cache", "id-exact", "subsample 80x60", "embree"), so every row can
// be reproduced with `paprsek render`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "frame/cpu_id_source.h"
#include "frame/frame_renderer.h"
#include "gl/gl_id_source.h"
#include "gl/presenter.h"
#include "scene/scene_loader.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include <embree3/rtcore.h>

#include "peer/embree_queries.h"
#endif

namespace paprsek {

namespace {

struct BenchArgs {
    std::vector<std::string> scenes;
    int warmup = 2;
    double seconds = 1.0;
    std::string json;
    std::string size = "640x480";
    std::string lights = "1,2,4,8";
    std::string gl = "auto";
    std::vector<std::string> only;  // configurations to run (exact names); empty: all
};

struct Machine {
    std::string cpu, simd, gl, embree;
    unsigned threads = 0;
    int lanes = 4;
};

Machine probeMachine(unsigned threads, const GlContext* context) {
    Machine m;
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
        if (line.rfind("model name", 0) == 0) {
            m.cpu = line.substr(line.find(':') + 2);
            break;
        }
    if (m.cpu.empty()) m.cpu = "unknown CPU";
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) {
        m.simd = "AVX-512";
        m.lanes = 16;
    } else if (__builtin_cpu_supports("avx2")) {
        m.simd = "AVX2";
        m.lanes = 8;
    } else {
        m.simd = "SSE2";
        m.lanes = 4;
    }
    m.threads = threads;
    m.gl = context ? currentGlInfo().renderer : "none";
#ifdef PAPRSEK_HAVE_EMBREE
    m.embree = "Embree " + std::to_string(RTC_VERSION_MAJOR) + "." +
               std::to_string(RTC_VERSION_MINOR) + "." + std::to_string(RTC_VERSION_PATCH);
#else
    m.embree = "missing";
#endif
    return m;
}

// The scene with `n` lights: its own first, then copies of them turned about the vertical axis
// through the scene's centre (thesis graph 4.2 varies the light count).
std::shared_ptr<const Scene> withLights(const Scene& base, std::size_t n) {
    auto s = std::make_shared<Scene>(base);
    if (base.lights.empty() || n == 0) return s;
    s->lights.clear();
    const Vec3 c = base.bounds.empty() ? Vec3(0.0f) : base.bounds.center();
    for (std::size_t i = 0; i < n; ++i) {
        Light l = base.lights[i % base.lights.size()];
        if (i >= base.lights.size()) {
            const float a = 2.0f * kPi * float(i) / float(n);
            const Vec3 d = l.position - c;
            l.position = c + Vec3(d.x * std::cos(a) - d.z * std::sin(a), d.y,
                                  d.x * std::sin(a) + d.z * std::cos(a));
        }
        s->lights.push_back(l);
    }
    return s;
}

struct Record {
    std::string scene, config;
    std::size_t lights = 0;
    int frames = 0;
    double fps = 0, totalMs = 0, idMs = 0, traceMs = 0, presentMs = 0;
    double mraysPrimary = 0, mraysShadow = 0, mraysReflection = 0, mraysRefraction = 0,
           mraysTotal = 0;
    double psnr = 0;  // against the reference trace; infinite when identical
};

// One configuration: how to set up a frame.
struct Config {
    std::string name;
    PrimaryMode primary = PrimaryMode::Trace;
    bool precompute = true, cameraSpace = true, shadowCache = true;
    std::string grid;                           // "80x60" or empty
    bool embree = false;                        // Embree's queries in the reference tracer
    bool primaryOnly = false, packets = false;  // primary rays only: own BVH, or Embree x16
    bool meshSpheres = false;                   // the ID pass draws icospheres, not impostors
};

Config named(std::string name) {
    Config c;
    c.name = std::move(name);
    return c;
}

class Bench {
  public:
    Bench(const BenchArgs& args, int w, int h, GlContext* context)
        : args_(args), w_(w), h_(h), context_(context) {}

    Record run(const std::string& sceneName, const std::shared_ptr<const Scene>& scene,
               const Config& c, const Rgba8Image& reference);

  private:
    const BenchArgs& args_;
    int w_, h_;
    GlContext* context_;
};

Record Bench::run(const std::string& sceneName, const std::shared_ptr<const Scene>& scene,
                  const Config& c, const Rgba8Image& reference) {
    FrameOptions opt;
    opt.width = w_;
    opt.height = h_;
    opt.primary = c.primary;
    opt.trace.precompute = c.precompute;
    opt.trace.cameraSpace = c.cameraSpace;
    opt.trace.shadowCache = c.shadowCache;
    if (!c.grid.empty()) {
        opt.grid.square = parseGridSquare(c.grid, w_, h_);
        opt.grid.fill = context_ ? GridFill::Gl : GridFill::Cpu;
    }
    FrameRenderer renderer(scene, opt);
    const Camera camera = scene->camera(w_, h_);
    renderer.setCamera(camera);
#ifdef PAPRSEK_HAVE_EMBREE
    std::unique_ptr<EmbreeQueries> embree;
    if (c.embree || c.packets) embree = std::make_unique<EmbreeQueries>(*scene);
    if (c.embree) renderer.setQueries(embree.get());
#endif
    const bool needIds = c.primary != PrimaryMode::Trace || !c.grid.empty();
    std::unique_ptr<GlIdSource> source;
    if (needIds) {
        if (!context_) throw Error("bench: " + c.name + " needs an OpenGL context");
        source = std::make_unique<GlIdSource>();
    }
    std::unique_ptr<GlPresenter> presenter;
    if (!c.grid.empty() && opt.grid.fill == GridFill::Gl) {
        presenter = std::make_unique<GlPresenter>();
        presenter->setScene(*scene);
    }
    IdBuffer ids;
    ProxyPlan plan;
    Image composed;
    std::vector<std::uint32_t> hits;
    TessOptions tess;  // render's default: impostor spheres, other spheres within a pixel
    tess.errorPx = 1.0f;
    tess.impostors = !c.meshSpheres;

    std::vector<double> total, id, trace, present;
    RayStats rays;
    double traceSum = 0.0;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    for (int f = 0;; ++f) {
        const bool timed = f >= args_.warmup;
        const auto t0 = Clock::now();
        double idMs = 0, presentMs = 0, traceMs = 0;
        if (c.primaryOnly) {
            // Primary rays only: the kernel the thesis's SIMD section speeds up.
            const auto p0 = Clock::now();
            if (c.packets) {
#ifdef PAPRSEK_HAVE_EMBREE
                embree->primaryPackets(camera, w_, h_, renderer.pool(), hits);
#endif
            } else {
                hits.assign(size_t(w_) * size_t(h_), 0u);
                primaryHits(renderer.tracer(), renderer.pool(), hits);
            }
            traceMs = std::chrono::duration<double, std::milli>(Clock::now() - p0).count();
            if (timed) rays.primary += std::uint64_t(w_) * std::uint64_t(h_);
        } else {
            if (source) {
                planProxies(*scene, camera, tess, plan);
                source->render(*scene, camera, plan, ids);
                idMs = source->stats().renderMs + source->stats().readbackMs;
            }
            renderer.render(source ? &ids : nullptr, &plan);
            traceMs = renderer.stats().traceMs;
            if (presenter) {
                presenter->compose(renderer.buffers().color, renderer.gridMesh(), composed);
                const PresentStats& ps = presenter->stats();
                presentMs = ps.uploadMs + ps.drawMs + ps.readbackMs;
            }
            if (timed) rays += renderer.stats().rays;
        }
        const double totalMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (timed) {
            total.push_back(totalMs);
            id.push_back(idMs);
            trace.push_back(traceMs);
            present.push_back(presentMs);
            traceSum += traceMs;
        }
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        if (int(total.size()) >= 3 && elapsed >= args_.seconds) break;
        if (int(total.size()) >= 1000) break;
    }
    Record r;
    r.scene = sceneName;
    r.config = c.name;
    r.lights = scene->lights.size();
    r.frames = int(total.size());
    r.totalMs = median(total);
    r.fps = r.totalMs > 0 ? 1000.0 / r.totalMs : 0.0;
    r.idMs = median(id);
    r.traceMs = median(trace);
    r.presentMs = median(present);
    const double us = traceSum * 1000.0;  // rays per microsecond = Mrays/s
    r.mraysPrimary = double(rays.primary) / us;
    r.mraysShadow = double(rays.shadow) / us;
    r.mraysReflection = double(rays.reflection) / us;
    r.mraysRefraction = double(rays.refraction) / us;
    r.mraysTotal = double(rays.total()) / us;
    if (c.primaryOnly) {
        r.psnr = NAN;  // no image
    } else {
        const Image& img = presenter ? composed : renderer.buffers().color;
        r.psnr = compareImages(toRgba8(img), reference).psnr;
    }
    return r;
}

std::string num(double v, int digits) {
    if (std::isnan(v)) return "-";
    if (std::isinf(v)) return "inf";
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

int run(const BenchArgs& args) {
    int w = 0, h = 0;
    parseSize("bench", args.size, w, h);
    std::vector<std::size_t> lightCounts;
    {
        std::stringstream in(args.lights == "none" ? std::string() : args.lights);
        for (std::string item; std::getline(in, item, ',');) {
            char* end = nullptr;
            const long n = std::strtol(item.c_str(), &end, 10);
            if (item.empty() || *end || n < 1 || n > 64)
                throw Error(
                    "bench: --lights must list light counts from 1 to 64, e.g. 1,2,4,8, or be "
                    "none");
            lightCounts.push_back(std::size_t(n));
        }
    }
    static const char* const kConfigs[] = {"trace",
                                           "id-raw",
                                           "id-fallback",
                                           "id-exact",
                                           "id-exact --tess auto",
                                           "subsample 20x15",
                                           "subsample 80x60",
                                           "subsample 32",
                                           "subsample 8",
                                           "primary rays",
                                           "embree",
                                           "embree primary rays x16",
                                           "trace --no-precompute",
                                           "trace --no-camera-space",
                                           "trace --no-shadow-cache"};
    for (const std::string& o : args.only)
        if (std::find(std::begin(kConfigs), std::end(kConfigs), o) == std::end(kConfigs))
            throw Error("bench: --only: unknown configuration \"" + o +
                        "\" (names as in the table, e.g. id-exact,primary rays)");
    std::vector<std::string> scenes = args.scenes;
    if (scenes.empty())
        for (int n = 1; n <= 3; ++n)
            scenes.push_back(std::string(PAPRSEK_ASSET_DIR) + "/scenes/scene" + std::to_string(n) +
                             ".json");
    // Every scene is read before anything is measured: a bad one fails at once.
    std::vector<std::shared_ptr<const Scene>> loaded;
    for (const std::string& s : scenes) loaded.push_back(loadScene(s));

    auto context = makeHeadlessContext(args.gl);
    const Machine m =
        probeMachine(std::max(1u, std::thread::hardware_concurrency()), context.get());
    std::printf("machine: %s, %u threads, %s (%d float lanes), GL: %s, peer: %s\n", m.cpu.c_str(),
                m.threads, m.simd.c_str(), m.lanes, m.gl.c_str(), m.embree.c_str());
    std::printf("%dx%d, %d warm-up frames, then at least %.2f s and 3 frames per row (medians)\n",
                w, h, args.warmup, args.seconds);
    std::printf(
        "| scene | config | lights | fps | total ms | id ms | trace ms | present ms | "
        "Mrays/s prim | shadow | refl | refr | all | PSNR dB |\n");
    std::printf(
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: | ---: |\n");
    std::fflush(stdout);

    Bench bench(args, w, h, context.get());
    std::vector<Record> records;
    auto emit = [&](const Record& r) {
        std::printf("| %s | %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                    r.scene.c_str(), r.config.c_str(), r.lights, num(r.fps, 1).c_str(),
                    num(r.totalMs, 2).c_str(), num(r.idMs, 2).c_str(), num(r.traceMs, 2).c_str(),
                    num(r.presentMs, 2).c_str(), num(r.mraysPrimary, 2).c_str(),
                    num(r.mraysShadow, 2).c_str(), num(r.mraysReflection, 2).c_str(),
                    num(r.mraysRefraction, 2).c_str(), num(r.mraysTotal, 2).c_str(),
                    num(r.psnr, 2).c_str());
        std::fflush(stdout);
        records.push_back(r);
    };
    for (size_t si = 0; si < scenes.size(); ++si) {
        const std::string name = std::filesystem::path(scenes[si]).stem().string();
        const std::shared_ptr<const Scene>& base = loaded[si];
        FrameOptions refOpt;
        refOpt.width = w;
        refOpt.height = h;
        auto referenceOf = [&](const std::shared_ptr<const Scene>& s) {
            FrameRenderer r(s, refOpt);
            return toRgba8(r.render().color);
        };
        const Rgba8Image ref = referenceOf(base);
        std::vector<Config> configs;
        configs.push_back(named("trace"));
        if (context) {
            for (PrimaryMode p :
                 {PrimaryMode::IdRaw, PrimaryMode::IdFallback, PrimaryMode::IdExact}) {
                Config c = named(primaryModeName(p));
                c.primary = p;
                configs.push_back(c);
            }
            Config meshes = named("id-exact --tess auto");
            meshes.primary = PrimaryMode::IdExact;
            meshes.meshSpheres = true;
            configs.push_back(meshes);
            // The thesis's grids of a 640x480 image: 32- and 8-pixel squares, named as the
            // render flag that gives them at this size.
            for (auto [grid, px] : {std::pair{"20x15", "32"}, std::pair{"80x60", "8"}}) {
                const bool thesisSize = w == 640 && h == 480;
                Config c = named(std::string("subsample ") + (thesisSize ? grid : px));
                c.primary = PrimaryMode::IdExact;
                c.grid = px;
                configs.push_back(c);
            }
        }
        Config primary = named("primary rays");
        primary.primaryOnly = true;
        configs.push_back(primary);
#ifdef PAPRSEK_HAVE_EMBREE
        Config embree = named("embree");
        embree.embree = true;
        configs.push_back(embree);
        Config packets = named("embree primary rays x16");
        packets.primaryOnly = packets.packets = true;
        configs.push_back(packets);
#endif
        auto wanted = [&](const std::string& config) {
            return args.only.empty() ||
                   std::find(args.only.begin(), args.only.end(), config) != args.only.end();
        };
        for (const Config& c : configs)
            if (wanted(c.name)) emit(bench.run(name, base, c, ref));
        // Thesis graph 4.2: each optimisation off in turn, over the light counts.
        for (std::size_t n : lightCounts) {
            auto lit = withLights(*base, n);
            const Rgba8Image litRef = referenceOf(lit);
            Config on = named("trace");
            Config noPre = named("trace --no-precompute");
            noPre.precompute = false;
            Config noCam = named("trace --no-camera-space");
            noCam.cameraSpace = false;
            Config noCache = named("trace --no-shadow-cache");
            noCache.shadowCache = false;
            for (const Config& c : {on, noPre, noCam, noCache}) {
                if (!wanted(c.name)) continue;
                Record r = bench.run(name, lit, c, litRef);
                r.config += " (lights " + std::to_string(n) + ")";
                emit(r);
            }
        }
    }
    if (!args.json.empty()) {
        std::ostringstream o;
        o << "{\n  \"machine\": {\"cpu\": " << jsonString(m.cpu) << ", \"threads\": " << m.threads
          << ", \"simd\": " << jsonString(m.simd) << ", \"simd_lanes\": " << m.lanes
          << ", \"gl_renderer\": " << jsonString(m.gl) << ", \"embree\": " << jsonString(m.embree)
          << "},\n  \"width\": " << w << ",\n  \"height\": " << h << ",\n  \"records\": [\n";
        for (size_t i = 0; i < records.size(); ++i) {
            const Record& r = records[i];
            std::string config = r.config;
            const auto paren = config.find(" (lights ");
            if (paren != std::string::npos) config.resize(paren);
            o << "    {\"scene\": " << jsonString(r.scene) << ", \"config\": " << jsonString(config)
              << ", \"lights\": " << r.lights << ", \"frames\": " << r.frames
              << ", \"fps\": " << jsonNumber(r.fps)
              << ", \"ms\": {\"total\": " << jsonNumber(r.totalMs)
              << ", \"id_pass\": " << jsonNumber(r.idMs) << ", \"trace\": " << jsonNumber(r.traceMs)
              << ", \"present\": " << jsonNumber(r.presentMs)
              << "}, \"mrays\": {\"primary\": " << jsonNumber(r.mraysPrimary)
              << ", \"shadow\": " << jsonNumber(r.mraysShadow)
              << ", \"reflection\": " << jsonNumber(r.mraysReflection)
              << ", \"refraction\": " << jsonNumber(r.mraysRefraction)
              << ", \"total\": " << jsonNumber(r.mraysTotal)
              << "}, \"psnr_db\": " << jsonNumber(r.psnr) << "}"
              << (i + 1 < records.size() ? "," : "") << "\n";
        }
        o << "  ]\n}\n";
        writeFileAtomic(args.json, o.str());
    }
    return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Benchmarks: fps, ms per phase and Mrays/s per scene and configuration");
    cmd->add_option("scenes", args->scenes, "Scene files (JSON); the thesis's scenes 1-3 if none");
    cmd->add_option("--warmup", args->warmup, "Untimed frames before each row")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000));
    cmd->add_option("--seconds", args->seconds, "Time per row, at least 3 frames")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    cmd->add_option("--json", args->json, "Also write the machine and every row as JSON");
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--lights", args->lights,
                    "Light counts of the optimisation rows (thesis graph 4.2)")
        ->capture_default_str();
    cmd->add_option("--gl", args->gl, "GL backend: auto, egl, osmesa")->capture_default_str();
    cmd->add_option("--only", args->only,
                    "Run only these configurations (names as in the table, comma-separated)")
        ->delimiter(',');
    return [args] { return run(*args); };
}

}  // namespace paprsek
