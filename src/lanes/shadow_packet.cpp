// The shadow packet kernel (lanes/shadow_packet.h), compiled once per SIMD target.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/shadow_packet.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "lanes/lane_ops-inl.h"
#include "lanes/packet_ops-inl.h"

#include "geometry/bvh.h"
#include "geometry/mesh.h"
#include "lanes/mesh_lanes.h"
#include "lanes/shadow_packet.h"
#include "scene/scene.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace {

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

using ops::bitsOf;  // the mask bits of a comparison, lane 0 lowest

using ops::Inverse;
using ops::inverseOf;
using ops::slabMask;

// The roots of an untransformed sphere for one SIMD group of lanes, sphereRootsUnit's
// operations in its order: `valid` where the line meets the sphere (and q is not 0), t0 <= t1.
struct SphereRoots {
    V t0, t1;
    hn::Mask<D> valid;
};
HWY_INLINE SphereRoots sphereRootsLanes(const glm::vec4& s, const ShadowPacket& p, size_t g) {
    const D d;
    const V cx = hn::Set(d, s.x), cy = hn::Set(d, s.y), cz = hn::Set(d, s.z);
    const V rr = hn::Set(d, s.w * s.w);
    const V zero = hn::Zero(d);
    const V ocx = hn::Sub(hn::LoadU(d, p.ox + g), cx);
    const V ocy = hn::Sub(hn::LoadU(d, p.oy + g), cy);
    const V ocz = hn::Sub(hn::LoadU(d, p.oz + g), cz);
    const V dx = hn::LoadU(d, p.dx + g), dy = hn::LoadU(d, p.dy + g), dz = hn::LoadU(d, p.dz + g);
    // glm::dot sums (x + y) + z.
    const V b = hn::Add(hn::Add(hn::Mul(ocx, dx), hn::Mul(ocy, dy)), hn::Mul(ocz, dz));
    const V fx = hn::Sub(ocx, hn::Mul(b, dx)), fy = hn::Sub(ocy, hn::Mul(b, dy)),
            fz = hn::Sub(ocz, hn::Mul(b, dz));
    const V ff = hn::Add(hn::Add(hn::Mul(fx, fx), hn::Mul(fy, fy)), hn::Mul(fz, fz));
    const V disc = hn::Sub(rr, ff);
    const auto meets = hn::Not(hn::Lt(disc, zero));
    if (hn::AllFalse(d, meets)) return SphereRoots{zero, zero, meets};
    const V sq = hn::Sqrt(disc);
    const V nb = hn::Neg(b);
    const V q = hn::IfThenElse(hn::Gt(b, zero), hn::Sub(nb, sq), hn::Add(nb, sq));
    const V oo = hn::Add(hn::Add(hn::Mul(ocx, ocx), hn::Mul(ocy, ocy)), hn::Mul(ocz, ocz));
    const V c = hn::Sub(oo, rr);
    const V r0 = hn::Div(c, q), r1 = q;
    const auto swap = hn::Gt(r0, r1);
    return SphereRoots{hn::IfThenElse(swap, r1, r0), hn::IfThenElse(swap, r0, r1),
                       hn::And(meets, hn::Not(hn::Eq(q, zero)))};
}

// An untransformed sphere against the lanes in `mask`: sphereRootsUnit and pickRoot over
// (0, tMax), operation for operation. Returns the lanes it hits; where tOut is given, it receives
// pickRoot's root of those lanes.
HWY_INLINE std::uint32_t sphereMask(const glm::vec4& s, const ShadowPacket& p, std::uint32_t mask,
                                    float* tOut = nullptr) {
    const D d;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V zero = hn::Zero(d);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kShadowLanes); g += N) {
        if (!((mask >> g) & group)) continue;
        const SphereRoots r = sphereRootsLanes(s, p, g);
        if (hn::AllFalse(d, r.valid)) continue;
        const V tMax = hn::LoadU(d, p.tMax + g);
        const auto in0 = hn::And(hn::Gt(r.t0, zero), hn::Lt(r.t0, tMax));
        const auto in1 = hn::And(hn::Gt(r.t1, zero), hn::Lt(r.t1, tMax));
        const auto hit = hn::And(r.valid, hn::Or(in0, in1));
        if (tOut) hn::StoreU(hn::IfThenElse(in0, r.t0, r.t1), d, tOut + g);
        out |= bitsOf(d, hit) << g;
    }
    return out & mask;
}

