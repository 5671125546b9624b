// Animation for the viewer (the thesis's animated scenes): the spheres of a scene move along
// small closed paths, each with its own phase, hopping over their resting places. Only spheres
// placed directly in world space move; everything else stays. The BVH is refitted per frame,
// not rebuilt (100,000 spheres: see docs/performance.md).
#pragma once

#include <vector>

#include "scene/scene.h"

namespace paprsek {

class SceneAnimation {
  public:
    explicit SceneAnimation(const Scene& base);
    // Moves the spheres of `scene` (a copy of the base scene) to time t, in seconds.
    void apply(double t, Scene& scene) const;
    std::size_t moving() const { return movers_.size(); }

  private:
    struct Mover {
        std::uint32_t object;
        Vec3 rest;
        float radius, phase;
    };
    std::vector<Mover> movers_;
};

}  // namespace paprsek
