// The shading oracle: each pixel's colour in double precision, independent of the code it checks.
// Only the built Scene is shared (what the loader made of the file: shapes, transforms,
// materials, lights); the oracle's rays, intersections (spans of every solid, CSG combined from
// them), normals, shadow tests and Phong terms are its own arithmetic. It judges a pixel only
// where the answer is stable: the same surface, leaf and lights seen by rays a twentieth of a
// pixel to either side, no second surface within 1e-5 of the distance, no light within a
// milliradian of the surface's horizon and no shadow ray ending within 1e-6 of a surface. Textures
// are off (plain material colours); reflection and refraction are not modelled, so the scenes it
// judges have neither.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "frame/frame_renderer.h"
#include "geometry/csg.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "precision_oracle.h"
#include "scene/scene.h"

namespace paprsek::test::shading {

using DMat3 = glm::dmat3;

using test::DRay;  // the precision oracle's camera ray, in double from the float camera

// A boundary of a solid along a ray: where, the outward unit normal there (world) and the leaf.
struct Event {
    double t = 0.0;
    DVec3 n{0.0};
    const Primitive* leaf = nullptr;
};
struct DSpan {
    Event in, out;
};

// Object space of a primitive, in double.
struct Frame {
    DMat3 inv{1.0}, invT{1.0};
    DVec3 offset{0.0};
    explicit Frame(const Transform& xf) {
        const DMat3 m(xf.linear());
        inv = glm::inverse(m);
        invT = glm::transpose(inv);
        offset = DVec3(xf.offset());
    }
    DRay toObject(const DRay& r) const { return DRay{inv * (r.o - offset), inv * r.d}; }
    DVec3 normalToWorld(const DVec3& n) const { return glm::normalize(invT * n); }
};

// The spans of a bounded solid along the whole line of the ray, sorted.
inline void solidSpans(const Primitive& prim, const DRay& ray, std::vector<DSpan>& out);

inline void sphereSpans(const Primitive& prim, const DRay& ray, std::vector<DSpan>& out) {
    const Sphere& s = shapeAs<Sphere>(prim.shape);
    const Frame f(prim.worldFromObject);
    const DRay r = f.toObject(ray);
    const DVec3 oc = r.o - DVec3(s.center);
    const double a = glm::dot(r.d, r.d), b = glm::dot(oc, r.d);
    const double rad = s.radius;
    const DVec3 closest = oc - (b / a) * r.d;
    const double disc = a * (rad * rad - glm::dot(closest, closest));
    if (!(disc > 0.0)) return;
    const double q = b > 0.0 ? -b - std::sqrt(disc) : -b + std::sqrt(disc);
    double t0 = (glm::dot(oc, oc) - rad * rad) / q, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    auto normal = [&](double t) {
        return f.normalToWorld((r.o + t * r.d - DVec3(s.center)) / rad);
    };
    out.push_back(DSpan{Event{t0, normal(t0), &prim}, Event{t1, normal(t1), &prim}});
}

inline void boxSpans(const Primitive& prim, const DRay& ray, std::vector<DSpan>& out) {
    const Box& b = shapeAs<Box>(prim.shape);
    const Frame f(prim.worldFromObject);
    const DRay r = f.toObject(ray);
    double tn = -INFINITY, tf = INFINITY;
    int an = -1, af = -1;
    for (int a = 0; a < 3; ++a) {
        if (r.d[a] == 0.0) {
            if (r.o[a] < b.lo[a] || r.o[a] > b.hi[a]) return;
            continue;
        }
        double t0 = (double(b.lo[a]) - r.o[a]) / r.d[a], t1 = (double(b.hi[a]) - r.o[a]) / r.d[a];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tn) tn = t0, an = a;
        if (t1 < tf) tf = t1, af = a;
    }
    if (!(tn < tf) || an < 0 || af < 0) return;
    DVec3 nn(0.0), nf(0.0);
    nn[an] = r.d[an] > 0.0 ? -1.0 : 1.0;
    nf[af] = r.d[af] > 0.0 ? 1.0 : -1.0;
    out.push_back(
        DSpan{Event{tn, f.normalToWorld(nn), &prim}, Event{tf, f.normalToWorld(nf), &prim}});
}