// An untransformed plane (normal, offset) against the lanes in `mask`: intersect's plane test,
// offset - dot(n, o) over dot(n, d), within (0, tMax). Returns the lanes it hits; where tOut is
// given, it receives their distances.
HWY_INLINE std::uint32_t planeMask(const glm::vec4& pl, const ShadowPacket& p, std::uint32_t mask,
                                   float* tOut = nullptr) {
    const D d;
    const size_t N = hn::Lanes(d);
    const std::uint32_t group = N >= 32 ? ~0u : (1u << N) - 1u;
    const V nx = hn::Set(d, pl.x), ny = hn::Set(d, pl.y), nz = hn::Set(d, pl.z);
    const V offset = hn::Set(d, pl.w), zero = hn::Zero(d);
    std::uint32_t out = 0;
    for (size_t g = 0; g < size_t(kShadowLanes); g += N) {
        if (!((mask >> g) & group)) continue;
        const V no = hn::Add(
            hn::Add(hn::Mul(nx, hn::LoadU(d, p.ox + g)), hn::Mul(ny, hn::LoadU(d, p.oy + g))),
            hn::Mul(nz, hn::LoadU(d, p.oz + g)));
        const V den = hn::Add(
            hn::Add(hn::Mul(nx, hn::LoadU(d, p.dx + g)), hn::Mul(ny, hn::LoadU(d, p.dy + g))),
            hn::Mul(nz, hn::LoadU(d, p.dz + g)));
        const auto nonZero = hn::Not(hn::Eq(den, zero));
        const V t = hn::Div(hn::Sub(offset, no), hn::IfThenElse(nonZero, den, hn::Set(d, 1.0f)));
        const auto in = hn::And(hn::Gt(t, zero), hn::Lt(t, hn::LoadU(d, p.tMax + g)));
        if (tOut) hn::StoreU(t, d, tOut + g);
        out |= bitsOf(d, hn::And(nonZero, in)) << g;
    }
    return out & mask;
}

// Any object of one leaf entry against the lanes in `mask`; returns the lanes occluded.
HWY_INLINE std::uint32_t objectMask(const ShadowScene& ss, std::uint32_t object, const glm::vec4& s,
                                    const ShadowPacket& p, std::uint32_t mask,
                                    TestCounter& counter) {
    if (s.w >= 0.0f) {
        counter.tests += std::uint64_t(__builtin_popcount(mask));
        return sphereMask(s, p, mask);
    }
    if (const MeshData* mesh = ss.meshes[object]) return occludedMeshLanes(*mesh, p, mask, counter);
    const Primitive& prim = ss.scene->objects[object].prim;
    std::uint32_t out = 0;
    for (std::uint32_t m = mask; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (occluded(prim, p.ray(k), Interval{0.0f, p.tMax[k]}, counter)) out |= 1u << k;
    }
    return out;
}

// Child c of a wide node against the lanes in `mask` (slabMask).
template <bool kEnter>
HWY_INLINE std::uint32_t boxMask(const Bvh4Node& n, int c, const ShadowPacket& p, const Inverse& l,
                                 std::uint32_t mask, float& enter) {
    const float lo[3] = {n.lo[0][c], n.lo[1][c], n.lo[2][c]};
    const float hi[3] = {n.hi[0][c], n.hi[1][c], n.hi[2][c]};
    return slabMask<kEnter>(lo, hi, p, l, p.tMax, mask, enter);
}

