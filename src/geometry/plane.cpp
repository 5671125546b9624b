#include "geometry/plane.h"

#include <cmath>

namespace paprsek {

void surfaceInObject(const Plane& pl, const Hit&, bool, ObjectSurface& out) {
    out.n = pl.normal;
    const float dist = glm::dot(pl.normal, out.po) - pl.offset;
    out.error = gammaBound(8) * (3.0f * maxAbs(out.po) + std::abs(pl.offset));
    out.po = out.po - dist * pl.normal;
    out.uv = Vec2(glm::dot(out.po, pl.uAxis), glm::dot(out.po, pl.vAxis)) / pl.uvScale;
}

void placeShape(const Plane& o, const Transform& world, Plane& pl, Transform&) {
    const Vec3 n = world.normalToWorld(o.normal);
    const Vec3 onPlane = world.pointToWorld(o.normal * o.offset);
    pl.normal = n;
    pl.offset = glm::dot(n, onPlane);
    const Vec3 helper = std::abs(n.y) < 0.9f ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    pl.uAxis = glm::normalize(glm::cross(helper, n));
    pl.vAxis = glm::cross(n, pl.uAxis);
    pl.uvScale = o.uvScale;
}

}  // namespace paprsek
