#include "trace/tracer.h"

#include <algorithm>

#include "core/scratch.h"
#include "lanes/phong_lanes.h"
#include "lanes/surface_lanes.h"
#include "lanes/texture_lanes.h"

namespace paprsek {

float schlick(float cosTheta, float n1, float n2) {
    float r0 = (n1 - n2) / (n1 + n2);
    r0 *= r0;
    float m = 1.0f - std::clamp(cosTheta, 0.0f, 1.0f);
    return r0 + (1.0f - r0) * m * m * m * m * m;
}

bool refractDir(const Vec3& d, const Vec3& n, float eta, Vec3& out) {
    float cosI = -glm::dot(d, n);
    float k = 1.0f - eta * eta * (1.0f - cosI * cosI);
    if (k < 0.0f) return false;
    out = glm::normalize(eta * d + (eta * cosI - std::sqrt(k)) * n);
    return true;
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
    distanceHit_.assign(scene.objects.size(), 0);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const WorldForm f = worldForm(scene.objects[i].prim);
        distanceHit_[i] = f.sphere || f.plane;
    }
    for (const Material& m : scene.materials)
        uvMaterial_.push_back(options.textures && uvTexture(m.texture) ? 1 : 0);
    setCamera(scene.camera());
}

void Tracer::setCamera(const Camera& camera) {
    camera_ = camera;
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
        const WorldForm f = worldForm(scene_.objects[i].prim);
        if (const Sphere* s = f.sphere) {
            Vec3 oc = camera.position - s->center;
            primaryConstants_[i] = glm::vec4(oc, sphereConstant(oc, s->radius));
            primaryRadius_[i] = s->radius;
        } else if (const Plane* pl = f.plane) {
            primaryConstants_[i] =
                glm::vec4(0.0f, 0.0f, 0.0f, pl->offset - glm::dot(pl->normal, camera.position));
        }
    }
    const std::vector<std::uint32_t>& leaf = shadowScene_.leafObjects;
    leafPrimary_.resize(leaf.size());
    leafRadius_.resize(leaf.size());
    for (std::size_t j = 0; j < leaf.size(); ++j) {
        leafPrimary_[j] = primaryConstants_[leaf[j]];
        leafRadius_[j] = primaryRadius_[leaf[j]];
    }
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
    if (distanceHit_[object]) {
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

bool Tracer::occluded(const Ray& ray, float maxT, int light, State& st,
                      std::uint32_t object) const {
    Interval iv{0.0f, maxT};
    if (queries_) return queries_->occluded(ray, iv, st.counter);
    if (!options_.anyHitShadows) {
        Hit h;
        std::uint32_t obj;
        return closestHit(ray, iv, h, obj, st.counter);
    }
    ObjectId cached = kNoObject;
    if (options_.shadowCache && light >= 0) {
        cached = st.shadowCache[size_t(light)];
        if (cached != kNoObject &&
            paprsek::occluded(scene_.objects[indexFromObjectId(cached)].prim, ray, iv, st.counter))
            return true;
    }
    ObjectId blocker = kNoObject;
    auto test = [&](ObjectIndex obj) {
        if (objectIdFromIndex(obj) == cached) return false;
        if (paprsek::occluded(scene_.objects[obj].prim, ray, iv, st.counter)) {
            blocker = objectIdFromIndex(obj);
            return true;
        }
        return false;
    };
    bool found = false;
    for (std::uint32_t p : scene_.planes)
        if (test(p)) {
            found = true;
            break;
        }
    const std::uint32_t *listed = nullptr, *listEnd = nullptr;
    if (!found && light >= 0 && object != kNoObjectIndex &&
        lists_.find(std::size_t(light), object, listed, listEnd)) {
        for (; listed != listEnd; ++listed)
            if (test(*listed)) {
                found = true;
                break;
            }
    } else if (!found) {
        if (options_.useBvh) {
            scene_.bvh.traverse(ray, iv, [&](std::uint32_t k, Interval&) {
                found = test(scene_.bounded[k]);
                return found;
            });
        } else {
            for (std::uint32_t b : scene_.bounded)
                if (test(b)) {
                    found = true;
                    break;
                }
        }
    }
    if (found && options_.shadowCache && light >= 0) st.shadowCache[size_t(light)] = blocker;
    return found;
}

namespace {
// Mixes one value into the secondary key (SplitMix64's finaliser over a running sum).
std::uint64_t mixKey(std::uint64_t key, std::uint64_t value) {
    std::uint64_t z = key + 0x9e3779b97f4a7c15ull + value;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
}  // namespace

namespace {
// The rays a reflecting or transparent surface sends on, as the shading traces them (the one
// place both the single-ray tree and the lanes make them): the mirror ray, and for a transparent
// material the refracted ray (Snell) unless the light is totally reflected, with Schlick's
// Fresnel weight of the reflected part (1 on total internal reflection). The lanes make the
// mirror rays over lanes (mirrorRayLanes, the same operations) and pass them in.
struct SecondaryRays {
    Ray reflected;
    Ray refracted;
    bool refracts = false;
    float fresnel = 1.0f;
};
SecondaryRays secondaryRays(const Ray& ray, const SurfacePoint& sp, bool outside,
                            const Material& mat, float sceneScale, const Ray* mirrorRay = nullptr) {
    SecondaryRays out;
    const Vec3 n = outside ? sp.n : -sp.n;
    const Vec3 ng = outside ? sp.ng : -sp.ng;
    if (mirrorRay) {
        out.reflected = *mirrorRay;
    } else {
        const Vec3 mirror = glm::normalize(reflect(ray.dir, n));
        out.reflected = Ray{offsetRayOrigin(sp.p, sp.pError, ng, mirror, sceneScale), mirror};
    }
    if (!(mat.transparency > 0.0f)) return out;
    const float n1 = outside ? 1.0f : mat.ior, n2 = outside ? mat.ior : 1.0f;
    const float cosI = glm::dot(-ray.dir, n);
    Vec3 refracted;
    if (refractDir(ray.dir, n, n1 / n2, refracted)) {
        // Schlick wants the angle on the side of the lower index.
        const float cosT = -glm::dot(refracted, n);
        out.fresnel = schlick(n1 <= n2 ? cosI : cosT, n1, n2);
        out.refracted = Ray{offsetRayOrigin(sp.p, sp.pError, ng, refracted, sceneScale), refracted};
        out.refracts = true;
    }
    return out;
}
}  // namespace

bool Tracer::uvTexture(int texture) const {
    if (texture < 0) return false;
    TextureKind k = scene_.textures[size_t(texture)].kind();
    return k == TextureKind::Image || k == TextureKind::Checker;
}

Rgb Tracer::shade(const Ray& ray, const Hit& hit, int depth, State& st) const {
    return shadeSurface(ray, surface(ray, hit), depth, st, kNoObjectIndex);
}

template <bool kProbe>
Rgb Tracer::shadeSurface(const Ray& ray, const SurfacePoint& sp, std::uint32_t object, int depth,
                         State& st, std::uint64_t lights, ShadeSplit* splitArg,
                         std::uint64_t* keyArg) const {
    ShadeSplit* const split = kProbe ? splitArg : nullptr;
    std::uint64_t* const key = kProbe ? keyArg : nullptr;
    const Material& mat = scene_.materials[sp.material];
    const int texture = options_.textures ? mat.texture : -1;
    Rgb tex(1.0f);
    if (texture >= 0) tex = scene_.textures[size_t(texture)].eval(sp.uv, sp.objectPoint);
    tex *= sp.tint;  // a mesh's vertex colour: 1 elsewhere, which changes no bit

    // Shade the side the ray sees.
    bool outside = glm::dot(ray.dir, sp.ng) < 0.0f;
    Vec3 n = outside ? sp.n : -sp.n;
    Vec3 ng = outside ? sp.ng : -sp.ng;
    Vec3 toEye = -ray.dir;

    Rgb color = unlitTerm(scene_.ambient, mat) * tex;
    Rgb mod(0.0f), spec(0.0f);  // the split's terms, summed only when one is asked for
    if (split) mod = unlitTerm(scene_.ambient, mat);
    std::uint64_t lit = 0;
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
        if (!(lights & lightBit(i))) continue;
        const Light& light = scene_.lights[i];
        LightRay lr;
        if (!lightRay(sp.p, sp.pError, n, ng, light.position, scene_.scale, lr)) continue;
        ++st.stats.shadow;
        if (occluded(lr.shadow, lr.maxT, int(i), st, object)) continue;
        const Vec3& l = lr.l;
        const float nDotL = lr.nDotL;
        lit |= lightBit(i);
        color += mat.diffuse * tex * light.color * nDotL;
        if (split) mod += mat.diffuse * light.color * nDotL;
        if (mat.specular != Rgb(0.0f)) {
            float rDotV = glm::dot(reflect(-l, n), toEye);
            if (rDotV > 0.0f) {
                Rgb s = mat.specular * light.color * specularPower(rDotV, mat.shininess);
                color += s;
                if (split) spec += s;
            }
        }
    }
    if (key) *key = mixKey(*key, lit);
    if (split) {
        const bool uv = uvTexture(texture);
        split->lights = lit;
        split->material = sp.material;
        split->texture = uv ? texture : -1;
        split->mod = uv ? mod * sp.tint : mod * tex;
        split->add = spec;
        split->uv = sp.uv;
    }
    if (depth >= maxDepth_) return color;

    if (!(mat.reflectivity > 0.0f) && !(mat.transparency > 0.0f)) return color;
    return addSecondary<kProbe>(ray, sp, outside, depth, st, split, key, color);
}

template <bool kProbe>
Rgb Tracer::addSecondary(const Ray& ray, const SurfacePoint& sp, bool outside, int depth, State& st,
                         ShadeSplit* split, std::uint64_t* key, Rgb color) const {
    const Material& mat = scene_.materials[sp.material];
    const SecondaryRays rays = secondaryRays(ray, sp, outside, mat, scene_.scale);
    const float weight = st.weight;
    const float minWeight = options_.minWeight;
    // Traces a secondary ray at its weight in the pixel; 0 where the weight is too small.
    auto secondary = [&](const Ray& r, RayKind kind, float w, ShadeSplit* sub) {
        if (w < minWeight) return Rgb(0.0f);
        st.weight = w;
        Rgb c = traceSplit<kProbe>(r, depth + 1, kind, st, sub, key);
        st.weight = weight;
        return c;
    };
    if (mat.reflectivity > 0.0f) {
        const Ray& r = rays.reflected;
        if (split && depth == 0) {
            // The first reflection keeps its own texture: the grid's second texture unit.
            ShadeSplit seen;
            color += mat.reflectivity *
                     secondary(r, RayKind::Reflection, weight * mat.reflectivity, &seen);
            split->reflMod = mat.reflectivity * seen.mod;
            split->reflUv = seen.uv;
            split->reflDist = seen.hitDist;
            split->reflTexture = seen.texture;
            split->add += mat.reflectivity * seen.add;
        } else {
            Rgb c = secondary(r, RayKind::Reflection, weight * mat.reflectivity, nullptr);
            color += mat.reflectivity * c;
            if (split) split->add += mat.reflectivity * c;
        }
    }
    if (mat.transparency > 0.0f) {
        const float fresnel = rays.fresnel;
        const Rgb through = rays.refracts
                                ? secondary(rays.refracted, RayKind::Refraction,
                                            weight * mat.transparency * (1.0f - fresnel), nullptr)
                                : Rgb(0.0f);
        Rgb reflected = secondary(rays.reflected, RayKind::Reflection,
                                  weight * mat.transparency * fresnel, nullptr);
        Rgb c = mat.transparency * ((1.0f - fresnel) * through + fresnel * reflected);
        color += c;
        if (split) split->add += c;
    }
    return color;
}

Rgb Tracer::shadeSurface(const Ray& ray, const SurfacePoint& sp, int depth, State& st,
                         std::uint32_t object) const {
    return shadeSurface<false>(ray, sp, object, depth, st, kAllLights, nullptr, nullptr);
}

Rgb Tracer::trace(const Ray& ray, int depth, RayKind kind, State& st) const {
    return traceSplit<false>(ray, depth, kind, st, nullptr, nullptr);
}

template <bool kProbe>
Rgb Tracer::traceSplit(const Ray& ray, int depth, RayKind kind, State& st, ShadeSplit* splitArg,
                       std::uint64_t* keyArg) const {
    ShadeSplit* const split = kProbe ? splitArg : nullptr;
    std::uint64_t* const key = kProbe ? keyArg : nullptr;
    switch (kind) {
        case RayKind::Primary:
            ++st.stats.primary;
            break;
        case RayKind::Shadow:
            ++st.stats.shadow;
            break;
        case RayKind::Reflection:
            ++st.stats.reflection;
            break;
        case RayKind::Refraction:
            ++st.stats.refraction;
            break;
    }
    Hit hit;
    std::uint32_t object = 0;
    if (!closestHit(ray, Interval{}, hit, object, st.counter)) {
        if (key) *key = mixKey(*key, kNoObject);
        if (split) split->add = scene_.background;
        return scene_.background;
    }
    if (key) *key = mixKey(*key, scene_.objects[object].id);
    Rgb c = shadeSurface<kProbe>(ray, surface(ray, hit), object, depth, st, kAllLights, split, key);
    if (split) split->hitDist = hit.t;
    return c;
}

PixelSample Tracer::shadePrimary(const Ray& ray, const Hit& hit, std::uint32_t object, State& st,
                                 std::uint64_t lights, ShadeSplit* split) const {
    PixelSample out;
    out.id = scene_.objects[object].id;
    out.depth = hit.t;
    SurfacePoint sp = surface(ray, hit);
    out.normal = sp.n;
    std::uint64_t key = 0;
    out.color = split ? shadeSurface<true>(ray, sp, object, 0, st, lights, split, &key)
                      : shadeSurface<false>(ray, sp, object, 0, st, lights, nullptr, nullptr);
    if (split) finishPrimarySplit(ray, hit.t, key, *split);
    return out;
}

void Tracer::finishPrimarySplit(const Ray& ray, float t, std::uint64_t key,
                                ShadeSplit& split) const {
    split.secondary = key;
    // A mirror's image lies as far behind it as the reflected ray travelled.
    const float axial = glm::dot(ray.dir, camera_.forward) / glm::length(ray.dir);
    split.hitDist = t;
    split.q = 1.0f / (t * axial);
    split.reflQ = split.reflTexture >= 0 ? 1.0f / ((t + split.reflDist) * axial) : 0.0f;
}

bool Tracer::lanesShading() const {
    return options_.shadowPackets && options_.anyHitShadows && options_.useBvh && !queries_ &&
           scene_.lights.size() <= std::size_t(kPhongLights);
}

void Tracer::shadePrimaryPacket(const HitLanes& in, State& st, ShadedPacket& out,
                                ShadeSplit split[]) const {
    if (!lanesShading()) {
        for (std::uint32_t m = in.lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            const PixelSample s = shadePrimary(in.ray(k), in.hit(k), in.object[k], st, kAllLights,
                                               split ? &split[k] : nullptr);
            out.color[k] = s.color;
            out.normal[k] = s.normal;
        }
        return;
    }
    float weight[kShadowLanes];
    std::uint64_t key[kShadowLanes] = {};
    std::fill(weight, weight + kShadowLanes, st.weight);
    shadeLanes(in, 0, weight, st, out.normals ? out.normal : nullptr, out.color,
               split ? key : nullptr, split);
    if (split)
        for (std::uint32_t m = in.lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            finishPrimarySplit(in.ray(k), in.t[k], key[k], split[k]);
        }
}

void Tracer::shadeLanes(const HitLanes& in, int depth, const float weight[], State& st,
                        Vec3 normal[], Rgb color[], std::uint64_t key[], ShadeSplit split[]) const {
    static_assert(kShadowLanes == kPhongLanes, "one packet of hits, shadowed and shaded");
    std::uint32_t outside = 0;  // lanes whose ray meets the surface from outside
    PhongLanes ph;
    ph.lights = int(scene_.lights.size());
    const std::uint32_t lanes = in.lanes;
    if (!lanes) return;
    const int first = __builtin_ctz(lanes);
    std::uint32_t imageLanes = 0;
    std::uint32_t tinted = 0;  // lanes whose point carries a vertex colour
    std::uint32_t bounce = 0;  // lanes whose material reflects or transmits
    int imageTexture[kShadowLanes];
    alignas(64) float u[kShadowLanes] = {}, v[kShadowLanes] = {};
    // World-space spheres and planes: their surface points over lanes (surfaceLanes, the
    // operations of surfaceAt); other shapes one at a time.
    SurfaceLanes sl;
    // Lane k's shape, if the kernel takes it (a world-space sphere or plane, not seen from
    // inside): its fields written, the bit of its kind returned.
    auto laneShape = [&](int k, const Primitive& leaf, bool flip) -> std::uint32_t* {
        if (flip) return nullptr;
        const WorldForm f = worldForm(leaf);
        if (f.sphere) {
            const Sphere& s = *f.sphere;
            sl.cx[k] = s.center.x, sl.cy[k] = s.center.y, sl.cz[k] = s.center.z;
            sl.r[k] = s.radius;
            return &sl.spheres;
        }
        if (!f.plane) return nullptr;
        const Plane& pl = *f.plane;
        sl.cx[k] = pl.normal.x, sl.cy[k] = pl.normal.y, sl.cz[k] = pl.normal.z;
        sl.ux[k] = pl.uAxis.x, sl.uy[k] = pl.uAxis.y, sl.uz[k] = pl.uAxis.z;
        sl.vx[k] = pl.vAxis.x, sl.vy[k] = pl.vAxis.y, sl.vz[k] = pl.vAxis.z;
        sl.uvScale[k] = pl.uvScale;
        sl.w[k] = pl.offset;
        return &sl.planes;
    };
    // Every lane on one object, seen from one side? (All lanes' leaves are defined.)
    const Primitive* const leaf0 = in.leaf[first];
    std::uint32_t otherLeaf = 0;
    for (int k = 0; k < kShadowLanes; ++k) otherLeaf |= std::uint32_t(in.leaf[k] != leaf0) << k;
    bool oneLeaf = !(otherLeaf & lanes);
    const bool flip0 = in.flip(first);
    if (in.fullHits & lanes)  // (only a full hit can be flipped)
        for (std::uint32_t m = lanes; m && oneLeaf; m &= m - 1)
            oneLeaf = in.flip(__builtin_ctz(m)) == flip0;
    std::uint32_t kernelLanes = 0;
    if (oneLeaf) {
        if (std::uint32_t* kind = laneShape(first, *leaf0, flip0)) {
            // The shape's fields in every lane (broadcast stores).
            auto spread = [&](float* a) { std::fill(a, a + kPhongLanes, a[first]); };
            for (float* a : {sl.cx, sl.cy, sl.cz}) spread(a);
            if (kind == &sl.spheres) {
                spread(sl.r);
            } else {
                for (float* a : {sl.ux, sl.uy, sl.uz, sl.vx, sl.vy, sl.vz, sl.uvScale, sl.w})
                    spread(a);
            }
            *kind = lanes;
            kernelLanes = lanes;
        }
    } else {
        for (std::uint32_t m = lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            if (std::uint32_t* kind = laneShape(k, *in.leaf[k], in.flip(k))) {
                *kind |= 1u << k;
                kernelLanes |= 1u << k;
            }
        }
    }
    if (kernelLanes) {  // the rays, whole arrays (every lane is defined)
        std::copy(in.ox, in.ox + kShadowLanes, sl.ox);
        std::copy(in.oy, in.oy + kShadowLanes, sl.oy);
        std::copy(in.oz, in.oz + kShadowLanes, sl.oz);
        std::copy(in.dx, in.dx + kShadowLanes, sl.dx);
        std::copy(in.dy, in.dy + kShadowLanes, sl.dy);
        std::copy(in.dz, in.dz + kShadowLanes, sl.dz);
        std::copy(in.t, in.t + kShadowLanes, sl.t);
    }
    const std::uint32_t laneSurfaces = sl.spheres | sl.planes;
    if (laneSurfaces) {
        surfaceLanes(sl, ph);
        outside = sl.outside & laneSurfaces;
    }
    // Each lane's surface point: the scalar lanes' written here, the kernel's lanes' only where
    // something needs one as a whole (point(k)); their materials and coordinates are read from
    // the lanes.
    Scratch<SurfacePoint, kShadowLanes> sp;
    std::uint32_t material[kShadowLanes];
    std::uint32_t pointed = ~laneSurfaces;               // lanes whose sp[] is written
    const bool oneKernelLeaf = oneLeaf && laneSurfaces;  // then laneSurfaces == lanes
    if (oneKernelLeaf) {
        std::fill(material, material + kShadowLanes, leaf0->material);
    } else {
        for (std::uint32_t m = laneSurfaces; m; m &= m - 1)
            material[__builtin_ctz(m)] = in.leaf[__builtin_ctz(m)]->material;
    }
    // A kernel lane's texture coordinates, as surfaceAt gives them (a sphere placed by a
    // rotation reads them in its textures' frame).
    auto laneUv = [&](int k) {
        if (sl.planes >> k & 1u) return Vec2(sl.u[k], sl.v[k]);
        if (!uvMaterial_[material[k]]) return Vec2(0.0f);
        const Vec3 n(sl.nx[k], sl.ny[k], sl.nz[k]);
        return sphereUvAt(*worldForm(*in.leaf[k]).sphere, n);
    };
    // The point surfaceAt would give, from the kernel's lanes.
    auto point = [&](int k) -> const SurfacePoint& {
        if (!(pointed >> k & 1u)) {
            SurfacePoint& s = sp[k];
            const Vec3 p(ph.px[k], ph.py[k], ph.pz[k]), n(sl.nx[k], sl.ny[k], sl.nz[k]);
            s.p = p;
            s.pError = ph.perr[k];
            s.n = n;
            s.ng = n;
            const Sphere* sphere = sl.spheres >> k & 1u ? worldForm(*in.leaf[k]).sphere : nullptr;
            s.objectPoint = sphere && sphere->frame ? sphere->frame->pointToObject(p) : p;
            s.tint = Rgb(1.0f);
            s.material = material[k];
            s.uv = laneUv(k);
            pointed |= 1u << k;
        }
        return sp[k];
    };
    for (std::uint32_t m = lanes & ~laneSurfaces; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        // surfaceAt, and the side seen as the kernel gives it for its lanes.
        const Ray ray = in.ray(k);
        surface(ray, in.hit(k), sp[k]);
        if (sp[k].tint != Rgb(1.0f)) tinted |= 1u << k;
        const bool out = glm::dot(ray.dir, sp[k].ng) < 0.0f;
        outside |= std::uint32_t(out) << k;
        const Vec3 n = out ? sp[k].n : -sp[k].n;
        const Vec3 toEye = -ray.dir;
        const Vec3 ng = out ? sp[k].ng : -sp[k].ng;
        ph.nx[k] = n.x, ph.ny[k] = n.y, ph.nz[k] = n.z;
        ph.px[k] = sp[k].p.x, ph.py[k] = sp[k].p.y, ph.pz[k] = sp[k].p.z;
        ph.perr[k] = sp[k].pError;
        ph.gx[k] = ng.x, ph.gy[k] = ng.y, ph.gz[k] = ng.z;
        ph.ex[k] = toEye.x, ph.ey[k] = toEye.y, ph.ez[k] = toEye.z;
        material[k] = sp[k].material;
    }
    // Any lane's texture coordinates.
    auto uvOf = [&](int k) { return laneSurfaces >> k & 1u ? laneUv(k) : sp[k].uv; };
    // shadeSurface's direct part up to the lights: the texel and the material's terms. One
    // material for the whole packet is the usual case (a tile on one object), filled as such;
    // otherwise lane by lane.
    bool oneMaterial = true;
    if (!oneKernelLeaf)
        for (std::uint32_t m = lanes; m; m &= m - 1)
            oneMaterial &= material[__builtin_ctz(m)] == material[first];
    auto isImage = [&](int texture) {
        return texture >= 0 && scene_.textures[size_t(texture)].kind() == TextureKind::Image;
    };
    auto texel = [&](int k, int texture) {  // image textures are read below, over lanes
        Rgb tex(1.0f);
        if (isImage(texture)) {
            const Vec2 uv = uvOf(k);
            u[k] = uv.x;
            v[k] = uv.y;
        } else if (texture >= 0) {
            const SurfacePoint& s = point(k);
            tex = scene_.textures[size_t(texture)].eval(s.uv, s.objectPoint);
        }
        ph.texR[k] = tex.r, ph.texG[k] = tex.g, ph.texB[k] = tex.b;
    };
    auto bounces = [](const Material& mat) {
        return mat.reflectivity > 0.0f || mat.transparency > 0.0f;
    };
    auto setMaterial = [&](int k, const Material& mat, const Rgb& amb) {
        ph.ambR[k] = amb.r, ph.ambG[k] = amb.g, ph.ambB[k] = amb.b;
        ph.difR[k] = mat.diffuse.r, ph.difG[k] = mat.diffuse.g, ph.difB[k] = mat.diffuse.b;
        ph.speR[k] = mat.specular.r, ph.speG[k] = mat.specular.g, ph.speB[k] = mat.specular.b;
        ph.shininess[k] = mat.shininess;
    };
    int oneImage = -1;  // the image texture of every lane, when they share one
    if (oneMaterial) {
        const Material& mat = scene_.materials[material[first]];
        const int texture = options_.textures ? mat.texture : -1;
        const Rgb amb = unlitTerm(scene_.ambient, mat);
        if (isImage(texture)) {  // the lanes' coordinates; the texels are read below
            oneImage = texture;
            if (sl.planes == lanes && lanes == (1u << kPhongLanes) - 1u) {  // (all written)
                std::copy(sl.u, sl.u + kPhongLanes, u);
                std::copy(sl.v, sl.v + kPhongLanes, v);
            } else {
                for (std::uint32_t m = lanes; m; m &= m - 1) {
                    const int k = __builtin_ctz(m);
                    const Vec2 uv = uvOf(k);
                    u[k] = uv.x;
                    v[k] = uv.y;
                }
            }
        } else if (texture < 0) {
            std::fill(ph.texR, ph.texR + kPhongLanes, 1.0f);
            std::fill(ph.texG, ph.texG + kPhongLanes, 1.0f);
            std::fill(ph.texB, ph.texB + kPhongLanes, 1.0f);
        } else {
            for (std::uint32_t m = lanes; m; m &= m - 1) texel(__builtin_ctz(m), texture);
        }
        for (int k = 0; k < kPhongLanes; ++k) setMaterial(k, mat, amb);  // broadcast stores
        if (mat.specular != Rgb(0.0f)) ph.specular = lanes;
        if (bounces(mat)) bounce = lanes;
    } else {
        for (std::uint32_t m = lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            const Material& mat = scene_.materials[material[k]];
            const int texture = options_.textures ? mat.texture : -1;
            texel(k, texture);
            if (isImage(texture)) {
                imageTexture[k] = texture;
                imageLanes |= 1u << k;
            }
            setMaterial(k, mat, unlitTerm(scene_.ambient, mat));
            if (mat.specular != Rgb(0.0f)) ph.specular |= 1u << k;
            if (bounces(mat)) bounce |= 1u << k;
        }
    }
    // Image textures: Texture::eval over lanes, one call per texture of the tile.
    if (oneImage >= 0)
        imageTexelLanes(scene_.textures[size_t(oneImage)], u, v, lanes, ph.texR, ph.texG, ph.texB);
    for (std::uint32_t left = imageLanes; left;) {
        const int texture = imageTexture[__builtin_ctz(left)];
        std::uint32_t same = 0;
        for (std::uint32_t m = left; m; m &= m - 1)
            if (imageTexture[__builtin_ctz(m)] == texture) same |= 1u << __builtin_ctz(m);
        imageTexelLanes(scene_.textures[size_t(texture)], u, v, same, ph.texR, ph.texG, ph.texB);
        left &= ~same;
    }
    for (std::uint32_t m = tinted; m; m &= m - 1) {  // a mesh's vertex colours, as shadeSurface
        const int k = __builtin_ctz(m);              // multiplies them
        ph.texR[k] *= sp[k].tint.r;
        ph.texG[k] *= sp[k].tint.g;
        ph.texB[k] *= sp[k].tint.b;
    }
    for (std::uint32_t m = ~lanes & ((1u << kPhongLanes) - 1u); m; m &= m - 1) {
        const int k = __builtin_ctz(m);  // lanes without a point: defined, unused
        ph.nx[k] = ph.ny[k] = ph.nz[k] = ph.ex[k] = ph.ey[k] = ph.ez[k] = 0.0f;
        ph.px[k] = ph.py[k] = ph.pz[k] = ph.gx[k] = ph.gy[k] = ph.gz[k] = ph.perr[k] = 0.0f;
        ph.texR[k] = ph.texG[k] = ph.texB[k] = ph.ambR[k] = ph.ambG[k] = ph.ambB[k] = 0.0f;
        ph.difR[k] = ph.difG[k] = ph.difB[k] = ph.speR[k] = ph.speG[k] = ph.speB[k] = 0.0f;
        ph.shininess[k] = 1.0f;
    }
    // The points' box, for the planes that each light's rays cannot meet.
    Aabb points;
    if (!lightPlanes_.empty()) {
        float lo[3], hi[3];
        pointBoxLanes(ph, lanes, lo, hi);
        points = Aabb{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])};
    }
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
        // lightRayLanes writes every group of lanes that has a ray, and phongLanes reads only
        // those: the light's other lanes are left unwritten.
        ShadowPacket packet;
        ph.lightColor[i] = scene_.lights[i].color;
        lightRayLanes(ph, int(i), scene_.lights[i].position, scene_.scale, lanes, packet);
        if (!packet.active) continue;
        st.stats.shadow += std::uint64_t(__builtin_popcount(packet.active));
        ph.lit[i] = packet.active &
                    ~occludedLanes(packet, i, in.object, st.counter, planesAside(points, i));
    }
    phongLanes(ph, lanes, color);
    if (normal)
        for (std::uint32_t m = lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            normal[k] = laneSurfaces >> k & 1u ? Vec3(sl.nx[k], sl.ny[k], sl.nz[k]) : sp[k].n;
        }
    if (key) {
        for (std::uint32_t m = lanes; m; m &= m - 1) point(__builtin_ctz(m));
        probeLanes(ph, in, sp.data(), key, split);
    }
    if (depth >= maxDepth_) return;

    // The secondary light, addSecondary's, level by level: each lane's mirror ray (a reflecting
    // material), refracted ray and Fresnel-reflected ray (a transparent one) join one packet per
    // kind; each packet is traced and its hits shaded together, one level deeper, and the colours
    // are added in addSecondary's order, so each lane's colour is still its bit for bit.
    const float minWeight = options_.minWeight;
    struct Branch {
        ShadowPacket rays;  // cleared once a lane has a ray: the kernels read whole groups
        float weight[kShadowLanes];
        Rgb seen[kShadowLanes];
        bool cleared = false;
        void add(int k, const Ray& r, float w) {
            if (!cleared) {
                rays = ShadowPacket{};
                cleared = true;
            }
            rays.set(k, r, kInfinity);
            weight[k] = w;
        }
    };
    Branch mirror, through, fresnelMirror;
    float fresnel[kShadowLanes];
    MirrorRays mirrors;
    mirrorRayLanes(ph, bounce, scene_.scale, mirrors);
    for (std::uint32_t m = bounce; m; m &= m - 1) {  // the lanes with reflected or refracted light
        const int k = __builtin_ctz(m);
        const Material& mat = scene_.materials[material[k]];
        const Ray reflected{Vec3(mirrors.ox[k], mirrors.oy[k], mirrors.oz[k]),
                            Vec3(mirrors.dx[k], mirrors.dy[k], mirrors.dz[k])};
        if (mat.reflectivity > 0.0f && weight[k] * mat.reflectivity >= minWeight)
            mirror.add(k, reflected, weight[k] * mat.reflectivity);
        if (!(mat.transparency > 0.0f)) continue;
        const SecondaryRays next = secondaryRays(in.ray(k), point(k), (outside >> k & 1u) != 0, mat,
                                                 scene_.scale, &reflected);
        fresnel[k] = next.fresnel;
        const float wThrough = weight[k] * mat.transparency * (1.0f - fresnel[k]);
        if (next.refracts && wThrough >= minWeight) through.add(k, next.refracted, wThrough);
        const float w = weight[k] * mat.transparency * fresnel[k];
        if (w >= minWeight) fresnelMirror.add(k, next.reflected, w);
    }
    if (!bounce) return;
    // A probe's first reflection is split too (the grid's second texture), a ray below the
    // weight limit leaving its split empty; deeper rays only carry the key on.
    const bool splitMirror = split && depth == 0;
    Scratch<ShadeSplit, kShadowLanes> mirrorSplit;
    if (splitMirror)
        for (std::uint32_t m = lanes; m; m &= m - 1) mirrorSplit[__builtin_ctz(m)] = ShadeSplit{};
    shadeBranch(mirror.rays, mirror.weight, RayKind::Reflection, depth, st, mirror.seen, key,
                splitMirror ? mirrorSplit.data() : nullptr);
    shadeBranch(through.rays, through.weight, RayKind::Refraction, depth, st, through.seen, key,
                nullptr);
    shadeBranch(fresnelMirror.rays, fresnelMirror.weight, RayKind::Reflection, depth, st,
                fresnelMirror.seen, key, nullptr);
    for (std::uint32_t m = bounce; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        const std::uint32_t bit = 1u << k;
        const Material& mat = scene_.materials[material[k]];
        // A ray below the weight limit brings no light (addSecondary's secondary() gives 0).
        if (mat.reflectivity > 0.0f) {
            const Rgb c = mirror.rays.active & bit ? mirror.seen[k] : Rgb(0.0f);
            color[k] += mat.reflectivity * c;
            if (splitMirror) {
                const ShadeSplit& seen = mirrorSplit[k];
                split[k].reflMod = mat.reflectivity * seen.mod;
                split[k].reflUv = seen.uv;
                split[k].reflDist = seen.hitDist;
                split[k].reflTexture = seen.texture;
                split[k].add += mat.reflectivity * seen.add;
            } else if (split) {
                split[k].add += mat.reflectivity * c;
            }
        }
        if (mat.transparency > 0.0f) {
            const Rgb t = through.rays.active & bit ? through.seen[k] : Rgb(0.0f);
            const Rgb r = fresnelMirror.rays.active & bit ? fresnelMirror.seen[k] : Rgb(0.0f);
            const Rgb c = mat.transparency * ((1.0f - fresnel[k]) * t + fresnel[k] * r);
            color[k] += c;
            if (split) split[k].add += c;
        }
    }
}