// A closed mesh: its crossings sorted, entering where the ray runs against the outward
// (counter-clockwise) normal.
inline void meshSpans(const Primitive& prim, const DRay& ray, std::vector<DSpan>& out) {
    const MeshData& m = *shapeAs<Mesh>(prim.shape).data;
    const DMat3 lin(prim.worldFromObject.linear());
    const DVec3 off(prim.worldFromObject.offset());
    std::vector<Event> crossings;
    for (std::size_t k = 0; k < m.triangleCount(); ++k) {
        const DVec3 a = lin * DVec3(m.positions[m.indices[3 * k]]) + off,
                    b = lin * DVec3(m.positions[m.indices[3 * k + 1]]) + off,
                    c = lin * DVec3(m.positions[m.indices[3 * k + 2]]) + off;
        const DVec3 n = glm::cross(b - a, c - a);
        const double den = glm::dot(n, ray.d);
        if (den == 0.0) continue;
        const double t = glm::dot(n, a - ray.o) / den;
        const DVec3 p = ray.o + t * ray.d;
        if (glm::dot(glm::cross(b - a, p - a), n) < 0.0 ||
            glm::dot(glm::cross(c - b, p - b), n) < 0.0 ||
            glm::dot(glm::cross(a - c, p - c), n) < 0.0)
            continue;
        crossings.push_back(Event{t, glm::normalize(n), &prim});
    }
    std::sort(crossings.begin(), crossings.end(),
              [](const Event& x, const Event& y) { return x.t < y.t; });
    bool inside = false;
    DSpan cur;
    for (const Event& e : crossings) {
        const bool entering = glm::dot(e.n, ray.d) < 0.0;
        if (entering && !inside) {
            cur.in = e;
            inside = true;
        } else if (!entering && inside) {
            cur.out = e;
            inside = false;
            out.push_back(cur);
        }
    }
}

// Boolean combination of two sorted span lists.
inline std::vector<DSpan> combine(CsgOp op, const std::vector<DSpan>& a,
                                  const std::vector<DSpan>& b) {
    // Every boundary, in order, with which operand it belongs to and whether it enters.
    struct Edge {
        Event e;
        int operand;
        bool enter;
    };
    std::vector<Edge> edges;
    for (const DSpan& s : a) edges.push_back({s.in, 0, true}), edges.push_back({s.out, 0, false});
    for (const DSpan& s : b) edges.push_back({s.in, 1, true}), edges.push_back({s.out, 1, false});
    std::stable_sort(edges.begin(), edges.end(),
                     [](const Edge& x, const Edge& y) { return x.e.t < y.e.t; });
    bool in[2] = {false, false};
    auto inside = [&] {
        switch (op) {
            case CsgOp::Union:
                return in[0] || in[1];
            case CsgOp::Intersection:
                return in[0] && in[1];
            case CsgOp::Difference:
                return in[0] && !in[1];
        }
        return false;
    };
    std::vector<DSpan> out;
    DSpan cur;
    bool was = false;
    for (const Edge& g : edges) {
        in[g.operand] = g.enter;
        const bool now = inside();
        if (now == was) continue;
        Event e = g.e;
        if (op == CsgOp::Difference && g.operand == 1) e.n = -e.n;  // B's surface bounds A - B
        if (now)
            cur.in = e;
        else
            cur.out = e, out.push_back(cur);
        was = now;
    }
    return out;
}

inline void solidSpans(const Primitive& prim, const DRay& ray, std::vector<DSpan>& out) {
    switch (shapeKind(prim.shape)) {
        case ShapeKind::Sphere:
            return sphereSpans(prim, ray, out);
        case ShapeKind::Box:
            return boxSpans(prim, ray, out);
        case ShapeKind::Mesh:
            return meshSpans(prim, ray, out);
        case ShapeKind::Csg: {
            const Csg& c = shapeAs<Csg>(prim.shape);
            std::vector<DSpan> a, b;
            solidSpans(*c.a, ray, a);
            solidSpans(*c.b, ray, b);
            const std::vector<DSpan> r = combine(c.op, a, b);
            out.insert(out.end(), r.begin(), r.end());
            return;
        }
        case ShapeKind::Plane:
            return;
    }
}

