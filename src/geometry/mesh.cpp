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

namespace {

// Triangle `tri` of a mesh against a ray.
bool hitTriangle(const MeshData& m, std::uint32_t tri, const Ray& ray, const Interval& iv, float& t,
                 float& b1, float& b2) {
    const std::uint32_t* ix = &m.indices[3 * size_t(tri)];
    return intersectTriangle(m.positions[ix[0]], m.positions[ix[1]], m.positions[ix[2]], ray, iv, t,
                             b1, b2);
}

}  // namespace

bool intersectMesh(const MeshData& m, const Primitive* self, const Ray& ray, const Interval& iv,
                   Hit& hit, TestCounter& counter) {
    Interval range = iv;
    bool found = false;
    m.bvh.traverse(ray, range, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        if (hitTriangle(m, tri, ray, r, t, b1, b2)) {
            r.tMax = t;
            hit = Hit{t, self, tri, b1, b2, false};
            found = true;
        }
        return false;
    });
    return found;
}

bool occludedMesh(const MeshData& m, const Ray& ray, const Interval& iv, TestCounter& counter) {
    Interval range = iv;
    bool found = false;
    m.bvh.traverse(ray, range, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        found = hitTriangle(m, tri, ray, r, t, b1, b2);
        return found;
    });
    return found;
}

bool meshSpans(const MeshData& m, const Primitive* self, const Ray& ray, SpanList& out,
               TestCounter& counter) {
    // The nearest crossings from out.from on, kept sorted as the BVH finds them in any order;
    // `cut` is the nearest one that did not fit (the list is exact before it).
    constexpr int kMaxCrossings = 2 * kMaxSpans;
    Hit crossings[kMaxCrossings];
    int n = 0;
    float cut = kInfinity;
    // Before out.from only the last crossing matters: the ray is inside after it if it enters.
    float lastBefore = -kInfinity;
    bool insideAtFrom = false;
    auto entering = [&](std::uint32_t tri) {
        const std::uint32_t* ix = &m.indices[3 * size_t(tri)];
        const Vec3 ng = glm::cross(m.positions[ix[1]] - m.positions[ix[0]],
                                   m.positions[ix[2]] - m.positions[ix[0]]);
        return glm::dot(ng, ray.dir) < 0.0f;
    };
    Interval all{-kInfinity, kInfinity};
    m.bvh.traverse(ray, all, [&](std::uint32_t tri, Interval& r) {
        ++counter.tests;
        float t, b1, b2;
        if (!hitTriangle(m, tri, ray, r, t, b1, b2)) return false;
        if (t < out.from) {
            if (t > lastBefore) lastBefore = t, insideAtFrom = entering(tri);
            return false;
        }
        if (t >= cut) return false;
        const Hit h{t, self, tri, b1, b2, false};
        if (n == kMaxCrossings) {
            if (t >= crossings[n - 1].t) {
                cut = t;
                return false;
            }
            cut = crossings[--n].t;  // the farthest kept makes room
        }
        int i = n++;
        for (; i > 0 && crossings[i - 1].t > t; --i) crossings[i] = crossings[i - 1];
        crossings[i] = h;
        return false;
    });
    bool inside = insideAtFrom;
    Span current;
    current.enter = Hit{out.from, nullptr, 0, 0.0f, 0.0f, false};  // the window's start
    for (int i = 0; i < n; ++i) {
        const bool in = entering(crossings[i].triangle);
        if (in && !inside) {
            current.enter = crossings[i];
            inside = true;
        } else if (!in && inside) {
            current.exit = crossings[i];
            inside = false;
            out.push(current);
        }
    }
    if (cut < kInfinity) {
        // Inside where the kept crossings end: the span is open at the cut.
        if (inside) {
            current.exit = Hit{cut, nullptr, 0, 0.0f, 0.0f, false};
            out.push(current);
        }
        out.validTo = std::min(out.validTo, cut);
    }
    return out.complete();
}

void surfaceInObject(const Mesh& mesh, const Hit& hit, bool, ObjectSurface& out) {
    const MeshData& m = *mesh.data;
    const std::uint32_t* ix = &m.indices[3 * size_t(hit.triangle)];
    const float b0 = 1.0f - hit.b1 - hit.b2;
    const Vec3 &p0 = m.positions[ix[0]], &p1 = m.positions[ix[1]], &p2 = m.positions[ix[2]];
    out.ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    out.n = out.ng;
    out.po = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
    out.error = m.spawnError[hit.triangle];
    if (!m.normals.empty()) {
        const Vec3 sn =
            b0 * m.normals[ix[0]] + hit.b1 * m.normals[ix[1]] + hit.b2 * m.normals[ix[2]];
        const float len = glm::length(sn);
        if (len > 0.0f) out.n = sn / len;
    }
    if (!m.colors.empty())
        out.tint = b0 * m.colors[ix[0]] + hit.b1 * m.colors[ix[1]] + hit.b2 * m.colors[ix[2]];
    if (!m.uvs.empty()) {
        out.uv = b0 * m.uvs[ix[0]] + hit.b1 * m.uvs[ix[1]] + hit.b2 * m.uvs[ix[2]];
    } else {
        const Vec3 e = glm::max(m.bounds.extent(), Vec3(1e-20f));
        out.uv = Vec2((out.po[m.uAxis] - m.bounds.lo[m.uAxis]) / e[m.uAxis],
                      (out.po[m.vAxis] - m.bounds.lo[m.vAxis]) / e[m.vAxis]);
    }
}

}  // namespace paprsek