std::uint32_t Tracer::occludedLanes(const ShadowPacket& packet, std::size_t light,
                                    const std::uint32_t objects[], TestCounter& counter,
                                    std::uint64_t aside) const {
    if (lists_.kept() == 0)
        return occludedPacket(shadowScene_, packet, packet.active, aside, counter);
    std::uint32_t done = 0, traverse = 0;
    for (std::uint32_t left = packet.active; left;) {
        const std::uint32_t object = objects[__builtin_ctz(left)];
        std::uint32_t same = 0;  // branch-free over all lanes: the compiler's vector compare
        for (int k = 0; k < kShadowLanes; ++k) same |= std::uint32_t(objects[k] == object) << k;
        same &= left;
        left &= ~same;
        const std::uint32_t *begin, *end;
        if (lists_.find(light, object, begin, end))
            done |= occludedListed(shadowScene_, packet, same, begin, std::uint32_t(end - begin),
                                   aside, counter);
        else
            traverse |= same;
    }
    if (traverse) done |= occludedPacket(shadowScene_, packet, traverse, aside, counter);
    return done;
}

void Tracer::probeLanes(const PhongLanes& ph, const HitLanes& in, const SurfacePoint sp[],
                        std::uint64_t key[], ShadeSplit split[]) const {
    for (std::uint32_t m = in.lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        std::uint64_t lit = 0;
        for (int i = 0; i < ph.lights; ++i)
            if (ph.lit[i] >> k & 1u) lit |= lightBit(std::size_t(i));
        key[k] = mixKey(key[k], lit);
        if (!split) continue;
        // shadeSurface's split terms, operation for operation, from the lanes' light directions.
        const Material& mat = scene_.materials[sp[k].material];
        const int texture = options_.textures ? mat.texture : -1;
        const Vec3 n(ph.nx[k], ph.ny[k], ph.nz[k]);
        const Vec3 toEye = -Vec3(in.dx[k], in.dy[k], in.dz[k]);
        Rgb mod = unlitTerm(scene_.ambient, mat), spec(0.0f);
        for (int i = 0; i < ph.lights; ++i) {
            if (!(ph.lit[i] >> k & 1u)) continue;
            const Rgb& lightColor = scene_.lights[size_t(i)].color;
            mod += mat.diffuse * lightColor * ph.nDotL[i][k];
            if (mat.specular != Rgb(0.0f)) {
                const Vec3 l(ph.lx[i][k], ph.ly[i][k], ph.lz[i][k]);
                const float rDotV = glm::dot(reflect(-l, n), toEye);
                if (rDotV > 0.0f)
                    spec += mat.specular * lightColor * specularPower(rDotV, mat.shininess);
            }
        }
        const bool uv = uvTexture(texture);
        ShadeSplit& out = split[k];
        out = ShadeSplit{};
        out.lights = lit;
        out.material = sp[k].material;
        out.texture = uv ? texture : -1;
        out.mod = uv ? mod * sp[k].tint : mod * Rgb(ph.texR[k], ph.texG[k], ph.texB[k]);
        out.add = spec;
        out.uv = sp[k].uv;
    }
}

