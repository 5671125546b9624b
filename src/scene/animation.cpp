#include "scene/animation.h"

#include <cmath>

namespace paprsek {

SceneAnimation::SceneAnimation(const Scene& base) {
    for (std::uint32_t i = 0; i < base.objects.size(); ++i) {
        const Sphere* s = worldForm(base.objects[i].prim).sphere;
        if (!s || s->frame) continue;
        // A fixed, well-spread phase per object (the golden angle).
        movers_.push_back(Mover{i, s->center, s->radius, 2.39996323f * float(i)});
    }
}

void SceneAnimation::apply(double t, Scene& scene) const {
    for (const Mover& m : movers_) {
        Primitive& p = scene.objects[m.object].prim;
        const float a = float(1.3 * t) + m.phase;
        // A circle of half a radius around the resting place, hopping up to 0.8 radii.
        const Vec3 offset = m.radius * Vec3(0.5f * (std::cos(a) - 1.0f),
                                            0.8f * std::abs(std::sin(a)), 0.5f * std::sin(a));
        std::get<Sphere>(p.shape).center = m.rest + offset;
        p.bounds = shapeBounds(p.shape, p.worldFromObject);
    }
    // The spheres stay within a radius of where the tree was built: refitting keeps its
    // quality (docs/performance.md, "a million objects": refit against rebuild).
    refitAcceleration(scene);
}

}  // namespace paprsek
