// Image comparison: the measure behind `render --compare`, the render tests and later the
// quality columns of the benchmarks. Works on 8-bit images, the bytes that users see.
#pragma once

#include <cstddef>

#include "core/image.h"

namespace paprsek {

struct ImageDiff {
    std::size_t pixels = 0;
    std::size_t differingPixels = 0;  // any channel differs
    double meanAbs = 0.0;             // mean absolute difference per channel, 0..255
    int maxAbs = 0;                   // largest channel difference, 0..255
    double psnr = 0.0;                // dB; infinite for identical images
};

// Compares RGB channels; throws Error("compare: ...") when the sizes differ.
ImageDiff compareImages(const Rgba8Image& a, const Rgba8Image& b);

}  // namespace paprsek
