#include "frame/proxy_plan.h"

namespace paprsek {

namespace {

Mat4 toMat4(const Transform& t) {
    Mat4 m(1.0f);
    for (int c = 0; c < 3; ++c) m[c] = glm::vec4(t.linear()[c], 0.0f);
    m[3] = glm::vec4(t.offset(), 1.0f);
    return m;
}

Mat4 translateScale(const Vec3& t, const Vec3& s) {
    Mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

float maxAxisScale(const Mat3& m) {
    return std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
}

constexpr float kHugeErrorPx = 1.0e6f;

std::size_t planeFanTriangles() {
    static const std::size_t n = planeFan().triangleCount();
    return n;
}

class Planner {
  public:
    Planner(const Scene& scene, const Camera& camera, const TessOptions& options, ProxyPlan& plan)
        : scene_(scene),
          camera_(camera),
          options_(options),
          plan_(plan),
          focal_(0.5f * float(camera.height) / camera.tanHalfFovY) {}

    // Planning only (the errors, no parts), or drawing too.
    bool dry = false;

    float add(const Primitive& p, ObjectId id) {
        switch (shapeKind(p.shape)) {
            case ShapeKind::Sphere:
                return addSphere(p, shapeAs<Sphere>(p.shape), id);
            case ShapeKind::Plane: {
                const Plane& pl = shapeAs<Plane>(p.shape);
                Vec3 centre = camera_.position -
                              (glm::dot(pl.normal, camera_.position) - pl.offset) * pl.normal;
                // The fan's unit is the scene's size; its rings reach 2^40 of them.
                float s = std::max(scene_.scale, glm::length(camera_.position - centre));
                Mat4 m(1.0f);
                m[0] = glm::vec4(pl.uAxis * s, 0.0f);
                m[1] = glm::vec4(pl.normal, 0.0f);
                m[2] = glm::vec4(pl.vAxis * s, 0.0f);
                m[3] = glm::vec4(centre, 1.0f);
                push(ProxyPart::Kind::Plane, m, id, planeFanTriangles());
                return 0.0f;
            }
            case ShapeKind::Box: {
                const Box& b = shapeAs<Box>(p.shape);
                push(ProxyPart::Kind::Cube,
                     toMat4(p.worldFromObject) * translateScale(0.5f * (b.lo + b.hi), b.hi - b.lo),
                     id, 12);
                return 0.0f;
            }
            case ShapeKind::Mesh: {
                const MeshData& m = *shapeAs<Mesh>(p.shape).data;
                ProxyPart part;
                part.kind = ProxyPart::Kind::Mesh;
                part.mesh = &m;
                part.id = id;
                keep(part, m.triangleCount());
                return 0.0f;
            }
            case ShapeKind::Csg: {
                // A union is covered by all its children; an intersection or difference lies
                // inside its first child, whose proxy stands for it.
                const Csg& c = shapeAs<Csg>(p.shape);
                float e = add(*c.a, id);
                if (c.op == CsgOp::Union) e = std::max(e, add(*c.b, id));
                return e;
            }
        }
        return 0.0f;
    }

  private:
    void keep(const ProxyPart& part, std::size_t triangles) {
        if (dry) return;
        plan_.parts.push_back(part);
        plan_.triangles += triangles;
    }

    float errorPx(const SphereTessellation& t, float radius, float distance) const {
        float d = proxyInradius(t);
        float gap = options_.fit == ProxyFit::Inscribed ? 1.0f - d : 1.0f / d - 1.0f;
        return distance > 0.0f ? gap * radius * focal_ / distance : kHugeErrorPx;
    }

    float addSphere(const Primitive& p, const Sphere& s, ObjectId id) {
        // (The identity's scale is 1 and its point the point itself, exactly.)
        const bool identity = p.worldFromObject.isIdentity();
        float radius = identity ? s.radius : s.radius * maxAxisScale(p.worldFromObject.linear());
        Vec3 centre = identity ? s.center : p.worldFromObject.pointToWorld(s.center);
        // The silhouette is at least this far away: a conservative distance for the error.
        float distance = glm::length(centre - camera_.position) - radius;
        if (options_.impostors && identity && distance > 0.02f * radius + 4.0f * plan_.nearPlane) {
            // Exact silhouette: no error beyond the rasterizer's, which the band's extra pixel
            // covers. Well clear of the camera, so that the quad is in front of the near plane.
            if (dry) return 0.0f;
            Mat4 m(0.0f);
            m[0][0] = s.radius;
            m[3] = glm::vec4(s.center, 1.0f);
            push(ProxyPart::Kind::Impostor, m, id, 2);
            return 0.0f;
        }
        SphereTessellation t = options_.sphere;
        if (options_.errorPx > 0.0f) {
            t = SphereTessellation{};
            for (t.level = 0; t.level < 7; ++t.level)
                if (errorPx(t, radius, distance) <= options_.errorPx) break;
        }
        float err = errorPx(t, radius, distance);
        Mat4 m = toMat4(p.worldFromObject) * translateScale(s.center, Vec3(s.radius));
        if (options_.fit == ProxyFit::Circumscribed)
            m = m * translateScale(Vec3(0.0f), Vec3(1.0f / proxyInradius(t)));
        ProxyPart part;
        part.kind = ProxyPart::Kind::Sphere;
        part.tess = t;
        part.worldFromProxy = m;
        part.id = id;
        keep(part, t.triangles());
        // A circumscribed proxy covers every pixel of its sphere: it can only add pixels, which
        // the exact test then rejects.
        return options_.fit == ProxyFit::Inscribed ? err : 0.0f;
    }

    void push(ProxyPart::Kind kind, const Mat4& m, ObjectId id, std::size_t triangles) {
        ProxyPart part;
        part.kind = kind;
        part.worldFromProxy = m;
        part.id = id;
        keep(part, triangles);
    }

    const Scene& scene_;
    const Camera& camera_;
    const TessOptions& options_;
    ProxyPlan& plan_;
    float focal_;
};

// The screen rectangle of a box, or false when part of it is behind the camera.
bool projectBox(const Camera& cam, const Aabb& b, PixelRect& r) {
    float aspect = float(cam.width) / float(cam.height);
    float x0 = kInfinity, y0 = kInfinity, x1 = -kInfinity, y1 = -kInfinity;
    for (int i = 0; i < 8; ++i) {
        Vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        Vec3 v = c - cam.position;
        float z = glm::dot(v, cam.forward);
        if (!(z > 0.0f)) return false;
        float px = (glm::dot(v, cam.right) / z / (cam.tanHalfFovY * aspect) + 1.0f) * 0.5f *
                   float(cam.width);
        float py = (1.0f - glm::dot(v, cam.up) / z / cam.tanHalfFovY) * 0.5f * float(cam.height);
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
    r = PixelRect{int(std::floor(x0)), int(std::floor(y0)), int(std::ceil(x1)), int(std::ceil(y1))};
    return true;
}

}  // namespace

void planProxies(const Scene& scene, const Camera& camera, const TessOptions& options,
                 ProxyPlan& plan, bool smallTraced, ThreadPool* pool) {
    plan.parts.clear();
    plan.smallObjects.clear();
    plan.errorPx.assign(scene.objects.size(), 0.0f);
    plan.maxErrorPx = 0.0f;
    plan.triangles = 0;
    // The near plane: far below the scene's size. Whatever comes nearer would be clipped away
    // and leave a wrong ID; then every pixel is traced.
    plan.nearPlane = 1e-5f * scene.scale;
    // First the errors alone, for the band's width, and each object's screen rectangle; then
    // which objects are worth drawing; then their parts. The first two run in chunks on the
    // pool's threads (a million objects are ~100 ms of one core), each chunk writing its own
    // objects and its own summary; only the first reads the objects themselves (184 bytes each:
    // at a million the reading is most of the time).
    const size_t n = scene.objects.size();
    constexpr size_t kChunk = 8192;
    const size_t chunks = std::max<size_t>(1, (n + kChunk - 1) / kChunk);
    plan.chunkMaxError.assign(chunks, 0.0f);
    plan.chunkTooNear.assign(chunks, 0);
    plan.chunkSmall.resize(chunks);
    plan.rects.resize(n);
    plan.undrawn.assign(n, 0);
    auto forChunks = [&](const auto& fn) {
        if (pool && chunks > 1)
            pool->run(chunks, [&](size_t c, unsigned) { fn(c); });
        else
            for (size_t c = 0; c < chunks; ++c) fn(c);
    };
    auto tooNear = [&](const Aabb& b) {
        Vec3 q = glm::clamp(camera.position, b.lo, b.hi);
        return glm::length(q - camera.position) < 2.0f * plan.nearPlane;
    };
    forChunks([&](size_t c) {
        Planner planner(scene, camera, options, plan);
        planner.dry = true;
        float maxError = 0.0f;
        bool near = false;
        for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
            const SceneObject& o = scene.objects[i];
            PixelRect& r = plan.rects[i];
            r = PixelRect{0, 0, -1, -1};  // not on the screen's plane
            if (o.prim.bounded() && o.prim.bounds.empty()) {
                plan.undrawn[i] = 1;  // never hit, never drawn
                continue;
            }
            plan.errorPx[i] = planner.add(o.prim, o.id);
            maxError = std::max(maxError, plan.errorPx[i]);
            if (!o.prim.bounded()) continue;
            near = near || tooNear(o.prim.bounds);
            if (!projectBox(camera, o.prim.bounds, r)) r = PixelRect{0, 0, -1, -1};
        }
        plan.chunkMaxError[c] = maxError;
        plan.chunkTooNear[c] = near;
    });
    for (size_t c = 0; c < chunks; ++c) {
        plan.maxErrorPx = std::max(plan.maxErrorPx, plan.chunkMaxError[c]);
        if (plan.chunkTooNear[c]) plan.maxErrorPx = kHugeErrorPx;
    }
    for (std::uint32_t i : scene.planes) {
        const Plane& pl = *std::get_if<Plane>(&scene.objects[i].prim.shape);
        if (std::abs(glm::dot(pl.normal, camera.position) - pl.offset) < 2.0f * plan.nearPlane)
            plan.maxErrorPx = kHugeErrorPx;
    }
    // An object a few pixels wide may have a proxy that covers no pixel centre at all, and then
    // no ID edge marks it: its whole rectangle is traced.
    const int margin = int(std::ceil(plan.maxErrorPx)) + 2;
    // Objects that draw nothing worth drawing: wholly off the screen, or (smallTraced) small, so
    // that id-exact traces every pixel they could cover. Their proxies are left out of the pass:
    // a pixel a small object truly covers lies in its rectangle, and whatever else shows in the
    // buffer there is traced over; outside it the object covers nothing.
    std::vector<std::uint8_t>& undrawn = plan.undrawn;
    forChunks([&](size_t c) {
        std::vector<PixelRect>& small = plan.chunkSmall[c];
        small.clear();
        for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
            PixelRect r = plan.rects[i];
            if (r.x1 < r.x0) continue;  // unbounded, empty, or partly behind the camera
            if (r.x1 <= 0 || r.y1 <= 0 || r.x0 >= camera.width || r.y0 >= camera.height) {
                undrawn[i] = 1;
                continue;
            }
            if (r.x1 - r.x0 >= 2 * margin + 2 && r.y1 - r.y0 >= 2 * margin + 2) continue;
            r = PixelRect{std::max(0, r.x0 - margin), std::max(0, r.y0 - margin),
                          std::min(camera.width, r.x1 + margin),
                          std::min(camera.height, r.y1 + margin)};
            if (r.x0 < r.x1 && r.y0 < r.y1) small.push_back(r);
            undrawn[i] = smallTraced;
        }
    });
    for (size_t c = 0; c < chunks; ++c)
        plan.smallObjects.insert(plan.smallObjects.end(), plan.chunkSmall[c].begin(),
                                 plan.chunkSmall[c].end());
    Planner planner(scene, camera, options, plan);
    for (size_t i = 0; i < n; ++i)
        if (!undrawn[i]) planner.add(scene.objects[i].prim, scene.objects[i].id);
}

}  // namespace paprsek
