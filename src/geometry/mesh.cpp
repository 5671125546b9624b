#include "geometry/mesh.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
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
    const std::vector<std::uint32_t>& order = bvh.indices();
    for (int a = 0; a < 3; ++a)
        for (std::vector<float>* v : {&leaf.p0[a], &leaf.e1[a], &leaf.e2[a]})
            v->assign(order.size() + kLeafPad, 0.0f);
    for (std::size_t s = 0; s < order.size(); ++s) {
        const std::uint32_t* ix = &indices[3 * std::size_t(order[s])];
        const Vec3 &p0 = positions[ix[0]], e1 = positions[ix[1]] - p0, e2 = positions[ix[2]] - p0;
        for (int a = 0; a < 3; ++a) {
            leaf.p0[a][s] = p0[a];
            leaf.e1[a][s] = e1[a];
            leaf.e2[a][s] = e2[a];
        }
    }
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

std::uint32_t hitTriangleSlots(const MeshData& m, std::uint32_t first, std::uint32_t n,
                               const Ray& ray, const Interval& iv, float t[4], float b1[4],
                               float b2[4]) {
#if defined(__SSE2__)
    const MeshData::LeafTriangles& L = m.leaf;
    // intersectTriangle's operations lane by lane: glm's cross (x.y y.z - y.y x.z, ...) and dot
    // ((x + y) + z), no fused multiply-add, its tests as ordered comparisons (NaN fails them as
    // it fails the scalar ones).
    auto load = [&](const std::vector<float>& v) { return _mm_loadu_ps(v.data() + first); };
    const __m128 p0x = load(L.p0[0]), p0y = load(L.p0[1]), p0z = load(L.p0[2]);
    const __m128 e1x = load(L.e1[0]), e1y = load(L.e1[1]), e1z = load(L.e1[2]);
    const __m128 e2x = load(L.e2[0]), e2y = load(L.e2[1]), e2z = load(L.e2[2]);
    const __m128 dx = _mm_set1_ps(ray.dir.x), dy = _mm_set1_ps(ray.dir.y),
                 dz = _mm_set1_ps(ray.dir.z);
    const auto mul = [](__m128 a, __m128 b) { return _mm_mul_ps(a, b); };
    const auto sub = [](__m128 a, __m128 b) { return _mm_sub_ps(a, b); };
    const auto dot = [&](__m128 ax, __m128 ay, __m128 az, __m128 bx, __m128 by, __m128 bz) {
        return _mm_add_ps(_mm_add_ps(mul(ax, bx), mul(ay, by)), mul(az, bz));
    };
    // pv = cross(d, e2)
    const __m128 pvx = sub(mul(dy, e2z), mul(e2y, dz));
    const __m128 pvy = sub(mul(dz, e2x), mul(e2z, dx));
    const __m128 pvz = sub(mul(dx, e2y), mul(e2x, dy));
    const __m128 det = dot(e1x, e1y, e1z, pvx, pvy, pvz);
    const __m128 absDet = _mm_andnot_ps(_mm_set1_ps(-0.0f), det);
    __m128 ok = _mm_and_ps(_mm_cmpneq_ps(det, _mm_setzero_ps()),
                           _mm_cmplt_ps(absDet, _mm_set1_ps(kInfinity)));
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), det);
    // tv = origin - p0
    const __m128 tvx = sub(_mm_set1_ps(ray.origin.x), p0x),
                 tvy = sub(_mm_set1_ps(ray.origin.y), p0y),
                 tvz = sub(_mm_set1_ps(ray.origin.z), p0z);
    const __m128 u = mul(dot(tvx, tvy, tvz, pvx, pvy, pvz), inv);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    ok = _mm_andnot_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmpgt_ps(u, one)), ok);
    // qv = cross(tv, e1)
    const __m128 qvx = sub(mul(tvy, e1z), mul(e1y, tvz));
    const __m128 qvy = sub(mul(tvz, e1x), mul(e1z, tvx));
    const __m128 qvz = sub(mul(tvx, e1y), mul(e1x, tvy));
    const __m128 v = mul(dot(dx, dy, dz, qvx, qvy, qvz), inv);
    ok = _mm_andnot_ps(_mm_or_ps(_mm_cmplt_ps(v, zero), _mm_cmpgt_ps(_mm_add_ps(u, v), one)), ok);
    const __m128 tt = mul(dot(e2x, e2y, e2z, qvx, qvy, qvz), inv);
    ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpgt_ps(tt, _mm_set1_ps(iv.tMin)),
                                   _mm_cmplt_ps(tt, _mm_set1_ps(iv.tMax))));
    _mm_storeu_ps(t, tt);
    _mm_storeu_ps(b1, u);
    _mm_storeu_ps(b2, v);
    return std::uint32_t(_mm_movemask_ps(ok)) & ((1u << n) - 1u);
