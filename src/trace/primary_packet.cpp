// Primary rays as packets: a tile of up to 4x4 pixels shares one traversal of the 4-wide BVH,
// culled by the tile's frustum and by the farthest closest hit found so far; at the leaves,
// untransformed spheres are tested against the packet's 16 rays at once over the SIMD lanes of
// the target in use (lanes/primary_lanes.h; the thesis's "4 rays x 1 object", section 3.1.6,
// made 16). The sphere test is intersectSpherePrimary operation for operation, lane by lane (no
// contraction: the project builds with -ffp-contract=off), so each ray's distance is the
// single-ray one bit for bit.
#include <cstring>

#include "lanes/mesh_lanes.h"
#include "lanes/primary_lanes.h"
#include "trace/tracer.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace paprsek {

namespace {

constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
static_assert(kLanes == kPrimaryLanes, "a tile's rays fill the sphere kernel's lanes");

// The four side planes of the pyramid from the eye through the tile's corner rays, normals
// inwards (a degenerate tile of one row or column gives zero normals, which cull nothing).
struct Frustum {
    Vec3 n[4];
};

// The corner rays of the pyramid through the outer edges of the pixels [x0, x1) x [y0, y1):
// every pixel centre inside lies strictly within it (the directions are affine in the position
// on the image), and it has width even for one row or column of pixels.
void edgePyramid(const Camera& camera, int x0, int y0, int x1, int y1, Vec3 corner[4]) {
    corner[0] = camera.rayThrough(float(x0), float(y0)).dir;
    corner[1] = camera.rayThrough(float(x1), float(y0)).dir;
    corner[2] = camera.rayThrough(float(x1), float(y1)).dir;
    corner[3] = camera.rayThrough(float(x0), float(y1)).dir;
}

Frustum tileFrustum(const Vec3 corner[4]) {
    Frustum f;
    const Vec3 mid = corner[0] + corner[1] + corner[2] + corner[3];
    for (int i = 0; i < 4; ++i) {
        Vec3 n = glm::cross(corner[i], corner[(i + 1) % 4]);
        if (glm::dot(n, mid) < 0.0f) n = -n;
        f.n[i] = n;
    }
    return f;
}

// closestOver's rule for a lane's candidate hit on `object` at tHit: taken where none is held,
// nearer, or as near (tMax is open to the held distance) and of a lower index.
bool takePrimary(PrimaryClosest& best, int k, std::uint32_t object, float tHit) {
    const ObjectId id = objectIdFromIndex(object);
    if (best.objects[k] != kNoObject && !(tHit < best.t[k]) && id > best.objects[k]) return false;
    best.objects[k] = id;
    best.t[k] = tHit;
    best.tMax[k] = nextUp(tHit);
    return true;
}

// takePrimary of a full hit, keeping a mesh's triangle and barycentrics (PrimaryClosest).
void takePrimaryHit(PrimaryClosest& best, int k, std::uint32_t object, const Hit& hit, bool mesh) {
    if (!takePrimary(best, k, object, hit.t) || !mesh) return;
    best.triangle[k] = hit.triangle;
    best.b1[k] = hit.b1;
    best.b2[k] = hit.b2;
    best.meshHits |= 1u << k;
}

}  // namespace

void Tracer::primaryRays(int x0, int y0, PacketRays& rays) const {
    primaryRayLanes(camera_, x0, y0, rays.dx, rays.dy, rays.dz);
}

std::uint32_t Tracer::intersectPrimaryLanes(std::uint32_t object, const PacketRays& rays,
                                            std::uint32_t lanes, const float tMax[], float t[],
                                            TestCounter& counter) const {
    if (!lanes) return 0;
    if (options_.cameraSpace && laneKernels_[object]) {
        alignas(64) float tm[kLanes];
        for (int k = 0; k < kLanes; ++k) tm[k] = lanes >> k & 1u ? tMax[k] : 0.0f;
        counter.tests += std::uint64_t(__builtin_popcount(lanes));
        glm::vec4 scratch;
        const glm::vec4& kc = frameConstant(object, scratch);
        const WorldForm f = worldForm(scene_.objects[object].prim);
        if (f.sphere)
            return primarySphereLanes(Vec3(kc), kc.w, primaryRadius_[object], rays.dx, rays.dy,
                                      rays.dz, tm, t) &
                   lanes;
        return primaryPlaneLanes(f.plane->normal, kc.w, rays.dx, rays.dy, rays.dz, tm, t) & lanes;
    }
    std::uint32_t out = 0;
    for (std::uint32_t m = lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        Hit hit;
        const Ray ray{camera_.position, Vec3(rays.dx[k], rays.dy[k], rays.dz[k])};
        if (intersectPrimary(object, ray, Interval{0.0f, tMax[k]}, hit, counter)) {
            t[k] = hit.t;
            out |= 1u << k;
        }
    }
    return out;
}

