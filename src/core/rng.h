// A small, fully specified random generator (SplitMix64). The scene generators and the procedural
// textures need the same numbers on every machine, which <random>'s distributions do not promise.
#pragma once

#include <cstdint>

namespace paprsek {

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    // Uniform in [0, 1).
    float uniform() { return float(next() >> 40) * (1.0f / 16777216.0f); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

  private:
    std::uint64_t state_;
};

}  // namespace paprsek