#else
    std::uint32_t mask = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t* ix = &m.indices[3 * std::size_t(m.bvh.indices()[first + i])];
        if (intersectTriangle(m.positions[ix[0]], m.positions[ix[1]], m.positions[ix[2]], ray, iv,
                              t[i], b1[i], b2[i]))
            mask |= 1u << i;
    }
    return mask;
#endif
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

// A leaf's slots, four at a time (a leaf holds up to Bvh::kMaxLeafSize, more only at the
// BVH's depth limit): visit(slot, t, b1, b2) for each hit in slot order, tested against r as
// it stands before the group (the caller's closest-hit rule decides among them); true from
// visit stops.
template <class Visit>
bool leafHits(const MeshData& m, std::uint32_t first, std::uint32_t count, const Ray& ray,
              Interval& r, TestCounter& counter, Visit&& visit) {
    for (std::uint32_t g = 0; g < count; g += 4) {
        const std::uint32_t n = std::min<std::uint32_t>(4, count - g);
        counter.tests += n;
        float t[4], b1[4], b2[4];
        for (std::uint32_t mask = hitTriangleSlots(m, first + g, n, ray, r, t, b1, b2); mask;
             mask &= mask - 1) {
            const int i = __builtin_ctz(mask);
            if (visit(first + g + std::uint32_t(i), t[i], b1[i], b2[i])) return true;
        }
    }
    return false;
}

void closestInMesh(const MeshData& m, std::uint32_t root, const Ray& ray, const Interval& iv,
                   MeshClosest& c, TestCounter& counter) {
    Interval boxes{iv.tMin, c.boxMax};
    Interval test{iv.tMin, c.testMax};
    m.bvh.traverseLeavesFrom(
        root, ray, boxes, [&](std::uint32_t first, std::uint32_t count, Interval& r, float enter) {
            return leafHits(m, first, count, ray, test, counter,
                            [&](std::uint32_t slot, float t, float b1, float b2) {
                                // (A hit before the leaf's box, beyond kMeshBoxSlack, is not
                                // taken: every box around a hit taken is entered within it.)
                                if (t * kMeshBoxSlack < enter) return false;
                                if (!(t < c.t || (t == c.t && slot < c.slot))) return false;
                                c.t = t;
                                c.b1 = b1;
                                c.b2 = b2;
                                c.slot = slot;
                                c.testMax = test.tMax = nextUp(t);
                                c.boxMax = r.tMax = std::min(iv.tMax, t * kMeshBoxSlack);
                                return false;
                            });
        });
}

bool occludedInMesh(const MeshData& m, std::uint32_t root, const Ray& ray, const Interval& iv,
                    TestCounter& counter) {
    Interval range = iv;
    bool found = false;
    m.bvh.traverseLeavesFrom(
        root, ray, range, [&](std::uint32_t first, std::uint32_t count, Interval& r, float enter) {
            found = leafHits(
                m, first, count, ray, r, counter,
                [&](std::uint32_t, float t, float, float) { return !(t * kMeshBoxSlack < enter); });
            return found;
        });
    return found;
}

bool intersectMesh(const MeshData& m, const Primitive* self, const Ray& ray, const Interval& iv,
                   Hit& hit, TestCounter& counter) {
    MeshClosest c;
    c.testMax = c.boxMax = iv.tMax;
    closestInMesh(m, 0, ray, iv, c, counter);
    if (c.slot == MeshClosest::kNone) return false;
    hit = Hit{c.t, self, m.bvh.indices()[c.slot], c.b1, c.b2, false};
    return true;
}

bool occludedMesh(const MeshData& m, const Ray& ray, const Interval& iv, TestCounter& counter) {
    return occludedInMesh(m, 0, ray, iv, counter);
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
