#include "report/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/image.h"
#include "report/bench_data.h"
#include "report/bench_plot.h"
#include "report/sweep_data.h"
#include "report/sweep_plot.h"
#include "report/text_out.h"

namespace paprsek {

namespace fs = std::filesystem;

namespace {

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            default:
                o += c;
        }
    }
    return o;
}

// A table's number; an infinite PSNR is an identical image.
std::string fixed(double v, int digits) {
    return std::isinf(v) ? "identical" : fixedNumber(v, digits);
}

// A path relative to the page, with "/" whatever the platform, for src and href.
std::string linkTo(const fs::path& p, const fs::path& base) {
    return fs::relative(p, base).generic_string();
}

enum class Kind { None, Sweep, Bench };

Kind kindOf(const fs::path& file) {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return Kind::None;
    if (j.contains("rows") && j.contains("frames")) return Kind::Sweep;
    if (j.contains("records") && j.contains("machine")) return Kind::Bench;
    return Kind::None;
}

std::string commandBlock(const std::string& command) {
    if (command.empty())
        return "<p class=\"note\">The command was not recorded (a file from before paprsek "
               "recorded its command line).</p>\n";
    return "<pre>" + esc(command) + "</pre>\n";
}

std::string image(const fs::path& file, const fs::path& base, const std::string& alt,
                  ReportSummary& summary) {
    const std::string rel = linkTo(file, base);
    summary.images.push_back(rel);
    return "<p><a href=\"" + esc(rel) + "\"><img src=\"" + esc(rel) + "\" alt=\"" + esc(alt) +
           "\"></a></p>\n";
}

std::string sweepSection(const fs::path& json, const fs::path& base, ReportSummary& summary) {
    SweepInfo info;
    const std::vector<SweepRow> rows = readSweepJson(json.string(), info);
    const fs::path dir = json.parent_path();
    std::ostringstream h;
    h << "<section>\n<h2>Tessellation sweep: " << esc(info.scene) << "</h2>\n<p>" << info.width
      << "x" << info.height << ", " << info.frames << " frames a row (medians), " << rows.size()
      << " rows from <a href=\"" << esc(linkTo(json, base)) << "\">" << esc(linkTo(json, base))
      << "</a>";
    if (!info.machine.empty()) h << "; " << esc(info.machine);
    h << ".</p>\n" << commandBlock(info.command);
    const std::string problem = writeSweepPlot(dir.string(), info, rows);
    if (problem.empty())
        h << image(dir / "sweep.png", base, "the sweep's four panels", summary);
    else
        summary.problems.push_back(linkTo(json, base) + ": gnuplot failed: " + problem);
    // Drawn again from the per-level images where they are; a folder kept without them (as
    // the docs keep theirs) shows the sheet the sweep drew.
    if (writeContactSheet(dir.string(), info, rows) > 0 || fs::exists(dir / "contact-sheet.png"))
        h << "<h3>Wrong-ID pixels per level</h3>\n"
          << image(dir / "contact-sheet.png", base, "each level's wrong-ID pixels", summary);
    h << "<table>\n<tr><th>level</th><th>mode</th><th>triangles</th><th>ID pass ms</th><th>CPU "
         "ms</th><th>total ms</th><th>wrong-ID pixels</th><th>re-traced</th><th>fall-back</th>"
         "<th>PSNR dB</th><th>max error</th></tr>\n";
    for (const SweepRow& r : rows)
        h << "<tr><td>" << esc(r.level) << "</td><td>" << esc(r.mode) << "</td><td>" << r.triangles
          << "</td><td>" << fixed(r.idMs + r.readbackMs, 1) << "</td><td>" << fixed(r.cpuMs, 1)
          << "</td><td>" << fixed(r.totalMs, 1) << "</td><td>" << r.wrongIds << "</td><td>"
          << r.retraced << "</td><td>" << r.fallback << "</td><td>" << fixed(r.psnr, 2)
          << "</td><td>" << r.maxError << "</td></tr>\n";
    h << "</table>\n</section>\n";
    summary.sweeps.push_back(linkTo(json, base));
    return h.str();
}

