#include "frame/proxy_plan.h"

#include <algorithm>
#include <cmath>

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
constexpr std::size_t kWalkObjects = 4096;  // id-exact plans through the BVH from this many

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

    // Each kind's proxy: its silhouette error in pixels (0: exact).
    float add(const Primitive& p, ObjectId id) {
        return visitShape(p.shape, Overloaded{
                                       [&](const Sphere& s) { return addSphere(p, s, id); },
                                       [&](const Plane& pl) { return addPlane(pl, id); },
                                       [&](const Box& b) { return addBox(p, b, id); },
                                       [&](const Mesh& m) { return addMesh(*m.data, id); },
                                       [&](const Csg& c) { return addCsg(c, id); },
                                   });
    }

  private:
    float addPlane(const Plane& pl, ObjectId id) {
        Vec3 centre =
            camera_.position - (glm::dot(pl.normal, camera_.position) - pl.offset) * pl.normal;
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
    float addBox(const Primitive& p, const Box& b, ObjectId id) {
        push(ProxyPart::Kind::Cube,
             toMat4(p.worldFromObject) * translateScale(0.5f * (b.lo + b.hi), b.hi - b.lo), id, 12);
        return 0.0f;
    }
    float addMesh(const MeshData& m, ObjectId id) {
        ProxyPart part;
        part.kind = ProxyPart::Kind::Mesh;
        part.mesh = &m;
        part.id = id;
        keep(part, m.triangleCount());
        return 0.0f;
    }
    float addCsg(const Csg& c, ObjectId id) {
        // A union is covered by all its children; an intersection or difference lies inside its
        // first child, whose proxy stands for it.
        float e = add(*c.a, id);
        if (c.op == CsgOp::Union) e = std::max(e, add(*c.b, id));
        return e;
    }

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

// Whether a box reaches within twice the near plane of the eye (its proxy could be clipped).
bool tooNear(const Camera& cam, const Aabb& b, float nearPlane) {
    const Vec3 q = glm::clamp(cam.position, b.lo, b.hi);
    return glm::length(q - cam.position) < 2.0f * nearPlane;
}

// Whether a plane passes within twice the near plane of the eye.
bool anyPlaneTooNear(const Scene& scene, const Camera& cam, float nearPlane) {
    for (std::uint32_t i : scene.planes) {
        const Plane& pl = scene.plane(i);
        if (std::abs(glm::dot(pl.normal, cam.position) - pl.offset) < 2.0f * nearPlane) return true;
    }
    return false;
}

bool offScreen(const Camera& cam, const PixelRect& r) {
    return r.x1 <= 0 || r.y1 <= 0 || r.x0 >= cam.width || r.y0 >= cam.height;
}

// Whether an object of screen rectangle r is small: its proxy may cover no pixel centre.
bool smallRect(const PixelRect& r, int margin) {
    return r.x1 - r.x0 < 2 * margin + 2 || r.y1 - r.y0 < 2 * margin + 2;
}

// The rectangle id-exact traces for a small object or subtree: r widened by the margin, on the
// screen.
PixelRect tracedRect(const Camera& cam, const PixelRect& r, int margin) {
    return PixelRect{std::max(0, r.x0 - margin), std::max(0, r.y0 - margin),
                     std::min(cam.width, r.x1 + margin), std::min(cam.height, r.y1 + margin)};
}

// What one walk of id-exact's plan through the BVH found (planThroughBvh).
struct BvhWalk {
    float maxError = 0.0f;
    bool tooNear = false;
    std::size_t visited = 0;  // nodes
};

// id-exact's plan (small objects traced, not drawn) by a walk down the BVH instead of a visit of
// every object: a subtree wholly off the screen is left undrawn, as its objects would be one by
// one, and a subtree whose screen rectangle is at most kTracedRect pixels wide and high is
// traced over that rectangle, which holds each of its objects' rectangles, and not drawn.
// Tracing more pixels than needed never changes one (a traced pixel is the reference's), so the
// rule is exact whatever the subtree holds; the walk costs what is on the screen at the size it
// is seen there, not the scene's count. The leaves the walk reaches are planned one object at
// a time, as the full plan plans every object. On this machine a pixel traced in a packet costs
// no more than one resolved from the buffer and proven (docs/performance.md), so regions this
// small are not worth drawing; the constant is where that balance was measured.
void planThroughBvh(const Scene& scene, const Camera& camera, Planner& planner, ProxyPlan& plan,
                    int margin, BvhWalk& walk) {
    constexpr int kTracedRect = 32;
    const std::vector<BvhNode>& nodes = scene.bvh.nodes();
    const std::vector<std::uint32_t>& indices = scene.bvh.indices();
    auto traceRect = [&](const PixelRect& r) {
        const PixelRect band = tracedRect(camera, r, margin);
        if (band.x0 < band.x1 && band.y0 < band.y1) plan.tracedRects.push_back(band);
    };
    // The view frustum's four sides and the eye's plane, as planes through the eye whose
    // positive side sees nothing: a box wholly on the positive side of one is never hit by a
    // primary ray (each passes through a pixel centre, half a pixel inside the sides, in front
    // of the eye), whatever part of it lies behind the camera.
    const float tx = camera.tanHalfFovY * float(camera.width) / float(camera.height);
    const float ty = camera.tanHalfFovY;
    const Vec3 outward[5] = {camera.right - tx * camera.forward,
                             -camera.right - tx * camera.forward, camera.up - ty * camera.forward,
                             -camera.up - ty * camera.forward, -camera.forward};
    auto unseen = [&](const Aabb& b) {
        for (const Vec3& n : outward) {
            // The box's corner least on the plane's positive side.
            const Vec3 c(n.x > 0.0f ? b.lo.x : b.hi.x, n.y > 0.0f ? b.lo.y : b.hi.y,
                         n.z > 0.0f ? b.lo.z : b.hi.z);
            if (glm::dot(n, c - camera.position) > 0.0f) return true;
        }
        return false;
    };
    std::uint32_t stack[Bvh::kMaxDepth + 1];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t ni = stack[--top];
        ++walk.visited;
        const BvhNode& node = nodes[ni];
        PixelRect r;
        if (unseen(node.bounds)) continue;  // every object under it out of view: undrawn
        // (A subtree that reaches the camera's near zone or behind it is walked down: its
        // objects are planned one by one.)
        if (!tooNear(camera, node.bounds, plan.nearPlane) && projectBox(camera, node.bounds, r)) {
            if (offScreen(camera, r)) continue;  // every object under it off the screen: undrawn
            if (r.x1 - r.x0 <= kTracedRect && r.y1 - r.y0 <= kTracedRect) {
                traceRect(r);
                continue;
            }
        }
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = ni + 1;  // the left child, visited first
            continue;
        }
        for (std::uint32_t k = 0; k < node.count; ++k) {
            const std::uint32_t i = scene.bounded[indices[node.first + k]];
            const SceneObject& o = scene.objects[i];
            plan.errorPx[i] = planner.add(o.prim, o.id);
            walk.maxError = std::max(walk.maxError, plan.errorPx[i]);
            walk.tooNear = walk.tooNear || tooNear(camera, o.prim.bounds, plan.nearPlane);
            if (!projectBox(camera, o.prim.bounds, r)) {
                plan.drawn.push_back(i);  // partly behind the camera: drawn, clipped by GL
                continue;
            }
            if (offScreen(camera, r)) continue;
            if (smallRect(r, margin))
                traceRect(r);
            else
                plan.drawn.push_back(i);
        }
    }
}