// Every surface the ray's line crosses for t > tMin, nearest first, with the object it belongs to.
struct Crossing {
    Event e;
    std::size_t object;
};
inline std::vector<Crossing> crossings(const Scene& scene, const DRay& ray, double tMin) {
    std::vector<Crossing> all;
    std::vector<DSpan> spans;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Primitive& prim = scene.objects[i].prim;
        if (shapeKind(prim.shape) == ShapeKind::Plane) {
            const Plane& pl = shapeAs<Plane>(prim.shape);
            const Frame f(prim.worldFromObject);
            const DRay r = f.toObject(ray);
            const DVec3 n(pl.normal);
            const double den = glm::dot(n, r.d);
            if (den == 0.0) continue;
            const double t = (double(pl.offset) - glm::dot(n, r.o)) / den;
            if (t > tMin) all.push_back({Event{t, f.normalToWorld(n), &prim}, i});
            continue;
        }
        spans.clear();
        solidSpans(prim, ray, spans);
        for (const DSpan& s : spans) {
            if (s.in.t > tMin) all.push_back({s.in, i});
            if (s.out.t > tMin) all.push_back({s.out, i});
        }
    }
    std::sort(all.begin(), all.end(),
              [](const Crossing& x, const Crossing& y) { return x.e.t < y.e.t; });
    return all;
}

// One ray's answer: the object and leaf it shows (object -1: background), the lights that light
// it, its colour, and whether any part of it was too close to call.
struct Shaded {
    long object = -1;
    const Primitive* leaf = nullptr;
    std::uint64_t lit = 0;
    DVec3 color{0.0};
    bool unsure = false;
};

inline double specularPow(double x, double s) {
    return std::pow(x, s);
}

inline Shaded shadeRay(const Scene& scene, const DRay& ray) {
    Shaded out;
    const std::vector<Crossing> hits = crossings(scene, ray, 0.0);
    if (hits.empty()) {
        out.color = DVec3(scene.background.r, scene.background.g, scene.background.b);
        return out;
    }
    const Crossing& h = hits[0];
    if (hits.size() > 1 && hits[1].e.t <= h.e.t * (1.0 + 1e-5) && hits[1].e.leaf != h.e.leaf)
        out.unsure = true;  // two surfaces at one distance
    out.object = long(h.object);
    out.leaf = h.e.leaf;
    const DVec3 p = ray.o + h.e.t * ray.d;
    DVec3 n = h.e.n;
    if (glm::dot(ray.d, n) >= 0.0) n = -n;                       // the side seen
    if (std::abs(glm::dot(ray.d, n)) < 1e-3) out.unsure = true;  // grazing
    const Material& mat = scene.materials[h.e.leaf->material];
    const DVec3 amb = DVec3(scene.ambient.r, scene.ambient.g, scene.ambient.b) *
                          DVec3(mat.ambient.r, mat.ambient.g, mat.ambient.b) +
                      DVec3(mat.emission.r, mat.emission.g, mat.emission.b);
    DVec3 color = amb;
    const double sceneSize = double(scene.scale) + glm::length(p);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const DVec3 toLight = DVec3(light.position) - p;
        const double dist = glm::length(toLight);
        const DVec3 l = toLight / dist;
        const double nDotL = glm::dot(n, l);
        if (std::abs(nDotL) < 1e-3) out.unsure = true;  // the light at the horizon
        if (nDotL <= 0.0) continue;
        const DRay shadow{p, l};
        bool blocked = false;
        for (const Crossing& c : crossings(scene, shadow, 1e-9 * sceneSize)) {
            if (c.e.t > dist * (1.0 + 1e-6)) break;
            if (c.e.t >= dist * (1.0 - 1e-6) || c.e.t < 1e-6 * sceneSize) {
                out.unsure = true;  // a surface at either end of the shadow ray
                continue;
            }
            blocked = true;
            break;
        }
        if (blocked) continue;
        out.lit |= std::uint64_t(1) << (i % 64);
        const DVec3 lc(light.color.r, light.color.g, light.color.b);
        color += DVec3(mat.diffuse.r, mat.diffuse.g, mat.diffuse.b) * lc * nDotL;
        const DVec3 r = -l - 2.0 * glm::dot(-l, n) * n;
        const double rDotV = glm::dot(r, -ray.d);
        if (rDotV > 0.0)
            color += DVec3(mat.specular.r, mat.specular.g, mat.specular.b) * lc *
                     specularPow(rDotV, double(mat.shininess));
    }
    out.color = color;
    return out;
}