void Tracer::primaryMeshTake(const MeshData& mesh, std::uint32_t object, const PacketRays& rays,
                             PrimaryClosest& best, TestCounter& counter) const {
    ShadowPacket p;
    std::uint32_t lanes = 0;
    const Vec3 eye = camera_.position;
    for (int k = 0; k < kLanes; ++k) {
        p.ox[k] = eye.x, p.oy[k] = eye.y, p.oz[k] = eye.z;
        p.dx[k] = rays.dx[k], p.dy[k] = rays.dy[k], p.dz[k] = rays.dz[k];
        p.tMax[k] = best.tMax[k];
        if (best.tMax[k] > 0.0f) lanes |= 1u << k;
    }
    MeshLaneHits h;
    const Primitive* prim = &scene_.objects[object].prim;
    for (std::uint32_t m = closestMeshLanes(mesh, p, lanes, h, counter); m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        takePrimaryHit(best, k, object, Hit{h.t[k], prim, h.triangle[k], h.b1[k], h.b2[k], false},
                       true);
    }
}

void Tracer::closestHitsPrimaryPacket(int x0, int y0, PrimaryClosest& hits, TestCounter& counter,
                                      PacketRays* raysOut) const {
    const int side = kPacketSide;
    const int nx = std::min(side, camera_.width - x0), ny = std::min(side, camera_.height - y0);
    // The rays over lanes, each camera_.primaryRay's direction bit for bit.
    PacketRays local;
    PacketRays& pr = raysOut ? *raysOut : local;
    primaryRayLanes(camera_, x0, y0, pr.dx, pr.dy, pr.dz);
    std::uint32_t active = nx == side && ny == side ? (2u << (kLanes - 1)) - 1u : 0u;
    if (!active)
        for (int k = 0; k < kLanes; ++k)
            if (k % side < nx && k / side < ny) active |= 1u << k;
    auto dir = [&](int k) { return Vec3(pr.dx[k], pr.dy[k], pr.dz[k]); };
    if (nx > 1 && ny > 1) {
        const Vec3 corner[4] = {dir(0), dir(nx - 1), dir((ny - 1) * side + nx - 1),
                                dir((ny - 1) * side)};
        closestHitsPrimaryRays(pr, active, corner, hits, counter);
        return;
    }
    // A block of one row or column (at the image's edge): the pyramid through its outer pixel
    // edges, as one through its centres would have no width.
    Vec3 corner[4];
    edgePyramid(camera_, x0, y0, x0 + nx, y0 + ny, corner);
    closestHitsPrimaryRays(pr, active, corner, hits, counter);
}

void Tracer::closestHitsPrimaryThrough(int x0, int y0, int x1, int y1, const PacketRays& rays,
                                       std::uint32_t active, PrimaryClosest& hits,
                                       TestCounter& counter) const {
    Vec3 corner[4];
    edgePyramid(camera_, x0, y0, x1, y1, corner);
    closestHitsPrimaryRays(rays, active, corner, hits, counter);
}

void Tracer::closestHitsPrimaryPixels(const int px[], const int py[], int count,
                                      PrimaryClosest& hits, TestCounter& counter,
                                      PacketRays& rays) const {
    int x0 = px[0], x1 = px[0], y0 = py[0], y1 = py[0];
    for (int k = 0; k < kLanes; ++k) {
        // Lanes past the count repeat the first ray (defined, inactive).
        const int i = k < count ? k : 0;
        const Vec3 d = camera_.primaryRay(px[i], py[i]).dir;
        rays.dx[k] = d.x, rays.dy[k] = d.y, rays.dz[k] = d.z;
        x0 = std::min(x0, px[i]), x1 = std::max(x1, px[i]);
        y0 = std::min(y0, py[i]), y1 = std::max(y1, py[i]);
    }
    // Through the edges, not the centres: scattered pixels often share a row or a column (a
    // grid's corners do), and a pyramid of zero width culls nothing beside it.
    Vec3 corner[4];
    edgePyramid(camera_, x0, y0, x1 + 1, y1 + 1, corner);
    const std::uint32_t active = count >= kLanes ? ~0u >> (32 - kLanes) : (1u << count) - 1u;
    closestHitsPrimaryRays(rays, active, corner, hits, counter);
}

