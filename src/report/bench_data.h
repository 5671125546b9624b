// The bench's rows as data (`paprsek bench`): what the command measures and writes as JSON, and
// what its plot and the report read back.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace paprsek {

struct BenchMachine {
    std::string cpu, simd, gl, embree;
    unsigned threads = 0;
    int lanes = 4;
    // "AMD EPYC ..., 2 threads, avx2 (8 float lanes), GL: llvmpipe ..., peer: Embree 3.13.5"
    std::string line() const;
};

// The PSNR against the reference below which a row's speed is marked as that of another
// picture: the viewer's quality bound (pipeline/mode_choice.h's kModeMinPsnrDb).
constexpr double kAccurateDb = 40.0;

struct BenchRecord {
    std::string scene, config;  // config as on the render command line ("id-exact")
    bool lightSeries = false;   // one of the optimisation rows over light counts (graph 4.2)
    std::size_t lights = 0;
    int frames = 0;
    double fps = 0, totalMs = 0, idMs = 0, traceMs = 0, presentMs = 0;
    double minMs = 0, maxMs = 0;  // the fastest and slowest frame: the row's spread
    double mraysPrimary = 0, mraysShadow = 0, mraysReflection = 0, mraysRefraction = 0,
           mraysTotal = 0;
    double psnr = 0;  // against the reference trace; infinite when identical, NaN: no image
    // A grid row's medians of its phases, in ms of a core summed over the threads (GridPhase's
    // order: corners, tests, traced, fill); empty for other rows.
    std::vector<double> gridMs;
    // The name in the table: the configuration, and the light count of a light-series row.
    std::string label() const;
    // What the PSNR column says: "identical", "differs" or "none" (a row without an image).
    const char* image() const {
        if (std::isnan(psnr)) return "none";
        return std::isinf(psnr) ? "identical" : "differs";
    }
    // An image of the row below kAccurateDb: fast, but not the picture (the table and the plot
    // mark it).
    bool approximate() const;
    // A row that times one kernel (primary or shadow rays) rather than whole frames.
    bool kernelOnly() const;
    bool peer() const { return config.rfind("embree", 0) == 0; }
};

// What a scene costs before its first frame.
struct BenchLoad {
    std::string scene;
    std::size_t objects = 0;
    double parseMs = 0, buildMs = 0, bvhMs = 0;
    double embreeMs = std::numeric_limits<double>::quiet_NaN();  // NaN: Embree missing
};

struct BenchRun {
    BenchMachine machine;
    std::string command;  // the command line that measured it; empty where not recorded
    int width = 0, height = 0;
    std::vector<BenchRecord> records;
    std::vector<BenchLoad> loads;
};

std::string benchRecordJson(const BenchRecord& r);
std::string benchJson(const BenchRun& run);
// Throws Error("report: PATH: ...") for a file that is not a bench's JSON.
BenchRun readBenchJson(const std::string& path);

}  // namespace paprsek
