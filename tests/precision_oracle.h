// The double-precision oracle of the precision tests (render and GL): each pixel centre's ray
// in double from the same float camera, what it meets among spheres and planes, the object a
// pixel must show where that is decidable, and random scenes that the float formulation finds
// hard. docs/architecture.md ("How exact a hit is") gives the margin and where it comes from.
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.h"
#include "frame/frame_renderer.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"

namespace paprsek::test {

using DVec3 = glm::dvec3;

// The margin a float ray may be off the double one, at distance t from the camera and for an
// object of size r: 1e-4 of the object (its own float rounding, the sphere test's) and 1e-6 of
// the distance (the float ray's direction, rounded in the camera basis, the pixel position and
// the normalisation: a few units of 2^-24 each, times t).
inline double margin(double r, double t) {
    return 1e-4 * r + 1e-6 * t;
}

// The camera's pixel-centre ray in double, from the same float camera description.
struct DRay {
    DVec3 o, d;
};
// The ray through image point (px, py) in pixels.
inline DRay oracleRayThrough(const CameraDesc& c, int width, int height, double px, double py) {
    const DVec3 pos(c.position), look(c.lookAt), up0(c.up);
    const DVec3 f = glm::normalize(look - pos);
    const DVec3 r = glm::normalize(glm::cross(f, up0));
    const DVec3 u = glm::cross(r, f);
    const double t = std::tan(0.5 * double(c.fovY) * 3.14159265358979323846 / 180.0);
    const double aspect = double(width) / double(height);
    const double sx = (2.0 * px / width - 1.0) * t * aspect;
    const double sy = (1.0 - 2.0 * py / height) * t;
    return DRay{pos, glm::normalize(f + sx * r + sy * u)};
}
inline DRay oracleRay(const CameraDesc& c, int width, int height, int x, int y) {
    return oracleRayThrough(c, width, height, x + 0.5, y + 0.5);
}

// What the oracle says of one object along one ray.
struct Verdict {
    enum Kind { Miss, Hit, Unsure } kind = Miss;
    double t = 0.0;  // the hit's distance (Hit), or the nearest it could be (Unsure)
};

inline Verdict sphereVerdict(const Sphere& s, const DRay& ray) {
    const DVec3 oc = ray.o - DVec3(s.center);
    const double r = s.radius;
    const double b = glm::dot(oc, ray.d);
    const double f = glm::length(oc - b * ray.d);  // the ray's closest approach
    const double tClosest = -b;
    Verdict v;
    if (tClosest + r <= 0.0) return v;  // behind the camera
    const double m = margin(r, std::max(0.0, tClosest));
    if (glm::length(oc) <= r + m) return Verdict{Verdict::Unsure, 0.0};  // around the camera
    if (f > r + m) return v;
    const double h = std::sqrt(std::max(0.0, r * r - f * f));
    const double tNear = tClosest - h;
    if (f < r - m && tNear > 0.0) return Verdict{Verdict::Hit, tNear};
    return Verdict{Verdict::Unsure, std::max(0.0, tClosest - r)};
}

inline Verdict planeVerdict(const Plane& p, const DRay& ray) {
    const DVec3 n(p.normal);
    const double den = glm::dot(n, ray.d);
    const double t = (double(p.offset) - glm::dot(n, ray.o)) / den;
    if (!(t > 0.0) || !std::isfinite(t)) return Verdict{};
    // Grazing rays (under a milliradian) or far hits are too close to call.
    if (std::abs(den) < 1e-3 || t > 1e6) return Verdict{Verdict::Unsure, t};
    return Verdict{Verdict::Hit, t};
}

// Slabs in double of the box grown by g on every side (shrunk for g < 0).
inline bool boxSlabs(const Box& b, double g, const DRay& ray, double& tNear, double& tFar) {
    tNear = -INFINITY;
    tFar = INFINITY;
    for (int a = 0; a < 3; ++a) {
        const double lo = double(b.lo[a]) - g, hi = double(b.hi[a]) + g;
        if (!(hi > lo)) return false;  // shrunk away
        if (ray.d[a] == 0.0) {
            if (ray.o[a] < lo || ray.o[a] > hi) return false;
            continue;
        }
        double t0 = (lo - ray.o[a]) / ray.d[a], t1 = (hi - ray.o[a]) / ray.d[a];
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
    }
    return tNear <= tFar && tFar > 0.0;
}

// A box is surely hit where the ray crosses it shrunk by the margin, surely missed where it
// misses it grown by the margin.
inline Verdict boxVerdict(const Box& b, const DRay& ray) {
    const double size = 0.5 * glm::length(DVec3(b.hi) - DVec3(b.lo));
    const double reach = glm::length(0.5 * (DVec3(b.lo) + DVec3(b.hi)) - ray.o) + size;
    double tn = 0.0, tf = 0.0;
    if (!boxSlabs(b, margin(size, reach), ray, tn, tf)) return Verdict{};
    const double m = margin(size, std::max(0.0, tn));
    double sn = 0.0, sf = 0.0;
    if (!boxSlabs(b, 0.0, ray, sn, sf) || sn <= m || !boxSlabs(b, -m, ray, tn, tf))
        return Verdict{Verdict::Unsure, std::max(0.0, sn - m)};
    return Verdict{Verdict::Hit, sn};
}

// A mesh (world space) triangle by triangle in double: a sure hit where the ray crosses a
// triangle farther than the margin from each of its edges, a sure miss where it passes every
// triangle's plane outside one of its edges by the margin (or misses the plane).
inline Verdict meshVerdict(const MeshData& mesh, const DRay& ray) {
    Verdict best;
    double unsure = INFINITY;
    for (std::size_t k = 0; k < mesh.triangleCount(); ++k) {
        const DVec3 a(mesh.positions[mesh.indices[3 * k]]),
            b(mesh.positions[mesh.indices[3 * k + 1]]), c(mesh.positions[mesh.indices[3 * k + 2]]);
        const DVec3 n = glm::cross(b - a, c - a);
        const double area2 = glm::length(n);
        if (!(area2 > 0.0)) continue;
        const double den = glm::dot(n, ray.d);
        if (den == 0.0) continue;
        const double t = glm::dot(n, a - ray.o) / den;
        const DVec3 p = ray.o + t * ray.d;
        // Signed distances from p to the three edges, in the triangle's plane.
        double inside = INFINITY;
        const DVec3 v[3] = {a, b, c};
        for (int e = 0; e < 3; ++e) {
            const DVec3 p0 = v[e], p1 = v[(e + 1) % 3];
            const DVec3 edge = p1 - p0;
            inside = std::min(inside,
                              glm::dot(glm::cross(edge, p - p0), n) / (area2 * glm::length(edge)));
        }
        const double size =
            0.5 * std::max({glm::length(b - a), glm::length(c - a), glm::length(c - b)});
        const double m = margin(size, std::max(0.0, t));
        // Grazing crossings (under a milliradian) and crossings at the camera are unsure.
        const bool grazing = std::abs(den) < 1e-3 * area2;
        if (inside < -m || t < -m) continue;  // surely not this triangle
        if (inside > m && t > m && !grazing) {
            if (best.kind != Verdict::Hit || t < best.t) best = Verdict{Verdict::Hit, t};
        } else {
            unsure = std::min(unsure, std::max(0.0, t - m));
        }
    }
    if (unsure < INFINITY && (best.kind != Verdict::Hit || unsure <= best.t))
        return Verdict{Verdict::Unsure, unsure};
    return best;
}

struct Tally {
    std::size_t decided = 0, wrong = 0;
    std::array<std::size_t, 5> byKind{};  // decided pixels that show an object, by ShapeKind
    std::string first;                    // the first wrong pixel, described
};

// The object every decidable pixel must show: the nearest sure hit, when every other object is
// a sure miss or cannot come nearer than it by the margin. -1: undecidable; -2: background.
inline int expectedObject(const Scene& scene, const DRay& ray) {
    int best = -1;
    double bestT = INFINITY;
    std::vector<Verdict> vs(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Primitive& prim = scene.objects[i].prim;
        const Shape& shape = prim.shape;
        if (!prim.worldFromObject.isIdentity()) return -1;  // world-space shapes only
        if (const Sphere* s = std::get_if<Sphere>(&shape))
            vs[i] = sphereVerdict(*s, ray);
        else if (const Plane* p = std::get_if<Plane>(&shape))
            vs[i] = planeVerdict(*p, ray);
        else if (const Box* b = std::get_if<Box>(&shape))
            vs[i] = boxVerdict(*b, ray);
        else if (const Mesh* mesh = std::get_if<Mesh>(&shape))
            vs[i] = meshVerdict(*mesh->data, ray);
        else
            return -1;  // the oracle knows spheres, planes, axis-aligned boxes and meshes
        if (vs[i].kind == Verdict::Hit && vs[i].t < bestT) {
            bestT = vs[i].t;
            best = int(i);
        }
    }
    for (std::size_t i = 0; i < vs.size(); ++i) {
        if (int(i) == best || vs[i].kind == Verdict::Miss) continue;
        if (best < 0) return -1;  // an unsure object and nothing sure
        // Which is nearer is decidable when the other cannot come within 1e-5 of the distance
        // (a hundred times the float rounding of t).
        if (vs[i].t <= bestT * (1.0 + 1e-5)) return -1;
    }
    return best < 0 ? -2 : best;
}

// Compares the frame's IDs with the oracle's at every decidable pixel.
inline void tallyFrame(const Scene& scene, const FrameBuffers& b, int width, int height,
                       Tally& tally) {
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int want =
                expectedObject(scene, oracleRay(scene.cameraDesc, width, height, x, y));
            if (want == -1) continue;
            ++tally.decided;
            if (want >= 0)
                ++tally.byKind[std::size_t(shapeKind(scene.objects[size_t(want)].prim.shape))];
            const ObjectId expect = want == -2 ? kNoObject : objectIdFromIndex(std::uint32_t(want));
            const ObjectId got = b.ids[size_t(y) * size_t(width) + size_t(x)];
            if (got != expect) {
                if (tally.wrong++ == 0) {
                    std::ostringstream s;
                    s << "pixel " << x << "," << y << ": shows " << got << ", the oracle "
                      << expect;
                    tally.first = s.str();
                }
            }
        }
}