// planThroughBvh's plan: its walk, again with a wider small-object margin if the errors of the
// objects it met ask for one (a wider margin only leaves more subtrees and objects traced, so
// the second walk's errors are no larger); the unbounded objects drawn beside.
void planVisible(const Scene& scene, const Camera& camera, const TessOptions& options,
                 ProxyPlan& plan) {
    Planner dry(scene, camera, options, plan);
    dry.dry = true;
    const bool planeTooNear = anyPlaneTooNear(scene, camera, plan.nearPlane);
    BvhWalk walk;
    auto marginFor = [](float error) { return int(std::ceil(error)) + 2; };
    int margin = marginFor(0.0f);
    for (int pass = 0; pass < 2; ++pass) {
        plan.tracedRects.clear();
        plan.drawn.clear();
        walk = BvhWalk{};
        planThroughBvh(scene, camera, dry, plan, margin, walk);
        const float error = walk.tooNear || planeTooNear ? kHugeErrorPx : walk.maxError;
        plan.maxErrorPx = std::max(plan.maxErrorPx, error);
        if (marginFor(plan.maxErrorPx) <= margin) break;
        margin = marginFor(plan.maxErrorPx);
    }
    plan.walkedNodes = walk.visited;
    plan.drawn.insert(plan.drawn.end(), scene.planes.begin(), scene.planes.end());
    std::sort(plan.drawn.begin(), plan.drawn.end());  // drawn in the objects' order, as before
    Planner planner(scene, camera, options, plan);
    for (std::uint32_t i : plan.drawn) planner.add(scene.objects[i].prim, scene.objects[i].id);
}

}  // namespace

void planProxies(const Scene& scene, const Camera& camera, const TessOptions& options,
                 ProxyPlan& plan, bool smallTraced, ThreadPool* pool) {
    plan.parts.clear();
    plan.tracedRects.clear();
    plan.errorPx.assign(scene.objects.size(), 0.0f);
    plan.maxErrorPx = 0.0f;
    plan.triangles = 0;
    plan.walkedNodes = 0;
    // The near plane: far below the scene's size. Whatever comes nearer would be clipped away
    // and leave a wrong ID; then every pixel is traced.
    plan.nearPlane = 1e-5f * scene.scale;
    if (smallTraced && !scene.bvh.empty() && scene.bounded.size() >= kWalkObjects) {
        planVisible(scene, camera, options, plan);
        return;
    }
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
            near = near || tooNear(camera, o.prim.bounds, plan.nearPlane);
            if (!projectBox(camera, o.prim.bounds, r)) r = PixelRect{0, 0, -1, -1};
        }
        plan.chunkMaxError[c] = maxError;
        plan.chunkTooNear[c] = near;
    });
    for (size_t c = 0; c < chunks; ++c) {
        plan.maxErrorPx = std::max(plan.maxErrorPx, plan.chunkMaxError[c]);
        if (plan.chunkTooNear[c]) plan.maxErrorPx = kHugeErrorPx;
    }
    if (anyPlaneTooNear(scene, camera, plan.nearPlane)) plan.maxErrorPx = kHugeErrorPx;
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
            if (offScreen(camera, r)) {
                undrawn[i] = 1;
                continue;
            }
            if (!smallRect(r, margin)) continue;
            r = tracedRect(camera, r, margin);
            if (r.x0 < r.x1 && r.y0 < r.y1) small.push_back(r);
            undrawn[i] = smallTraced;
        }
    });
    for (size_t c = 0; c < chunks; ++c)
        plan.tracedRects.insert(plan.tracedRects.end(), plan.chunkSmall[c].begin(),
                                plan.chunkSmall[c].end());
    Planner planner(scene, camera, options, plan);
    for (size_t i = 0; i < n; ++i)
        if (!undrawn[i]) planner.add(scene.objects[i].prim, scene.objects[i].id);
}

}  // namespace paprsek
