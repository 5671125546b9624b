// The Whitted ray tracer: the correctness reference for every faster path in paprsek.
//
// Closest hit through the BVH (planes beside it); hard shadows from any-hit shadow rays; Phong per
// light; recursive reflection and refraction (Snell, total internal reflection, Schlick's Fresnel
// weight) to a configurable depth (thesis chapter 2). The quality-neutral optimisations of the
// thesis's section 3.1 are switches in TraceOptions; each leaves every pixel unchanged.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/object_id.h"
#include "lanes/primary_lanes.h"
#include "lanes/shadow_packet.h"
#include "scene/scene.h"
#include "trace/occluder_lists.h"

namespace paprsek {

struct PhongLanes;

struct TraceOptions {
    int maxDepth = -1;  // reflection/refraction depth; -1: the scene's
    // 3.1.1: the per-frame constant C = |o-c|^2 - r^2 of primary rays (and a plane's numerator)
    // computed once a frame; off, each test computes it again (the same value, bit for bit).
    bool precompute = true;
    bool cameraSpace = true;  // 3.1.2.1: primary rays relative to the camera origin
    // 3.1.6 for primary rays: 4x4 packets through the BVH over SIMD lanes, and 16x16 tiles of
    // them walked together where the frame's constants are precomputed; off, one ray at a time.
    bool primaryPackets = true;
    bool anyHitShadows = true;  // 3.1.2.2: shadow rays stop at the first occluder
    bool shadowCache = true;    // 3.1.5.1: each light tests its last occluder first
    // 3.1.6 for shadows: the shadow rays of a packet of primary hits traverse the BVH together,
    // over SIMD lanes (lanes/shadow_packet.h); the same occlusion, ray for ray.
    bool shadowPackets = true;
    // 3.1.5.2: per light and object, the objects that can lie between them (trace/
    // occluder_lists.h); a shadow ray from an object with a list tests only those.
    bool occluderLists = true;
    bool useBvh = true;    // off: test every object (for tests and measurements)
    bool textures = true;  // off: materials shade with their plain colours (the viewer's T)
    // Adaptive depth control (Hall and Greenberg 1983): a reflected or refracted ray whose
    // weight in the pixel (the product of the reflectivities and transmittances on its way) is
    // below this is not traced. Bounds the ray tree of mirror and glass scenes at any depth (a
    // tree of 2^depth rays otherwise); 0 traces the whole tree.
    float minWeight = 1.0f / 1024.0f;
    bool operator==(const TraceOptions&) const = default;
};

enum class RayKind : std::uint8_t { Primary, Shadow, Reflection, Refraction };

struct RayStats {
    std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0;
    std::uint64_t tests = 0;  // ray-primitive intersection tests
    std::uint64_t total() const { return primary + shadow + reflection + refraction; }
    RayStats& operator+=(const RayStats& o) {
        primary += o.primary;
        shadow += o.shadow;
        reflection += o.reflection;
        refraction += o.refraction;
        tests += o.tests;
        return *this;
    }
};

// All lights: the light mask of an unrestricted shading.
constexpr std::uint64_t kAllLights = ~std::uint64_t(0);
constexpr std::uint64_t lightBit(std::size_t light) {
    return std::uint64_t(1) << (light & 63u);
}

// A shaded primary hit, split into what the adaptive grid compares and what it interpolates
// (thesis 3.2.1 and 3.2.2.1). The colour is
//     texel(texture, uv) * mod + texel(reflTexture, reflUv) * reflMod + add,
// where a texture of -1 reads as white (solid textures are folded into mod), reflMod carries the
// first reflection's texture-modulated light and add everything else (specular, deeper
// reflections, refraction, background seen in a mirror).
struct ShadeSplit {
    std::uint64_t lights = 0;     // bit (i mod 64): light i lit the point (the combined light key)
    std::uint64_t secondary = 0;  // hash of the objects secondary rays met and of their lights
    Rgb mod{0.0f}, add{0.0f}, reflMod{0.0f};
    Vec2 uv{0.0f}, reflUv{0.0f};  // read only where texture, reflTexture >= 0 (else 0)
    // Reciprocal view depths (along the camera's axis) of the surface and of the reflected
    // surface's mirror image: interpolating uv * q and q, then dividing, is exact for planes.
    float q = 0.0f, reflQ = 0.0f;
    float hitDist = 0.0f;   // along the ray that met this surface
    float reflDist = 0.0f;  // along the first reflection, to the surface it met
    std::int32_t texture = -1, reflTexture = -1;  // uv textures (bitmap or checker), or -1
    std::uint32_t material = 0;
};

// What one primary ray found: the pixel's colour and the data of the debug views.
struct PixelSample {
    Rgb color{0.0f};
    ObjectId id = kNoObject;
    Vec3 normal{0.0f};
    float depth = kInfinity;
    std::uint32_t tests = 0;
};

// Another engine's scene queries (the Embree peer of `paprsek bench`): with one set, closest hits
// and shadow rays go through it while the shading stays the tracer's. One indirect call per ray
// there; the tracer's own path pays one null test.
//
// The packets of the tracer's own lanes (primary packets, shadow packets, reflection and
// refraction packets) go to it as packets too, so that a frame through it differs from the
// tracer's own only in the traversal: the packet calls' default asks one ray at a time.
class RayQueries {
  public:
    virtual ~RayQueries() = default;
    virtual bool closestHit(const Ray& ray, const Interval& iv, Hit& hit, std::uint32_t& object,
                            TestCounter& counter) const = 0;
    virtual bool occluded(const Ray& ray, const Interval& iv, TestCounter& counter) const = 0;
    // The lanes of `lanes` whose ray meets something in (0, tMax), with hits[k] and objects[k]
    // (a Scene::objects index) of each: closestHit's, lane by lane.
    virtual std::uint32_t closestLanes(const ShadowPacket& packet, std::uint32_t lanes, Hit hits[],
                                       std::uint32_t objects[], TestCounter& counter) const;
    // The lanes of `lanes` whose ray meets something in (0, tMax): occluded's, lane by lane.
    virtual std::uint32_t occludedLanes(const ShadowPacket& packet, std::uint32_t lanes,
                                        TestCounter& counter) const;
};

class Tracer {
  public:
    // Per-thread mutable state: counters and the shadow cache. Reset the cache at the start of
    // each tile so that results never depend on which thread traced what. Cache-line aligned:
    // the counters change on every ray, and two threads' states must not share a line.
    struct alignas(64) State {
        RayStats stats;
        TestCounter counter;
        std::vector<ObjectId> shadowCache;  // per light: the last occluder, or kNoObject
        float weight = 1.0f;                // of the ray being shaded in its pixel
        void beginTile() { std::fill(shadowCache.begin(), shadowCache.end(), kNoObject); }
    };

