#include "core/image_compare.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace paprsek {

ImageDiff compareImages(const Rgba8Image& a, const Rgba8Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("compare: sizes differ (" + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + " against " + std::to_string(b.width) + "x" +
                    std::to_string(b.height) + ")");
    ImageDiff d;
    d.pixels = size_t(a.width) * size_t(a.height);
    double sumAbs = 0.0, sumSq = 0.0;
    for (size_t i = 0; i < d.pixels; ++i) {
        bool differs = false;
        for (int c = 0; c < 3; ++c) {
            int diff = std::abs(int(a.bytes[4 * i + size_t(c)]) - int(b.bytes[4 * i + size_t(c)]));
            if (diff) differs = true;
            sumAbs += diff;
            sumSq += double(diff) * diff;
            d.maxAbs = std::max(d.maxAbs, diff);
        }
        if (differs) ++d.differingPixels;
    }
    double n = 3.0 * double(std::max<size_t>(d.pixels, 1));
    d.meanAbs = sumAbs / n;
    double mse = sumSq / n;
    d.psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
    return d;
}

}  // namespace paprsek
