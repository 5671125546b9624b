#include "frame/frame_renderer.h"

#include <algorithm>
#include <chrono>

#include "core/clock.h"
#include "core/error.h"
#include "core/scratch.h"

namespace paprsek {

FrameRenderer::FrameRenderer(std::shared_ptr<const Scene> scene, const FrameOptions& options)
    : scene_(std::move(scene)),
      options_(options),
      tracer_(*scene_, options.trace),
      resolver_(*scene_, tracer_, options.fit, options.width, options.height),
      sampleSide_(sampleSide(options.spp)),
      pool_(options.threads),
      workers_(pool_.size()) {
    if (options.pixelSize < 1 || options.tileSize % options.pixelSize != 0)
        throw Error("frame: the pixel size must divide the tile size (" +
                    std::to_string(options.tileSize) + ")");
    if (sampleSide_ == 0) throw Error("frame: samples a pixel must be a square (1, 4, 9, 16, ...)");
    if (options.spp > 1 && (options.grid.enabled() || options.pixelSize > 1))
        throw Error("frame: samples a pixel go with neither the grid nor a pixel size");
    tracer_.setCamera(scene_->camera(options.width, options.height));
    for (Worker& w : workers_) {
        w.state = tracer_.makeState();
        if (options.spp > 1) {
            w.sum.resize(std::size_t(options.tileSize) * std::size_t(options.tileSize));
            w.tests.resize(w.sum.size());
        }
    }
    size_t n = size_t(options.width) * size_t(options.height);
    buffers_.color = Image(options.width, options.height);
    buffers_.ids.assign(n, kNoObject);
    if (options.viewData) {
        buffers_.normals.assign(n, Vec3(0.0f));
        buffers_.depth.assign(n, kInfinity);
        buffers_.cost.assign(n, 0u);
    }
    setGrid(options.grid);
}

PixelSample FrameRenderer::primaryPixel(int x, int y, Worker& w, std::uint64_t lights,
                                        ShadeSplit* split) const {
    return options_.primary == PrimaryMode::Trace ? tracer_.tracePixel(x, y, w.state, lights, split)
                                                  : hybridPixel(x, y, w, lights, split);
}

PixelSample FrameRenderer::hybridPixel(int x, int y, Worker& w, std::uint64_t lights,
                                       ShadeSplit* split) const {
    return resolver_.resolve(x, y, resolver_.buffered(x, y), options_.primary, w.state, w.primary,
                             lights, split);
}

namespace {

// A well-mixed 64-bit hash (SplitMix64's finaliser) of a pixel and a stratum.
std::uint64_t sampleHash(int x, int y, int s) {
    std::uint64_t z =
        (std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y)) * 0x9e3779b97f4a7c15ull +
        std::uint64_t(s) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Where in pixel (x, y) its jittered sample of stratum (i, j) of k x k falls, each coordinate in
// [0, 1): --spp's points, whether traced singly (supersampled) or in packets (supersampleTile).
Vec2 stratumPoint(int x, int y, int i, int j, int k) {
    const float inv = 1.0f / float(k);
    const std::uint64_t h = sampleHash(x, y, j * k + i);
    const float u = float(h >> 40) * (1.0f / 16777216.0f);
    const float v = float((h >> 16) & 0xffffff) * (1.0f / 16777216.0f);
    return Vec2((float(i) + u) * inv, (float(j) + v) * inv);
}

}  // namespace

Vec2 samplePoint(int x, int y, unsigned index) {
    if (index == 0) return Vec2(0.5f);
    // 1/phi2 and 1/phi2^2, phi2 the plastic number (x^3 = x + 1), in 32-bit fixed point: the
    // sequence's points then wrap exactly (no float drift at large indices).
    constexpr std::uint32_t a1 = 3242174889u, a2 = 2447445413u;
    const std::uint64_t h = sampleHash(x, y, -1);
    const std::uint32_t u = std::uint32_t(h) + a1 * index, v = std::uint32_t(h >> 32) + a2 * index;
    return Vec2(float(u >> 8) * (1.0f / 16777216.0f), float(v >> 8) * (1.0f / 16777216.0f));
}

// Runs f(x0, y0, x1, y1, worker) over the frame's tiles, each on a worker whose state has begun
// the tile.
template <class F>
void FrameRenderer::forEachTile(F&& f) {
    const int ts = options_.tileSize, width = options_.width, height = options_.height;
    const int tilesX = (width + ts - 1) / ts;
    const std::size_t tiles = std::size_t(tilesX) * std::size_t((height + ts - 1) / ts);
    pool_.run(tiles, [&](std::size_t tile, unsigned worker) {
        Worker& w = workers_[worker];
        w.state.beginTile();
        const int x0 = int(tile % std::size_t(tilesX)) * ts,
                  y0 = int(tile / std::size_t(tilesX)) * ts;
        f(x0, y0, std::min(x0 + ts, width), std::min(y0 + ts, height), w);
    });
}

// The workers' counters, zeroed before a frame and summed into stats_ after it.
void FrameRenderer::beginStats() {
    for (Worker& w : workers_) {
        w.state.stats = RayStats{};
        w.state.counter = TestCounter{};
        w.primary = PrimaryStats{};
        w.grid = GridStats{};
        w.supersampled = 0;
    }
    frameCycles_ = cycleCount();
}

void FrameRenderer::gatherStats(std::chrono::steady_clock::time_point start) {
    stats_ = FrameStats{options_.width, options_.height, pool_.size(), 0.0,
                        RayStats{},     PrimaryStats{},  GridStats{}};
    for (Worker& w : workers_) {
        w.state.stats.tests = w.state.counter.tests;
        stats_.rays += w.state.stats;
        stats_.primary += w.primary;
        stats_.grid += w.grid;
        stats_.supersampled += w.supersampled;  // --adaptive-spp's, counted as they are traced
    }
    stats_.traceMs = msSince(start);
    // The grid's phases in ms of a core: the counter's ticks at the frame's rate.
    const std::uint64_t ticks = cycleCount() - frameCycles_;
    for (int k = 0; k < kGridPhases; ++k)
        stats_.grid.phaseMs[k] =
            ticks > 0 ? double(stats_.grid.phaseCycles[k]) * stats_.traceMs / double(ticks) : 0.0;
}

const FrameBuffers& FrameRenderer::renderSample(unsigned index) {
    const auto start = std::chrono::steady_clock::now();
    beginStats();
    forEachTile([&](int x0, int y0, int x1, int y1, Worker& w) {
        samplePackets(
            x0, y0, x1, y1, w, [index](int x, int y) { return samplePoint(x, y, index); },
            [this](int x, int y, const Rgb& c, ObjectId id, const Vec3& normal, float depth,
                   std::uint32_t tests) { store(x, y, c, id, normal, depth, tests); });
    });
    gatherStats(start);
    return buffers_;
}

// 4x4 packets of rays through a point of each pixel of [x0, x1) x [y0, y1) (point(x, y): its
// offset in the pixel), their hits shaded together as tracePackets shades a trace frame's; a hit
// that is more than its distance (a mesh, a CSG solid, a transformed shape) is traced again
// singly along its ray. Each pixel's sample goes to sink(x, y, colour, id, normal, depth, tests).
// The colours are the single rays' bit for bit (the packet kernels do the scalar operations).
template <class Point, class Sink>
void FrameRenderer::samplePackets(int x0, int y0, int x1, int y1, Worker& w, Point&& point,
                                  Sink&& sink) {
    const int side = Tracer::kPacketSide;
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    constexpr int kTileSide = 4 * Tracer::kPacketSide;
    Tracer::State& st = w.state;
    const Camera& camera = tracer_.camera();
    // Each 16x16 tile's rays first; its whole packets walk the BVH together
    // (closestHitsPrimaryTileThrough), the others one by one.
    Tracer::PrimaryTile tile;
    std::uint32_t actives[kTilePackets];
    for (int ty = y0; ty < y1; ty += kTileSide)
        for (int tx = x0; tx < x1; tx += kTileSide) {
            std::uint32_t present = 0, whole = 0;
            for (int p = 0; p < kTilePackets; ++p) {
                const int bx = tx + side * (p % 4), by = ty + side * (p / 4);
                if (bx >= x1 || by >= y1) continue;
                const int ex = std::min(bx + side, x1), ey = std::min(by + side, y1);
                Tracer::PacketRays& rays = tile.rays[p];
                std::uint32_t active = 0;
                for (int k = 0; k < kLanes; ++k) {
                    // Lanes past the tile repeat the block's first pixel (defined, inactive).
                    const bool in = bx + k % side < ex && by + k / side < ey;
                    const int x = in ? bx + k % side : bx, y = in ? by + k / side : by;
                    const Vec2 at = point(x, y);
                    const Vec3 d = camera.rayThrough(float(x) + at.x, float(y) + at.y).dir;
                    rays.dx[k] = d.x, rays.dy[k] = d.y, rays.dz[k] = d.z;
                    if (in) active |= 1u << k;
                }
                actives[p] = active;
                present |= 1u << p;
                if (active == ~0u >> (32 - kLanes)) whole |= 1u << p;
            }
            if (whole && !tracer_.closestHitsPrimaryTileThrough(tx, ty, whole, tile, st.counter))
                whole = 0;
            for (std::uint32_t left = present; left; left &= left - 1) {
                const int p = __builtin_ctz(left);
                const int bx = tx + side * (p % 4), by = ty + side * (p / 4);
                const Tracer::PacketRays& rays = tile.rays[p];
                const std::uint32_t active = actives[p];
                // The hits in the tile's slots, whether walked with it or alone.
                PrimaryClosest& hits = tile.hits[p];
                std::uint32_t tests = 0;
                if (whole >> p & 1u) {
                    tests = std::uint32_t(tile.tests[p] / std::uint64_t(kLanes));
                } else {
                    const int ex = std::min(bx + side, x1), ey = std::min(by + side, y1);
                    const std::uint64_t before = st.counter.tests;
                    tracer_.closestHitsPrimaryThrough(bx, by, ex, ey, rays, active, hits,
                                                      st.counter);
                    tests = std::uint32_t((st.counter.tests - before) / std::uint64_t(kLanes));
                }
                const Scene& scene = tracer_.scene();
                Tracer::HitLanes in;
                in.setRays(camera.position, rays);
                in.clearHits();
                Scratch<Hit, kLanes> full;  // the lanes' full hits (Tracer::addPrimaryHit)
                for (std::uint32_t bits = active; bits; bits &= bits - 1) {
                    const int k = __builtin_ctz(bits);
                    const int x = bx + k % side, y = by + k / side;
                    if (hits.objects[k] == kNoObject) {
                        ++st.stats.primary;
                        const PixelSample b = tracer_.background();
                        sink(x, y, b.color, b.id, b.normal, b.depth, tests);
                    } else if (tracer_.addPrimaryHit(in, full.data(), k, hits, st.counter)) {
                        ++st.stats.primary;
                    } else {
                        const PixelSample s = tracer_.traceCameraRay(in.ray(k), st);
                        sink(x, y, s.color, s.id, s.normal, s.depth, s.tests);
                    }
                }
                if (!in.lanes) continue;
                Tracer::ShadedPacket shaded;
                tracer_.shadePrimaryPacket(in, st, shaded);
                for (std::uint32_t m = in.lanes; m; m &= m - 1) {
                    const int k = __builtin_ctz(m);
                    sink(bx + k % side, by + k / side, shaded.color[k],
                         scene.objects[in.object[k]].id, shaded.normal[k], in.t[k], tests);
                }
            }
        }
}

// A tile of --spp N (every pixel): each of the k x k strata in turn as a packet pass over the
// tile, summed per pixel in supersampled()'s order, so the mean is its bit for bit; the debug
// views take the middle stratum's sample.
void FrameRenderer::supersampleTile(int x0, int y0, int x1, int y1, Worker& w) {
    const int k = sampleSide_;
    const int tw = x1 - x0;
    const std::size_t n = std::size_t(tw) * std::size_t(y1 - y0);
    std::fill_n(w.sum.begin(), n, Rgb(0.0f));
    std::fill_n(w.tests.begin(), n, 0u);
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            const bool middle = j == k / 2 && i == k / 2;
            samplePackets(
                x0, y0, x1, y1, w, [&](int x, int y) { return stratumPoint(x, y, i, j, k); },
                [&](int x, int y, const Rgb& c, ObjectId id, const Vec3& normal, float depth,
                    std::uint32_t tests) {
                    const std::size_t l =
                        std::size_t(y - y0) * std::size_t(tw) + std::size_t(x - x0);
                    w.sum[l] += c;
                    w.tests[l] += tests;
                    if (middle) store(x, y, c, id, normal, depth, 0);
                });
        }
    const float samples = float(k * k);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t l = std::size_t(y - y0) * std::size_t(tw) + std::size_t(x - x0);
            const std::size_t i = std::size_t(y) * std::size_t(options_.width) + std::size_t(x);
            buffers_.color.pixels()[i] = w.sum[l] / samples;
            if (options_.viewData) buffers_.cost[i] = w.tests[l];
        }
}