void Tracer::shadeBranch(ShadowPacket& packet, const float weight[], RayKind kind, int depth,
                         State& st, Rgb seen[], std::uint64_t key[], ShadeSplit split[]) const {
    if (!packet.active) return;
    const std::uint64_t traced = std::uint64_t(__builtin_popcount(packet.active));
    if (kind == RayKind::Refraction)
        st.stats.refraction += traced;
    else
        st.stats.reflection += traced;
    Scratch<Hit, kShadowLanes> hit;
    std::uint32_t object[kShadowLanes];
    const std::uint32_t met = closestPacket(shadowScene_, packet, hit.data(), object, st.counter);
    // The hits, in their lanes, the next level's; a miss sees the background.
    HitLanes next;
    next.setRays(packet);  // every lane defined (the packet was cleared)
    next.clearHits();
    std::uint64_t nextKey[kShadowLanes];
    for (std::uint32_t m = packet.active; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (!(met >> k & 1u)) {
            seen[k] = scene_.background;
            if (key) key[k] = mixKey(key[k], kNoObject);
            if (split) split[k].add = scene_.background;
            continue;
        }
        if (key) nextKey[k] = mixKey(key[k], scene_.objects[object[k]].id);
        next.add(k, hit[k].t, hit[k].leaf, object[k]);
    }
    next.fullHits = next.lanes;
    next.hits = hit.data();
    if (!next.lanes) return;
    Scratch<ShadeSplit, kShadowLanes> nextSplit;
    Rgb shaded[kShadowLanes];
    shadeLanes(next, depth + 1, weight, st, nullptr, shaded, key ? nextKey : nullptr,
               split ? nextSplit.data() : nullptr);
    for (std::uint32_t m = next.lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        seen[k] = shaded[k];
        if (key) key[k] = nextKey[k];
        if (split) {
            split[k] = nextSplit[k];
            split[k].hitDist = hit[k].t;
        }
    }
}

void Tracer::splitBackground(ShadeSplit& split) const {
    split = ShadeSplit{};
    split.add = scene_.background;
}

PixelSample Tracer::tracePixel(int x, int y, State& st, std::uint64_t lights,
                               ShadeSplit* split) const {
    return traceRay(camera_.primaryRay(x, y), st, lights, split);
}

PixelSample Tracer::traceRay(const Ray& ray, State& st, std::uint64_t lights,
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
