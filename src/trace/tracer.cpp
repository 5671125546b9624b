// Tracer: the scene's per-frame constants (primary-ray constants, light planes, shadow scene)
// and the single-ray closest hits. Its other rooms: shadow.cpp (shadow rays), shade.cpp (Whitted
// shading of single rays and their secondary rays), shade_lanes.cpp (the same over SIMD lanes),
// primary_packet.cpp (primary rays in packets and tiles).
#include "trace/tracer.h"

#include <algorithm>

namespace paprsek {

std::uint32_t RayQueries::closestLanes(const ShadowPacket& packet, std::uint32_t lanes, Hit hits[],
                                       std::uint32_t objects[], TestCounter& counter) const {
    std::uint32_t out = 0;
    for (std::uint32_t m = lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (closestHit(packet.ray(k), Interval{0.0f, packet.tMax[k]}, hits[k], objects[k], counter))
            out |= 1u << k;
    }
    return out;
}

std::uint32_t RayQueries::occludedLanes(const ShadowPacket& packet, std::uint32_t lanes,
                                        TestCounter& counter) const {
    std::uint32_t out = 0;
    for (std::uint32_t m = lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (occluded(packet.ray(k), Interval{0.0f, packet.tMax[k]}, counter)) out |= 1u << k;
    }
    return out;
}

Tracer::Tracer(const Scene& scene, const TraceOptions& options)
    : scene_(scene),
      options_(options),
      maxDepth_(options.maxDepth >= 0 ? options.maxDepth : scene.maxDepth),
      primaryConstants_(scene.objects.size(), glm::vec4(0.0f)),
      primaryRadius_(scene.objects.size(), -1.0f),
      shadowScene_(scene) {
    if (options_.occluderLists && options_.anyHitShadows) lists_ = OccluderLists(scene);
    makeLightPlanes();
    laneKernels_.assign(scene.objects.size(), 0);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const WorldForm f = worldForm(scene.objects[i].prim);
        laneKernels_[i] = f.sphere || f.plane;
    }
    for (const Material& m : scene.materials)
        uvMaterial_.push_back(options.textures && uvTexture(m.texture) ? 1 : 0);
    setCamera(scene.camera());
}

void Tracer::setCamera(const Camera& camera) {
    camera_ = camera;
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
        if (!laneKernels_[i]) continue;
        primaryConstants_[i] = primaryConstant(std::uint32_t(i));
        if (const Sphere* s = worldForm(scene_.objects[i].prim).sphere)
            primaryRadius_[i] = s->radius;
    }
    const std::vector<std::uint32_t>& leaf = shadowScene_.leafObjects;
    leafPrimary_.resize(leaf.size());
    leafRadius_.resize(leaf.size());
    for (std::size_t j = 0; j < leaf.size(); ++j) {
        leafPrimary_[j] = primaryConstants_[leaf[j]];
        leafRadius_[j] = primaryRadius_[leaf[j]];
    }
}

glm::vec4 Tracer::primaryConstant(std::uint32_t object) const {
    const WorldForm f = worldForm(scene_.objects[object].prim);
    if (const Sphere* s = f.sphere) {
        const Vec3 oc = camera_.position - s->center;
        return glm::vec4(oc, sphereConstant(oc, s->radius));
    }
    if (const Plane* pl = f.plane)
        return glm::vec4(0.0f, 0.0f, 0.0f, pl->offset - glm::dot(pl->normal, camera_.position));
    return glm::vec4(0.0f);
}

void Tracer::sceneChanged() {
    shadowScene_ = ShadowScene(scene_);
    // Moved objects invalidate the lists. Made again where that costs about a millisecond (an
    // animated frame pays it); larger animated scenes shadow through the BVH.
    const bool small = scene_.bounded.size() * scene_.lights.size() <= 4096;
    lists_ = options_.occluderLists && options_.anyHitShadows && small ? OccluderLists(scene_)
                                                                       : OccluderLists();
    makeLightPlanes();
    setCamera(camera_);
}