// What the oracle says of a pixel: judged (stable) or not, and if judged its colour.
struct PixelVerdict {
    bool judged = false;
    Shaded centre;
};
inline PixelVerdict pixelVerdict(const Scene& scene, int width, int height, int x, int y) {
    const CameraDesc& c = scene.cameraDesc;
    PixelVerdict v;
    v.centre = shadeRay(scene, test::oracleRayThrough(c, width, height, x + 0.5, y + 0.5));
    if (v.centre.unsure) return v;
    constexpr double kJitter = 0.05;  // of a pixel
    const double offsets[4][2] = {{kJitter, 0}, {-kJitter, 0}, {0, kJitter}, {0, -kJitter}};
    for (const auto& o : offsets) {
        const Shaded s = shadeRay(
            scene, test::oracleRayThrough(c, width, height, x + 0.5 + o[0], y + 0.5 + o[1]));
        if (s.unsure || s.object != v.centre.object || s.leaf != v.centre.leaf ||
            s.lit != v.centre.lit)
            return v;
    }
    v.judged = true;
    return v;
}

// A frame against the oracle: pixels judged, of them those whose colour (each channel clamped
// to [0, 1]) is within `tolerance`, and the judged pixels by the kind of the leaf they show.
struct ShadingTally {
    std::size_t judged = 0, agree = 0, lit = 0, litAgree = 0, wrongObject = 0;
    std::size_t byKind[5] = {};
    std::size_t transformed = 0;  // judged pixels on a transformed leaf
    std::string first;            // the first pixel that disagrees
};
// With `ids` (the frame's object IDs) the object each judged pixel shows is compared as well.
inline void tallyShading(const Scene& scene, const Image& img, double tolerance, ShadingTally& t,
                         const std::vector<ObjectId>* ids = nullptr) {
    const int w = img.width(), h = img.height();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const PixelVerdict v = pixelVerdict(scene, w, h, x, y);
            if (!v.judged) continue;
            ++t.judged;
            if (v.centre.leaf) {
                ++t.byKind[std::size_t(shapeKind(v.centre.leaf->shape))];
                t.transformed += !v.centre.leaf->worldFromObject.isIdentity();
            }
            const Rgb& got = img.at(x, y);
            const double diff = std::max({std::abs(std::clamp(double(got.r), 0.0, 1.0) -
                                                   std::clamp(v.centre.color.r, 0.0, 1.0)),
                                          std::abs(std::clamp(double(got.g), 0.0, 1.0) -
                                                   std::clamp(v.centre.color.g, 0.0, 1.0)),
                                          std::abs(std::clamp(double(got.b), 0.0, 1.0) -
                                                   std::clamp(v.centre.color.b, 0.0, 1.0))});
            const ObjectId want =
                v.centre.object < 0 ? kNoObject : objectIdFromIndex(std::uint32_t(v.centre.object));
            const bool sameObject =
                !ids || (*ids)[std::size_t(y) * std::size_t(w) + std::size_t(x)] == want;
            t.wrongObject += !sameObject;
            const bool ok = diff <= tolerance && sameObject;
            t.agree += ok;
            if (v.centre.lit) {
                ++t.lit;
                t.litAgree += ok;
            }
            if (!ok && t.first.empty())
                t.first = "pixel " + std::to_string(x) + "," + std::to_string(y) + ": off by " +
                          std::to_string(diff) + " (object " + std::to_string(v.centre.object) +
                          ", lights " + std::to_string(v.centre.lit) + ")";
        }
}

}  // namespace paprsek::test::shading
