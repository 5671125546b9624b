// The running mean of a progressive refinement's frames (FrameRenderer::renderSample): the
// viewer adds one while the camera rests and shows the mean, reset on any change. Sums are kept
// per pixel in float: at the 4,096 samples the viewer allows, a sum of colours up to a few units
// keeps 2^-12 of its value, far below one 8-bit level of the mean.
#pragma once

#include <cstddef>
#include <vector>

#include "core/image.h"

namespace paprsek {

class SampleAccumulator {
  public:
    // Starts afresh at this size (allocates only when the size changes).
    void reset(int width, int height) {
        if (width != mean_.width() || height != mean_.height()) mean_ = Image(width, height);
        sum_.assign(std::size_t(width) * std::size_t(height), Rgb(0.0f));
        count_ = 0;
    }
    // Lets the samples go, keeping the buffers (the next add() starts a new mean after reset()).
    void clear() { count_ = 0; }
    void add(const Image& frame) {
        const std::vector<Rgb>& c = frame.pixels();
        for (std::size_t i = 0; i < sum_.size() && i < c.size(); ++i) sum_[i] += c[i];
        ++count_;
    }
    int count() const { return count_; }
    // The mean of the frames added since the last reset.
    const Image& mean() {
        const float inv = count_ > 0 ? 1.0f / float(count_) : 0.0f;
        std::vector<Rgb>& m = mean_.pixels();
        for (std::size_t i = 0; i < sum_.size(); ++i) m[i] = sum_[i] * inv;
        return mean_;
    }

  private:
    std::vector<Rgb> sum_;
    Image mean_;
    int count_ = 0;
};

}  // namespace paprsek
