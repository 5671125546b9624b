// `paprsek bench`: what the thesis measured, one reproducible command. Per scene and
// configuration: fps, ms per phase, Mrays/s by ray kind and the image's PSNR against the
// reference, with the machine printed first. Configurations are named as on the render command
// line ("trace --no-shadow-cache", "id-exact", "subsample 80x60", "embree"), so every row can
// be reproduced with `paprsek render`.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <thread>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "frame/cpu_id_source.h"
#include "lanes/simd.h"
#include "pipeline/cli_range.h"
#include "pipeline/mode_choice.h"
#include "report/bench_data.h"
#include "report/bench_plot.h"
#include "scene/scene_loader.h"
#ifdef PAPRSEK_HAVE_EMBREE
#include <embree3/rtcore.h>

#include "peer/embree_queries.h"
#endif
#include "pipeline/frame_pipeline.h"

namespace paprsek {

#ifndef PAPRSEK_HAVE_EMBREE
class EmbreeQueries;
#endif

namespace {

struct BenchArgs {
    std::vector<std::string> scenes;
    std::string up = "y";  // --model-up: how the model files among the scenes are read
    int warmup = 2;
    double seconds = 1.0;
    std::string json;
    std::string plot;  // a PNG of the rows (bench_plot.h), or empty
    std::string lights = "1,2,4,8";
    std::vector<std::string> only;  // configurations to run (exact names); empty: all
    std::string images;             // a folder for each row's image, or empty
    FrameSettings frame;            // the base of every row; each row changes what its name says
    BenchArgs() { frame.size = "640x480"; }
};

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

using Record = BenchRecord;

// A packet of the primary hits' shadow rays toward one light, with the object each ray leaves.
struct ShadowWork {
    ShadowPacket packet;
    std::uint32_t light = 0;
    std::uint32_t objects[kShadowLanes] = {};
};
using Load = BenchLoad;

// One configuration: what it changes in the base setup of the command line.
struct Config {
    std::string name;
    PrimaryMode primary = PrimaryMode::Trace;
    bool precompute = true, cameraSpace = true, shadowCache = true, shadowPackets = true;
    bool occluderLists = true, anyHit = true;
    std::string grid;                           // "8" (square pixels) or empty
    bool embree = false;                        // Embree's queries in the reference tracer
    bool primaryOnly = false, packets = false;  // primary rays only: own BVH, or Embree x16
    bool shadowOnly = false;   // the primary hits' shadow rays only (packets: Embree's x16)
    bool meshSpheres = false;  // the ID pass draws icospheres, not impostors
    bool inFlight = false;     // each frame queues the next one's ID pass before its trace

    FrameSetup apply(FrameSetup s, float tessError) const {
        FrameOptions& f = s.frame;
        f.primary = primary;
        f.trace.precompute = f.trace.precompute && precompute;
        f.trace.cameraSpace = f.trace.cameraSpace && cameraSpace;
        f.trace.shadowCache = f.trace.shadowCache && shadowCache;
        f.trace.shadowPackets = f.trace.shadowPackets && shadowPackets;
        f.trace.occluderLists = f.trace.occluderLists && occluderLists;
        f.trace.anyHitShadows = f.trace.anyHitShadows && anyHit;
        f.grid.square = 0;
        if (!grid.empty()) {
            f.grid.square = parseGridSquare(grid, f.width, f.height);
            f.grid.minSquare = std::min(f.grid.minSquare, f.grid.square);
            f.pixelSize = 1;
        }
        s.embree = s.embree || embree;
        if (meshSpheres) s.tess = parseTess("auto", tessError, f.fit);
        return s;
    }
};

Config named(std::string name) {
    Config c;
    c.name = std::move(name);
    return c;
}

// The timed frames of one row: each frame's time and its phases, the rays traced and the time
// spent tracing them; record() gives the row's medians and ray rates.
struct FrameSamples {
    std::vector<double> total, id, trace, present;
    std::vector<double> grid[kGridPhases];  // a grid row's phases, ms of a core
    RayStats rays;
    double traceSum = 0.0;
    Record record() const;
};

class Bench {
  public:
    Bench(const BenchArgs& args, const FrameSetup& base, GlContext* context)
        : args_(args), base_(base), context_(context) {}