    Tracer(const Scene& scene, const TraceOptions& options);

    // Sets the camera of the primary rays and precomputes their per-object constants.
    void setCamera(const Camera& camera);
    // The scene's objects moved and its BVH was rebuilt (animation): the lane kernels' copies of
    // the geometry and the per-frame constants are made again, and the occluder lists where they
    // are small (up to 4,096 light and object pairs; larger scenes' are dropped while they move).
    void sceneChanged();
    const Camera& camera() const { return camera_; }
    const Scene& scene() const { return scene_; }
    const TraceOptions& options() const { return options_; }
    State makeState() const;
    void setQueries(const RayQueries* queries) { queries_ = queries; }
    // What the shadow packet kernel reads of the scene (lanes/shadow_packet.h).
    const ShadowScene& shadowScene() const { return shadowScene_; }

    // `lights` restricts the primary hit's shadow rays to the lights whose bits are set (the
    // others are taken as blocked: the adaptive grid's exact fill); `split`, if given, receives
    // the grid's decomposition of the pixel.
    PixelSample tracePixel(int x, int y, State& st, std::uint64_t lights = kAllLights,
                           ShadeSplit* split = nullptr) const;
    // The same for any ray from the camera's position (an anti-aliasing sample); the ray must
    // start there (the per-frame primary constants are the camera's).
    PixelSample traceCameraRay(const Ray& ray, State& st, std::uint64_t lights = kAllLights,
                               ShadeSplit* split = nullptr) const;
    // The pixel of a primary ray whose closest hit (on `object`) is already known.
    PixelSample shadePrimary(const Ray& ray, const Hit& hit, std::uint32_t object, State& st,
                             std::uint64_t lights = kAllLights, ShadeSplit* split = nullptr) const;
    // shadePrimary for up to kShadowLanes primary hits at once (all lights) over SIMD lanes: the
    // shadow rays of each light made (lanes/phong_lanes.h) and traced as one packet
    // (lanes/shadow_packet.h), the direct light over lanes, reflection and refraction singly;
    // pixel for pixel shadePrimary's colour, bit for bit. `split`, if given, receives each
    // pixel's split (the grid's corners), shadePrimary's bit for bit.
    // The pixels come back field by field (ShadedPacket); their IDs and depths are the caller's
    // objects and hit distances.
    struct ShadedPacket {
        Rgb color[kShadowLanes];
        Vec3 normal[kShadowLanes];  // written where `normals` is set
        bool normals = true;
    };
    // A primary packet's ray directions, lane k for pixel (x0 + k % side, y0 + k / side) of its
    // 4x4 tile.
    static constexpr int kPacketSide = 4;
    using PacketRays = PrimaryPacketRays;  // the lane kernels' type, the tile walk's too
    static_assert(kPacketSide * kPacketSide == kPrimaryLanes, "a tile's rays fill a packet");
    static_assert(kPacketSide * kPacketSide == kShadowLanes, "a tile's rays fill a packet");
    // A packet of hits to shade: lane k holds a ray and its hit where bit k of `lanes` is set,
    // the lanes in any pattern (a tile's pixels stay in place). Every lane's ray, t, leaf and
    // object are defined (off `lanes`: any finite ray, leaf nullptr, object kNoObjectIndex), so
    // whole groups can be copied and compared. A lane's hit is {t, leaf} (a sphere's or plane's,
    // known by its distance) unless bit k of `fullHits` says hits[k] holds it (t and leaf equal
    // to its own).
    struct HitLanes {
        alignas(64) float ox[kShadowLanes], oy[kShadowLanes], oz[kShadowLanes];
        alignas(64) float dx[kShadowLanes], dy[kShadowLanes], dz[kShadowLanes];
        alignas(64) float t[kShadowLanes];
        const Primitive* leaf[kShadowLanes];
        std::uint32_t object[kShadowLanes];  // Scene::objects indices
        const Hit* hits = nullptr;
        std::uint32_t lanes = 0, fullHits = 0;
        Ray ray(int k) const { return Ray{Vec3(ox[k], oy[k], oz[k]), Vec3(dx[k], dy[k], dz[k])}; }
        Hit hit(int k) const {
            return fullHits >> k & 1u ? hits[k] : Hit{t[k], leaf[k], 0, 0.0f, 0.0f, false};
        }
        bool flip(int k) const { return (fullHits >> k & 1u) && hits[k].flip; }
        // The rays: a packet's camera rays from `eye`, or a packet of secondary rays.
        void setRays(const Vec3& eye, const PacketRays& r) {
            std::fill(ox, ox + kShadowLanes, eye.x);
            std::fill(oy, oy + kShadowLanes, eye.y);
            std::fill(oz, oz + kShadowLanes, eye.z);
            std::copy(r.dx, r.dx + kShadowLanes, dx);
            std::copy(r.dy, r.dy + kShadowLanes, dy);
            std::copy(r.dz, r.dz + kShadowLanes, dz);
        }
        void setRays(const ShadowPacket& p) {
            std::copy(p.ox, p.ox + kShadowLanes, ox);
            std::copy(p.oy, p.oy + kShadowLanes, oy);
            std::copy(p.oz, p.oz + kShadowLanes, oz);
            std::copy(p.dx, p.dx + kShadowLanes, dx);
            std::copy(p.dy, p.dy + kShadowLanes, dy);
            std::copy(p.dz, p.dz + kShadowLanes, dz);
        }
        // No hit yet: every lane empty and defined.
        void clearHits() {
            std::fill(t, t + kShadowLanes, 0.0f);
            // Copied from zeros: GCC makes the fill a `rep stos`, whose start-up cost a packet
            // paid (~3% of scene 1's frame), and the copy plain vector stores.
            static constexpr const Primitive* kNone[kShadowLanes] = {};
            std::memcpy(leaf, kNone, sizeof leaf);
            std::fill(object, object + kShadowLanes, kNoObjectIndex);
            lanes = fullHits = 0;
        }
        // Lane k's hit {t, leaf} on `objectIndex` (a distance hit: Tracer::hasLaneKernels).
        void add(int k, float tHit, const Primitive* hitLeaf, std::uint32_t objectIndex) {
            t[k] = tHit;
            leaf[k] = hitLeaf;
            object[k] = objectIndex;
            lanes |= 1u << k;
        }
    };
    // The primary hits of a packet shaded: out's lane k for each lane of `in` (split[k] too,
    // where given).
    void shadePrimaryPacket(const HitLanes& in, State& st, ShadedPacket& out,
                            ShadeSplit split[] = nullptr) const;
    // The split of a primary ray that met nothing.
    void splitBackground(ShadeSplit& split) const;
    PixelSample background() const {
        PixelSample s;
        s.color = scene_.background;
        return s;
    }
    // Colour seen along a ray (kind is counted; depth 0 is the primary level).
    Rgb trace(const Ray& ray, int depth, RayKind kind, State& st) const;

