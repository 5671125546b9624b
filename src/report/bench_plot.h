// The bench as a picture: per scene, frames per second of each configuration as bars with the
// peer's (Embree) beside paprsek's, the ray kernels' Mrays/s the same way, and the thesis's
// optimisation rows over light counts as lines (graph 4.2); error bars are each row's fastest
// and slowest frame.
#pragma once

#include <string>

#include "report/bench_data.h"

namespace paprsek {

// Draws `png` through gnuplot (its script beside it, the same name with .gp). Returns "" or why
// not.
std::string writeBenchPlot(const std::string& png, const BenchRun& run);

}  // namespace paprsek
