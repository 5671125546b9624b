// FrameRenderer's adaptive grid (frame/adaptive_grid.h has the logic it drives).
//
// One task per row of top-level squares, subdivided level by level. Corner samples live on a
// lattice shared by all squares: before a level is decided, the thread claims the corners its
// squares need that no thread has taken, traces them as packets of 16 (shaded over lanes, splits
// included), and waits for any another thread claimed. A corner is traced once per frame, and a
// sample is a pure function of its pixel, so the image does not depend on which thread traced
// what or with which other corners.
#include <thread>

#include "core/clock.h"
#include "core/error.h"
#include "core/scratch.h"
#include "frame/frame_renderer.h"
#include "lanes/fill_lanes.h"
#include "lanes/texture_lanes.h"

namespace paprsek {

void FrameRenderer::setGrid(const GridOptions& grid) {
    options_.grid = grid;
    squares_.clear();
    mesh_.clear();
    if (!grid.enabled()) {
        lattice_.clear();
        latticeState_.reset();
        latticeStride_ = latticeRows_ = 0;
        buffers_.fill.clear();
        return;
    }
    checkMinSquare(grid.minSquare, grid.square);
    const int s = grid.square, m = grid.minSquare;
    latticeStride_ = size_t((options_.width + s - 1) / s) * size_t(s / m) + 1;
    latticeRows_ = size_t((options_.height + s - 1) / s) * size_t(s / m) + 1;
    const size_t n = latticeStride_ * latticeRows_;
    lattice_.assign(n, GridSample{});
    latticeState_ = std::make_unique<std::atomic<std::uint32_t>[]>(n);
    for (size_t i = 0; i < n; ++i) latticeState_[i].store(0u, std::memory_order_relaxed);
    latticeFrame_ = 0;
    buffers_.fill.assign(size_t(options_.width) * size_t(options_.height), 0);
    // Any worker may take any row: each holds room for a row's largest level (all its squares of
    // the minimum size), their corners and the row's tiles of traced packets, so that no frame
    // allocates.
    const size_t squares = size_t((options_.width + m - 1) / m) * size_t(s / m);
    const int tile = 4 * Tracer::kPacketSide;
    const size_t tiles = size_t((options_.width + tile - 1) / tile) * size_t((s + tile - 1) / tile);
    for (Worker& w : workers_) {
        w.level.reserve(squares);
        w.next.reserve(squares);
        w.corners.reserve(4 * squares);
        w.waits.reserve(4 * squares);
        w.traced.reserve(squares);
        w.tilePackets.reserve(tiles);
    }
}

void FrameRenderer::renderGrid() {
    if (++latticeFrame_ >= (1u << 30)) {  // the stamps would wrap: start again from zero
        for (size_t i = 0; i < latticeStride_ * latticeRows_; ++i) latticeState_[i].store(0u);
        latticeFrame_ = 1;
    }
    const int s = options_.grid.square;
    const size_t rows = size_t((options_.height + s - 1) / s);
    rowSquares_.resize(rows);
    pool_.run(rows, [&](std::size_t row, unsigned worker) { gridRow(row, workers_[worker]); });

    squares_.clear();
    for (const std::vector<GridSquare>& r : rowSquares_)
        squares_.insert(squares_.end(), r.begin(), r.end());
    mesh_.clear();
    if (options_.grid.fill == GridFill::Gl) buildMesh();
}

void FrameRenderer::gridRow(std::size_t row, Worker& w) {
    const int s = options_.grid.square;
    const int y = int(row) * s;
    std::vector<GridSquare>& leaves = rowSquares_[row];
    leaves.clear();
    w.level.clear();
    for (int x = 0; x < options_.width; x += s)
        w.level.push_back(GridSquare{x, y, s, SquareFill::Traced});
    w.state.beginTile();
    // Each step's time to its phase (GridStats::phaseCycles).
    auto timed = [&](GridPhase phase, auto&& step) {
        const std::uint64_t start = cycleCount();
        step();
        w.grid.phaseCycles[int(phase)] += cycleCount() - start;
    };
    subdivideLevels(
        w.level, w.next, options_.grid.minSquare, options_.width, options_.height,
        [&](const std::vector<GridSquare>& level) {
            timed(GridPhase::Corners, [&] { sampleCorners(level, w); });
        },
        [&](int cx, int cy) -> const GridSample& { return lattice_[latticeIndex(cx, cy)]; },
        [&](const GridSquare& sq, const GridSample* const c[4]) {
            SquareVerdict v{};
            timed(GridPhase::Tests, [&] { v = uniformSquare(sq, c); });
            return v;
        },
        [&](const GridSquare& sq, bool uniform, const GridSample* const c[4]) {
            leaves.push_back(sq);
            GridSquare& leaf = leaves.back();  // written in place, read back whole below
            leaf.fill = !uniform                                ? SquareFill::Traced
                        : options_.grid.fill == GridFill::Exact ? SquareFill::Exact
                                                                : SquareFill::Interpolated;
            timed(uniform ? GridPhase::Fill : GridPhase::Traced, [&] { fillSquare(leaf, c, w); });
        },
        [&](const GridSquare&) { ++w.grid.splits; });
    timed(GridPhase::Traced, [&] { traceGridSquares(y, w); });
}

void FrameRenderer::traceGridSquares(int y0, Worker& w) {
    // Each square's packets into the 16x16 tiles of the row (columns from the image's left
    // edge, rows from the row's top), tile by tile in order.
    constexpr int kTileSide = 4 * Tracer::kPacketSide, side = Tracer::kPacketSide;
    const int width = options_.width, height = options_.height;
    const int tilesX = (width + kTileSide - 1) / kTileSide;
    const int tilesY = (options_.grid.square + kTileSide - 1) / kTileSide;
    std::vector<std::uint32_t>& masks = w.tilePackets;
    masks.assign(size_t(tilesX) * size_t(tilesY), 0u);
    for (const GridSquare& sq : w.traced) {
        const int xe = std::min(sq.x + sq.size, width), ye = std::min(sq.y + sq.size, height);
        for (int by = sq.y; by < ye; by += side)
            for (int bx = sq.x; bx < xe; bx += side) {
                const int tx = bx / kTileSide, ty = (by - y0) / kTileSide;
                const int p = (bx % kTileSide) / side + 4 * (((by - y0) % kTileSide) / side);
                masks[size_t(ty) * size_t(tilesX) + size_t(tx)] |= 1u << p;
            }
    }
    w.traced.clear();
    Tracer::PrimaryTile tile;
    PrimaryResolver::Block block;
    for (int ty = 0; ty < tilesY; ++ty)
        for (int tx = 0; tx < tilesX; ++tx)
            if (const std::uint32_t m = masks[size_t(ty) * size_t(tilesX) + size_t(tx)]) {
                w.state.beginTile();
                tracePacketTile(tx * kTileSide, y0 + ty * kTileSide, width, height, m, w, tile,
                                block);
            }
}

void FrameRenderer::sampleCorners(const std::vector<GridSquare>& level, Worker& w) {
    const std::uint32_t busy = 2 * latticeFrame_ + 1, ready = busy + 1;
    // Claim the corners no thread has taken yet; trace them; only then wait for those another
    // thread is tracing (which waits for nothing while it traces its own: no deadlock).
    std::vector<std::uint32_t>& mine = w.corners;
    std::vector<std::uint32_t>& wait = w.waits;
    mine.clear();
    wait.clear();
    auto corners = [&](auto&& each) {
        for (const GridSquare& sq : level)
            for (int k = 0; k < 4; ++k)
                each(std::uint32_t(
                    latticeIndex(sq.x + (k & 1) * sq.size, sq.y + (k >> 1) * sq.size)));
    };
    corners([&](std::uint32_t i) {
        std::uint32_t seen = latticeState_[i].load(std::memory_order_acquire);
        if (seen == ready) return;
        if (seen != busy &&
            latticeState_[i].compare_exchange_strong(seen, busy, std::memory_order_acq_rel)) {
            mine.push_back(i);
            return;
        }
        wait.push_back(i);  // busy: claimed by another thread, or by this one for another square
    });
    for (std::size_t at = 0; at < mine.size(); at += kCornerPacket)
        traceCorners(mine.data() + at, int(std::min(mine.size() - at, kCornerPacket)), w);
    for (std::uint32_t i : wait)
        // Another thread is tracing it: a wait of at most one packet.
        while (latticeState_[i].load(std::memory_order_acquire) != ready) std::this_thread::yield();
}

// Up to kCornerPacket corners claimed by this thread. In trace and id-exact modes (id-exact is
// the trace bit for bit) their primary rays go as one packet of scattered pixels, cheaper than
// id-exact's proof for pixels this far apart, and the hits known by their distance are shaded
// over lanes with their splits; other hits, and the other modes, one corner at a time. Each
// sample is its pixel's tracePixel (or hybrid pixel), split included, bit for bit.
void FrameRenderer::traceCorners(const std::uint32_t lattice[], int count, Worker& w) {
    const std::uint32_t ready = 2 * latticeFrame_ + 2;
    Tracer::State& st = w.state;
    int px[kCornerPacket] = {}, py[kCornerPacket] = {};
    for (int k = 0; k < count; ++k) {
        const int m = options_.grid.minSquare;
        const int x = int(lattice[k] % latticeStride_) * m,
                  y = int(lattice[k] / latticeStride_) * m;
        px[k] = std::min(x, options_.width - 1);
        py[k] = std::min(y, options_.height - 1);
    }
    w.grid.samples += std::uint64_t(count);
    if (options_.primary != PrimaryMode::Trace && options_.primary != PrimaryMode::IdExact) {
        for (int k = 0; k < count; ++k) {
            GridSample& g = lattice_[lattice[k]];
            g.split = ShadeSplit{};
            g.pixel = hybridPixel(px[k], py[k], w, kAllLights, &g.split);
            latticeState_[lattice[k]].store(ready, std::memory_order_release);
        }
        return;
    }
    static_assert(kCornerPacket == std::size_t(Tracer::kPacketSide * Tracer::kPacketSide));
    PrimaryClosest hits;
    Tracer::PacketRays rays;
    const std::uint64_t before = st.counter.tests;
    tracer_.closestHitsPrimaryPixels(px, py, count, hits, st.counter, rays);
    const std::uint32_t tests = std::uint32_t((st.counter.tests - before) / std::uint64_t(count));
    Tracer::HitLanes in;  // the corners shaded together, in their lanes
    in.setRays(tracer_.camera().position, rays);
    in.clearHits();
    Scratch<Hit, kCornerPacket> full;  // the corners' full hits (Tracer::addPrimaryHit)
    for (int k = 0; k < count; ++k) {
        GridSample& g = lattice_[lattice[k]];
        if (hits.objects[k] == kNoObject) {
            ++st.stats.primary;
            g.pixel = tracer_.background();
            g.pixel.tests = tests;
            tracer_.splitBackground(g.split);
        } else if (tracer_.addPrimaryHit(in, full.data(), k, hits, st.counter)) {
            ++st.stats.primary;
            continue;
        } else {
            g.split = ShadeSplit{};
            g.pixel = tracer_.tracePixel(px[k], py[k], st, kAllLights, &g.split);
            g.pixel.tests = tests;
        }
        latticeState_[lattice[k]].store(ready, std::memory_order_release);
    }
    if (!in.lanes) return;
    Tracer::ShadedPacket shaded;
    Scratch<ShadeSplit, kCornerPacket> splits;
    for (std::uint32_t m = in.lanes; m; m &= m - 1) splits[__builtin_ctz(m)] = ShadeSplit{};
    tracer_.shadePrimaryPacket(in, st, shaded, splits.data());
    for (std::uint32_t m = in.lanes; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        GridSample& g = lattice_[lattice[k]];
        g.pixel = PixelSample{shaded.color[k], scene_->objects[in.object[k]].id, shaded.normal[k],
                              in.t[k], tests};
        g.split = splits[k];
        latticeState_[lattice[k]].store(ready, std::memory_order_release);
    }
}

SquareVerdict FrameRenderer::uniformSquare(const GridSquare& sq,
                                           const GridSample* const c[4]) const {
    const GridSample& a = *c[0];
    for (int k = 1; k < 4; ++k)
        if (!sameKey(a, *c[k])) return SquareVerdict::Split;
    if (options_.grid.fill != GridFill::Exact && a.pixel.id != kNoObject) {
        // Interpolation needs one material, no crease between the corners (a box's edge: the
        // keys agree across it) and texture coordinates without a seam. A plane's uv is
        // linear across any square; other shapes' charts wrap or change (a sphere's u goes
        // from 1 to 0), seen as a jump of more than half the texture.
        const bool plane = worldForm(scene_->objects[indexFromObjectId(a.pixel.id)].prim).plane;
        // What a refracted ray sees moves across the square as no linear term does (the split
        // keeps it as one colour, its textures unread), nor would it in a smaller square.
        if (scene_->materials[a.split.material].transparency > 0.0f) return SquareVerdict::Whole;
        for (int k = 1; k < 4; ++k) {
            const ShadeSplit& b = c[k]->split;
            if (b.material != a.split.material || b.texture != a.split.texture ||
                b.reflTexture != a.split.reflTexture)
                return SquareVerdict::Split;
            if (glm::dot(c[k]->pixel.normal, a.pixel.normal) < kGridCrease)
                return SquareVerdict::Split;
            if (!plane && a.split.texture >= 0 &&
                (std::abs(b.uv.x - a.split.uv.x) > 0.5f || std::abs(b.uv.y - a.split.uv.y) > 0.5f))
                return SquareVerdict::Split;
            if (a.split.reflTexture >= 0 && (std::abs(b.reflUv.x - a.split.reflUv.x) > 0.5f ||
                                             std::abs(b.reflUv.y - a.split.reflUv.y) > 0.5f))
                return SquareVerdict::Split;
        }
    }
    if (options_.grid.idTest && resolver_.ids()) {
        // Every buffered ID inside names the corners' object, and (id-exact) no pixel inside
        // is one whose buffered ID could be wrong.
        // Row by row without an early exit inside a row: the compiler's vector loop.
        const int w = options_.width;
        const int xe = std::min(sq.x + sq.size, w), ye = std::min(sq.y + sq.size, options_.height);
        const bool exact = options_.primary == PrimaryMode::IdExact;
        const ObjectId id = a.pixel.id;
        for (int y = sq.y; y < ye; ++y) {
            const size_t row = size_t(y) * size_t(w) + size_t(sq.x);
            const ObjectId* ids = resolver_.ids()->ids.data() + row;
            ObjectId other = 0;
            for (int i = 0; i < xe - sq.x; ++i) other |= ids[i] ^ id;
            if (other) return SquareVerdict::Split;
            if (!exact) continue;
            const std::uint8_t* band = resolver_.band().data() + row;
            std::uint8_t in = 0;
            for (int i = 0; i < xe - sq.x; ++i) in |= band[i];
            if (in) return SquareVerdict::Split;
        }
    }
    // Last, as the dearest tests.
    if (options_.grid.fill != GridFill::Exact && a.pixel.id != kNoObject &&
        (highlightBetween(sq, c) || shadowBetween(sq, c)))
        return SquareVerdict::Split;
    return SquareVerdict::Uniform;
}

namespace {

// A convex region as the planes that bound it (inside: dot(n, x) <= d), with its box.
struct ConvexRegion {
    glm::vec4 planes[5];
    int count = 0;
    Aabb box;
    // False only where the box lies wholly outside one of the planes (or the region's box).
    bool mayMeet(const Aabb& b) const {
        if (b.lo.x > box.hi.x || b.hi.x < box.lo.x || b.lo.y > box.hi.y || b.hi.y < box.lo.y ||
            b.lo.z > box.hi.z || b.hi.z < box.lo.z)
            return false;
        const Vec3 c = b.center(), h = 0.5f * b.extent();
        for (int i = 0; i < count; ++i) {
            const Vec3 n(planes[i]);
            if (glm::dot(n, c) - glm::dot(glm::abs(n), h) > planes[i].w) return false;
        }
        return true;
    }
    // The same for an object: its box, and a world-space sphere (ShadowScene::spheres: centre,
    // radius; w < 0 for other objects) by its ball too.
    bool mayMeet(const Aabb& bounds, const glm::vec4& sphere) const {
        if (!mayMeet(bounds)) return false;
        if (sphere.w < 0.0f) return true;
        for (int i = 0; i < count; ++i)
            if (glm::dot(Vec3(planes[i]), Vec3(sphere)) - sphere.w > planes[i].w) return false;
        return true;
    }
};

}  // namespace

// Could a shadow edge lie between the corners of a square on a plane, which the light key of the
// corners cannot see (the thesis's small objects between corners, for shadows)? The square's
// points lie in the quadrilateral of its corners' points (a plane seen through a square of
// pixels), so their rays toward a light lie in the pyramid from the light over it. Toward a
// light that lit the four corners, any object whose box may meet the pyramid, or another plane
// that cuts it, might shadow a point inside. Toward one that lit none, a point inside may be lit
// unless one convex object (a sphere or a box) blocks all four corners' rays: then it blocks
// every ray of the pyramid (a ray to a point between the corners passes through the convex hull
// of the four blocked points).
bool FrameRenderer::shadowBetween(const GridSquare& sq, const GridSample* const c[4]) const {
    const std::uint32_t object = indexFromObjectId(c[0]->pixel.id);
    const Plane* own = worldForm(scene_->objects[object].prim).plane;
    if (!own) return false;
    const std::uint64_t lit = c[0]->split.lights;
    const Camera& camera = tracer_.camera();
    Vec3 p[4];  // around the quadrilateral: the corners 0, 1, 3, 2
    const int around[4] = {0, 1, 3, 2};
    for (int k = 0; k < 4; ++k) {
        const int corner = around[k];
        const int x = std::min(sq.x + (corner & 1) * sq.size, options_.width - 1);
        const int y = std::min(sq.y + (corner >> 1) * sq.size, options_.height - 1);
        p[k] = camera.primaryRay(x, y).at(c[corner]->pixel.depth);
    }
    // The offset origins of shadow rays and the corners' rounding: a margin of the scene's scale.
    const float margin = 1e-4f * scene_->scale;
    const Vec3 centre = 0.25f * (p[0] + p[1] + p[2] + p[3]);
    const std::vector<BvhNode>& nodes = scene_->bvh.nodes();
    const std::vector<glm::vec4>& spheres = tracer_.shadowScene().spheres;
    auto mayMeetObject = [&](const ConvexRegion& r, std::uint32_t o) {
        return r.mayMeet(scene_->objects[o].prim.bounds, spheres[o]);
    };
    for (std::size_t i = 0; i < scene_->lights.size(); ++i) {
        const bool litHere = lit & lightBit(i);
        const Vec3 l = scene_->lights[i].position;
        // A light behind the plane lights no point of it (the corners' key says so).
        if (!litHere && (glm::dot(own->normal, l) - own->offset) *
                                (glm::dot(own->normal, camera.position) - own->offset) <=
                            0.0f)
            continue;
        ConvexRegion r;
        // Each face through three of its points, turned so that the other points lie inside.
        auto face = [&](const Vec3& a, const Vec3& b, const Vec3& e, const Vec3& inside) {
            Vec3 n = glm::cross(b - a, e - a);
            const float len = glm::length(n);
            if (!(len > 0.0f)) return;  // degenerate: the other faces bound it
            n /= len;
            if (glm::dot(n, inside - a) > 0.0f) n = -n;
            r.planes[r.count++] = glm::vec4(n, glm::dot(n, a) + margin);
        };
        const Vec3 inside = 0.5f * (centre + l);
        for (int k = 0; k < 4; ++k) face(l, p[k], p[(k + 1) % 4], inside);
        face(p[0], p[1], p[2], inside);
        r.box.extend(l);
        for (const Vec3& q : p) r.box.extend(q);
        r.box.lo -= Vec3(margin);
        r.box.hi += Vec3(margin);
        for (std::uint32_t plane : scene_->planes) {
            if (plane == object) continue;
            const Primitive& other = scene_->objects[plane].prim;
            const Plane* pl = worldForm(other).plane;
            if (!pl) return true;  // not bounded here
            // A plane cuts the pyramid where its corners do not all lie on one side.
            int below = glm::dot(pl->normal, l) < pl->offset;
            for (const Vec3& q : p) below += glm::dot(pl->normal, q) < pl->offset;
            if (below != 0 && below != 5) return true;
        }
        auto enter = [&](std::uint32_t n) { return r.mayMeet(nodes[n].bounds); };
        auto leftFirst = [](std::uint32_t) { return false; };
        if (litHere) {
            if (scene_->bvh.search(enter, leftFirst, [&](std::uint32_t k) {
                    return mayMeetObject(r, scene_->bounded[k]);
                }))
                return true;
            continue;
        }
        const bool covered = scene_->bvh.search(enter, leftFirst, [&](std::uint32_t k) {
            const std::uint32_t index = scene_->bounded[k];
            const Primitive& o = scene_->objects[index].prim;
            if (!convexSolid(o) || !mayMeetObject(r, index)) return false;
            TestCounter counter;
            for (const Vec3& q : p) {
                const Vec3 d = l - q;
                const float len = glm::length(d);
                if (!occluded(o, Ray{q, d / len}, Interval{0.0f, len}, counter)) return false;
            }
            return true;
        });
        if (!covered) return true;
    }
    return false;
}

// Could a specular highlight lie between the corners of a square that shows one material? Per
// light that lit the corners, the spread of the Phong factor that the corners' cones allow.
bool FrameRenderer::highlightBetween(const GridSquare& sq, const GridSample* const c[4]) const {
    const Material& mat = scene_->materials[c[0]->split.material];
    const float strength = std::max({mat.specular.r, mat.specular.g, mat.specular.b});
    if (!(strength > 0.0f)) return false;
    const Camera& camera = tracer_.camera();
    Vec3 normals[4], points[4];
    bool placed = false;
    for (std::size_t i = 0; i < scene_->lights.size(); ++i) {
        const Light& light = scene_->lights[i];
        const float most = strength * std::max({light.color.r, light.color.g, light.color.b});
        if (!(c[0]->split.lights & lightBit(i)) || most <= kGridHighlight) continue;
        for (int k = 0; k < 4 && !placed; ++k) {
            const int x = std::min(sq.x + (k & 1) * sq.size, options_.width - 1);
            const int y = std::min(sq.y + (k >> 1) * sq.size, options_.height - 1);
            normals[k] = c[k]->pixel.normal;
            points[k] = camera.primaryRay(x, y).at(c[k]->pixel.depth);
        }
        placed = true;
        const MirrorRange m = mirrorCosineRange(normals, points, camera.position, light.position);
        const float spread = specularPower(std::max(m.hi, 0.0f), mat.shininess) -
                             specularPower(std::max(m.lo, 0.0f), mat.shininess);
        if (spread * most > kGridHighlight) return true;
    }
    return false;
}

PixelSample FrameRenderer::exactFillPixel(int x, int y, const GridSample& key, Worker& w) const {
    if (options_.primary != PrimaryMode::Trace) {
        // The primary mode resolves the pixel; the key's lights apply where it is the key's
        // object (with the ID-buffer test, everywhere).
        const bool same = resolver_.buffered(x, y) == key.pixel.id;
        return hybridPixel(x, y, w, same ? key.split.lights : kAllLights, nullptr);
    }
    // Without an ID buffer: the thesis's fill, only the square's object is intersected, and a
    // ray off it is traced fully (id-fallback with the square's object for the buffer's).
    return resolver_.resolve(x, y, key.pixel.id, PrimaryMode::IdFallback, w.state, w.primary,
                             key.split.lights);
}

void FrameRenderer::fillSquare(const GridSquare& sq, const GridSample* const c[4], Worker& w) {
    const int width = options_.width, height = options_.height;
    const int xe = std::min(sq.x + sq.size, width), ye = std::min(sq.y + sq.size, height);
    ++w.grid.squares[int(sq.fill)];
    w.grid.pixels[int(sq.fill)] += std::uint64_t(xe - sq.x) * std::uint64_t(ye - sq.y);
    // Outlines only where they leave something to see inside.
    const std::uint8_t mark = std::uint8_t(1 + int(sq.fill));
    const bool outline = sq.size >= 4;
    const std::uint8_t border = outline ? std::uint8_t(mark | kGridBorder) : mark;
    for (int y = sq.y; y < ye; ++y) {
        auto row = buffers_.fill.begin() + std::ptrdiff_t(size_t(y) * size_t(width) + size_t(sq.x));
        // The top row and the left column outlined.
        std::fill_n(row, xe - sq.x, y == sq.y ? border : mark);
        *row = border;
    }

    if (sq.fill == SquareFill::Interpolated && sq.size == 1) {
        // A one-pixel square is its own top-left corner: the interpolation is the sample.
        PixelSample s = c[0]->pixel;
        s.color =
            gridColor(*scene_, termsOf(c[0]->split), c[0]->split.texture, c[0]->split.reflTexture);
        s.tests = 0;
        store(sq.x, sq.y, s);
        return;
    }
    if (sq.fill == SquareFill::Interpolated) {
        if (options_.grid.fill == GridFill::Cpu) {
            fillInterpolated(sq, c);
            return;
        }
        // The gl fill leaves the colour to the presenter.
        PixelSample s = c[0]->pixel;
        s.tests = 0;
        s.color = Rgb(0.0f);
        for (int y = sq.y; y < ye; ++y)
            for (int x = sq.x; x < xe; ++x) store(x, y, s);
        return;
    }
    if (sq.fill == SquareFill::Traced && sq.size >= Tracer::kPacketSide) {
        // Every pixel as the frame without a grid traces it: 4x4 packets, shaded over lanes,
        // after the row's squares are decided, with the row's other traced packets of the same
        // 16x16 tile (traceGridSquares). A pixel's sample does not depend on how it is traced,
        // so the square's corners come out as the lattice has them.
        w.traced.push_back(sq);
        return;
    }
    w.state.beginTile();
    // Exact squares and traced ones smaller than a packet: every pixel traced (an exact one
    // against the square's object), but the square's own corners (its top left, and those
    // clamped into it at the image's edges) are reused. Only these: whether another square's
    // corner inside this one is traced yet depends on the threads' timing, and an exact-filled
    // pixel may differ from a fully traced one.
    const int cx[4] = {sq.x, std::min(sq.x + sq.size, width - 1), sq.x,
                       std::min(sq.x + sq.size, width - 1)};
    const int cy[4] = {sq.y, sq.y, std::min(sq.y + sq.size, height - 1),
                       std::min(sq.y + sq.size, height - 1)};
    for (int y = sq.y; y < ye; ++y)
        for (int x = sq.x; x < xe; ++x) {
            const GridSample* own = nullptr;
            for (int k = 0; k < 4 && !own; ++k)
                if (cx[k] == x && cy[k] == y) own = c[k];
            if (own) {
                store(x, y, own->pixel);
                continue;
            }
            store(x, y,
                  sq.fill == SquareFill::Exact ? exactFillPixel(x, y, *c[0], w)
                                               : primaryPixel(x, y, w, kAllLights, nullptr));
        }
}

// The CPU fill: gridColor of each pixel's interpolated terms, kFillLanes pixels at once: the
// terms, divisions and colour over lanes (lanes/fill_lanes.h), the texels of an image texture
// too (imageTexelLanes, Texture::eval's bits), each lane gridColor's operations in its order.
void FrameRenderer::fillInterpolated(const GridSquare& sq, const GridSample* const c[4]) {
    constexpr int L = kFillLanes;
    static_assert(kFillTerms == kGridTerms && kFillLanes <= kTextureLanes);
    const SquareRamp ramp(sq, c, options_.width, options_.height);
    const GridSample& a = *c[0];
    const int textures[2] = {a.split.texture, a.split.reflTexture};
    const int w = ramp.xe - ramp.xs, h = ramp.ye - ramp.ys, count = w * h;
    // What every pixel of the square takes from its corner A: the object, normal and depth
    // (store()'s fields but the colour), a row at a time.
    const size_t width = size_t(options_.width);
    for (int y = ramp.ys; y < ramp.ye; ++y) {
        const size_t at = size_t(y) * width + size_t(ramp.xs);
        std::fill_n(buffers_.ids.begin() + std::ptrdiff_t(at), w, a.pixel.id);
        if (!options_.viewData) continue;
        std::fill_n(buffers_.normals.begin() + std::ptrdiff_t(at), w, a.pixel.normal);
        std::fill_n(buffers_.depth.begin() + std::ptrdiff_t(at), w, a.pixel.depth);
        std::fill_n(buffers_.cost.begin() + std::ptrdiff_t(at), w, 0u);
    }
    Rgb* const colour = buffers_.color.pixels().data();
    FillLanes f;
    ramp.planes(f.base, f.dx, f.dy);
    for (int first = 0; first < count; first += L) {
        const int n = std::min(L, count - first);
        // The square's pixels row by row; lanes past the last repeat it.
        fillPixelLanes(f, first, count, w, h);
        fillTermLanes(f);
        const std::uint32_t chunk = (1u << n) - 1u;  // n <= 16
        for (int unit = 0; unit < 2; ++unit) {
            for (int ch = 0; ch < 3; ++ch) std::fill_n(f.texel[unit][ch], L, 1.0f);
            const std::uint32_t lanes = textures[unit] < 0 ? 0u : f.valid[unit] & chunk;
            if (!lanes) continue;
            const Texture& tex = scene_->textures[size_t(textures[unit])];
            const float* u = f.uv[unit][0];
            const float* v = f.uv[unit][1];
            if (tex.kind() == TextureKind::Image) {
                imageTexelLanes(tex, u, v, lanes, f.texel[unit][0], f.texel[unit][1],
                                f.texel[unit][2]);
                continue;
            }
            for (std::uint32_t m = lanes; m; m &= m - 1) {
                const int i = __builtin_ctz(m);
                const Rgb t = tex.eval(Vec2(u[i], v[i]), Vec3(0.0f));
                f.texel[unit][0][i] = t.r, f.texel[unit][1][i] = t.g, f.texel[unit][2][i] = t.b;
            }
        }
        fillColourLanes(f);
        for (int i = 0; i < n; ++i)
            colour[size_t(ramp.ys + f.row[i]) * width + size_t(ramp.xs + f.column[i])] =
                Rgb(f.colour[0][i], f.colour[1][i], f.colour[2][i]);
    }
}

void FrameRenderer::buildMesh() {
    // Grouped by the textures they read, so that each pair of textures is bound once; within a
    // group in row order (a fixed order, and std::sort needs no buffer, unlike stable_sort).
    std::vector<const GridSquare*>& quads = meshOrder_;
    quads.clear();
    for (const GridSquare& sq : squares_)
        if (sq.fill == SquareFill::Interpolated && sq.size > 1) quads.push_back(&sq);
    auto textures = [&](const GridSquare* sq) {
        const ShadeSplit& s = lattice_[latticeIndex(sq->x, sq->y)].split;
        return std::make_pair(s.texture, s.reflTexture);
    };
    std::sort(quads.begin(), quads.end(), [&](const GridSquare* a, const GridSquare* b) {
        const auto ta = textures(a), tb = textures(b);
        if (ta != tb) return ta < tb;
        return a->y != b->y ? a->y < b->y : a->x < b->x;
    });
    mesh_.vertices.reserve(quads.size() * 6);
    for (const GridSquare* sq : quads) {
        const GridSample* c[4] = {&gridSample(sq->x, sq->y), &gridSample(sq->x + sq->size, sq->y),
                                  &gridSample(sq->x, sq->y + sq->size),
                                  &gridSample(sq->x + sq->size, sq->y + sq->size)};
        auto [tex, refl] = textures(sq);
        if (mesh_.batches.empty() || mesh_.batches.back().texture != tex ||
            mesh_.batches.back().reflTexture != refl)
            mesh_.batches.push_back(GridBatch{tex, refl, mesh_.vertices.size(), 0});
        appendQuad(SquareRamp(*sq, c, options_.width, options_.height), mesh_.vertices);
        mesh_.batches.back().count += 6;
    }
}

}  // namespace paprsek