void Tracer::primaryPlanes(const PacketRays& pr, std::uint32_t activeLanes, PrimaryClosest& best,
                           TestCounter& counter) const {
    const std::uint64_t rayCount = std::uint64_t(__builtin_popcount(activeLanes));
    for (std::uint32_t p : scene_.planes) {
        const Primitive& prim = scene_.objects[p].prim;
        if (const Plane* pl = worldForm(prim).plane) {
            // intersectPrimary's plane form, over lanes.
            glm::vec4 scratch;
            primaryPlaneTake(pl->normal, frameConstant(p, scratch).w, pr.dx, pr.dy, pr.dz,
                             objectIdFromIndex(p), best);
            counter.tests += rayCount;
            continue;
        }
        for (int k = 0; k < kLanes; ++k) {
            Hit hit;
            const Ray ray{camera_.position, Vec3(pr.dx[k], pr.dy[k], pr.dz[k])};
            if ((activeLanes >> k & 1u) &&
                intersectPrimary(p, ray, Interval{0.0f, best.tMax[k]}, hit, counter))
                takePrimary(best, k, p, hit.t);
        }
    }
}

std::uint32_t Tracer::wholeTilePackets(int x0, int y0, int x1, int y1) const {
    x1 = std::min(x1, camera_.width);
    y1 = std::min(y1, camera_.height);
    std::uint32_t out = 0;
    for (int p = 0; p < kTilePackets; ++p) {
        const int bx = x0 + kPacketSide * (p % 4), by = y0 + kPacketSide * (p / 4);
        if (bx + kPacketSide <= x1 && by + kPacketSide <= y1) out |= 1u << p;
    }
    return out;
}

namespace {

// A leaf object that is not an untransformed sphere, against a tile packet's 16 rays: the
// single packet's testLeaf for such objects.
struct TileOther {
    const Tracer* tracer;
    TestCounter* counter;
    Tracer::PrimaryTile* tile;  // its tests[p] count the packet's tests
    Vec3 eye;
};

}  // namespace

bool Tracer::closestHitsPrimaryTile(int x0, int y0, std::uint32_t packets, PrimaryTile& tile,
                                    TestCounter& counter) const {
    if (!tileWalks()) return false;
    for (std::uint32_t m = packets; m; m &= m - 1) {
        const int p = __builtin_ctz(m);
        PacketRays& pr = tile.rays[p];
        primaryRayLanes(camera_, x0 + kPacketSide * (p % 4), y0 + kPacketSide * (p / 4), pr.dx,
                        pr.dy, pr.dz);
    }
    walkPrimaryTile(x0, y0, packets, 0.5f, float(kPacketSide) - 0.5f, tile, counter);
    return true;
}

bool Tracer::closestHitsPrimaryTileThrough(int x0, int y0, std::uint32_t packets, PrimaryTile& tile,
                                           TestCounter& counter) const {
    if (!tileWalks()) return false;
    walkPrimaryTile(x0, y0, packets, 0.0f, float(kPacketSide), tile, counter);
    return true;
}

bool Tracer::addPrimaryHit(HitLanes& in, Hit full[], int k, const PrimaryClosest& hits,
                           TestCounter& counter) const {
    const std::uint32_t object = indexFromObjectId(hits.objects[k]);
    const float t = hits.t[k];
    if (hasLaneKernels(object)) {
        in.add(k, t, &scene_.objects[object].prim, object);
        return true;
    }
    Hit& h = full[k];
    if ((hits.meshHits >> k & 1u) && shadowScene_.meshes[object]) {
        h = Hit{t, &scene_.objects[object].prim, hits.triangle[k], hits.b1[k], hits.b2[k], false};
    } else if (!intersectPrimary(object, in.ray(k), Interval{0.0f, nextUp(t)}, h, counter) ||
               h.t != t) {
        return false;
    }
    in.hits = full;
    in.add(k, h.t, h.leaf, object);
    in.fullHits |= 1u << k;
    return true;
}

bool Tracer::primaryPacketsApply() const {
    return options_.primaryPackets && options_.useBvh && options_.cameraSpace;
}

bool Tracer::tileWalks() const {
    return primaryPacketsApply() && options_.precompute && !queries_;
}

