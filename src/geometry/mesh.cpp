#include "geometry/mesh.h"

namespace paprsek {

void MeshData::finalize() {
    bounds = Aabb();
    for (const Vec3& p : positions) bounds.extend(p);
    std::vector<Aabb> boxes(triangleCount());
    for (size_t i = 0; i < boxes.size(); ++i)
        for (int k = 0; k < 3; ++k) boxes[i].extend(positions[indices[3 * i + size_t(k)]]);
    bvh = Bvh(boxes);
    // Planar texture coordinates use the two longest axes of the bounds.
    Vec3 e = bounds.extent();
    int minAxis = (e.x <= e.y && e.x <= e.z) ? 0 : (e.y <= e.z ? 1 : 2);
    uAxis = minAxis == 0 ? 1 : 0;
    vAxis = minAxis == 2 ? 1 : 2;
}

bool intersectTriangle(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Ray& ray,
                       const Interval& iv, float& t, float& b1, float& b2) {
    Vec3 e1 = p1 - p0, e2 = p2 - p0;
    Vec3 pv = glm::cross(ray.dir, e2);
    float det = glm::dot(e1, pv);
    if (det == 0.0f || !std::isfinite(det)) return false;
    float inv = 1.0f / det;
    Vec3 tv = ray.origin - p0;
    float u = glm::dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    Vec3 qv = glm::cross(tv, e1);
    float v = glm::dot(ray.dir, qv) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    float tt = glm::dot(e2, qv) * inv;
    if (!(tt > iv.tMin && tt < iv.tMax)) return false;
    t = tt;
    b1 = u;
    b2 = v;
    return true;
}

}  // namespace paprsek