// The lanes of `active` that one of the scene's planes occludes.
HWY_INLINE std::uint32_t planesMask(const ShadowScene& ss, const ShadowPacket& p,
                                    std::uint32_t active, std::uint64_t skip,
                                    TestCounter& counter) {
    const Scene& scene = *ss.scene;
    std::uint32_t done = 0;
    for (size_t i = 0; i < scene.planes.size(); ++i) {
        if (i < 64 && (skip >> i & 1u)) continue;
        const std::uint32_t live = active & ~done;
        if (ss.planeLanes[i]) {
            counter.tests += std::uint64_t(__builtin_popcount(live));
            done |= planeMask(ss.planes[i], p, live);
        } else {
            done |= objectMask(ss, scene.planes[i], ss.spheres[scene.planes[i]], p, live, counter);
        }
        if (done == active) break;
    }
    return done;
}

}  // namespace

std::uint32_t OccludedListed(const ShadowScene& ss, const ShadowPacket& p, std::uint32_t active,
                             const std::uint32_t* items, std::uint32_t count,
                             std::uint64_t skipPlanes, TestCounter& counter) {
    std::uint32_t done = planesMask(ss, p, active, skipPlanes, counter);
    Inverse l;
    bool inverse = false;
    for (std::uint32_t i = 0; i < count && done != active; ++i) {
        const std::uint32_t o = items[i];
        std::uint32_t live = active & ~done;
        if (!(ss.spheres[o].w >= 0.0f)) {
            // Other shapes cost more than a box: the lanes that meet the object's box (which
            // the BVH's boxes around it hold), as its leaf would be reached.
            if (!inverse) l = inverseOf(p), inverse = true;
            const Aabb& b = ss.scene->objects[o].prim.bounds;
            const float lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
            float unused;
            live = slabMask<false>(lo, hi, p, l, p.tMax, live, unused);
            if (!live) continue;
        }
        done |= objectMask(ss, o, ss.spheres[o], p, live, counter);
    }
    return done;
}

std::uint32_t OccludedPacket(const ShadowScene& ss, const ShadowPacket& p, std::uint32_t active,
                             std::uint64_t skipPlanes, TestCounter& counter) {
    const Scene& scene = *ss.scene;
    std::uint32_t done = planesMask(ss, p, active, skipPlanes, counter);  // the lanes occluded
    if (done == active) return done;
    const std::vector<Bvh4Node>& nodes = scene.bvh.wideNodes();
    if (nodes.empty()) return done;

    const Inverse l = inverseOf(p);
    struct Entry {
        std::uint32_t child, count, mask;
    };
    Entry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    Entry cur{0, 0, active & ~done};
    for (;;) {
        const std::uint32_t mask = cur.mask & ~done;
        if (mask) {
            if (cur.count > 0) {
                for (std::uint32_t i = 0; i < cur.count; ++i) {
                    const std::uint32_t live = mask & ~done;
                    if (!live) break;
                    const std::uint32_t j = cur.child + i;  // leaf slot: contiguous
                    done |= objectMask(ss, ss.leafObjects[j], ss.leafSpheres[j], p, live, counter);
                }
                if (done == active) return done;
            } else {
                const Bvh4Node& n = nodes[cur.child];
                for (int c = 0; c < 4; ++c) {
                    if (!(n.used >> c & 1u)) continue;
                    float unused;
                    const std::uint32_t m = boxMask<false>(n, c, p, l, mask, unused);
                    if (m) stack[top++] = Entry{n.child[c], n.count[c], m};
                }
            }
        }
        if (top == 0) return done;
        cur = stack[--top];
    }
}

