// The sweep's pictures: sweep.png (four panels, one question each) and contact-sheet.png (each
// level's frame with its wrong-ID pixels in magenta, the thesis's figure 3.9 generalised).
#pragma once

#include <string>
#include <vector>

#include "report/sweep_data.h"

namespace paprsek {

// DIR/sweep.png through gnuplot (its script beside it as sweep.gp). Returns "" or why not.
std::string writeSweepPlot(const std::string& dir, const SweepInfo& info,
                           const std::vector<SweepRow>& rows);

// DIR/contact-sheet.png from the DIR/wrong-ids-LEVEL.png images the sweep wrote: a row per
// family, each level's frame scaled down (a pixel stays magenta if any it covers is), its level
// and wrong-ID count under it. Returns how many frames it holds (0: no file written).
int writeContactSheet(const std::string& dir, const SweepInfo& info,
                      const std::vector<SweepRow>& rows);

}  // namespace paprsek
