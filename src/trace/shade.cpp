// Tracer's Whitted shading of single rays: Phong with shadows, textures, and the reflected and
// refracted rays of the ray tree (thesis section 2.4); primary hits with the grid's split.
#include <algorithm>

#include "trace/shading_rules.h"
#include "trace/tracer.h"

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

SecondaryRays secondaryRays(const Ray& ray, const SurfacePoint& sp, bool outside,
                            const Material& mat, float sceneScale, const Ray* mirrorRay) {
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

void Tracer::splitBackground(ShadeSplit& split) const {
    split = ShadeSplit{};
    split.add = scene_.background;
}

}  // namespace paprsek