// closestOver's rule for a lane's candidate: nearer, or as near (the interval ends just above the
// best distance) and of a lower index.
namespace {
struct ClosestState {
    const ShadowScene& ss;
    ShadowPacket& p;
    Hit* hits;
    std::uint32_t* objects;
    std::uint32_t found = 0;
    HWY_INLINE void take(int k, const Hit& h, std::uint32_t object) {
        if ((found >> k & 1u) && !(h.t < hits[k].t || object < objects[k])) return;
        hits[k] = h;
        objects[k] = object;
        p.tMax[k] = nextUp(h.t);
        found |= 1u << k;
    }
    // Lanes `hit` of a lane test with distances t, on `object`.
    HWY_INLINE void takeLanes(std::uint32_t hit, const float* t, std::uint32_t object) {
        const Primitive* prim = &ss.scene->objects[object].prim;
        for (std::uint32_t m = hit; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            take(k, Hit{t[k], prim, 0, 0.0f, 0.0f, false}, object);
        }
    }
    HWY_INLINE void object(std::uint32_t object, const glm::vec4& s, std::uint32_t mask,
                           TestCounter& counter) {
        alignas(64) float t[kShadowLanes];
        if (s.w >= 0.0f) {
            counter.tests += std::uint64_t(__builtin_popcount(mask));
            takeLanes(sphereMask(s, p, mask, t), t, object);
            return;
        }
        const Primitive& prim = ss.scene->objects[object].prim;
        if (const MeshData* mesh = ss.meshes[object]) {
            MeshLaneHits mh;
            for (std::uint32_t m = closestMeshLanes(*mesh, p, mask, mh, counter); m; m &= m - 1) {
                const int k = __builtin_ctz(m);
                take(k, Hit{mh.t[k], &prim, mh.triangle[k], mh.b1[k], mh.b2[k], false}, object);
            }
            return;
        }
        for (std::uint32_t m = mask; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            Hit h;
            if (intersect(prim, p.ray(k), Interval{0.0f, p.tMax[k]}, h, counter))
                take(k, h, object);
        }
    }
};
}  // namespace

std::uint32_t ClosestPacket(const ShadowScene& ss, ShadowPacket& p, Hit hits[],
                            std::uint32_t objects[], TestCounter& counter) {
    const Scene& scene = *ss.scene;
    ClosestState cs{ss, p, hits, objects};
    const std::uint32_t active = p.active;
    for (size_t i = 0; i < scene.planes.size(); ++i) {
        if (ss.planeLanes[i]) {
            alignas(64) float t[kShadowLanes];
            counter.tests += std::uint64_t(__builtin_popcount(active));
            cs.takeLanes(planeMask(ss.planes[i], p, active, t), t, scene.planes[i]);
        } else {
            cs.object(scene.planes[i], ss.spheres[scene.planes[i]], active, counter);
        }
    }
    const std::vector<Bvh4Node>& nodes = scene.bvh.wideNodes();
    if (nodes.empty()) return cs.found;
    const Inverse l = inverseOf(p);
    struct Entry {
        std::uint32_t child, count, mask;
        float enter;
    };
    Entry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    Entry cur{0, 0, active, 0.0f};
    for (;;) {
        if (cur.count > 0) {
            for (std::uint32_t i = 0; i < cur.count; ++i)
                cs.object(ss.leafObjects[cur.child + i], ss.leafSpheres[cur.child + i], cur.mask,
                          counter);
        } else {
            const Bvh4Node& n = nodes[cur.child];
            Entry children[4];
            int hitCount = 0;
            for (int c = 0; c < 4; ++c) {
                if (!(n.used >> c & 1u)) continue;
                float enter;
                const std::uint32_t m = boxMask<true>(n, c, p, l, cur.mask, enter);
                if (!m) continue;
                // Nearest first: kept sorted by entry distance, farthest at the front.
                int j = hitCount++;
                for (; j > 0 && children[j - 1].enter < enter; --j) children[j] = children[j - 1];
                children[j] = Entry{n.child[c], n.count[c], m, enter};
            }
            for (int j = 0; j < hitCount; ++j) stack[top++] = children[j];
        }
        // Entries that every lane's closest hit since has passed are skipped.
        for (;;) {
            if (top == 0) return cs.found;
            cur = stack[--top];
            float reach = 0.0f;
            for (std::uint32_t m = cur.mask; m; m &= m - 1)
                reach = std::max(reach, p.tMax[__builtin_ctz(m)]);
            if (!(cur.enter > reach)) break;
        }
    }
}