    // Closest hit over the whole scene; object is the top-level object index.
    bool closestHit(const Ray& ray, Interval iv, Hit& hit, std::uint32_t& object,
                    TestCounter& counter) const;
    // Closest hit of a primary ray (origin at the camera), using the per-frame constants.
    bool closestHitPrimary(const Ray& ray, Hit& hit, std::uint32_t& object,
                           TestCounter& counter) const;
    // The closest hits of the primary rays of the tile of kPacketSide^2 pixels at (x0, y0),
    // traced as one packet (trace/primary_packet.cpp); hits.objects[k] (k = row * side +
    // column) receives the ObjectId hit, or kNoObject for a miss or a pixel beyond the image,
    // hits.t[k] the distance (and a mesh's hit the rest of its Hit: PrimaryClosest). Each ray's
    // hit is closestHitPrimary's, bit for bit (ties included: the lowest index wins in both).
    // `rays`, if given, receives the packet's ray directions (camera().primaryRay's, bit for
    // bit), lane k for the pixel (x0 + k % side, y0 + k / side) or, beyond the image, the last
    // column's or row's.
    void closestHitsPrimaryPacket(int x0, int y0, PrimaryClosest& hits, TestCounter& counter,
                                  PacketRays* rays = nullptr) const;
    // The closest hits of a tile of up to 4x4 such packets (16x16 pixels) at (x0, y0), walked
    // through the BVH together (lanes/primary_lanes.h, primaryTileWalk): packet p is the one at
    // (x0 + 4 (p % 4), y0 + 4 (p / 4)); hits[p] and rays[p] are what closestHitsPrimaryPacket
    // gives it, bit for bit, and tests[p] its tests.
    struct PrimaryTile {
        PrimaryClosest hits[kTilePackets];
        PacketRays rays[kTilePackets];
        std::uint64_t tests[kTilePackets];
    };
    // Traces the packets of `packets` (bit p: packet p, which must lie wholly inside the
    // image) as one tile; false, tracing nothing, where the walk does not apply (Embree's
    // queries, no BVH, no per-frame constants): trace them one by one then.
    bool closestHitsPrimaryTile(int x0, int y0, std::uint32_t packets, PrimaryTile& tile,
                                TestCounter& counter) const;
    // The same for rays through any points of their pixels, given in tile.rays (lane k of
    // packet p through pixel (x0 + 4 (p % 4) + k % 4, y0 + 4 (p / 4) + k / 4)): supersampling's
    // jittered samples. Culled by the planes through the packets' outer pixel edges, as
    // closestHitsPrimaryThrough culls one packet.
    bool closestHitsPrimaryTileThrough(int x0, int y0, std::uint32_t packets, PrimaryTile& tile,
                                       TestCounter& counter) const;
    // The packets of the 16x16 tile at (x0, y0) that lie wholly inside [0, x1) x [0, y1) (and
    // the image): those closestHitsPrimaryTile takes.
    std::uint32_t wholeTilePackets(int x0, int y0, int x1, int y1) const;
    // The same for up to kPacketSide^2 pixels anywhere in the image, (px[k], py[k]) for k below
    // `count` (the grid's corners): hits as above, kNoObject past the count;
    // `rays` receives lane k's direction (camera().primaryRay(px[k], py[k])'s).
    void closestHitsPrimaryPixels(const int px[], const int py[], int count, PrimaryClosest& hits,
                                  TestCounter& counter, PacketRays& rays) const;
    // The same for rays from the camera through any points of the pixels [x0, x1) x [y0, y1)
    // (at most kPacketSide on a side; lane k for pixel (x0 + k % side, y0 + k / side)), the
    // lanes of `active`: progressive refinement's jittered samples. Culled by the pyramid
    // through the block's outer pixel edges, which holds every point of its pixels.
    void closestHitsPrimaryThrough(int x0, int y0, int x1, int y1, const PacketRays& rays,
                                   std::uint32_t active, PrimaryClosest& hits,
                                   TestCounter& counter) const;
    // The directions of the packet's rays alone (closestHitsPrimaryPacket's `rays`).
    void primaryRays(int x0, int y0, PacketRays& rays) const;
    // intersectPrimary over the lanes of `lanes` of a packet's rays: the lanes that meet `object`
    // within (0, tMax[k]), with t[k] their distances, bit for bit intersectPrimary's (over SIMD
    // lanes where the object is an untransformed sphere or plane, singly otherwise).
    std::uint32_t intersectPrimaryLanes(std::uint32_t object, const PacketRays& rays,
                                        std::uint32_t lanes, const float tMax[], float t[],
                                        TestCounter& counter) const;
    // Whether `object` has lane kernels (its world form is a sphere or a plane, worldForm): the
    // primary, shadow and surface kernels over SIMD lanes take it, with its per-frame constants,
    // and its primary hit is all in its distance, {t, &prim} as intersectPrimary makes it
    // (Tracer::HitLanes holds such hits).
    bool hasLaneKernels(std::uint32_t object) const { return laneKernels_[object] != 0; }
    // Lane k of a packet of primary hits to shade, for a ray (in.ray(k)) that a packet found
    // first on hits.objects[k] at distance hits.t[k]: a hit known by its distance where the
    // object has lane kernels; otherwise its full hit (a mesh's triangle and barycentrics, a CSG
    // leaf) written into full[k], with in.hits pointed at `full` -- a mesh's as the packet found
    // it (hits.meshHits), any other's from that object alone, by the test the packet made of
    // it. False, adding nothing, where that test does not give t again: the caller traces the
    // pixel instead.
    bool addPrimaryHit(HitLanes& in, Hit full[], int k, const PrimaryClosest& hits,
                       TestCounter& counter) const;
    // Primary-ray test against one object only (the hybrid mode's per-pixel test).
    bool intersectPrimary(std::uint32_t object, const Ray& ray, const Interval& iv, Hit& hit,
                          TestCounter& counter) const;
    // Is anything between the ray origin and maxT? light >= 0 uses that light's shadow cache
    // and, where the ray leaves a point of `object` (a Scene::objects index), the object's
    // occluder list for the light.
    bool occluded(const Ray& ray, float maxT, int light, State& st,
                  std::uint32_t object = kNoObjectIndex) const;
    // The lanes of a packet of shadow rays toward light `light` that something blocks; lane k
    // leaves a point of objects[k] (all kShadowLanes defined): lanes of one object with an
    // occluder list test that list, the others traverse the BVH together.
    // `aside`: planes that no lane's ray meets (planesAside), left out.
    std::uint32_t occludedLanes(const ShadowPacket& packet, std::size_t light,
                                const std::uint32_t objects[], TestCounter& counter,
                                std::uint64_t aside = 0) const;
    // The planes of ShadowScene::planes (of the first 64, bit i for plane i) that no shadow ray
    // toward light `light` from a point of the box `points` can meet, as lightRay makes it: the
    // points and the light lie on one side of the plane, farther from it than the rays' offsets
    // and rounding could carry them (the proof is at makeLightPlanes). 0 where occluder lists
    // are off.
    std::uint64_t planesAside(const Aabb& points, std::size_t light) const;
    // The occluder lists in use (empty where the option is off).
    const OccluderLists& occluderLists() const { return lists_; }
    // Whitted shading at a primary or secondary hit (on `object`, where it is known).
    Rgb shade(const Ray& ray, const Hit& hit, int depth, State& st) const;
    Rgb shadeSurface(const Ray& ray, const SurfacePoint& sp, int depth, State& st,
                     std::uint32_t object = kNoObjectIndex) const;
    // Does the grid interpolate this texture through uv (bitmaps and checkers), or is it folded
    // into the corner colours (solid textures)?
    bool uvTexture(int texture) const;

