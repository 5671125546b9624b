#include "geometry/box.h"

#include <cmath>

namespace paprsek {

void surfaceInObject(const Box& b, const Hit&, bool, ObjectSurface& out) {
    const Vec3 c = 0.5f * (b.lo + b.hi), h = 0.5f * (b.hi - b.lo);
    const Vec3 q = (out.po - c) / h;  // in [-1, 1]^3
    int axis = 0;
    if (std::abs(q.y) > std::abs(q[axis])) axis = 1;
    if (std::abs(q.z) > std::abs(q[axis])) axis = 2;
    Vec3 n(0.0f);
    n[axis] = q[axis] >= 0.0f ? 1.0f : -1.0f;
    out.n = n;
    out.po[axis] = q[axis] >= 0.0f ? b.hi[axis] : b.lo[axis];
    const int ua = axis == 0 ? 2 : 0, va = axis == 1 ? 2 : 1;
    out.uv = Vec2(0.5f + 0.5f * q[ua], 0.5f - 0.5f * q[va]);
}

void placeShape(const Box& o, const Transform& world, Box& out, Transform& worldFromObject) {
    const Mat3& m = world.linear();
    const bool diagonal = m[0][1] == 0 && m[0][2] == 0 && m[1][0] == 0 && m[1][2] == 0 &&
                          m[2][0] == 0 && m[2][1] == 0 && m[0][0] > 0 && m[1][1] > 0 && m[2][2] > 0;
    if (diagonal) {
        out = Box{world.pointToWorld(o.lo), world.pointToWorld(o.hi)};
    } else {
        out = o;
        worldFromObject = world;
    }
}

}  // namespace paprsek
