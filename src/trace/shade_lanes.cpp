// Tracer's shading over SIMD lanes: a packet of hits shaded together (surface points, textures,
// Phong and its shadow packets over lanes), its secondary rays traced and shaded as the next
// level's packets; each lane's colour bit for bit the single-ray shading's (shade.cpp).
#include <algorithm>

#include "core/scratch.h"
#include "lanes/phong_lanes.h"
#include "lanes/surface_lanes.h"
#include "lanes/texture_lanes.h"
#include "trace/shading_rules.h"
#include "trace/tracer.h"

namespace paprsek {

bool Tracer::lanesShading() const {
    return options_.shadowPackets && options_.anyHitShadows && options_.useBvh &&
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

// One packet's shading in progress (Tracer::shadeLanes), handed from phase to phase: the
// lanes' surface points (the kernel's lanes in `sl`, the others in `sp`), their materials and
// Phong inputs (`ph`), and what the later phases need to know of them.
struct Tracer::LaneShading {
    LaneShading(const HitLanes& hits, const std::vector<std::uint8_t>& uvMaterials)
        : in(hits), lanes(hits.lanes), first(__builtin_ctz(hits.lanes)), uvMaterial(uvMaterials) {}
    const HitLanes& in;
    const std::uint32_t lanes;
    const int first;
    const std::vector<std::uint8_t>& uvMaterial;
    PhongLanes ph;
    // World-space spheres and planes: their surface points over lanes (surfaceLanes, the
    // operations of surfaceAt); other shapes one at a time.
    SurfaceLanes sl;
    std::uint32_t kernelSurfaces =
        0;                         // lanes whose point the kernel gives (sl.spheres | sl.planes)
    bool oneLeaf = false;          // every lane on one object, seen from one side
    bool oneKernelLeaf = false;    // and that object the kernel's (kernelSurfaces == lanes)
    std::uint32_t outside = 0;     // lanes whose ray meets the surface from outside
    std::uint32_t tinted = 0;      // lanes whose point carries a vertex colour
    std::uint32_t bounce = 0;      // lanes whose material reflects or transmits
    std::uint32_t imageLanes = 0;  // lanes of several materials with image textures
    int imageTexture[kShadowLanes];
    alignas(64) float u[kShadowLanes] = {}, v[kShadowLanes] = {};
    // Each lane's surface point: the scalar lanes' written at once, the kernel's lanes' only
    // where something needs one as a whole (point(k)); their materials and coordinates are read
    // from the lanes.
    Scratch<SurfacePoint, kShadowLanes> sp;
    std::uint32_t material[kShadowLanes];
    std::uint32_t pointed = 0;  // lanes whose sp[] is written

    // A kernel lane's texture coordinates, as surfaceAt gives them (a sphere placed by a
    // rotation reads them in its textures' frame).
    Vec2 laneUv(int k) const {
        if (sl.planes >> k & 1u) return Vec2(sl.u[k], sl.v[k]);
        if (!uvMaterial[material[k]]) return Vec2(0.0f);
        const Vec3 n(sl.nx[k], sl.ny[k], sl.nz[k]);
        return sphereUvAt(*worldForm(*in.leaf[k]).sphere, n);
    }
    // Any lane's texture coordinates.
    Vec2 uvOf(int k) const { return kernelSurfaces >> k & 1u ? laneUv(k) : sp[k].uv; }
    // The point surfaceAt would give, from the kernel's lanes.
    const SurfacePoint& point(int k) {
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
    }
    // Lane k's shape into the kernel's lanes, if the kernel takes it (a world-space sphere or
    // plane, not seen from inside): its fields written, the mask of its kind returned.
    std::uint32_t* kernelShape(int k, const Primitive& leaf, bool flip) {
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
    }
};

void Tracer::shadeLanes(const HitLanes& in, int depth, const float weight[], State& st,
                        Vec3 normal[], Rgb color[], std::uint64_t key[], ShadeSplit split[]) const {
    static_assert(kShadowLanes == kPhongLanes, "one packet of hits, shadowed and shaded");
    if (!in.lanes) return;
    LaneShading ls(in, uvMaterial_);
    ls.ph.lights = int(scene_.lights.size());
    laneSurfaces(ls);
    laneMaterials(ls);
    laneLights(ls, st, color);
    if (normal)
        for (std::uint32_t m = ls.lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            normal[k] = ls.kernelSurfaces >> k & 1u ? Vec3(ls.sl.nx[k], ls.sl.ny[k], ls.sl.nz[k])
                                                    : ls.sp[k].n;
        }
    if (key) {
        for (std::uint32_t m = ls.lanes; m; m &= m - 1) ls.point(__builtin_ctz(m));
        probeLanes(ls.ph, in, ls.sp.data(), key, split);
    }
    if (depth >= maxDepth_) return;
    laneSecondaries(ls, depth, weight, st, color, key, split);
}

PAPRSEK_ALWAYS_INLINE void Tracer::laneSurfaces(LaneShading& ls) const {
    const HitLanes& in = ls.in;
    const std::uint32_t lanes = ls.lanes;
    const int first = ls.first;
    SurfaceLanes& sl = ls.sl;
    PhongLanes& ph = ls.ph;
    // Every lane on one object, seen from one side? (All lanes' leaves are defined.)
    const Primitive* const leaf0 = in.leaf[first];
    std::uint32_t otherLeaf = 0;
    for (int k = 0; k < kShadowLanes; ++k) otherLeaf |= std::uint32_t(in.leaf[k] != leaf0) << k;
    bool oneLeaf = !(otherLeaf & lanes);
    const bool flip0 = in.flip(first);
    if (in.fullHits & lanes)  // (only a full hit can be flipped)
        for (std::uint32_t m = lanes; m && oneLeaf; m &= m - 1)
            oneLeaf = in.flip(__builtin_ctz(m)) == flip0;
    ls.oneLeaf = oneLeaf;
    std::uint32_t kernelLanes = 0;
    if (oneLeaf) {
        if (std::uint32_t* kind = ls.kernelShape(first, *leaf0, flip0)) {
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
            if (std::uint32_t* kind = ls.kernelShape(k, *in.leaf[k], in.flip(k))) {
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
    ls.kernelSurfaces = laneSurfaces;
    if (laneSurfaces) {
        surfaceLanes(sl, ph);
        ls.outside = sl.outside & laneSurfaces;
    }
    ls.pointed = ~laneSurfaces;
    ls.oneKernelLeaf = oneLeaf && laneSurfaces;  // then laneSurfaces == lanes
    if (ls.oneKernelLeaf) {
        std::fill(ls.material, ls.material + kShadowLanes, leaf0->material);
    } else {
        for (std::uint32_t m = laneSurfaces; m; m &= m - 1)
            ls.material[__builtin_ctz(m)] = in.leaf[__builtin_ctz(m)]->material;
    }
    for (std::uint32_t m = lanes & ~laneSurfaces; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        // surfaceAt, and the side seen as the kernel gives it for its lanes.
        const Ray ray = in.ray(k);
        SurfacePoint& p = ls.sp[k];
        surface(ray, in.hit(k), p);
        if (p.tint != Rgb(1.0f)) ls.tinted |= 1u << k;
        const bool out = glm::dot(ray.dir, p.ng) < 0.0f;
        ls.outside |= std::uint32_t(out) << k;
        const Vec3 n = out ? p.n : -p.n;
        const Vec3 toEye = -ray.dir;
        const Vec3 ng = out ? p.ng : -p.ng;
        ph.nx[k] = n.x, ph.ny[k] = n.y, ph.nz[k] = n.z;
        ph.px[k] = p.p.x, ph.py[k] = p.p.y, ph.pz[k] = p.p.z;
        ph.perr[k] = p.pError;
        ph.gx[k] = ng.x, ph.gy[k] = ng.y, ph.gz[k] = ng.z;
        ph.ex[k] = toEye.x, ph.ey[k] = toEye.y, ph.ez[k] = toEye.z;
        ls.material[k] = p.material;
    }
}

namespace {
bool bounces(const Material& mat) {
    return mat.reflectivity > 0.0f || mat.transparency > 0.0f;
}
void setMaterial(PhongLanes& ph, int k, const Material& mat, const Rgb& amb) {
    ph.ambR[k] = amb.r, ph.ambG[k] = amb.g, ph.ambB[k] = amb.b;
    ph.difR[k] = mat.diffuse.r, ph.difG[k] = mat.diffuse.g, ph.difB[k] = mat.diffuse.b;
    ph.speR[k] = mat.specular.r, ph.speG[k] = mat.specular.g, ph.speB[k] = mat.specular.b;
    ph.shininess[k] = mat.shininess;
}
}  // namespace

PAPRSEK_ALWAYS_INLINE void Tracer::laneMaterials(LaneShading& ls) const {
    // shadeSurface's direct part up to the lights: the texel and the material's terms. One
    // material for the whole packet is the usual case (a tile on one object), filled as such;
    // otherwise lane by lane.
    const std::uint32_t lanes = ls.lanes;
    const int first = ls.first;
    PhongLanes& ph = ls.ph;
    bool oneMaterial = true;
    if (!ls.oneKernelLeaf)
        for (std::uint32_t m = lanes; m; m &= m - 1)
            oneMaterial &= ls.material[__builtin_ctz(m)] == ls.material[first];
    auto isImage = [&](int texture) {
        return texture >= 0 && scene_.textures[size_t(texture)].kind() == TextureKind::Image;
    };
    auto texel = [&](int k, int texture) {  // image textures are read below, over lanes
        Rgb tex(1.0f);
        if (isImage(texture)) {
            const Vec2 uv = ls.uvOf(k);
            ls.u[k] = uv.x;
            ls.v[k] = uv.y;
        } else if (texture >= 0) {
            const SurfacePoint& s = ls.point(k);
            tex = scene_.textures[size_t(texture)].eval(s.uv, s.objectPoint);
        }
        ph.texR[k] = tex.r, ph.texG[k] = tex.g, ph.texB[k] = tex.b;
    };
    int oneImage = -1;  // the image texture of every lane, when they share one
    if (oneMaterial) {
        const Material& mat = scene_.materials[ls.material[first]];
        const int texture = options_.textures ? mat.texture : -1;
        const Rgb amb = unlitTerm(scene_.ambient, mat);
        if (isImage(texture)) {  // the lanes' coordinates; the texels are read below
            oneImage = texture;
            if (ls.sl.planes == lanes && lanes == (1u << kPhongLanes) - 1u) {  // (all written)
                std::copy(ls.sl.u, ls.sl.u + kPhongLanes, ls.u);
                std::copy(ls.sl.v, ls.sl.v + kPhongLanes, ls.v);
            } else {
                for (std::uint32_t m = lanes; m; m &= m - 1) {
                    const int k = __builtin_ctz(m);
                    const Vec2 uv = ls.uvOf(k);
                    ls.u[k] = uv.x;
                    ls.v[k] = uv.y;
                }
            }
        } else if (texture < 0) {
            std::fill(ph.texR, ph.texR + kPhongLanes, 1.0f);
            std::fill(ph.texG, ph.texG + kPhongLanes, 1.0f);
            std::fill(ph.texB, ph.texB + kPhongLanes, 1.0f);
        } else {
            for (std::uint32_t m = lanes; m; m &= m - 1) texel(__builtin_ctz(m), texture);
        }
        for (int k = 0; k < kPhongLanes; ++k) setMaterial(ph, k, mat, amb);  // broadcast stores
        if (mat.specular != Rgb(0.0f)) ph.specular = lanes;
        if (bounces(mat)) ls.bounce = lanes;
    } else {
        for (std::uint32_t m = lanes; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            const Material& mat = scene_.materials[ls.material[k]];
            const int texture = options_.textures ? mat.texture : -1;
            texel(k, texture);
            if (isImage(texture)) {
                ls.imageTexture[k] = texture;
                ls.imageLanes |= 1u << k;
            }
            setMaterial(ph, k, mat, unlitTerm(scene_.ambient, mat));
            if (mat.specular != Rgb(0.0f)) ph.specular |= 1u << k;
            if (bounces(mat)) ls.bounce |= 1u << k;
        }
    }
    // Image textures: Texture::eval over lanes, one call per texture of the tile.
    if (oneImage >= 0)
        imageTexelLanes(scene_.textures[size_t(oneImage)], ls.u, ls.v, lanes, ph.texR, ph.texG,
                        ph.texB);
    for (std::uint32_t left = ls.imageLanes; left;) {
        const int texture = ls.imageTexture[__builtin_ctz(left)];
        std::uint32_t same = 0;
        for (std::uint32_t m = left; m; m &= m - 1)
            if (ls.imageTexture[__builtin_ctz(m)] == texture) same |= 1u << __builtin_ctz(m);
        imageTexelLanes(scene_.textures[size_t(texture)], ls.u, ls.v, same, ph.texR, ph.texG,
                        ph.texB);
        left &= ~same;
    }
    for (std::uint32_t m = ls.tinted; m; m &= m - 1) {  // a mesh's vertex colours, as
        const int k = __builtin_ctz(m);                 // shadeSurface multiplies them
        ph.texR[k] *= ls.sp[k].tint.r;
        ph.texG[k] *= ls.sp[k].tint.g;
        ph.texB[k] *= ls.sp[k].tint.b;
    }
    for (std::uint32_t m = ~lanes & ((1u << kPhongLanes) - 1u); m; m &= m - 1) {
        const int k = __builtin_ctz(m);  // lanes without a point: defined, unused
        ph.nx[k] = ph.ny[k] = ph.nz[k] = ph.ex[k] = ph.ey[k] = ph.ez[k] = 0.0f;
        ph.px[k] = ph.py[k] = ph.pz[k] = ph.gx[k] = ph.gy[k] = ph.gz[k] = ph.perr[k] = 0.0f;
        ph.texR[k] = ph.texG[k] = ph.texB[k] = ph.ambR[k] = ph.ambG[k] = ph.ambB[k] = 0.0f;
        ph.difR[k] = ph.difG[k] = ph.difB[k] = ph.speR[k] = ph.speG[k] = ph.speB[k] = 0.0f;
        ph.shininess[k] = 1.0f;
    }
}

PAPRSEK_ALWAYS_INLINE void Tracer::laneLights(LaneShading& ls, State& st, Rgb color[]) const {
    PhongLanes& ph = ls.ph;
    // The points' box, for the planes that each light's rays cannot meet.
    Aabb points;
    if (!lightPlanes_.empty()) {
        float lo[3], hi[3];
        pointBoxLanes(ph, ls.lanes, lo, hi);
        points = Aabb{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])};
    }
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
        // lightRayLanes writes every group of lanes that has a ray, and phongLanes reads only
        // those: the light's other lanes are left unwritten.
        ShadowPacket packet;
        ph.lightColor[i] = scene_.lights[i].color;
        lightRayLanes(ph, int(i), scene_.lights[i].position, scene_.scale, ls.lanes, packet);
        if (!packet.active) continue;
        st.stats.shadow += std::uint64_t(__builtin_popcount(packet.active));
        ph.lit[i] = packet.active &
                    ~occludedLanes(packet, i, ls.in.object, st.counter, planesAside(points, i));
    }
    phongLanes(ph, ls.lanes, color);
}

PAPRSEK_ALWAYS_INLINE void Tracer::laneSecondaries(LaneShading& ls, int depth, const float weight[],
                                                   State& st, Rgb color[], std::uint64_t key[],
                                                   ShadeSplit split[]) const {
    // The secondary light, addSecondary's, level by level: each lane's mirror ray (a reflecting
    // material), refracted ray and Fresnel-reflected ray (a transparent one) join one packet per
    // kind; each packet is traced and its hits shaded together, one level deeper, and the colours
    // are added in addSecondary's order, so each lane's colour is still its bit for bit.
    const float minWeight = options_.minWeight;
    const std::uint32_t bounce = ls.bounce;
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
    mirrorRayLanes(ls.ph, bounce, scene_.scale, mirrors);
    for (std::uint32_t m = bounce; m; m &= m - 1) {  // the lanes with reflected or refracted light
        const int k = __builtin_ctz(m);
        const Material& mat = scene_.materials[ls.material[k]];
        const Ray reflected{Vec3(mirrors.ox[k], mirrors.oy[k], mirrors.oz[k]),
                            Vec3(mirrors.dx[k], mirrors.dy[k], mirrors.dz[k])};
        if (mat.reflectivity > 0.0f && weight[k] * mat.reflectivity >= minWeight)
            mirror.add(k, reflected, weight[k] * mat.reflectivity);
        if (!(mat.transparency > 0.0f)) continue;
        const SecondaryRays next = secondaryRays(
            ls.in.ray(k), ls.point(k), (ls.outside >> k & 1u) != 0, mat, scene_.scale, &reflected);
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
        for (std::uint32_t m = ls.lanes; m; m &= m - 1)
            mirrorSplit[__builtin_ctz(m)] = ShadeSplit{};
    shadeBranch(mirror.rays, mirror.weight, RayKind::Reflection, depth, st, mirror.seen, key,
                splitMirror ? mirrorSplit.data() : nullptr);
    shadeBranch(through.rays, through.weight, RayKind::Refraction, depth, st, through.seen, key,
                nullptr);
    shadeBranch(fresnelMirror.rays, fresnelMirror.weight, RayKind::Reflection, depth, st,
                fresnelMirror.seen, key, nullptr);
    for (std::uint32_t m = bounce; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        const std::uint32_t bit = 1u << k;
        const Material& mat = scene_.materials[ls.material[k]];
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
    const std::uint32_t met =
        queries_ ? queries_->closestLanes(packet, packet.active, hit.data(), object, st.counter)
                 : closestPacket(shadowScene_, packet, hit.data(), object, st.counter);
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

}  // namespace paprsek
