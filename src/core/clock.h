// Wall-clock time for reports: milliseconds since a steady_clock instant.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace paprsek {

inline double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// A cheap counter for timing many short steps inside a frame (the grid's phases): the time-stamp
// counter on x86 (a few ns to read, where steady_clock takes ~20), nanoseconds elsewhere. Its
// rate is not known in advance: a report scales the counts by the frame's wall-clock time over
// the frame's count.
inline std::uint64_t cycleCount() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count());
#endif
}

// The median of a run's times (the upper middle of an even count; 0 for none): every median
// that paprsek reports (render --frames, bench, sweep, view, the mode choice).
inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace paprsek