  private:
    // Whether shading runs over lanes (shadePrimaryPacket): shadow packets on, BVH, no peer,
    // at most kPhongLights lights.
    bool lanesShading() const;
    // The colours of up to kShadowLanes hits of rays at one depth, with the rays' weights in
    // their pixels: shadeSurface's, bit for bit, with the direct light and its shadow rays over
    // lanes, and the mirror, refracted and Fresnel-reflected rays of the lanes traced and shaded
    // as the next level's packets. A probe (the grid's
    // corners) passes `key`, each lane's secondary key carried on as shadeSurface<true> does,
    // and `split` where the lanes' splits are wanted (the first reflection's too at depth 0).
    // Every array is indexed by lane, as `in` is; `normal` (where given) receives each hit's
    // shading normal.
    void shadeLanes(const HitLanes& in, int depth, const float weight[], State& st, Vec3 normal[],
                    Rgb color[], std::uint64_t key[] = nullptr, ShadeSplit split[] = nullptr) const;
    // shadeLanes's phases (trace/shade_lanes.cpp), over one packet's LaneShading: the surface
    // points (the kernel's lanes and the others), the materials and texels, the lights with their
    // shadow packets and Phong, and the secondary rays as the next level's packets.
    struct LaneShading;
    void laneSurfaces(LaneShading& ls) const;
    void laneMaterials(LaneShading& ls) const;
    void laneLights(LaneShading& ls, State& st, Rgb color[]) const;
    void laneSecondaries(LaneShading& ls, int depth, const float weight[], State& st, Rgb color[],
                         std::uint64_t key[], ShadeSplit split[]) const;
    // A probe's lanes after the direct light: the light key mixed into each lane's key and, with
    // `split`, shadeSurface's split terms from the lanes' light directions.
    void probeLanes(const PhongLanes& ph, const HitLanes& in, const SurfacePoint sp[],
                    std::uint64_t key[], ShadeSplit split[]) const;
    // shadePrimary's last touches to a split: the key and the interpolation's depths.
    void finishPrimarySplit(const Ray& ray, float t, std::uint64_t key, ShadeSplit& split) const;
    // The light the active lanes of a packet of secondary rays (of one kind, from hits at
    // `depth`, with their weights) bring back: traced as one closest-hit packet, the hits shaded
    // over lanes at depth + 1; seen[k] for each active lane (the background on a miss). A probe's
    // `key` and `split` as shadeLanes's, per lane of the packet.
    void shadeBranch(ShadowPacket& packet, const float weight[], RayKind kind, int depth, State& st,
                     Rgb seen[], std::uint64_t key[] = nullptr, ShadeSplit split[] = nullptr) const;
    // The shading with the grid's controls: only lights in `lights`; `split` receives this
    // surface's decomposition (the first reflection is split too when depth is 0); `key`
    // accumulates the secondary key. kProbe false compiles split and key away (the reference
    // path pays nothing for them).
    template <bool kProbe>
    Rgb shadeSurface(const Ray& ray, const SurfacePoint& sp, std::uint32_t object, int depth,
                     State& st, std::uint64_t lights, ShadeSplit* split, std::uint64_t* key) const;
    // The reflected and refracted light of a surface added to `color` (its direct light), for a
    // material that reflects or refracts, below the maximum depth; `outside`: the side seen.
    template <bool kProbe>
    Rgb addSecondary(const Ray& ray, const SurfacePoint& sp, bool outside, int depth, State& st,
                     ShadeSplit* split, std::uint64_t* key, Rgb color) const;
    template <bool kProbe>
    Rgb traceSplit(const Ray& ray, int depth, RayKind kind, State& st, ShadeSplit* split,
                   std::uint64_t* key) const;

