#include "geometry/mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace paprsek {

void MeshData::finalize() {
    bounds = Aabb();
    for (const Vec3& p : positions) bounds.extend(p);
    std::vector<Aabb> boxes(triangleCount());
    for (size_t i = 0; i < boxes.size(); ++i)
        for (int k = 0; k < 3; ++k) boxes[i].extend(positions[indices[3 * i + size_t(k)]]);
    bvh = Bvh(boxes);
    spawnError.resize(triangleCount());
    for (size_t i = 0; i < spawnError.size(); ++i) {
        const Vec3 &a = positions[indices[3 * i]], &b = positions[indices[3 * i + 1]],
                   &c = positions[indices[3 * i + 2]];
        float edges[3] = {glm::length(b - a), glm::length(c - b), glm::length(a - c)};
        std::sort(edges, edges + 3);
        const float area2 = glm::length(glm::cross(b - a, c - a));
        // The smallest angle is opposite the shortest edge, between the two longer ones.
        spawnError[i] = area2 > 0.0f ? gammaBound(7) * std::max({maxAbs(a), maxAbs(b), maxAbs(c)}) +
                                           gammaBound(8) * edges[2] * (edges[1] * edges[2] / area2)
                                     : 0.0f;
    }
    // Planar texture coordinates use the two longest axes of the bounds.
    Vec3 e = bounds.extent();
    int minAxis = (e.x <= e.y && e.x <= e.z) ? 0 : (e.y <= e.z ? 1 : 2);
    uAxis = minAxis == 0 ? 1 : 0;
    vAxis = minAxis == 2 ? 1 : 2;
}

void orientToNormals(MeshData& m) {
    if (m.normals.size() != m.positions.size()) return;
    auto usable = [](const Vec3& n) {
        const float l = glm::length(n);
        return l > 0.0f && std::isfinite(l);
    };
    std::vector<bool> bad(m.normals.size(), false);
    bool anyBad = false;
    for (std::size_t v = 0; v < m.normals.size(); ++v)
        if (!usable(m.normals[v])) {
            bad[v] = anyBad = true;
            m.normals[v] = Vec3(0.0f);  // summed from its faces below
        }
    const std::size_t n = m.triangleCount();
    if (anyBad) {
        for (std::size_t t = 0; t < n; ++t) {
            const std::uint32_t* ix = &m.indices[3 * t];
            const Vec3 face = glm::cross(m.positions[ix[1]] - m.positions[ix[0]],
                                         m.positions[ix[2]] - m.positions[ix[0]]);
            if (!usable(face)) continue;
            for (int k = 0; k < 3; ++k)
                if (bad[ix[k]]) m.normals[ix[k]] += face;
        }
        // Used by no triangle of any area: never shaded; any unit vector will do.
        for (std::size_t v = 0; v < m.normals.size(); ++v)
            if (bad[v] && !usable(m.normals[v])) m.normals[v] = Vec3(0.0f, 0.0f, 1.0f);
    }
    for (std::size_t t = 0; t < n; ++t) {
        std::uint32_t* ix = &m.indices[3 * t];
        const Vec3 face = glm::cross(m.positions[ix[1]] - m.positions[ix[0]],
                                     m.positions[ix[2]] - m.positions[ix[0]]);
        const Vec3 mean = glm::normalize(m.normals[ix[0]]) + glm::normalize(m.normals[ix[1]]) +
                          glm::normalize(m.normals[ix[2]]);
        if (glm::dot(face, mean) < 0.0f) std::swap(ix[1], ix[2]);
    }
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
