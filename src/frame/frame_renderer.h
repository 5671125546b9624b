// FrameRenderer: one frame of the CPU pipeline. The image is cut into tiles that a thread pool
// traces; every pixel is independent, so the output is the same at any thread count (and each
// tile starts with a fresh shadow cache, so that the test counts and the cost view are too).
//
// Its rooms: this file and frame_renderer.cpp hold the tiles, primary packets and the frame's
// buffers and statistics; primary_resolver.{h,cpp} the hybrid modes' per-pixel resolution from
// the ID buffer and id-exact's proof; frame_grid.cpp the adaptive grid (adaptive_grid.h has its
// pure logic). Shading is the tracer's (trace/tracer.h). Primary rays come from one of four
// modes: trace (the reference: every primary ray through the BVH), id-raw, id-fallback and
// id-exact (PrimaryResolver).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <atomic>
#include <chrono>

#include "core/image.h"
#include "core/thread_pool.h"
#include "frame/adaptive_grid.h"
#include "frame/id_buffer.h"
#include "frame/primary_resolver.h"
#include "trace/tracer.h"

namespace paprsek {

struct FrameOptions {
    int width = 640;
    int height = 480;
    unsigned threads = 0;  // 0: all cores
    int tileSize = 16;
    TraceOptions trace;
    // A FrameRenderer of its own has no ID buffer to read, so it traces; the commands start from
    // FrameSettings::primary (kCommandPrimaryMode, auto: autoPrimaryMode).
    PrimaryMode primary = PrimaryMode::Trace;
    ProxyFit fit = ProxyFit::Inscribed;  // of the ID pass's proxies (for id-exact's neighbours)
    GridOptions grid;                    // adaptive subsampling (off unless grid.square > 0)
    int pixelSize = 1;  // one ray per NxN block, copied to the block (thesis table 4.2)
    // Samples a pixel (a square: k x k strata, each jittered by a hash of pixel and stratum, so
    // the image is the same at any thread count). Above 1 every sample is traced: the hybrid
    // modes resolve pixel centres, which the samples are not.
    int spp = 1;
    // With spp > 1: supersample only the pixels at an edge of the one-ray frame (an object ID
    // that differs from a neighbour's, or a colour step to one: silhouettes, shadow edges,
    // highlights, texture detail); the others keep their one ray, through the primary mode.
    bool adaptiveSpp = false;
    // Keep each pixel's normal, depth and test count for the debug views (normal, depth, cost).
    // Off, a frame writes only colours and IDs: 16 of its 36 bytes a pixel, 6 MB less memory
    // traffic a 640x480 frame (docs/performance.md). render, view, sweep and bench turn it off
    // unless the view shown reads it.
    bool viewData = true;
    bool operator==(const FrameOptions&) const = default;
};

// Where in pixel (x, y) its sample `index` of a progressive refinement falls, each coordinate in
// [0, 1): the centre for index 0; then the R2 sequence (the plastic number's low-discrepancy
// points: any run of consecutive indices covers the pixel evenly), rotated per pixel by a hash
// of (x, y), so that neighbouring pixels' errors do not line up into a pattern.
Vec2 samplePoint(int x, int y, unsigned index);

// The side k of the k x k strata of `spp` samples a pixel; 0 where spp is not a square >= 1.
inline int sampleSide(int spp) {
    long long k = 1;
    while (k * k < spp) ++k;
    return spp >= 1 && k * k == spp ? int(k) : 0;
}

// The options of the reference trace of the same frame: every primary ray traced, no grid, one
// ray per pixel (what --check, the sweep and the bench compare with).
inline FrameOptions referenceOptions(FrameOptions options) {
    options.primary = PrimaryMode::Trace;
    options.grid = GridOptions{};
    options.pixelSize = 1;
    return options;
}

// Per pixel of a subsampled frame: 1 + the SquareFill of its square, with kGridBorder set on
// the top row and left column of squares of 4 pixels or more (the grid view draws them).
constexpr std::uint8_t kGridBorder = 0x80;

// Everything a frame produces: the colour image and the per-pixel data of the debug views.
// Row 0 is the top row.
struct FrameBuffers {
    Image color;
    std::vector<ObjectId> ids;
    std::vector<Vec3> normals;        // empty without FrameOptions::viewData
    std::vector<float> depth;         // empty without FrameOptions::viewData
    std::vector<std::uint32_t> cost;  // empty without FrameOptions::viewData
    std::vector<std::uint8_t> fill;   // subsampled frames only
};

struct FrameStats {
    int width = 0, height = 0;
    unsigned threads = 0;
    double traceMs = 0.0;
    RayStats rays;
    PrimaryStats primary;
    GridStats grid;
    std::size_t supersampled = 0;  // pixels whose every sample was traced (spp > 1)
};

class FrameRenderer {
  public:
    FrameRenderer(std::shared_ptr<const Scene> scene, const FrameOptions& options);