    // Whether primary rays go in packets: the option, the BVH and camera space in use, no peer.
    bool primaryPacketsApply() const;
    // Whether the tile walk applies: the packets, and the per-frame constants it reads per leaf.
    bool tileWalks() const;
    // An untransformed sphere's or plane's primary-ray constant for the camera now, as
    // primaryConstants_ holds it (computed again where precompute is off).
    glm::vec4 primaryConstant(std::uint32_t object) const;
    const glm::vec4& frameConstant(std::uint32_t object, glm::vec4& scratch) const {
        if (options_.precompute) return primaryConstants_[object];
        return scratch = primaryConstant(object);
    }
    // The tile's packets' hits from their rays (tile.rays), culled by the planes at `from` and
    // `to` pixels into each packet's columns and rows.
    void walkPrimaryTile(int x0, int y0, std::uint32_t packets, float from, float to,
                         PrimaryTile& tile, TestCounter& counter) const;
    // The scene's planes taken into a packet's closest hits (the lanes of `active`).
    void primaryPlanes(const PacketRays& rays, std::uint32_t active, PrimaryClosest& best,
                       TestCounter& counter) const;
    // The packet traversal of both: the lanes of `active`, culled by the pyramid of the four
    // corner directions (in order around it), which holds every ray of the packet.
    void closestHitsPrimaryRays(const PacketRays& rays, std::uint32_t active, const Vec3 corner[4],
                                PrimaryClosest& best, TestCounter& counter) const;
    // The lanes of a packet of primary rays that can still hit (tMax above 0) against an
    // untransformed mesh's packet walk (lanes/mesh_lanes.h), its hits taken into `best` with
    // their triangles.
    void primaryMeshTake(const MeshData& mesh, std::uint32_t object, const PacketRays& rays,
                         PrimaryClosest& best, TestCounter& counter) const;

