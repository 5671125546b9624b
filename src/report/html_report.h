// `paprsek report DIR`: one self-contained HTML page (no network: inline style, images beside
// it) from what the sweep and the bench wrote: their plots, redrawn from the JSON, their tables,
// the machine and the command lines that made them.
#pragma once

#include <string>
#include <vector>

namespace paprsek {

struct ReportSummary {
    std::vector<std::string> sweeps, benches;  // the JSON files read, relative to DIR
    std::vector<std::string> images;           // the images the page shows, relative to DIR
    std::vector<std::string> problems;         // plots that could not be drawn, one line each
};

// Reads DIR's sweep.json and bench JSON files (any *.json with "records") and those of its
// sub-folders, redraws their plots beside them, and writes the page to `out` (DIR/report.html
// when empty). Throws Error when DIR holds neither.
ReportSummary writeReport(const std::string& dir, const std::string& out);

}  // namespace paprsek
