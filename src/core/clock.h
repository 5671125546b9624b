// Wall-clock time for reports: milliseconds since a steady_clock instant.
#pragma once

#include <chrono>

namespace paprsek {

inline double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace paprsek