std::string benchSection(const fs::path& json, const fs::path& base, ReportSummary& summary) {
    const BenchRun run = readBenchJson(json.string());
    std::ostringstream h;
    h << "<section>\n<h2>Bench: " << esc(json.stem().string()) << "</h2>\n<p>" << run.width << "x"
      << run.height << ", " << run.records.size() << " rows from <a href=\""
      << esc(linkTo(json, base)) << "\">" << esc(linkTo(json, base)) << "</a>; "
      << esc(run.machine.line()) << ".</p>\n"
      << commandBlock(run.command);
    fs::path png = json;
    png.replace_extension(".png");
    const std::string problem = writeBenchPlot(png.string(), run);
    if (problem.empty())
        h << image(png, base, "the bench's rows as bars and lines", summary);
    else
        summary.problems.push_back(linkTo(json, base) + ": gnuplot failed: " + problem);
    h << "<table>\n<tr><th>scene</th><th>config</th><th>lights</th><th>fps</th><th>total "
         "ms</th><th>min-max ms</th><th>ID pass ms</th><th>trace ms</th><th>Mrays/s</th>"
         "<th>PSNR dB</th></tr>\n";
    for (const BenchRecord& r : run.records)
        h << "<tr><td>" << esc(r.scene) << "</td><td>" << esc(r.label()) << "</td><td>" << r.lights
          << "</td><td>" << fixed(r.fps, 1) << "</td><td>" << fixed(r.totalMs, 2) << "</td><td>"
          << fixed(r.minMs, 2) << "-" << fixed(r.maxMs, 2) << "</td><td>" << fixed(r.idMs, 2)
          << "</td><td>" << fixed(r.traceMs, 2) << "</td><td>" << fixed(r.mraysTotal, 2)
          << "</td><td>"
          << (std::isnan(r.psnr) ? std::string("no image")
                                 : fixed(r.psnr, 2) + (r.approximate() ? " (below 40)" : ""))
          << "</td></tr>\n";
    h << "</table>\n";
    if (!run.loads.empty()) {
        h << "<h3>Loading</h3>\n<table>\n<tr><th>scene</th><th>objects</th><th>read and parse "
             "ms</th><th>build ms</th><th>BVH ms</th><th>Embree's BVH ms</th></tr>\n";
        for (const BenchLoad& l : run.loads)
            h << "<tr><td>" << esc(l.scene) << "</td><td>" << l.objects << "</td><td>"
              << fixed(l.parseMs, 1) << "</td><td>" << fixed(l.buildMs, 1) << "</td><td>"
              << fixed(l.bvhMs, 1) << "</td><td>" << fixed(l.embreeMs, 1) << "</td></tr>\n";
        h << "</table>\n";
    }
    h << "</section>\n";
    summary.benches.push_back(linkTo(json, base));
    return h.str();
}

const char* kStyle =
    "body{font-family:sans-serif;max-width:1600px;margin:1em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;font-size:0.85em;margin:0.5em 0 1.5em}"
    "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
    "td:first-child,td:nth-child(2),th{text-align:left}th{background:#f0f0f0}"
    "img{max-width:100%;border:1px solid #ddd}pre{background:#f6f6f6;padding:0.5em;"
    "overflow-x:auto}.note{color:#777}section{margin-bottom:2.5em}";

}  // namespace

ReportSummary writeReport(const std::string& dirName, const std::string& outName) {
    const fs::path dir(dirName);
    if (!fs::is_directory(dir)) throw Error("report: " + dirName + " is not a folder");
    const fs::path out = outName.empty() ? dir / "report.html" : fs::path(outName);
    const fs::path base = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    // DIR's files, then each sub-folder's, in name order.
    std::vector<fs::path> folders{dir}, files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_directory()) folders.push_back(e.path());
    std::sort(folders.begin() + 1, folders.end());
    for (const fs::path& f : folders) {
        std::vector<fs::path> here;
        for (const fs::directory_entry& e : fs::directory_iterator(f))
            if (e.is_regular_file() && e.path().extension() == ".json") here.push_back(e.path());
        std::sort(here.begin(), here.end());
        files.insert(files.end(), here.begin(), here.end());
    }
    ReportSummary summary;
    std::ostringstream sweeps, benches;
    for (const fs::path& f : files) {
        switch (kindOf(f)) {
            case Kind::Sweep:
                sweeps << sweepSection(f, base, summary);
                break;
            case Kind::Bench:
                benches << benchSection(f, base, summary);
                break;
            case Kind::None:
                break;
        }
    }
    if (summary.sweeps.empty() && summary.benches.empty())
        throw Error("report: " + dirName +
                    " holds no sweep.json and no bench JSON (paprsek sweep -o DIR, paprsek "
                    "bench --json DIR/bench.json)");
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<title>paprsek report: " << esc(dir.filename().string()) << "</title>\n<style>" << kStyle
      << "</style>\n</head>\n<body>\n<h1>paprsek report</h1>\n<p>" << summary.sweeps.size()
      << " sweep" << (summary.sweeps.size() == 1 ? "" : "s") << " and " << summary.benches.size()
      << " bench run" << (summary.benches.size() == 1 ? "" : "s") << " from <code>" << esc(dirName)
      << "</code>. Each section says the machine and the command that measured it; the plots "
         "are drawn again from the JSON beside them.</p>\n"
      << sweeps.str() << benches.str() << "</body>\n</html>\n";
    writeFileAtomic(out.string(), h.str());
    return summary;
}

}  // namespace paprsek
