#include "geometry/tessellate.h"

#include <cstdio>
#include <map>
#include <mutex>

#include "core/error.h"

namespace paprsek {

std::size_t SphereTessellation::triangles() const {
    if (kind == Kind::Icosphere) return std::size_t(20) << (2 * level);
    return std::size_t(2) * std::size_t(slices) * std::size_t(stacks - 1);
}

std::string SphereTessellation::name() const {
    if (kind == Kind::Icosphere) return "ico" + std::to_string(level);
    return "uv:" + std::to_string(slices) + "x" + std::to_string(stacks);
}

SphereTessellation parseSphereTessellation(const std::string& text) {
    SphereTessellation t;
    int a = 0, b = 0;
    char x = 0, extra = 0;
    if (text.rfind("uv:", 0) == 0) {
        if (std::sscanf(text.c_str() + 3, "%d%c%d%c", &a, &x, &b, &extra) != 3 || x != 'x' ||
            a < 3 || b < 2 || a > 1024 || b > 1024)
            throw Error("tess: \"" + text +
                        "\" must be uv:SLICESxSTACKS (slices >= 3, stacks >= 2)");
        t.kind = SphereTessellation::Kind::UvSphere;
        t.slices = a;
        t.stacks = b;
        return t;
    }
    // An icosphere by its level (0..7) or by its triangles (20, 80, ... 327680: 20 * 4^level).
    if (std::sscanf(text.c_str(), "%d%c", &a, &extra) == 1) {
        for (int level = 0; level <= 7; ++level)
            if (a == level || a == 20 << (2 * level)) {
                t.level = level;
                return t;
            }
    }
    throw Error("tess: \"" + text +
                "\" must be an icosphere level 0..7 or its triangles (20, 80, ... 327680), or "
                "uv:SxT");
}

ProxyMesh icosphere(int level) {
    const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
    ProxyMesh m;
    m.positions = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (Vec3& p : m.positions) p = glm::normalize(p);
    // Counter-clockwise seen from outside.
    m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            std::uint32_t i = std::uint32_t(m.positions.size());
            m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            mid.emplace(key, i);
            return i;
        };
        std::vector<std::uint32_t> next;
        next.reserve(m.indices.size() * 4);
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
            std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(next);
    }
    return m;
}

ProxyMesh uvSphere(int slices, int stacks) {
    ProxyMesh m;
    // Poles are single vertices; rings 1..stacks-1 in between.
    m.positions.push_back({0, 1, 0});
    for (int i = 1; i < stacks; ++i) {
        float theta = kPi * float(i) / float(stacks);
        for (int j = 0; j < slices; ++j) {
            float phi = 2.0f * kPi * float(j) / float(slices);
            m.positions.push_back({std::sin(theta) * std::cos(phi), std::cos(theta),
                                   std::sin(theta) * std::sin(phi)});
        }
    }
    m.positions.push_back({0, -1, 0});
    auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * slices + (j % slices)); };
    std::uint32_t south = std::uint32_t(m.positions.size() - 1);
    for (int j = 0; j < slices; ++j)
        m.indices.insert(m.indices.end(), {0, ring(1, j + 1), ring(1, j)});
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            std::uint32_t a = ring(i, j), b = ring(i, j + 1), c = ring(i + 1, j),
                          d = ring(i + 1, j + 1);
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    for (int j = 0; j < slices; ++j)
        m.indices.insert(m.indices.end(), {south, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
    return m;
}

ProxyMesh sphereProxy(const SphereTessellation& t) {
    return t.kind == SphereTessellation::Kind::Icosphere ? icosphere(t.level)
                                                         : uvSphere(t.slices, t.stacks);
}

ProxyMesh unitCube() {
    ProxyMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(
            {(i & 1) ? 0.5f : -0.5f, (i & 2) ? 0.5f : -0.5f, (i & 4) ? 0.5f : -0.5f});
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

ProxyMesh planeFan() {
    constexpr int kSegments = 8, kFirst = -20, kLast = 40;
    ProxyMesh m;
    m.positions.push_back({0, 0, 0});
    for (int k = kFirst; k <= kLast; ++k) {
        float r = std::ldexp(1.0f, k);
        for (int j = 0; j < kSegments; ++j) {
            float phi = 2.0f * kPi * float(j) / float(kSegments);
            m.positions.push_back({r * std::cos(phi), 0.0f, r * std::sin(phi)});
        }
    }
    auto at = [&](int ring, int j) {
        return std::uint32_t(1 + ring * kSegments + (j % kSegments));
    };
    for (int j = 0; j < kSegments; ++j)
        m.indices.insert(m.indices.end(), {0, at(0, j + 1), at(0, j)});
    for (int ring = 0; ring < kLast - kFirst; ++ring)
        for (int j = 0; j < kSegments; ++j) {
            std::uint32_t a = at(ring, j), b = at(ring, j + 1), c = at(ring + 1, j),
                          d = at(ring + 1, j + 1);
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    return m;
}

float proxyInradius(const ProxyMesh& m) {
    float d = 1.0f;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
             c = m.positions[m.indices[t + 2]];
        Vec3 n = glm::cross(b - a, c - a);
        float len = glm::length(n);
        if (len > 0.0f) d = std::min(d, std::abs(glm::dot(n / len, a)));
    }
    return d;
}

float proxyInradius(const SphereTessellation& t) {
    static std::mutex mutex;
    static std::vector<std::pair<SphereTessellation, float>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, v] : cache)
        if (k == t) return v;
    float d = proxyInradius(sphereProxy(t));
    cache.emplace_back(t, d);
    return d;
}

}  // namespace paprsek