    template <class TestObject>
    bool closestOver(const Ray& ray, Interval iv, Hit& hit, std::uint32_t& object,
                     TestObject&& testObject) const;

    const Scene& scene_;
    TraceOptions options_;
    int maxDepth_;
    Camera camera_;
    const RayQueries* queries_ = nullptr;
    // The surface at a hit, with texture coordinates only where the material reads them (the
    // grid's split reads them only there too).
    SurfacePoint surface(const Ray& ray, const Hit& hit) const {
        return surfaceAt(ray, hit, uvMaterial_[hit.leaf->material] != 0);
    }
    // The same, written into `sp` in place (a packet's array of points).
    void surface(const Ray& ray, const Hit& hit, SurfacePoint& sp) const {
        surfaceAt(ray, hit, uvMaterial_[hit.leaf->material] != 0, sp);
    }

    std::vector<std::uint8_t> uvMaterial_;  // per material: its texture is read through uv
    // Per object: xyz = o - c of a world-space sphere for the camera origin, w = C; for planes
    // w = offset - dot(n, o).
    std::vector<glm::vec4> primaryConstants_;
    std::vector<float> primaryRadius_;  // per object: an untransformed sphere's radius, else -1
    std::vector<std::uint8_t> laneKernels_;  // per object: hasLaneKernels
    // primaryConstants_ and primaryRadius_ per slot of the BVH's leaf order (ShadowScene's
    // leafObjects), read contiguously by the primary packets' leaves.
    std::vector<glm::vec4> leafPrimary_;
    std::vector<float> leafRadius_;
    ShadowScene shadowScene_;
    OccluderLists lists_;
    // Per light: its side of each plane and the part of planesAside's margin that does not
    // depend on the points. Empty where occluder lists are off or there are no lane planes.
    std::vector<LightPlaneSides> lightPlanes_;
    void makeLightPlanes();
};

// The shadow ray from a point toward a light, as the shading traces it: false where the light
// lies behind the side seen (n, ng face the viewer), so that no ray is traced.
struct LightRay {
    Vec3 l;       // unit, toward the light
    float nDotL;  // dot(n, l)
    Ray shadow;   // from the offset point
    float maxT;   // to the light
};
inline bool lightRay(const Vec3& p, float pError, const Vec3& n, const Vec3& ng,
                     const Vec3& lightPosition, float sceneScale, LightRay& out) {
    const Vec3 toLight = lightPosition - p;
    const float dist = glm::length(toLight);
    if (!(dist > 0.0f)) return false;
    out.l = toLight / dist;
    out.nDotL = glm::dot(n, out.l);
    if (out.nDotL <= 0.0f || glm::dot(ng, out.l) <= 0.0f) return false;
    out.shadow = Ray{offsetRayOrigin(p, pError, ng, out.l, sceneScale), out.l};
    out.maxT = glm::length(lightPosition - out.shadow.origin);
    return true;
}

// Schlick's approximation of the Fresnel reflectance; cosTheta on the side of the lower index.
float schlick(float cosTheta, float n1, float n2);
// Refracts unit d through unit n (facing against d) with eta = n1 / n2; false on total internal
// reflection.
bool refractDir(const Vec3& d, const Vec3& n, float eta, Vec3& out);

}  // namespace paprsek
