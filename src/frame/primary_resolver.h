// PrimaryResolver: how the hybrid modes resolve a pixel's primary ray from the object the ID
// buffer names, and id-exact's proof that the buffered object is the reference's (thesis sections
// 3.1.4 and 3.2.2.2; docs/architecture.md):
//   id-raw       trust the ID buffer: intersect only the buffered object, a miss is background;
//   id-fallback  as id-raw, but a miss is traced fully;
//   id-exact     as id-fallback, and every pixel where the buffered ID can be wrong is traced
//                fully too: the band around ID edges and small objects' rectangles, and hits
//                that a neighbour (or an object whose box holds the hit point) could beat.
// No GL here; FrameRenderer owns one and calls it per pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frame/id_buffer.h"
#include "frame/neighbours.h"
#include "trace/tracer.h"

namespace paprsek {

enum class PrimaryMode : std::uint8_t { Trace, IdRaw, IdFallback, IdExact };
PrimaryMode parsePrimaryMode(const std::string& name);
const char* primaryModeName(PrimaryMode mode);

// How the primary rays of the hybrid modes were resolved.
struct PrimaryStats {
    std::uint64_t trusted = 0;   // the buffered ID (or background) was used as it was
    std::uint64_t fallback = 0;  // the buffered object was missed: traced fully
    std::uint64_t retraced = 0;  // id-exact: near an ID edge, in a small object's rectangle, or
                                 // a neighbour was nearer: traced fully
    std::uint64_t total() const { return trusted + fallback + retraced; }
    PrimaryStats& operator+=(const PrimaryStats& o) {
        trusted += o.trusted;
        fallback += o.fallback;
        retraced += o.retraced;
        return *this;
    }
};

class PrimaryResolver {
  public:
    PrimaryResolver(const Scene& scene, const Tracer& tracer, ProxyFit fit, int width, int height)
        : scene_(scene), tracer_(tracer), fit_(fit), width_(width), height_(height) {}

    // Before a frame: the ID buffer (nullptr in trace mode without a grid test) and, for
    // id-exact, the plan it was drawn from, from which the re-trace band is built.
    void beginFrame(const IdBuffer* ids, const ProxyPlan* plan, PrimaryMode mode);
    // The scene's objects moved: id-exact's neighbour lists are rebuilt before the next frame.
    void sceneChanged() { neighbours_ = NeighbourLists{}; }

    const IdBuffer* ids() const { return ids_; }
    ObjectId buffered(int x, int y) const { return ids_->at(x, y); }
    // id-exact's band of the last frame (1: traced fully whatever the ID says).
    bool inBand(int x, int y) const { return band_[index(x, y)] != 0; }
    const std::vector<std::uint8_t>& band() const { return band_; }

    // The primary pixel through the object `id` names (the ID buffer's, or a uniform square's),
    // as `mode` resolves it. `lights` restricts only a trusted hit's shading (the grid's exact
    // fill); whatever is traced fully is traced with every light.
    PixelSample resolve(int x, int y, ObjectId id, PrimaryMode mode, Tracer::State& st,
                        PrimaryStats& stats, std::uint64_t lights = kAllLights,
                        ShadeSplit* split = nullptr) const;
    // resolve up to the trusted hit's shading, so that a caller can shade many hits together
    // (Tracer::shadePrimaryPacket): Shade leaves the primary ray, its hit on `object` and the
    // tests spent in `out.tests`, for the caller to shade as shadePrimary does; Sample has filled
    // `out` (background, or traced fully).
    enum class Resolved : std::uint8_t { Sample, Shade };
    Resolved resolveHit(int x, int y, ObjectId id, PrimaryMode mode, Tracer::State& st,
                        PrimaryStats& stats, ShadeSplit* split, Ray& ray, Hit& hit,
                        ObjectIndex& object, PixelSample& out) const;

    // The ID modes over a packet: the pixels of the 4x4 block at (x0, y0) in `lanes` (none in
    // the band) resolved together. Buffered objects whose hit is a distance are intersected and
    // proven over SIMD lanes, per object of the block rather than per pixel (a superset of each
    // pixel's doubt tests: never fewer pixels traced fully than resolve's); other pixels go
    // through resolveHit one by one. The stats count as resolve's.
    struct Block {
        std::uint32_t full = 0;  // missed the buffered object, or doubted: to be traced fully
        std::uint32_t done = 0;  // sample[k] is the pixel (background, or resolved singly)
        Hit hit[Tracer::kPacketSide * Tracer::kPacketSide];  // the shade lanes' full hits
        PixelSample sample[Tracer::kPacketSide * Tracer::kPacketSide];  // .tests of shade lanes
    };
    // `mode` is id-raw, id-fallback or id-exact, each as resolve does it per pixel: a lane that
    // misses its buffered object is background (id-raw) or traced fully; only id-exact doubts.
    // The trusted lanes join `shade`, the packet to be shaded by the caller: their t, leaf and
    // object, and a full hit in out.hit where a lane needs one (shade.hits is pointed there).
    void resolveBlock(int x0, int y0, std::uint32_t lanes, const Tracer::PacketRays& rays,
                      PrimaryMode mode, Tracer::State& st, PrimaryStats& stats, Block& out,
                      Tracer::HitLanes& shade) const;

  private:
    // doubt over lanes: of the `lanes` that hit `object` at t[k], those a nearer object could
    // take (a superset of doubt's per pixel: the box query covers every lane's hit point).
    std::uint32_t doubtLanes(std::uint32_t object, const Tracer::PacketRays& rays,
                             std::uint32_t lanes, const float t[], TestCounter& counter) const;
    std::size_t index(int x, int y) const { return size_t(y) * size_t(width_) + size_t(x); }
    // id-exact's proof for a hit on `object`: could anything at or before it be the reference's?
    bool doubt(std::uint32_t object, const Ray& ray, const Hit& hit, TestCounter& counter) const;
    void buildBand(const ProxyPlan& plan);
    static constexpr int kDirectDilation = 8;  // band radii up to this: shifted ORs

    const Scene& scene_;
    const Tracer& tracer_;
    ProxyFit fit_;
    int width_, height_;
    const IdBuffer* ids_ = nullptr;
    std::vector<std::uint8_t> band_, scratch_;
    NeighbourLists neighbours_;
};

}  // namespace paprsek