    // A row; `lightSeries`: one of the optimisation rows over light counts.
    Record run(const std::string& sceneName, const std::shared_ptr<const Scene>& scene,
               const Config& c, const Rgba8Image& reference, bool lightSeries = false);

  private:
    // Primary rays only: the kernel the thesis's SIMD section speeds up.
    double primaryRays(FramePipeline& pipeline, const Config& c, const EmbreeQueries* embree,
                       std::vector<std::uint32_t>& hits) const;
    // The primary hits' shadow rays only, as packets: paprsek's kernel or Embree's.
    double shadowRays(FramePipeline& pipeline, const Config& c, const EmbreeQueries* embree,
                      const std::vector<ShadowWork>& packets) const;
    const BenchArgs& args_;
    const FrameSetup& base_;
    GlContext* context_;
};

double Bench::primaryRays(FramePipeline& pipeline, const Config& c, const EmbreeQueries* embree,
                          std::vector<std::uint32_t>& hits) const {
    using Clock = std::chrono::steady_clock;
    const int w = base_.frame.width, h = base_.frame.height;
    const auto p0 = Clock::now();
    if (c.packets) {
#ifdef PAPRSEK_HAVE_EMBREE
        embree->primaryPackets(pipeline.camera(), w, h, pipeline.renderer().pool(), hits);
#else
        (void)embree;
#endif
    } else {
        hits.assign(size_t(w) * size_t(h), 0u);
        primaryHits(pipeline.renderer().tracer(), pipeline.renderer().pool(), hits);
    }
    return msSince(p0);
}

// The shadow rays of the frame's primary hits, one packet per 4x4 tile and light, made as the
// shading makes them (LightRay from the side the camera sees).
std::vector<ShadowWork> primaryShadowPackets(const Tracer& tracer) {
    const Camera& cam = tracer.camera();
    const Scene& scene = tracer.scene();
    const int side = Tracer::kPacketSide;
    std::vector<ShadowWork> out;
    std::vector<ShadowWork> tile(scene.lights.size());
    for (std::size_t i = 0; i < tile.size(); ++i) tile[i].light = std::uint32_t(i);
    TestCounter counter;
    for (int y0 = 0; y0 < cam.height; y0 += side)
        for (int x0 = 0; x0 < cam.width; x0 += side) {
            for (ShadowWork& p : tile) p.packet.active = 0;
            for (int k = 0; k < side * side; ++k) {
                const int x = x0 + k % side, y = y0 + k / side;
                if (x >= cam.width || y >= cam.height) continue;
                const Ray ray = cam.primaryRay(x, y);
                Hit hit;
                std::uint32_t object = 0;
                if (!tracer.closestHitPrimary(ray, hit, object, counter)) continue;
                const SurfacePoint sp = surfaceAt(ray, hit, false);
                const bool outside = glm::dot(ray.dir, sp.ng) < 0.0f;
                for (size_t i = 0; i < scene.lights.size(); ++i) {
                    LightRay lr;
                    if (lightRay(sp.p, sp.pError, outside ? sp.n : -sp.n, outside ? sp.ng : -sp.ng,
                                 scene.lights[i].position, scene.scale, lr)) {
                        tile[i].packet.set(k, lr.shadow, lr.maxT);
                        tile[i].objects[k] = object;
                    }
                }
            }
            for (const ShadowWork& p : tile)
                if (p.packet.active) out.push_back(p);
        }
    return out;
}

double Bench::shadowRays(FramePipeline& pipeline, const Config& c, const EmbreeQueries* embree,
                         const std::vector<ShadowWork>& packets) const {
    const Tracer& tracer = pipeline.renderer().tracer();
    using Clock = std::chrono::steady_clock;
    const std::size_t n = packets.size(), chunk = 64;
    std::vector<std::uint32_t> occluded(n);
    const auto p0 = Clock::now();
    pipeline.renderer().pool().run((n + chunk - 1) / chunk, [&](std::size_t job, unsigned) {
        TestCounter counter;
        for (std::size_t i = job * chunk; i < std::min(n, (job + 1) * chunk); ++i) {
#ifdef PAPRSEK_HAVE_EMBREE
            if (c.packets) {
                occluded[i] =
                    embree->occludedLanes(packets[i].packet, packets[i].packet.active, counter);
                continue;
            }
#else
            (void)c;
            (void)embree;
#endif
            occluded[i] = tracer.occludedLanes(packets[i].packet, packets[i].light,
                                               packets[i].objects, counter);
        }
    });
    return msSince(p0);
}

Record FrameSamples::record() const {
    Record r;
    r.frames = int(total.size());
    r.totalMs = median(total);
    r.minMs = total.empty() ? 0.0 : *std::min_element(total.begin(), total.end());
    r.maxMs = total.empty() ? 0.0 : *std::max_element(total.begin(), total.end());
    r.fps = r.totalMs > 0 ? 1000.0 / r.totalMs : 0.0;
    r.idMs = median(id);
    r.traceMs = median(trace);
    r.presentMs = median(present);
    if (!grid[0].empty())
        for (const std::vector<double>& phase : grid) r.gridMs.push_back(median(phase));
    const double us = traceSum * 1000.0;  // rays per microsecond = Mrays/s
    r.mraysPrimary = double(rays.primary) / us;
    r.mraysShadow = double(rays.shadow) / us;
    r.mraysReflection = double(rays.reflection) / us;
    r.mraysRefraction = double(rays.refraction) / us;
    r.mraysTotal = double(rays.total()) / us;
    return r;
}

Record Bench::run(const std::string& sceneName, const std::shared_ptr<const Scene>& scene,
                  const Config& c, const Rgba8Image& reference, bool lightSeries) {
    FrameSetup setup = c.apply(base_, args_.frame.tessError);
    setup.frame.viewData = false;  // the rows measure (and --images writes) the shaded image
    if (needsIdPass(setup) && !context_)
        throw Error("bench: " + c.name + " needs an OpenGL context");
    FramePipeline pipeline(scene, setup, context_ != nullptr, context_ ? context_->name() : "");
    const int w = setup.frame.width, h = setup.frame.height;
#ifdef PAPRSEK_HAVE_EMBREE
    std::unique_ptr<EmbreeQueries> embree;
    if (c.packets) embree = std::make_unique<EmbreeQueries>(*scene);
    const EmbreeQueries* packets = embree.get();
#else
    const EmbreeQueries* packets = nullptr;
#endif
    std::vector<std::uint32_t> hits;
    std::vector<ShadowWork> shadows;
    std::uint64_t shadowCount = 0;
    if (c.shadowOnly) {
        shadows = primaryShadowPackets(pipeline.renderer().tracer());
        for (const ShadowWork& p : shadows)
            shadowCount += std::uint64_t(__builtin_popcount(p.packet.active));
    }
    FrameSamples samples;
    std::vector<double>&total = samples.total, &id = samples.id, &trace = samples.trace,
    &present = samples.present;
    RayStats& rays = samples.rays;
    double& traceSum = samples.traceSum;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    for (int f = 0;; ++f) {
        const bool timed = f >= args_.warmup;
        const auto t0 = Clock::now();
        FrameTimes t;
        if (c.primaryOnly) {
            t.traceMs = primaryRays(pipeline, c, packets, hits);
            if (timed) rays.primary += std::uint64_t(w) * std::uint64_t(h);
        } else if (c.shadowOnly) {
            t.traceMs = shadowRays(pipeline, c, packets, shadows);
            if (timed) rays.shadow += shadowCount;
        } else {
            pipeline.render(c.inFlight ? &pipeline.camera() : nullptr);
            t = pipeline.times();
            if (timed) rays += pipeline.stats().rays;
        }
        const double totalMs = msSince(t0);
        if (timed) {
            total.push_back(totalMs);
            id.push_back(t.idMs + t.readbackMs);
            trace.push_back(t.traceMs);
            present.push_back(t.presentMs);
            traceSum += t.traceMs;
            if (pipeline.setup().frame.grid.enabled() && !c.primaryOnly && !c.shadowOnly)
                for (int k = 0; k < kGridPhases; ++k)
                    samples.grid[k].push_back(pipeline.stats().grid.phaseMs[k]);
        }
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        if (int(total.size()) >= 3 && elapsed >= args_.seconds) break;
        if (int(total.size()) >= 1000) break;
    }
    Record r = samples.record();
    r.scene = sceneName;
    r.config = c.name;
    r.lightSeries = lightSeries;
    r.lights = scene->lights.size();
    if (c.primaryOnly || c.shadowOnly) {
        r.psnr = NAN;  // no image
    } else {
        const Rgba8Image img = toRgba8(pipeline.image());
        r.psnr = compareImages(img, reference).psnr;
        if (!args_.images.empty())
            writePng((std::filesystem::path(args_.images) /
                      (fileSafe(sceneName + "-" + r.label()) + ".png"))
                         .string(),
                     img);
    }
    return r;
}

std::vector<std::size_t> parseLights(const std::string& lights) {
    std::vector<std::size_t> counts;
    std::stringstream in(lights == "none" ? std::string() : lights);
    for (std::string item; std::getline(in, item, ',');) {
        char* end = nullptr;
        const long n = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end || n < 1 || n > 64)
            throw Error(
                "bench: --lights must list light counts from 1 to 64, e.g. 1,2,4,8, or be none");
        counts.push_back(std::size_t(n));
    }
    return counts;
}

const char* const kConfigs[] = {"trace",
                                "id-raw",
                                "id-fallback",
                                "id-exact",
                                "id-exact --tess auto",
                                "id-exact in flight",
                                "subsample 20x15",
                                "subsample 80x60",
                                "subsample 80x60 in flight",
                                "subsample 32",
                                "subsample 8",
                                "subsample 8 in flight",
                                "primary rays",
                                "embree",
                                "embree primary rays x16",
                                "shadow rays",
                                "shadow rays --no-occluder-lists",
                                "embree shadow rays x16",
                                "trace --no-precompute",
                                "trace --no-camera-space",
                                "trace --no-shadow-cache",
                                "trace --no-shadow-packets",
                                "trace --no-occluder-lists",
                                "basic algorithm"};

// The rows of a scene at its own lights, in table order.
std::vector<Config> sceneConfigs(bool gl, int w, int h) {
    std::vector<Config> configs;
    configs.push_back(named("trace"));
    if (gl) {
        for (PrimaryMode p : {PrimaryMode::IdRaw, PrimaryMode::IdFallback, PrimaryMode::IdExact}) {
            Config c = named(primaryModeName(p));
            c.primary = p;
            configs.push_back(c);
        }
        Config meshes = named("id-exact --tess auto");
        meshes.primary = PrimaryMode::IdExact;
        meshes.meshSpheres = true;
        configs.push_back(meshes);
        Config inFlight = named("id-exact in flight");
        inFlight.primary = PrimaryMode::IdExact;
        inFlight.inFlight = true;
        configs.push_back(inFlight);
        // The thesis's grids of a 640x480 image: 32- and 8-pixel squares, named as the render
        // flag that gives them at this size.
        for (auto [grid, px] : {std::pair{"20x15", "32"}, std::pair{"80x60", "8"}}) {
            const bool thesisSize = w == 640 && h == 480;
            Config c = named(std::string("subsample ") + (thesisSize ? grid : px));
            c.primary = PrimaryMode::IdExact;
            c.grid = px;
            configs.push_back(c);
            if (c.grid == "8") {
                c.name += " in flight";
                c.inFlight = true;
                configs.push_back(c);
            }
        }
    }
    Config primary = named("primary rays");
    primary.primaryOnly = true;
    configs.push_back(primary);
    Config shadows = named("shadow rays");
    shadows.shadowOnly = true;
    configs.push_back(shadows);
    Config bvhShadows = named("shadow rays --no-occluder-lists");
    bvhShadows.shadowOnly = true;
    bvhShadows.occluderLists = false;
    configs.push_back(bvhShadows);
#ifdef PAPRSEK_HAVE_EMBREE
    Config embree = named("embree");
    embree.embree = true;
    configs.push_back(embree);
    Config packets = named("embree primary rays x16");
    packets.primaryOnly = packets.packets = true;
    configs.push_back(packets);
    Config embreeShadows = named("embree shadow rays x16");
    embreeShadows.shadowOnly = embreeShadows.packets = true;
    configs.push_back(embreeShadows);
#endif
    return configs;
}

// Thesis graph 4.2: each optimisation off in turn.
std::vector<Config> switchConfigs() {
    Config on = named("trace");
    Config noPre = named("trace --no-precompute");
    noPre.precompute = false;
    Config noCam = named("trace --no-camera-space");
    noCam.cameraSpace = false;
    Config noCache = named("trace --no-shadow-cache");
    noCache.shadowCache = false;
    Config noPackets = named("trace --no-shadow-packets");
    noPackets.shadowPackets = false;
    Config noLists = named("trace --no-occluder-lists");
    noLists.occluderLists = false;
    // The thesis's basic algorithm: none of its section 3.1's means (closest hits for shadows
    // too), the BVH kept.
    Config basic = named("basic algorithm");
    basic.precompute = basic.cameraSpace = basic.shadowCache = basic.shadowPackets = false;
    basic.occluderLists = basic.anyHit = false;
    return {on, noPre, noCam, noCache, noPackets, noLists, basic};
}

void printHeader(const BenchMachine& m, const BenchArgs& args, int w, int h, std::size_t rows) {
    std::printf("machine: %s\n", m.line().c_str());
    std::printf(
        "%dx%d, %zu rows: %d warm-up frames, then at least %.2f s and 3 frames each (medians; "
        "min-max: the fastest and slowest frame)\n",
        w, h, rows, args.warmup, args.seconds);
    std::printf(
        "| scene | config | lights | fps | total ms | min-max ms | id ms | trace ms | present ms | "
        "Mrays/s prim | shadow | refl | refr | all | PSNR dB |\n");
    std::printf(
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: | ---: |\n");
    std::fflush(stdout);
}

// The bench marks rows below the bound that the viewer's choice keeps.
static_assert(kAccurateDb == kModeMinPsnrDb);

void printRecord(const Record& r) {
    const std::string spread = fixedNumber(r.minMs, 2) + "-" + fixedNumber(r.maxMs, 2);
    std::string psnr = std::isnan(r.psnr)   ? "-"
                       : std::isinf(r.psnr) ? "identical"
                                            : fixedNumber(r.psnr, 2);
    if (r.approximate()) psnr += " (below " + fixedNumber(kAccurateDb, 0) + ")";
    std::printf("| %s | %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                r.scene.c_str(), r.label().c_str(), r.lights, fixedNumber(r.fps, 1).c_str(),
                fixedNumber(r.totalMs, 2).c_str(), spread.c_str(), fixedNumber(r.idMs, 2).c_str(),
                fixedNumber(r.traceMs, 2).c_str(), fixedNumber(r.presentMs, 2).c_str(),
                fixedNumber(r.mraysPrimary, 2).c_str(), fixedNumber(r.mraysShadow, 2).c_str(),
                fixedNumber(r.mraysReflection, 2).c_str(),
                fixedNumber(r.mraysRefraction, 2).c_str(), fixedNumber(r.mraysTotal, 2).c_str(),
                psnr.c_str());
    std::fflush(stdout);
}

// What a scene costs before its first frame: reading and parsing the file, building the scene
// (objects, checks, BVH), and the BVH alone against Embree's over the same objects.
std::shared_ptr<const Scene> loadTimed(const std::string& path, const std::string& name,
                                       const ModelOptions& model, Load& load) {
    SceneOpenTimes times;
    // --model-up for the model files; a scene file says its own.
    ModelOptions options = model;
    options.zUp = model.zUp && isModelFile(path);
    std::shared_ptr<const Scene> scene = openScene(path, options, &times);
    load.parseMs = times.parseMs;
    load.buildMs = times.loadMs - times.parseMs;
    load.scene = name;
    load.objects = scene->objects.size();
    // The BVH: the median of three builds over the bounded objects' boxes; Embree's the same
    // (its device, geometry and rtcCommitScene, as the peer's queries build them).
    std::vector<Aabb> boxes;
    boxes.reserve(scene->bounded.size());
    for (std::uint32_t i : scene->bounded) boxes.push_back(scene->objects[i].prim.bounds);
    std::vector<double> own, peer;
    for (int k = 0; k < 3; ++k) {
        auto t0 = std::chrono::steady_clock::now();
        const Bvh bvh(boxes);
        own.push_back(msSince(t0));
#ifdef PAPRSEK_HAVE_EMBREE
        t0 = std::chrono::steady_clock::now();
        { const EmbreeQueries queries(*scene); }
        peer.push_back(msSince(t0));
#endif
    }
    load.bvhMs = median(own);
    if (!peer.empty()) load.embreeMs = median(peer);
    return scene;
}

void printLoad(const Load& l) {
    auto rate = [&](double ms) { return fixedNumber(double(l.objects) / ms / 1000.0, 2); };
    std::printf("load: %s: %zu objects, read and parse %s ms, build %s ms; BVH %s ms (%s M/s)",
                l.scene.c_str(), l.objects, fixedNumber(l.parseMs, 1).c_str(),
                fixedNumber(l.buildMs, 1).c_str(), fixedNumber(l.bvhMs, 1).c_str(),
                rate(l.bvhMs).c_str());
    if (std::isnan(l.embreeMs))
        std::printf(", Embree missing\n");
    else
        std::printf(", Embree's %s ms (%s M/s)\n", fixedNumber(l.embreeMs, 1).c_str(),
                    rate(l.embreeMs).c_str());
}

bool wantedConfig(const BenchArgs& args, const std::string& config) {
    return args.only.empty() ||
           std::find(args.only.begin(), args.only.end(), config) != args.only.end();
}

// The rows benchScene will run, said before the first: its own lights' configurations, then the
// switches over the light counts, per scene.
std::size_t countRows(const BenchArgs& args, bool gl, const FrameSetup& base,
                      const std::vector<std::size_t>& lightCounts, std::size_t scenes) {
    std::size_t perScene = 0;
    for (const Config& c : sceneConfigs(gl, base.frame.width, base.frame.height))
        perScene += wantedConfig(args, c.name);
    for (const Config& c : switchConfigs())
        perScene += wantedConfig(args, c.name) * lightCounts.size();
    return perScene * scenes;
}

// Every row of one scene: its own lights, then the switches over the light counts.
void benchScene(Bench& bench, const BenchArgs& args, const FrameSetup& base,
                const std::string& name, const std::shared_ptr<const Scene>& scene, bool gl,
                const std::vector<std::size_t>& lightCounts, std::vector<Record>& records) {
    auto referenceOf = [&](const std::shared_ptr<const Scene>& s) {
        return toRgba8(referenceFrame(s, base.frame).color);
    };
    auto wanted = [&](const std::string& config) { return wantedConfig(args, config); };
    auto emit = [&](const Record& r) {
        printRecord(r);
        records.push_back(r);
    };
    const Rgba8Image ref = referenceOf(scene);
    for (const Config& c : sceneConfigs(gl, base.frame.width, base.frame.height))
        if (wanted(c.name)) emit(bench.run(name, scene, c, ref));
    for (std::size_t n : lightCounts) {
        auto lit = withLights(*scene, n);
        const Rgba8Image litRef = referenceOf(lit);
        for (const Config& c : switchConfigs())
            if (wanted(c.name)) emit(bench.run(name, lit, c, litRef, true));
    }
}

// The default set's real model: 121,000 triangles in 34 parts, a user's glTF.
constexpr const char* kBenchModel =
    "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

int run(const BenchArgs& args) {
    const FrameSetup base = resolve(args.frame, "bench", 640, 480);
    // Its rows measure the primary modes and the grid, which --spp would replace by tracing.
    if (base.frame.spp > 1) throw Error("bench: --spp: the rows measure one sample a pixel");
    const std::vector<std::size_t> lightCounts = parseLights(args.lights);
    for (const std::string& o : args.only)
        if (std::find(std::begin(kConfigs), std::end(kConfigs), o) == std::end(kConfigs))
            throw Error("bench: --only: unknown configuration \"" + o +
                        "\" (names as in the table, e.g. id-exact,primary rays)");
    std::vector<std::string> scenes = args.scenes;
    if (scenes.empty()) {
        for (int n = 1; n <= 3; ++n)
            scenes.push_back(assetDir() + "/scenes/scene" + std::to_string(n) + ".json");
        scenes.push_back("terrain:1000000");  // the large mesh
        // A real model of many parts (Debian's assimp-testmodels, which setup.sh installs).
        if (std::filesystem::exists(kBenchModel)) scenes.push_back(kBenchModel);
    }
    // Generated scenes, `terrain:N`: written to a temporary PLY, read as any model file, removed.
    std::vector<std::filesystem::path> generated;
    struct Remove {
        std::vector<std::filesystem::path>& files;
        ~Remove() {
            std::error_code ec;
            for (const auto& f : files) std::filesystem::remove(f, ec);
        }
    } removeAfter{generated};
    std::vector<std::string> names;  // in the table: a file's stem, or terrainN
    for (std::string& s : scenes) {
        names.push_back(std::filesystem::path(s).stem().string());
        if (s.rfind("terrain:", 0) != 0) continue;
        const std::string count = s.substr(8);
        long long triangles = 0;
        const auto r = std::from_chars(count.data(), count.data() + count.size(), triangles);
        if (r.ec != std::errc() || r.ptr != count.data() + count.size() || triangles < 2 ||
            triangles > 100000000)
            throw Error("bench: " + s +
                        ": a generated terrain is terrain:N, N triangles from 2 "
                        "to 100000000");
        const std::filesystem::path file =
            std::filesystem::temp_directory_path() /
            ("paprsek-" + std::to_string(::getpid()) + "-terrain" + count + ".ply");
        generateTerrain(triangles, file.string());
        generated.push_back(file);
        s = file.string();
        names.back() = "terrain" + count;
    }
    // Every scene is read before anything is measured: a bad one fails at once.
    std::vector<std::shared_ptr<const Scene>> loaded;
    std::vector<Load> loads(scenes.size());
    for (size_t i = 0; i < scenes.size(); ++i)
        loaded.push_back(withCamera(
            loadTimed(scenes[i], names[i], modelOptions(args.up, args.frame.noTextures), loads[i]),
            base, "bench"));
    if (!args.images.empty()) std::filesystem::create_directories(args.images);

    auto context = makeHeadlessContext(base.gl);
    selectSimd(base.simd);  // before the machine line names it
    BenchRun result;
    result.machine = probeMachine(std::max(1u, std::thread::hardware_concurrency()), context.get());
    result.command = commandLine();
    result.width = base.frame.width;
    result.height = base.frame.height;
    const BenchMachine& m = result.machine;
    printHeader(m, args, base.frame.width, base.frame.height,
                countRows(args, context != nullptr, base, lightCounts, scenes.size()));
    Bench bench(args, base, context.get());
    for (size_t si = 0; si < scenes.size(); ++si)
        benchScene(bench, args, base, names[si], loaded[si], context != nullptr, lightCounts,
                   result.records);
    for (const Load& l : loads) printLoad(l);
    result.loads = loads;
    if (!args.json.empty()) writeFileAtomic(args.json, benchJson(result));
    if (!args.plot.empty()) {
        const std::string problem = writeBenchPlot(args.plot, result);
        if (!problem.empty()) throw Error("bench: --plot: gnuplot failed: " + problem);
        std::printf("bench: plot -> %s\n", args.plot.c_str());
    }
    return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Benchmarks: fps, ms per phase and Mrays/s per scene and configuration");
    cmd->add_option("scenes", args->scenes,
                    "Scene or model files, or terrain:N (a generated terrain of N triangles); "
                    "the thesis's scenes 1-3, terrain:1000000 and (where Debian's "
                    "assimp-testmodels is installed) its 2CylinderEngine.glb if none");
    cmd->add_option("--warmup", args->warmup, "Untimed frames before each row")
        ->capture_default_str()
        ->check(cliRange(0, 1000));
    cmd->add_option("--seconds", args->seconds, "Time per row, at least 3 frames")
        ->capture_default_str()
        ->check(cliRange(0.0, 3600.0));
    cmd->add_option("--json", args->json, "Also write the machine and every row as JSON");
    cmd->add_option("--plot", args->plot,
                    "Also draw the rows as a PNG: fps per configuration beside the peer's, "
                    "the optimisations over light counts (gnuplot)");
    cmd->add_option("--lights", args->lights,
                    "Light counts of the optimisation rows (thesis graph 4.2)")
        ->capture_default_str();
    cmd->add_option("--only", args->only,
                    "Run only these configurations (names as in the table, comma-separated)")
        ->delimiter(',');
    cmd->add_option("--images", args->images,
                    "Also write each row's image to this folder (SCENE-CONFIG.png)");
    addUpOption(cmd, args->up, true);
    bindFrameSettings(*cmd, args->frame);
    return [args] { return run(*args); };
}

}  // namespace paprsek
