// The tessellation sweep's rows (`paprsek sweep`) as data: what the command measures, writes as
// CSV and JSON, and what the plots and the report read back.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace paprsek {

struct SweepRow {
    std::string level, mode;  // level "reference" is the exact trace without an ID pass
    std::size_t triangles = 0;
    double idMs = 0, readbackMs = 0, cpuMs = 0, totalMs = 0;
    std::size_t wrongIds = 0, fallback = 0, retraced = 0;
    double psnr = 0;  // infinite when identical
    int maxError = 0;
};

// The three ways a level names its tessellation, each a series of its own in the plots.
enum class SweepFamily { Reference, Icosphere, UvSphere, PixelError, Impostor };

// "reference", "80" or "2" (an icosphere by triangles or level), "uv:8x6", "0.5px" or "auto",
// "impostor".
SweepFamily sweepFamily(const std::string& level);
const char* sweepFamilyTitle(SweepFamily f);  // "icosphere", "UV sphere", "pixel-error LOD"
// A level with its unit: "80 tri/sphere", "level 2" (320 tri/sphere), "UV 8x6", "1 px error".
std::string sweepLevelLabel(const std::string& level);

// The sweep's file header, one row as a CSV line, and a sweep.csv read back (rows cut short by an
// interruption are left out). Throws Error for a file that is not a sweep CSV.
extern const char* const kSweepCsvHeader;
std::string sweepCsvLine(const SweepRow& r);
std::vector<SweepRow> readSweepCsv(const std::string& path);

// What sweep.json holds besides its rows.
struct SweepInfo {
    std::string scene, machine, command;
    int width = 0, height = 0, frames = 0;
};
std::string sweepJson(const SweepInfo& info, const std::vector<SweepRow>& rows);
// Throws Error("report: PATH: ...") for a file that is not a sweep's JSON.
std::vector<SweepRow> readSweepJson(const std::string& path, SweepInfo& info);

// One series of a plot: a family's rows of one mode, in the order of their x (triangles; the
// level's name breaks ties), so that a line through them never runs back.
struct SweepSeries {
    SweepFamily family;
    std::string mode;
    std::vector<const SweepRow*> rows;
};
std::vector<SweepSeries> sweepSeries(const std::vector<SweepRow>& rows);

}  // namespace paprsek
