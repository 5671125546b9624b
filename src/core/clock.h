// Wall-clock time for reports: milliseconds since a steady_clock instant.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace paprsek {

inline double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// The median of a run's times (the upper middle of an even count; 0 for none): every median
// that paprsek reports (render --frames, bench, sweep, view, the mode choice).
inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace paprsek