// The mean of k x k stratified, jittered samples; the debug views take the middle stratum's.
PixelSample FrameRenderer::supersampled(int x, int y, Worker& w) const {
    const int k = sampleSide_;
    Rgb sum(0.0f);
    PixelSample middle;
    std::uint32_t tests = 0;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            const Vec2 p = stratumPoint(x, y, i, j, k);
            const Ray ray = tracer_.camera().rayThrough(float(x) + p.x, float(y) + p.y);
            const PixelSample s = tracer_.traceCameraRay(ray, w.state);
            sum += s.color;
            tests += s.tests;
            if (j == k / 2 && i == k / 2) middle = s;
        }
    middle.color = sum / float(k * k);
    middle.tests = tests;
    return middle;
}

// A colour step that anti-aliasing should smooth: the second difference across a pixel (along a
// row, a column or a diagonal) of more than about five 8-bit levels in some channel. Smooth
// shading changes linearly from pixel to pixel and passes; shadow edges, highlights and texture
// detail do not. 0.05 (~13 levels): docs/results.md weighs it against 0.02, 0.1 and 0.2.
constexpr float kEdgeContrast = 0.05f;

void FrameRenderer::supersampleEdges() {
    const int w = options_.width, h = options_.height;
    edges_.assign(std::size_t(w) * std::size_t(h), 0);
    const std::vector<Rgb>& color = buffers_.color.pixels();
    const std::vector<ObjectId>& ids = buffers_.ids;
    // Marks: a pixel whose ID differs from a neighbour's (of 8), or with a colour step across it
    // (kEdgeContrast; at the image's border, the pixel itself stands in for the missing one).
    // Row by row, each row's marks from the one-ray frame alone, so any thread order gives the
    // same marks.
    pool_.run(std::size_t(h), [&](std::size_t row, unsigned) {
        const int y = int(row);
        auto at = [&](int x, int y) {
            return std::size_t(std::clamp(y, 0, h - 1)) * std::size_t(w) +
                   std::size_t(std::clamp(x, 0, w - 1));
        };
        for (int x = 0; x < w; ++x) {
            const std::size_t i = at(x, y);
            std::uint8_t edge = 0;
            for (int dy = -1; dy <= 1 && !edge; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (ids[at(x + dx, y + dy)] != ids[i]) {
                        edge = 1;
                        break;
                    }
            // Across the pixel: the row, the column and both diagonals.
            const int step[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
            for (int k = 0; k < 4 && !edge; ++k) {
                const Rgb d = glm::abs(color[at(x - step[k][0], y - step[k][1])] - 2.0f * color[i] +
                                       color[at(x + step[k][0], y + step[k][1])]);
                edge = std::max({d.r, d.g, d.b}) > kEdgeContrast;
            }
            edges_[i] = edge;
        }
    });
    forEachTile([&](int x0, int y0, int x1, int y1, Worker& wk) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                if (edges_[std::size_t(y) * std::size_t(w) + std::size_t(x)]) {
                    store(x, y, supersampled(x, y, wk));
                    ++wk.supersampled;
                }
    });
}

void FrameRenderer::traceTile(int x0, int y0, int x1, int y1, Worker& w) {
    const int ps = options_.pixelSize;  // divides the tile size
    if (options_.spp > 1 && !options_.adaptiveSpp) {
        supersampleTile(x0, y0, x1, y1, w);
        return;
    }
    if (ps == 1) {
        tracePackets(x0, y0, x1, y1, w);
        return;
    }
    for (int y = y0; y < y1; y += ps)
        for (int x = x0; x < x1; x += ps) {
            PixelSample s = primaryPixel(x, y, w, kAllLights, nullptr);
            for (int by = y; by < std::min(y + ps, y1); ++by)
                for (int bx = x; bx < std::min(x + ps, x1); ++bx) store(bx, by, s);
        }
}

bool FrameRenderer::blockInBand(int x0, int y0, int x1, int y1) const {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (resolver_.inBand(x, y)) return true;
    return false;
}

// The pixels that trace their primary ray fully (all of them in trace mode, id-exact's band, the
// pixels id-fallback and id-exact give up on) take it from a packet of Tracer::kPacketSide^2
// rays, which finds each ray's closestHitPrimary hit bit for bit; the rest go through the
// resolver, a block at a time, in every ID mode. Objects whose hit needs more than a distance
// (meshes, CSG, transformed shapes) are traced again singly.
void FrameRenderer::tracePackets(int x0, int y0, int x1, int y1, Worker& w) {
    const int side = Tracer::kPacketSide;
    constexpr int kTileSide = 4 * Tracer::kPacketSide;
    Tracer::PrimaryTile tile;
    // Made once for all the region's packets: its default members (16 hits and samples) cost
    // a tenth of a frame when each packet made its own.
    PrimaryResolver::Block block;
    for (int ty = y0; ty < y1; ty += kTileSide)
        for (int tx = x0; tx < x1; tx += kTileSide) {
            const int tx1 = std::min(tx + kTileSide, x1), ty1 = std::min(ty + kTileSide, y1);
            std::uint32_t packets = 0;
            for (int by = ty; by < ty1; by += side)
                for (int bx = tx; bx < tx1; bx += side)
                    packets |= 1u << ((bx - tx) / side + 4 * ((by - ty) / side));
            tracePacketTile(tx, ty, x1, y1, packets, w, tile, block);
        }
}

// The packets of `packets` of the 16x16 tile at (tx, ty), clipped to [0, x1) x [0, y1). The
// whole packets that are traced fully (every one in trace mode, those the band touches in
// id-exact) walk the BVH together (the levels they share visited once:
// Tracer::closestHitsPrimaryTile), with the hits of one packet at a time, bit for bit.
void FrameRenderer::tracePacketTile(int tx, int ty, int x1, int y1, std::uint32_t packets,
                                    Worker& w, Tracer::PrimaryTile& tile,
                                    PrimaryResolver::Block& block) {
    const int side = Tracer::kPacketSide;
    const bool trace = options_.primary == PrimaryMode::Trace;
    const bool exact = options_.primary == PrimaryMode::IdExact;
    constexpr int kTileSide = 4 * Tracer::kPacketSide;
    const int tx1 = std::min(tx + kTileSide, x1), ty1 = std::min(ty + kTileSide, y1);
    std::uint32_t tiled =
        trace || exact ? tracer_.wholeTilePackets(tx, ty, tx1, ty1) & packets : 0u;
    if (exact)
        for (std::uint32_t m = tiled; m; m &= m - 1) {
            const int p = __builtin_ctz(m);
            const int bx = tx + side * (p % 4), by = ty + side * (p / 4);
            if (!blockInBand(bx, by, bx + side, by + side)) tiled &= ~(1u << p);
        }
    // (A lone packet walks alone: the tile's planes would cost it more than they share.)
    if (__builtin_popcount(tiled) < 2 ||
        !tracer_.closestHitsPrimaryTile(tx, ty, tiled, tile, w.state.counter))
        tiled = 0;
    for (std::uint32_t m = packets; m; m &= m - 1) {
        const int p = __builtin_ctz(m);
        tracePacket(tx + side * (p % 4), ty + side * (p / 4), x1, y1, w,
                    tiled >> p & 1u ? &tile : nullptr, p, block);
    }
}

// One packet of tracePackets: its rays (from `tile`, packet p, where given), the resolver's blocks,
// and the shading of its hits.
void FrameRenderer::tracePacket(int bx, int by, int x1, int y1, Worker& w,
                                const Tracer::PrimaryTile* tile, int p,
                                PrimaryResolver::Block& block) {
    const int side = Tracer::kPacketSide;
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    static_assert(kLanes <= kShadowLanes, "a primary packet's hits fit one shadow packet");
    const bool trace = options_.primary == PrimaryMode::Trace;
    const bool exact = options_.primary == PrimaryMode::IdExact;  // the only mode with a band
    Tracer::State& st = w.state;
    const Camera& camera = tracer_.camera();
    const Scene& scene = tracer_.scene();
    PrimaryClosest traced;  // the packet's hits where it was not traced with its tile
    const int ex = std::min(bx + side, x1), ey = std::min(by + side, y1);
    const std::uint32_t row = (1u << (ex - bx)) - 1u;
    std::uint32_t inside = 0, band = 0;
    for (int y = by; y < ey; ++y) inside |= row << ((y - by) * side);
    // id-exact: a block that the band touches is traced fully as one packet whatever
    // the proof would say of its other pixels, as the packet costs the same for 16 lanes
    // as for one.
    // (A packet traced with its tile is one the band touches, or trace mode's.)
    if (trace || tile || (exact && blockInBand(bx, by, ex, ey))) band = inside;
    Tracer::PacketRays rays;
    // The hits to shade together, each in its pixel's lane: the resolver's trusted ones
    // first, then those of the packet traced below.
    Tracer::HitLanes in;
    in.clearHits();
    // id-exact: the pixels off the band trust the ID buffer, resolved together.
    block.full = block.done = 0;
    if (inside & ~band) {
        tracer_.primaryRays(bx, by, rays);
        resolver_.resolveBlock(bx, by, inside & ~band, rays, options_.primary, st, w.primary, block,
                               in);
    }
    // The band and the pixels the proof gave up on are traced fully, as one packet.
    const std::uint32_t full = band | block.full;
    std::uint32_t tests = 0;
    // The packet's hits and rays: its tile's where it was traced with its tile (the band's, or
    // trace mode's: full), read in place.
    const PrimaryClosest* hits = &traced;
    const Tracer::PacketRays* hitRays = &rays;
    if (tile) {
        hits = &tile->hits[p];
        hitRays = &tile->rays[p];
        tests = std::uint32_t(tile->tests[p] / std::uint64_t(kLanes));
    } else if (full) {
        const std::uint64_t before = st.counter.tests;
        tracer_.closestHitsPrimaryPacket(bx, by, traced, st.counter, &rays);
        tests = std::uint32_t((st.counter.tests - before) / std::uint64_t(kLanes));
    }
    if (!trace) w.primary.retraced += std::uint64_t(__builtin_popcount(band));
    // Every hit known by its distance (or trusted from the buffer) is shaded with the
    // others in its pixel's lane (their shadow rays as packets); the rest are final
    // already or traced singly.
    in.setRays(camera.position, *hitRays);
    std::uint32_t cost[kLanes];
    for (std::uint32_t bits = inside; bits; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        const std::uint32_t bit = 1u << k;
        const int x = bx + k % side, y = by + k / side;
        if (block.done & bit) {
            store(x, y, block.sample[k]);
        } else if (in.lanes & bit) {  // trusted by the resolver
            cost[k] = block.sample[k].tests;
        } else if (hits->objects[k] == kNoObject) {
            ++st.stats.primary;
            PixelSample s = tracer_.background();
            s.tests = tests;
            store(x, y, s);
        } else if (tracer_.addPrimaryHit(in, block.hit, k, *hits, st.counter)) {
            // Shaded with the others (block.hit holds the resolver's full hits too).
            ++st.stats.primary;
            cost[k] = tests;
        } else {
            PixelSample s = tracer_.tracePixel(x, y, st);
            s.tests = tests;
            store(x, y, s);
        }
    }
    if (!in.lanes) return;
    Tracer::ShadedPacket shaded;
    shaded.normals = options_.viewData;  // (store reads them only then)
    tracer_.shadePrimaryPacket(in, st, shaded);
    for (std::uint32_t m = in.lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        store(bx + k % side, by + k / side, shaded.color[k], scene.objects[in.object[k]].id,
              shaded.normal[k], in.t[k], cost[k]);
    }
}

const FrameBuffers& FrameRenderer::render(const IdBuffer* ids, const ProxyPlan* plan) {
    const auto start = std::chrono::steady_clock::now();
    // Supersampled frames trace every sample: no ID buffer is needed (but for the one-ray
    // frame under adaptive supersampling).
    const bool every = options_.spp > 1 && !options_.adaptiveSpp;
    resolver_.beginFrame(ids, plan, every ? PrimaryMode::Trace : options_.primary);
    beginStats();
    if (options_.grid.enabled()) {
        renderGrid();
    } else {
        forEachTile(
            [&](int x0, int y0, int x1, int y1, Worker& w) { traceTile(x0, y0, x1, y1, w); });
        if (options_.spp > 1 && options_.adaptiveSpp) supersampleEdges();
    }
    gatherStats(start);
    if (every) stats_.supersampled = std::size_t(options_.width) * std::size_t(options_.height);
    return buffers_;
}

FrameBuffers referenceFrame(const std::shared_ptr<const Scene>& scene, const FrameOptions& options,
                            const Camera* camera) {
    FrameRenderer reference(scene, referenceOptions(options));
    if (camera) reference.setCamera(*camera);
    return reference.render();
}

}  // namespace paprsek