// A plane (unit normal n, offset c) cannot occlude the shadow ray o + t d, t in (0, tMax), that
// lightRay makes from a point p toward the light L when p and L lie on one side of it, both at
// least m from it, for
//   m = 1e-4 (scale + |L|_1 + |p|_1 + |c|).
// The origin o is p moved by eps = 1e-5 scale + 4e-6 |p|_inf < m / 5 and d points from p to L,
// with tMax = |L - o|: so o is on the side at least 0.8 m from the plane, the ray's end E within
// 2 eps of L at least 0.6 m, and the segment [o, E] does not cross the plane. Nor can the
// kernel's float test find a crossing: with s = dot(n, o) - c, its numerator c - dot(n, o) is
// within e_n = 2e-7 (|o|_1 + |c|) of -s, so negative, and a distance t > 0 needs a denominator
// dot(n, d) below 0, within e_d = 3.2e-7 of the exact dot(n, d) = -(s - s_E) / tMax. Then
//   t >= (s - e_n)(1 - u) / ((s - s_E) / tMax + e_d) >= tMax (1 + u)
// holds when s_E >= e_n + 2u s + 1.01 tMax e_d, which 0.6 m exceeds some forty times over
// (tMax <= |L|_1 + |o|_1); the float arithmetic that decides "at least m" below errs by under
// 1e-6 of m's terms. The other side is the same with the signs turned.
void Tracer::makeLightPlanes() {
    lightPlanes_.clear();
    const std::vector<glm::vec4>& planes = shadowScene_.planes;
    const std::size_t count = std::min<std::size_t>(planes.size(), 64);
    // The box and the test cost about two plane tests a light: below three planes they cost
    // more than they save (scene 1, one plane: 4% slower; docs/performance.md).
    std::size_t lanePlanes = 0;
    for (std::size_t j = 0; j < count; ++j) lanePlanes += shadowScene_.planeLanes[j];
    if (!(options_.occluderLists && options_.anyHitShadows) || lanePlanes < 3) return;
    const std::size_t padded = (count + kPlaneGroup - 1) / kPlaneGroup * kPlaneGroup;
    lightPlanes_.resize(scene_.lights.size());
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
        LightPlaneSides& s = lightPlanes_[i];
        for (std::vector<float>* v : {&s.nx, &s.ny, &s.nz, &s.c, &s.side, &s.margin})
            v->assign(padded, 0.0f);
        const glm::dvec3 l(scene_.lights[i].position);
        const double reach = double(scene_.scale) + std::abs(l.x) + std::abs(l.y) + std::abs(l.z);
        for (std::size_t j = 0; j < count; ++j) {
            if (!shadowScene_.planeLanes[j]) continue;  // side 0: never aside
            const glm::vec4& pl = planes[j];
            const glm::dvec4 dp(pl);
            const double side = dp.x * l.x + dp.y * l.y + dp.z * l.z - dp.w;
            const double margin = 1e-4 * (reach + std::abs(dp.w));
            // A light within the margin is aside of no box; so is one at a distance past floats.
            if (!(std::abs(side) >= margin) || !(std::abs(side) < 1e30)) continue;
            s.nx[j] = pl.x, s.ny[j] = pl.y, s.nz[j] = pl.z, s.c[j] = pl.w;
            s.side[j] = side > 0.0 ? 1.0f : -1.0f;
            s.margin[j] = float(margin);
        }
    }
}

std::uint64_t Tracer::planesAside(const Aabb& points, std::size_t light) const {
    if (lightPlanes_.empty()) return 0;
    const Vec3 &lo = points.lo, &hi = points.hi;
    // The largest |p|_1 of the box; none where it is empty or not finite.
    const float extent = std::max(std::abs(lo.x), std::abs(hi.x)) +
                         std::max(std::abs(lo.y), std::abs(hi.y)) +
                         std::max(std::abs(lo.z), std::abs(hi.z));
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z) || !(extent < 1e30f)) return 0;
    const float l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    return planesAsideLanes(lightPlanes_[light], l, h, 1e-4f * extent);
}

Tracer::State Tracer::makeState() const {
    State st;
    st.shadowCache.assign(scene_.lights.size(), kNoObject);
    return st;
}

