#include "geometry/sphere.h"

#include <algorithm>

namespace paprsek {

void surfaceInObject(const Sphere& s, const Hit&, bool wantUv, ObjectSurface& out) {
    Vec3 n = (out.po - s.center) / s.radius;
    float len = glm::length(n);
    if (len > 0.0f) {
        n /= len;
        out.po = s.center + s.radius * n;
    }
    out.n = n;
    out.error = gammaBound(6) * (maxAbs(s.center) + s.radius);
    if (s.frame) {  // (then the transform is the identity: po is the world point)
        out.objectPoint = s.frame->pointToObject(out.po);
        out.framed = true;
    }
    if (wantUv) out.uv = sphereUv(s.frame ? textureFrameNormal(*s.frame, n) : n);
}

Aabb worldBounds(const Sphere& s, const Transform& xf) {
    return xf.boundsToWorld(Aabb{s.center - Vec3(s.radius), s.center + Vec3(s.radius)});
}

void placeShape(const Sphere& o, const Transform& world, Sphere& out, Transform& worldFromObject) {
    float s = 1.0f;
    if (world.isTranslateUniformScale(&s)) {
        // Exact: a translated, uniformly scaled sphere is a world-space sphere.
        out = Sphere{world.pointToWorld(o.center), o.radius * s};
    } else if (world.isSimilarity(&s)) {
        // Rotated too: a world-space sphere whose textures keep the rotation.
        out = Sphere{world.pointToWorld(o.center), o.radius * s,
                     std::make_shared<const Transform>(world)};
    } else {
        out = Sphere{o.center, o.radius};
        worldFromObject = world;
    }
}

Vec2 sphereUv(const Vec3& n) {
    return Vec2(0.5f + std::atan2(n.z, n.x) / (2.0f * kPi),
                std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi);
}

}  // namespace paprsek