    // Renders with the scene's camera (or the last one set). The ID modes need the ID buffer
    // and the plan it was drawn from (for the re-trace band); trace needs neither.
    const FrameBuffers& render(const IdBuffer* ids = nullptr, const ProxyPlan* plan = nullptr);
    // One sample of every pixel, traced through the point samplePoint(x, y, index) of it (the
    // centre for index 0): the frames a progressive refinement averages (SampleAccumulator).
    // Every pixel is traced, whatever the primary mode and the grid; the same image at any
    // thread count.
    const FrameBuffers& renderSample(unsigned index);
    void setCamera(const Camera& camera) { tracer_.setCamera(camera); }
    // Scene queries by another engine (the bench's Embree peer); nullptr: paprsek's own.
    void setQueries(const RayQueries* queries) { tracer_.setQueries(queries); }
    // The scene's objects moved (animation): the tracer's copies of the geometry, per-frame
    // constants and id-exact's neighbour lists are rebuilt before the next frame.
    void sceneChanged() {
        tracer_.sceneChanged();
        resolver_.sceneChanged();
    }
    const FrameBuffers& buffers() const { return buffers_; }
    const FrameStats& stats() const { return stats_; }
    const Tracer& tracer() const { return tracer_; }
    const FrameOptions& options() const { return options_; }
    unsigned threads() const { return pool_.size(); }
    ThreadPool& pool() { return pool_; }
    // id-exact's band of the last frame (1: traced fully whatever the ID says).
    const std::vector<std::uint8_t>& band() const { return resolver_.band(); }
    // Adaptive subsampling: changes the grid between frames.
    void setGrid(const GridOptions& grid);
    // The leaf squares of the last subsampled frame (by rows of top-level squares, each in
    // subdivision order), and (with the gl fill) the interpolated ones as a mesh for the presenter.
    const std::vector<GridSquare>& gridSquares() const { return squares_; }
    const GridMesh& gridMesh() const { return mesh_; }
    // Per pixel of the last frame under --adaptive-spp: 1 where it was supersampled.
    const std::vector<std::uint8_t>& supersampledPixels() const { return edges_; }
    // A corner sample of the last subsampled frame (x, y on the lattice, unclamped).
    const GridSample& gridSample(int x, int y) const { return lattice_[latticeIndex(x, y)]; }

