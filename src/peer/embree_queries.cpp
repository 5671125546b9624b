#include "peer/embree_queries.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include "core/error.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"

namespace paprsek {

namespace {

// Embree wants denormals flushed in every thread that traces with it.
void flushDenormals() {
    thread_local bool set = false;
    if (set) return;
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    set = true;
}

}  // namespace

EmbreeQueries::EmbreeQueries(const Scene& scene) : scene_(scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw Error("embree: cannot create a device");
    rtc_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(rtc_, RTC_BUILD_QUALITY_HIGH);
    std::vector<std::uint32_t> spheres;
    for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
        const Primitive& p = scene.objects[i].prim;
        const WorldForm f = worldForm(p);
        if (f.sphere) {
            spheres.push_back(i);
        } else if (f.mesh) {
            const MeshData& d = *f.mesh;
            RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            auto* v = static_cast<float*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), d.positions.size()));
            for (size_t k = 0; k < d.positions.size(); ++k)
                for (int c = 0; c < 3; ++c) v[3 * k + size_t(c)] = d.positions[k][c];
            auto* ix = static_cast<unsigned*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        3 * sizeof(unsigned), d.triangleCount()));
            std::copy(d.indices.begin(), d.indices.end(), ix);
            rtcCommitGeometry(g);
            const unsigned id = rtcAttachGeometry(rtc_, g);
            rtcReleaseGeometry(g);
            if (meshObject_.size() <= id) meshObject_.resize(id + 1, 0);
            meshObject_[id] = i;
        } else {
            beside_.push_back(i);
        }
    }
    if (!spheres.empty()) {
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), spheres.size()));
        for (size_t k = 0; k < spheres.size(); ++k) {
            const Sphere& s = *worldForm(scene.objects[spheres[k]].prim).sphere;
            v[4 * k] = s.center.x;
            v[4 * k + 1] = s.center.y;
            v[4 * k + 2] = s.center.z;
            v[4 * k + 3] = s.radius;
        }
        rtcCommitGeometry(g);
        sphereGeom_ = rtcAttachGeometry(rtc_, g);
        rtcReleaseGeometry(g);
        sphereObject_ = std::move(spheres);
    }
    rtcCommitScene(rtc_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
        throw Error("embree: building the scene failed");
}

EmbreeQueries::~EmbreeQueries() {
    rtcReleaseScene(rtc_);
    rtcReleaseDevice(device_);
}

bool EmbreeQueries::closestHit(const Ray& ray, const Interval& iv, Hit& hit, std::uint32_t& object,
                               TestCounter& counter) const {
    flushDenormals();
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.dir.x;
    rh.ray.dir_y = ray.dir.y;
    rh.ray.dir_z = ray.dir.z;
    rh.ray.tnear = iv.tMin;
    rh.ray.tfar = iv.tMax;
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc_, &ctx, &rh);
    ++counter.tests;
    return finishHit(ray, iv, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar, hit,
                     object, counter);
}

bool EmbreeQueries::finishHit(const Ray& ray, const Interval& iv, unsigned geomID, unsigned primID,
                              float u, float v, float tfar, Hit& hit, std::uint32_t& object,
                              TestCounter& counter) const {
    bool found = false;
    Interval range = iv;
    if (geomID != RTC_INVALID_GEOMETRY_ID) {
        found = true;
        range.tMax = tfar;
        if (geomID == sphereGeom_) {
            object = sphereObject_[primID];
            const Primitive& prim = scene_.objects[object].prim;
            // Embree's sphere test is made for point clouds: at 36 units it places hits about
            // 1e-3 off the surface, enough to flip shadows where spheres overlap. paprsek's
            // test places the hit on the sphere Embree found.
            if (!intersect(prim, ray, iv, hit, counter))
                hit = Hit{tfar, &prim, 0, 0.0f, 0.0f, false};
            range.tMax = hit.t;
        } else {
            object = meshObject_[geomID];
            hit = Hit{tfar, &scene_.objects[object].prim, primID, u, v, false};
        }
    }
    for (std::uint32_t o : beside_)
        if (intersect(scene_.objects[o].prim, ray, range, hit, counter)) {
            range.tMax = hit.t;
            object = o;
            found = true;
        }
    return found;
}

bool EmbreeQueries::occluded(const Ray& ray, const Interval& iv, TestCounter& counter) const {
    flushDenormals();
    for (std::uint32_t o : beside_)
        if (paprsek::occluded(scene_.objects[o].prim, ray, iv, counter)) return true;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.dir.x;
    r.dir_y = ray.dir.y;
    r.dir_z = ray.dir.z;
    r.tnear = iv.tMin;
    r.tfar = iv.tMax;
    r.time = 0.0f;
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(rtc_, &ctx, &r);
    ++counter.tests;
    return r.tfar < 0.0f;
}

