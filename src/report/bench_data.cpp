#include "report/bench_data.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "frame/adaptive_grid.h"
#include "report/text_out.h"

namespace paprsek {

std::string BenchMachine::line() const {
    std::ostringstream s;
    s << cpu << ", " << threads << " threads, " << simd << " (" << lanes
      << " float lanes), GL: " << gl << ", peer: " << embree;
    return s.str();
}

std::string BenchRecord::label() const {
    return lightSeries ? config + " (lights " + std::to_string(lights) + ")" : config;
}

bool BenchRecord::approximate() const {
    return std::isfinite(psnr) && psnr < kAccurateDb;
}

bool BenchRecord::kernelOnly() const {
    return config.find("primary rays") != std::string::npos ||
           config.find("shadow rays") != std::string::npos;
}

std::string benchRecordJson(const BenchRecord& r) {
    std::ostringstream o;
    o << "{\"scene\": " << jsonString(r.scene) << ", \"config\": " << jsonString(r.config)
      << ", \"light_series\": " << (r.lightSeries ? "true" : "false")
      << ", \"lights\": " << r.lights << ", \"frames\": " << r.frames
      << ", \"fps\": " << jsonNumber(r.fps) << ", \"ms\": {\"total\": " << jsonNumber(r.totalMs)
      << ", \"total_min\": " << jsonNumber(r.minMs) << ", \"total_max\": " << jsonNumber(r.maxMs)
      << ", \"id_pass\": " << jsonNumber(r.idMs) << ", \"trace\": " << jsonNumber(r.traceMs)
      << ", \"present\": " << jsonNumber(r.presentMs)
      << "}, \"mrays\": {\"primary\": " << jsonNumber(r.mraysPrimary)
      << ", \"shadow\": " << jsonNumber(r.mraysShadow)
      << ", \"reflection\": " << jsonNumber(r.mraysReflection)
      << ", \"refraction\": " << jsonNumber(r.mraysRefraction)
      << ", \"total\": " << jsonNumber(r.mraysTotal) << "}, \"psnr_db\": " << jsonNumber(r.psnr)
      << ", \"image\": " << jsonString(r.image());
    if (!r.gridMs.empty()) {
        o << ", \"grid_core_ms\": {";
        for (size_t k = 0; k < r.gridMs.size(); ++k)
            o << (k ? ", " : "") << jsonString(gridPhaseName(GridPhase(k))) << ": "
              << jsonNumber(r.gridMs[k]);
        o << "}";
    }
    o << "}";
    return o.str();
}

namespace {

std::string loadJson(const BenchLoad& l) {
    std::ostringstream o;
    o << "{\"scene\": " << jsonString(l.scene) << ", \"objects\": " << l.objects
      << ", \"ms\": {\"read_and_parse\": " << jsonNumber(l.parseMs)
      << ", \"build\": " << jsonNumber(l.buildMs) << ", \"bvh\": " << jsonNumber(l.bvhMs)
      << ", \"embree_bvh\": " << jsonNumber(l.embreeMs) << "}}";
    return o.str();
}

}  // namespace

std::string benchJson(const BenchRun& run) {
    const BenchMachine& m = run.machine;
    std::ostringstream o;
    o << "{\n  \"machine\": {\"cpu\": " << jsonString(m.cpu) << ", \"threads\": " << m.threads
      << ", \"simd\": " << jsonString(m.simd) << ", \"simd_lanes\": " << m.lanes
      << ", \"gl_renderer\": " << jsonString(m.gl) << ", \"embree\": " << jsonString(m.embree)
      << "},\n  \"command\": " << jsonString(run.command) << ",\n  \"width\": " << run.width
      << ",\n  \"height\": " << run.height << ",\n  \"records\": [\n";
    for (size_t i = 0; i < run.records.size(); ++i)
        o << "    " << benchRecordJson(run.records[i]) << (i + 1 < run.records.size() ? "," : "")
          << "\n";
    o << "  ],\n  \"loads\": [\n";
    for (size_t i = 0; i < run.loads.size(); ++i)
        o << "    " << loadJson(run.loads[i]) << (i + 1 < run.loads.size() ? "," : "") << "\n";
    o << "  ]\n}\n";
    return o.str();
}

BenchRun readBenchJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error("report: cannot read " + path);
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        auto number = [](const nlohmann::json& o, const char* key, double null) {
            const auto it = o.find(key);
            return it == o.end() || it->is_null() ? null : it->get<double>();
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        BenchRun run;
        const nlohmann::json& m = j.at("machine");
        run.machine.cpu = m.at("cpu").get<std::string>();
        run.machine.threads = m.at("threads").get<unsigned>();
        run.machine.simd = m.at("simd").get<std::string>();
        run.machine.lanes = m.value("simd_lanes", 4);
        run.machine.gl = m.at("gl_renderer").get<std::string>();
        run.machine.embree = m.value("embree", std::string("missing"));
        run.command = j.value("command", std::string());
        run.width = j.at("width").get<int>();
        run.height = j.at("height").get<int>();
        // Files from before "light_series": a scene's rows at its own lights come first, so a
        // configuration seen again in the same scene is a light-series row.
        std::vector<std::pair<std::string, std::string>> seen;
        for (const nlohmann::json& e : j.at("records")) {
            BenchRecord r;
            r.scene = e.at("scene").get<std::string>();
            r.config = e.at("config").get<std::string>();
            const std::pair<std::string, std::string> key{r.scene, r.config};
            const bool again = std::find(seen.begin(), seen.end(), key) != seen.end();
            if (!again) seen.push_back(key);
            r.lightSeries = e.contains("light_series") ? e.at("light_series").get<bool>() : again;
            r.lights = e.at("lights").get<std::size_t>();
            r.frames = e.at("frames").get<int>();
            r.fps = number(e, "fps", 0);
            const nlohmann::json& ms = e.at("ms");
            r.totalMs = number(ms, "total", nan);
            r.minMs = number(ms, "total_min", r.totalMs);
            r.maxMs = number(ms, "total_max", r.totalMs);
            r.idMs = number(ms, "id_pass", nan);
            r.traceMs = number(ms, "trace", nan);
            r.presentMs = number(ms, "present", nan);
            const nlohmann::json& mr = e.at("mrays");
            r.mraysPrimary = number(mr, "primary", nan);
            r.mraysShadow = number(mr, "shadow", nan);
            r.mraysReflection = number(mr, "reflection", nan);
            r.mraysRefraction = number(mr, "refraction", nan);
            r.mraysTotal = number(mr, "total", nan);
            // Files from before "image" wrote null for identical images and for none.
            const std::string image =
                e.value("image", std::string(r.kernelOnly() ? "none" : "differs"));
            r.psnr = image == "none"        ? nan
                     : image == "identical" ? double(INFINITY)
                                            : number(e, "psnr_db", INFINITY);
            if (e.contains("grid_core_ms"))
                for (int k = 0; k < kGridPhases; ++k)
                    r.gridMs.push_back(
                        number(e.at("grid_core_ms"), gridPhaseName(GridPhase(k)), nan));
            run.records.push_back(r);
        }
        if (j.contains("loads"))
            for (const nlohmann::json& e : j.at("loads")) {
                BenchLoad l;
                l.scene = e.at("scene").get<std::string>();
                l.objects = e.at("objects").get<std::size_t>();
                const nlohmann::json& ms = e.at("ms");
                l.parseMs = number(ms, "read_and_parse", nan);
                l.buildMs = number(ms, "build", nan);
                l.bvhMs = number(ms, "bvh", nan);
                l.embreeMs = number(ms, "embree_bvh", nan);
                run.loads.push_back(l);
            }
        return run;
    } catch (const nlohmann::json::exception& e) {
        throw Error("report: " + path + " is not a bench's JSON (" + e.what() + ")");
    }
}

}  // namespace paprsek