  private:
    std::uint64_t frameCycles_ = 0;  // cycleCount() at beginStats: the grid phases' rate
    struct alignas(64) Worker {
        Tracer::State state;
        PrimaryStats primary;
        GridStats grid;
        std::size_t supersampled = 0;
        // The grid's scratch, kept between frames: a row's squares of one level and the next,
        // the lattice corners this thread claimed and those it found claimed.
        std::vector<GridSquare> level, next;
        std::vector<std::uint32_t> corners, waits;
        std::vector<GridSquare> traced;          // a row's squares traced whole (traceGridSquares)
        std::vector<std::uint32_t> tilePackets;  // and their packets by 16x16 tile
        // --spp's per-tile sums of the samples' colours and tests (a tile's pixels, kept).
        std::vector<Rgb> sum;
        std::vector<std::uint32_t> tests;
    };
    template <class F>
    void forEachTile(F&& f);
    void beginStats();
    void gatherStats(std::chrono::steady_clock::time_point start);
    void traceTile(int x0, int y0, int x1, int y1, Worker& w);
    PixelSample supersampled(int x, int y, Worker& w) const;
    // --adaptive-spp's second pass: the pixels at an edge of the one-ray frame just made are
    // marked (edges_), then supersampled, a tile at a time.
    void supersampleEdges();
    void tracePackets(int x0, int y0, int x1, int y1, Worker& w);
    void tracePacketTile(int tx, int ty, int x1, int y1, std::uint32_t packets, Worker& w,
                         Tracer::PrimaryTile& tile, PrimaryResolver::Block& block);
    // The grid's traced squares of at least a packet, gathered over a row of top-level squares
    // (row y0) and traced by 16x16 tiles of their packets.
    void traceGridSquares(int y0, Worker& w);
    // Whether id-exact's band touches a pixel of [x0, x1) x [y0, y1).
    bool blockInBand(int x0, int y0, int x1, int y1) const;
    void tracePacket(int bx, int by, int x1, int y1, Worker& w, const Tracer::PrimaryTile* tile,
                     int p, PrimaryResolver::Block& block);
    template <class Point, class Sink>
    void samplePackets(int x0, int y0, int x1, int y1, Worker& w, Point&& point, Sink&& sink);
    void supersampleTile(int x0, int y0, int x1, int y1, Worker& w);
    PixelSample hybridPixel(int x, int y, Worker& w, std::uint64_t lights = kAllLights,
                            ShadeSplit* split = nullptr) const;
    PixelSample primaryPixel(int x, int y, Worker& w, std::uint64_t lights,
                             ShadeSplit* split) const;
    void store(int x, int y, const PixelSample& s) {
        store(x, y, s.color, s.id, s.normal, s.depth, s.tests);
    }
    // The same, from a sample's fields (a packet's shaded pixels, read as they were written).
    // Inline: the fills call it for every pixel.
    void store(int x, int y, const Rgb& color, ObjectId id, const Vec3& normal, float depth,
               std::uint32_t tests) {
        const size_t i = size_t(y) * size_t(options_.width) + size_t(x);
        buffers_.color.pixels()[i] = color;
        buffers_.ids[i] = id;
        if (!options_.viewData) return;
        buffers_.normals[i] = normal;
        buffers_.depth[i] = depth;
        buffers_.cost[i] = tests;
    }
    // The adaptive grid (frame_grid.cpp).
    void renderGrid();
    void gridRow(std::size_t row, Worker& w);
    std::size_t latticeIndex(int x, int y) const {
        return size_t(y / options_.grid.minSquare) * latticeStride_ +
               size_t(x / options_.grid.minSquare);
    }
    // The corners of a level's squares, each traced once per frame by the thread that claims it.
    void sampleCorners(const std::vector<GridSquare>& level, Worker& w);
    static constexpr std::size_t kCornerPacket = 16;
    void traceCorners(const std::uint32_t lattice[], int count, Worker& w);
    SquareVerdict uniformSquare(const GridSquare& sq, const GridSample* const c[4]) const;
    bool highlightBetween(const GridSquare& sq, const GridSample* const c[4]) const;
    bool shadowBetween(const GridSquare& sq, const GridSample* const c[4]) const;
    void fillSquare(const GridSquare& sq, const GridSample* const c[4], Worker& w);
    void fillInterpolated(const GridSquare& sq, const GridSample* const c[4]);
    PixelSample exactFillPixel(int x, int y, const GridSample& key, Worker& w) const;
    void buildMesh();

    std::shared_ptr<const Scene> scene_;
    FrameOptions options_;
    Tracer tracer_;
    PrimaryResolver resolver_;
    int sampleSide_;  // of the anti-aliasing strata (sampleSide(options_.spp))
    ThreadPool pool_;
    std::vector<Worker> workers_;  // one per thread, allocated once
    FrameBuffers buffers_;
    FrameStats stats_;
    std::vector<std::uint8_t> edges_;  // per pixel: 1 where --adaptive-spp supersamples it
    // The grid's corner samples on the lattice of minimum-size squares; each is traced once per
    // frame by whichever thread needs it first (state: 2*frame+1 being traced, 2*frame+2 ready).
    std::vector<GridSample> lattice_;
    std::unique_ptr<std::atomic<std::uint32_t>[]> latticeState_;
    std::size_t latticeStride_ = 0, latticeRows_ = 0;
    std::uint32_t latticeFrame_ = 0;
    std::vector<std::vector<GridSquare>> rowSquares_;  // per row of top-level squares
    std::vector<GridSquare> squares_;
    std::vector<const GridSquare*> meshOrder_;  // buildMesh's scratch, kept between frames
    GridMesh mesh_;
};

// The reference trace of a frame (referenceOptions of `options`), at `camera` where given (else
// the scene's): what --check, the sweep and the bench compare with, rendered the one way.
FrameBuffers referenceFrame(const std::shared_ptr<const Scene>& scene, const FrameOptions& options,
                            const Camera* camera = nullptr);

}  // namespace paprsek