std::uint64_t PlanesAsideLanes(const LightPlaneSides& s, const float lo[3], const float hi[3],
                               float grow) {
    const D d;
    const size_t N = hn::Lanes(d);
    const V zero = hn::Zero(d);
    const V l[3] = {hn::Set(d, lo[0]), hn::Set(d, lo[1]), hn::Set(d, lo[2])};
    const V h[3] = {hn::Set(d, hi[0]), hn::Set(d, hi[1]), hn::Set(d, hi[2])};
    const V growV = hn::Set(d, grow);
    const float* n[3] = {s.nx.data(), s.ny.data(), s.nz.data()};
    std::uint64_t out = 0;
    for (size_t g = 0; g < s.side.size(); g += N) {
        const V c = hn::LoadU(d, s.c.data() + g);
        V near = hn::Neg(c), far = near;
        for (int a = 0; a < 3; ++a) {
            const V na = hn::LoadU(d, n[a] + g);
            const V t0 = hn::Mul(na, l[a]), t1 = hn::Mul(na, h[a]);
            near = hn::Add(near, hn::Min(t0, t1));
            far = hn::Add(far, hn::Max(t0, t1));
        }
        const V side = hn::LoadU(d, s.side.data() + g);
        const V least = hn::IfThenElse(hn::Gt(side, zero), near, hn::Neg(far));
        const auto ok = hn::And(hn::Ne(side, zero),
                                hn::Ge(least, hn::Add(hn::LoadU(d, s.margin.data() + g), growV)));
        out |= std::uint64_t(bitsOf(d, ok)) << g;
    }
    return out;
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(OccludedPacket);
HWY_EXPORT(OccludedListed);
HWY_EXPORT(ClosestPacket);
HWY_EXPORT(PlanesAsideLanes);

std::uint64_t planesAsideLanes(const LightPlaneSides& sides, const float lo[3], const float hi[3],
                               float grow) {
    return HWY_DYNAMIC_DISPATCH(PlanesAsideLanes)(sides, lo, hi, grow);
}

ShadowScene::ShadowScene(const Scene& s)
    : scene(&s),
      spheres(s.objects.size(), glm::vec4(-1.0f)),
      meshes(s.objects.size(), nullptr),
      planes(s.planes.size(), glm::vec4(0.0f)),
      planeLanes(s.planes.size(), 0) {
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const WorldForm f = worldForm(s.objects[i].prim);
        if (const Sphere* sp = f.sphere) spheres[i] = glm::vec4(sp->center, sp->radius);
        meshes[i] = f.mesh;
    }
    const std::vector<std::uint32_t>& indices = s.bvh.indices();
    leafObjects.resize(indices.size());
    leafSpheres.resize(indices.size());
    for (size_t j = 0; j < indices.size(); ++j) {
        leafObjects[j] = s.bounded[indices[j]];
        leafSpheres[j] = spheres[leafObjects[j]];
    }
    for (size_t i = 0; i < s.planes.size(); ++i) {
        if (const Plane* pl = worldForm(s.objects[s.planes[i]].prim).plane) {
            planes[i] = glm::vec4(pl->normal, pl->offset);
            planeLanes[i] = 1;
        }
    }
}

std::uint32_t occludedPacket(const ShadowScene& scene, const ShadowPacket& packet,
                             std::uint32_t lanes, std::uint64_t skipPlanes, TestCounter& counter) {
    return HWY_DYNAMIC_DISPATCH(OccludedPacket)(scene, packet, lanes & packet.active, skipPlanes,
                                                counter);
}

std::uint32_t occludedListed(const ShadowScene& scene, const ShadowPacket& packet,
                             std::uint32_t lanes, const std::uint32_t* objects, std::uint32_t count,
                             std::uint64_t skipPlanes, TestCounter& counter) {
    return HWY_DYNAMIC_DISPATCH(OccludedListed)(scene, packet, lanes & packet.active, objects,
                                                count, skipPlanes, counter);
}

std::uint32_t closestPacket(const ShadowScene& scene, ShadowPacket& packet, Hit hits[],
                            std::uint32_t objects[], TestCounter& counter) {
    return HWY_DYNAMIC_DISPATCH(ClosestPacket)(scene, packet, hits, objects, counter);
}

}  // namespace paprsek
#endif  // HWY_ONCE