void Tracer::walkPrimaryTile(int x0, int y0, std::uint32_t packets, float from, float to,
                             PrimaryTile& tile, TestCounter& counter) const {
    if (!packets) return;
    for (std::uint32_t m = packets; m; m &= m - 1) {
        const int p = __builtin_ctz(m);
        primaryClosestStart(tile.hits[p], ~0u >> (32 - kLanes));
        const std::uint64_t before = counter.tests;
        primaryPlanes(tile.rays[p], ~0u >> (32 - kLanes), tile.hits[p], counter);
        tile.tests[p] = counter.tests - before;
    }
    const std::vector<Bvh4Node>& nodes = scene_.bvh.wideNodes();
    if (nodes.empty()) return;
    // The planes through the eye and the lines of the image at `from` and `to` within each
    // column and row of packets (the pixel centres' outer lines, or the pixels' outer edges),
    // each through the tile's rays at two ends of that line (Camera::rayDirection before its
    // normalisation: the same plane), oriented towards the middle of its packets.
    PrimaryTilePlanes planes;
    auto dir = [&](float x, float y) { return camera_.rayDirection(x, y); };
    const float span = float(3 * kPacketSide);
    const float left = float(x0) + from, right = float(x0) + span + to;
    const float top = float(y0) + from, bottom = float(y0) + span + to;
    auto set = [&](int lane, const Vec3& a, const Vec3& b, const Vec3& inside) {
        Vec3 n = glm::cross(a, b);
        if (glm::dot(n, inside) < 0.0f) n = -n;
        planes.nx[lane] = n.x;
        planes.ny[lane] = n.y;
        planes.nz[lane] = n.z;
    };
    const float half = 0.5f * float(kPacketSide);
    const float middleX = float(x0) + 2.0f * float(kPacketSide),
                middleY = float(y0) + 2.0f * float(kPacketSide);
    for (int j = 0; j < 4; ++j) {
        const float x = float(x0 + kPacketSide * j), y = float(y0 + kPacketSide * j);
        set(j, dir(x + from, top), dir(x + from, bottom), dir(x + half, middleY));
        set(4 + j, dir(x + to, top), dir(x + to, bottom), dir(x + half, middleY));
        set(8 + j, dir(left, y + from), dir(right, y + from), dir(middleX, y + half));
        set(12 + j, dir(left, y + to), dir(right, y + to), dir(middleX, y + half));
    }
    TileOther other{this, &counter, &tile, camera_.position};
    PrimaryTileScene ts;
    ts.nodes = nodes.data();
    ts.leafObjects = shadowScene_.leafObjects.data();
    ts.leafRadius = leafRadius_.data();
    ts.leafPrimary = leafPrimary_.data();
    ts.eye = camera_.position;
    ts.context = &other;
    ts.other = [](const void* context, std::uint32_t object, const PacketRays& rays,
                  PrimaryClosest& best) {
        const TileOther& o = *static_cast<const TileOther*>(context);
        const std::uint64_t before = o.counter->tests;
        if (const MeshData* mesh = o.tracer->shadowScene_.meshes[object]) {
            o.tracer->primaryMeshTake(*mesh, object, rays, best, *o.counter);
            o.tile->tests[&best - o.tile->hits] += o.counter->tests - before;
            return;
        }
        for (int k = 0; k < kLanes; ++k) {
            Hit hit;
            const Ray ray{o.eye, Vec3(rays.dx[k], rays.dy[k], rays.dz[k])};
            if (o.tracer->intersectPrimary(object, ray, Interval{0.0f, best.tMax[k]}, hit,
                                           *o.counter))
                takePrimary(best, k, object, hit.t);
        }
        o.tile->tests[&best - o.tile->hits] += o.counter->tests - before;
    };
    std::uint64_t sphereTests[kTilePackets] = {};
    primaryTileWalk(ts, planes, tile.rays, packets, tile.hits, sphereTests);
    for (std::uint32_t m = packets; m; m &= m - 1) {
        const int p = __builtin_ctz(m);
        tile.tests[p] += sphereTests[p];
        counter.tests += sphereTests[p];
    }
}