// A random scene of spheres (sometimes a ground plane, up to three boxes) that the float
// formulation finds hard: long lenses, distance/radius up to 10^4, sub-pixel spheres, far from the
// origin.
inline std::string randomScene(std::uint64_t seed) {
    Rng rng(seed);
    auto pick = [&](float lo, float hi) { return rng.uniform(lo, hi); };
    auto logPick = [&](float lo, float hi) { return std::exp(pick(std::log(lo), std::log(hi))); };
    const float scale = std::array<float, 4>{1e-3f, 1.0f, 1.0f, 1e3f}[rng.next() % 4];
    const float offset = std::array<float, 4>{0.0f, 0.0f, 1e4f, 1e5f}[rng.next() % 4] * scale;
    const float fov = rng.next() % 4 == 0 ? pick(10.0f, 60.0f) : logPick(0.1f, 2.0f);
    const float dist = logPick(5.0f, 5000.0f) * scale;
    const DVec3 eye(offset + pick(-1, 1) * scale, offset * 0.5f, offset * 0.25f);
    const DVec3 fwd = glm::normalize(DVec3(pick(-0.3f, 0.3f), pick(-0.3f, 0.3f), 1.0));
    const DVec3 look = eye + fwd * double(dist);
    // The view's half width at the look-at distance.
    const double half = double(dist) * std::tan(0.5 * double(fov) * 3.14159265358979 / 180.0);
    std::ostringstream s;
    s.precision(9);
    s << "{\"camera\": {\"position\": [" << eye.x << ", " << eye.y << ", " << eye.z
      << "], \"look_at\": [" << look.x << ", " << look.y << ", " << look.z << "], \"fov\": " << fov
      << "},\n \"lights\": [{\"position\": [" << eye.x << ", " << eye.y + 10.0 * half << ", "
      << eye.z << "]}],\n \"objects\": [";
    const int n = 10 + int(rng.next() % 40);
    for (int i = 0; i < n; ++i) {
        const double d = double(dist) * pick(0.5f, 1.5f);
        const double ratio = double(logPick(10.0f, 1e4f));
        const double r = d / ratio;
        const DVec3 c =
            eye + fwd * d +
            DVec3(pick(-1.2f, 1.2f), pick(-1.2f, 1.2f), 0.0) * half * (d / double(dist));
        s << (i ? ",\n  " : "") << "{\"type\": \"sphere\", \"center\": [" << c.x << ", " << c.y
          << ", " << c.z << "], \"radius\": " << r << "}";
    }
    if (rng.next() % 3 == 0)
        s << ",\n  {\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": " << eye.y - 0.8 * half
          << "}";
    // A few axis-aligned boxes of the spheres' sizes.
    const int boxes = int(rng.next() % 4);
    for (int i = 0; i < boxes; ++i) {
        const double d = double(dist) * pick(0.5f, 1.5f);
        const double e = d / double(logPick(5.0f, 300.0f));
        const DVec3 c =
            eye + fwd * d +
            DVec3(pick(-1.0f, 1.0f), pick(-1.0f, 1.0f), 0.0) * half * (d / double(dist));
        s << ",\n  {\"type\": \"box\", \"min\": [" << c.x - e << ", " << c.y - 0.5 * e << ", "
          << c.z - e << "], \"max\": [" << c.x + e << ", " << c.y + 0.5 * e << ", " << c.z + e
          << "]}";
    }
    // Sometimes an octahedron mesh (closed, every edge shared).
    if (rng.next() % 2 == 0) {
        const double d = double(dist) * pick(0.5f, 1.5f);
        const double e = d / double(logPick(5.0f, 300.0f));
        const DVec3 c =
            eye + fwd * d +
            DVec3(pick(-1.0f, 1.0f), pick(-1.0f, 1.0f), 0.0) * half * (d / double(dist));
        s << ",\n  {\"type\": \"mesh\", \"vertices\": [";
        const DVec3 corner[6] = {{e, 0, 0},  {-e, 0, 0}, {0, e, 0},
                                 {0, -e, 0}, {0, 0, e},  {0, 0, -e}};
        for (int i = 0; i < 6; ++i)
            s << (i ? ", " : "") << "[" << c.x + corner[i].x << ", " << c.y + corner[i].y << ", "
              << c.z + corner[i].z << "]";
        s << "], \"triangles\": [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], "
             "[3, 1, 5], [0, 3, 5]]}";
    }
    s << "]}";
    return s.str();
}

}  // namespace paprsek::test