namespace {

// A packet's rays as Embree's, the lanes of `lanes` valid (the others with an empty interval).
template <class Rays>
void toEmbree(const ShadowPacket& packet, std::uint32_t lanes, Rays& r, int valid[16]) {
    for (int k = 0; k < 16; ++k) {
        valid[k] = lanes >> k & 1u ? -1 : 0;
        r.org_x[k] = packet.ox[k];
        r.org_y[k] = packet.oy[k];
        r.org_z[k] = packet.oz[k];
        r.dir_x[k] = packet.dx[k];
        r.dir_y[k] = packet.dy[k];
        r.dir_z[k] = packet.dz[k];
        r.tnear[k] = 0.0f;
        r.tfar[k] = valid[k] ? packet.tMax[k] : 0.0f;
        r.time[k] = 0.0f;
        r.mask[k] = ~0u;
        r.id[k] = unsigned(k);
        r.flags[k] = 0;
    }
}

// rtcIntersect16 of the packet's lanes in `lanes`, coherent (the tile's or a shading packet's).
void intersect16(RTCSceneTy* scene, const ShadowPacket& packet, std::uint32_t lanes,
                 RTCRayHit16& rh, int valid[16]) {
    toEmbree(packet, lanes, rh.ray, valid);
    for (int k = 0; k < 16; ++k) {
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, scene, &ctx, &rh);
}

}  // namespace

void EmbreeQueries::primaryPackets(const Camera& camera, int width, int height, ThreadPool& pool,
                                   std::vector<std::uint32_t>& objects) const {
    objects.assign(size_t(width) * size_t(height), 0u);
    const int bw = (width + 3) / 4, bh = (height + 3) / 4;
    pool.run(size_t(bw) * size_t(bh), [&](std::size_t block, unsigned) {
        flushDenormals();
        const int x0 = int(block % size_t(bw)) * 4, y0 = int(block / size_t(bw)) * 4;
        ShadowPacket packet{};
        std::uint32_t lanes = 0;
        for (int k = 0; k < 16; ++k) {
            const int x = x0 + k % 4, y = y0 + k / 4;
            packet.set(k, camera.primaryRay(std::min(x, width - 1), std::min(y, height - 1)),
                       kInfinity);
            if (x < width && y < height) lanes |= 1u << k;
        }
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        intersect16(rtc_, packet, lanes, rh, valid);
        for (int k = 0; k < 16; ++k) {
            const int x = x0 + k % 4, y = y0 + k / 4;
            if (!valid[k] || rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
            const std::uint32_t o = rh.hit.geomID[k] == sphereGeom_
                                        ? sphereObject_[rh.hit.primID[k]]
                                        : meshObject_[rh.hit.geomID[k]];
            objects[size_t(y) * size_t(width) + size_t(x)] = objectIdFromIndex(o);
        }
    });
}

std::uint32_t EmbreeQueries::occludedLanes(const ShadowPacket& packet, std::uint32_t lanes,
                                           TestCounter& counter) const {
    flushDenormals();
    std::uint32_t done = 0;
    for (std::uint32_t o : beside_)
        for (std::uint32_t m = lanes & ~done; m; m &= m - 1) {
            const int k = __builtin_ctz(m);
            if (paprsek::occluded(scene_.objects[o].prim, packet.ray(k),
                                  Interval{0.0f, packet.tMax[k]}, counter))
                done |= 1u << k;
        }
    const std::uint32_t live = lanes & ~done;
    if (!live) return done;
    static_assert(kShadowLanes == 16, "one Embree packet of 16 a shadow packet");
    alignas(64) RTCRay16 r;
    alignas(64) int valid[16];
    toEmbree(packet, live, r, valid);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded16(valid, rtc_, &ctx, &r);
    counter.tests += std::uint64_t(__builtin_popcount(live));
    for (int k = 0; k < 16; ++k)
        if (valid[k] && r.tfar[k] < 0.0f) done |= 1u << k;
    return done;
}

std::uint32_t EmbreeQueries::closestLanes(const ShadowPacket& packet, std::uint32_t lanes,
                                          Hit hits[], std::uint32_t objects[],
                                          TestCounter& counter) const {
    if (!lanes) return 0;
    flushDenormals();
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    intersect16(rtc_, packet, lanes, rh, valid);
    counter.tests += std::uint64_t(__builtin_popcount(lanes));
    std::uint32_t out = 0;
    for (std::uint32_t m = lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (finishHit(packet.ray(k), Interval{0.0f, packet.tMax[k]}, rh.hit.geomID[k],
                      rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k], rh.ray.tfar[k], hits[k],
                      objects[k], counter))
            out |= 1u << k;
    }
    return out;
}

}  // namespace paprsek