void Tracer::closestHitsPrimaryRays(const PacketRays& pr, std::uint32_t activeLanes,
                                    const Vec3 corner[4], PrimaryClosest& best,
                                    TestCounter& counter) const {
    const float* dx = pr.dx;
    const float* dy = pr.dy;
    const float* dz = pr.dz;
    const std::uint64_t rayCount = std::uint64_t(__builtin_popcount(activeLanes));
    auto active = [&](int k) { return (activeLanes >> k & 1u) != 0; };
    auto ray = [&](int k) { return Ray{camera_.position, Vec3(dx[k], dy[k], dz[k])}; };
    // tMax: the interval's end, open to the closest hit itself, so that of objects hit at one
    // distance the lowest index can win, as in closestOver.
    float* const tMax = best.tMax;
    primaryClosestStart(best, activeLanes);  // an inactive lane's tMax is 0: no hit
    if (!primaryPacketsApply()) {
        for (int k = 0; k < kLanes; ++k) {
            Hit hit;
            std::uint32_t object = 0;
            if (active(k) && closestHitPrimary(ray(k), hit, object, counter))
                takePrimaryHit(best, k, object, hit, shadowScene_.meshes[object] != nullptr);
        }
        return;
    }
    if (queries_) {  // another engine's traversal, as a packet
        ShadowPacket p;
        for (int k = 0; k < kLanes; ++k) p.set(k, ray(k), kInfinity);
        Hit hits[kLanes];
        std::uint32_t objects[kLanes];
        for (std::uint32_t m = queries_->closestLanes(p, activeLanes, hits, objects, counter); m;
             m &= m - 1) {
            const int k = __builtin_ctz(m);
            takePrimaryHit(best, k, objects[k], hits[k],
                           shadowScene_.meshes[objects[k]] != nullptr);
        }
        return;
    }
    auto take = [&](int k, std::uint32_t object, float tHit) {
        takePrimary(best, k, object, tHit);
    };
    primaryPlanes(pr, activeLanes, best, counter);
    const std::vector<Bvh4Node>& nodes = scene_.bvh.wideNodes();
    if (nodes.empty()) return;
    const Frustum fr = tileFrustum(corner);
    const Vec3 eye = camera_.position;
    auto farthestHit = [&] {
#if defined(__SSE2__)
        static_assert(kLanes == 16, "four SSE vectors");
        __m128 m = _mm_max_ps(_mm_max_ps(_mm_load_ps(tMax), _mm_load_ps(tMax + 4)),
                              _mm_max_ps(_mm_load_ps(tMax + 8), _mm_load_ps(tMax + 12)));
        m = _mm_max_ps(m, _mm_movehl_ps(m, m));
        m = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
        return std::max(0.0f, _mm_cvtss_f32(m));
#else
        float m = 0.0f;
        for (int k = 0; k < kLanes; ++k) m = std::max(m, tMax[k]);
        return m;
#endif
    };
    float maxT = farthestHit();

    // The primitive of one leaf slot against every ray of the packet.
    const std::vector<std::uint32_t>& leafObjects = shadowScene_.leafObjects;
    auto testLeaf = [&](std::uint32_t slot) {
        const std::uint32_t object = leafObjects[slot];
        const float radius = leafRadius_[slot];
        if (radius >= 0.0f) {
            glm::vec4 scratch;
            const glm::vec4& kc =
                options_.precompute ? leafPrimary_[slot] : (scratch = primaryConstant(object));
            primarySphereTake(Vec3(kc), kc.w, radius, dx, dy, dz, objectIdFromIndex(object), best);
            counter.tests += rayCount;
            return;
        }
        if (const MeshData* mesh = shadowScene_.meshes[object]) {
            primaryMeshTake(*mesh, object, pr, best, counter);
            return;
        }
        for (int k = 0; k < kLanes; ++k) {
            Hit hit;
            if (active(k) &&
                intersectPrimary(object, ray(k), Interval{0.0f, tMax[k]}, hit, counter))
                take(k, object, hit.t);
        }
    };

    // Children entered, keyed by the squared distance from the eye to their box (no ray of the
    // packet meets anything inside before that).
    WideEntry stack[3 * Bvh::kMaxDepth + 4];
    int top = 0;
    stack[top++] = WideEntry{0, 0, 0.0f};
    while (top > 0) {
        const WideEntry e = stack[--top];
        if (e.enter > maxT * maxT) continue;
        if (e.count > 0) {
            for (std::uint32_t i = 0; i < e.count; ++i) testLeaf(e.child + i);
            maxT = farthestHit();
            continue;
        }
        const Bvh4Node& n = nodes[e.child];
        alignas(16) float dist2[4];
        const int mask = frustumBoxes4(n, eye, fr.n, maxT, dist2);
        pushNearestLast(n, mask, dist2, stack, top);
    }
}

}  // namespace paprsek