// Planes first, then the BVH (or every bounded object): the one closest-hit loop, with the
// per-object test (the general one or the primary-ray form) as a parameter. Of objects hit at
// exactly one distance the lowest index wins, so that the result does not depend on the order
// of the tests (the packets of primary_packet.cpp test in another order): after a hit the
// interval stays open to that distance itself.
template <class TestObject>
bool Tracer::closestOver(const Ray& ray, Interval iv, Hit& hit, std::uint32_t& object,
                         TestObject&& testObject) const {
    bool found = false;
    auto test = [&](std::uint32_t obj, Interval& r) {
        Hit h;
        if (testObject(obj, r, h) && (!found || h.t < hit.t || obj < object)) {
            hit = h;
            r.tMax = nextUp(h.t);
            object = obj;
            found = true;
        }
    };
    for (std::uint32_t p : scene_.planes) test(p, iv);
    if (options_.useBvh) {
        scene_.bvh.traverse(ray, iv, [&](std::uint32_t k, Interval& r) {
            test(scene_.bounded[k], r);
            return false;
        });
    } else {
        for (std::uint32_t b : scene_.bounded) test(b, iv);
    }
    return found;
}

bool Tracer::closestHit(const Ray& ray, Interval iv, Hit& hit, std::uint32_t& object,
                        TestCounter& counter) const {
    if (queries_) return queries_->closestHit(ray, iv, hit, object, counter);
    return closestOver(ray, iv, hit, object, [&](std::uint32_t obj, const Interval& r, Hit& h) {
        return intersect(scene_.objects[obj].prim, ray, r, h, counter);
    });
}

bool Tracer::intersectPrimary(std::uint32_t object, const Ray& ray, const Interval& iv, Hit& hit,
                              TestCounter& counter) const {
    const Primitive& p = scene_.objects[object].prim;
    if (laneKernels_[object]) {
        // The thesis's primary-ray form; the per-frame parts are looked up or recomputed.
        const WorldForm f = worldForm(p);
        if (const Sphere* s = f.sphere) {
            ++counter.tests;
            const glm::vec4& k = primaryConstants_[object];
            Vec3 oc = options_.cameraSpace ? Vec3(k) : ray.origin - s->center;
            float c = options_.precompute ? k.w : sphereConstant(oc, s->radius);
            float t;
            if (!intersectSpherePrimary(oc, c, s->radius, ray.dir, iv, t)) return false;
            hit = Hit{t, &p, 0, 0.0f, 0.0f, false};
            return true;
        }
        if (const Plane* pl = f.plane) {
            ++counter.tests;
            float num = options_.precompute ? primaryConstants_[object].w
                                            : pl->offset - glm::dot(pl->normal, ray.origin);
            float t;
            if (!intersectPlaneWorld(*pl, num, ray.dir, iv, t)) return false;
            hit = Hit{t, &p, 0, 0.0f, 0.0f, false};
            return true;
        }
    }
    return intersect(p, ray, iv, hit, counter);
}

bool Tracer::closestHitPrimary(const Ray& ray, Hit& hit, std::uint32_t& object,
                               TestCounter& counter) const {
    if (queries_) return queries_->closestHit(ray, Interval{}, hit, object, counter);
    return closestOver(ray, Interval{}, hit, object,
                       [&](std::uint32_t obj, const Interval& r, Hit& h) {
                           return intersectPrimary(obj, ray, r, h, counter);
                       });
}

PixelSample Tracer::tracePixel(int x, int y, State& st, std::uint64_t lights,
                               ShadeSplit* split) const {
    return traceCameraRay(camera_.primaryRay(x, y), st, lights, split);
}

PixelSample Tracer::traceCameraRay(const Ray& ray, State& st, std::uint64_t lights,
                                   ShadeSplit* split) const {
    std::uint64_t before = st.counter.tests;
    ++st.stats.primary;
    Hit hit;
    std::uint32_t object = 0;
    PixelSample out;
    if (closestHitPrimary(ray, hit, object, st.counter)) {
        out = shadePrimary(ray, hit, object, st, lights, split);
    } else {
        out = background();
        if (split) splitBackground(*split);
    }
    out.tests = std::uint32_t(st.counter.tests - before);
    return out;
}

}  // namespace paprsek
