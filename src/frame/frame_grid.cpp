// FrameRenderer's adaptive grid (frame/adaptive_grid.h has the logic it drives).
//
// One task per row of top-level squares (rows keep the threads' lattice writes apart). Corner
// samples live on a lattice shared by all squares: a corner is traced once per frame by the first
// thread that needs it, and a sample is a pure function of its pixel, so the image does not depend
// on which thread traced what.
#include <thread>

#include "core/error.h"
#include "frame/frame_renderer.h"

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
    for (int x = 0; x < options_.width; x += s) {
        w.state.beginTile();
        subdivideSquare(
            x, y, s, options_.grid.minSquare, options_.width, options_.height,
            [&](int cx, int cy) -> const GridSample& { return corner(cx, cy, w); },
            [&](const GridSquare& sq, const GridSample* const c[4]) {
                return uniformSquare(sq, c);
            },
            [&](const GridSquare& sq, bool uniform, const GridSample* const c[4]) {
                GridSquare leaf = sq;
                leaf.fill = !uniform                                ? SquareFill::Traced
                            : options_.grid.fill == GridFill::Exact ? SquareFill::Exact
                                                                    : SquareFill::Interpolated;
                leaves.push_back(leaf);
                fillSquare(leaf, c, w);
            },
            [&](const GridSquare&) { ++w.grid.splits; });
    }
}

const GridSample& FrameRenderer::corner(int x, int y, Worker& w) {
    const size_t i = latticeIndex(x, y);
    std::atomic<std::uint32_t>& state = latticeState_[i];
    const std::uint32_t busy = 2 * latticeFrame_ + 1, ready = busy + 1;
    std::uint32_t seen = state.load(std::memory_order_acquire);
    if (seen == ready) return lattice_[i];
    if (seen != busy && state.compare_exchange_strong(seen, busy, std::memory_order_acq_rel)) {
        GridSample& g = lattice_[i];
        const int px = std::min(x, options_.width - 1), py = std::min(y, options_.height - 1);
        g.split = ShadeSplit{};
        g.pixel = primaryPixel(px, py, w, kAllLights, &g.split);
        ++w.grid.samples;
        state.store(ready, std::memory_order_release);
        return g;
    }
    // Another thread is tracing it: a wait of about one ray.
    while (state.load(std::memory_order_acquire) != ready) std::this_thread::yield();
    return lattice_[i];
}

bool FrameRenderer::uniformSquare(const GridSquare& sq, const GridSample* const c[4]) const {
    const GridSample& a = *c[0];
    for (int k = 1; k < 4; ++k)
        if (!sameKey(a, *c[k])) return false;
    if (options_.grid.fill != GridFill::Exact && a.pixel.id != kNoObject) {
        // Interpolation needs one material, no crease between the corners (a box's edge: the
        // keys agree across it) and texture coordinates without a seam. A plane's uv is
        // linear across any square; other shapes' charts wrap or change (a sphere's u goes
        // from 1 to 0), seen as a jump of more than half the texture.
        const bool plane = std::holds_alternative<Plane>(
            scene_->objects[indexFromObjectId(a.pixel.id)].prim.shape);
        for (int k = 1; k < 4; ++k) {
            const ShadeSplit& b = c[k]->split;
            if (b.material != a.split.material || b.texture != a.split.texture ||
                b.reflTexture != a.split.reflTexture)
                return false;
            if (glm::dot(c[k]->pixel.normal, a.pixel.normal) < kGridCrease) return false;
            if (!plane && a.split.texture >= 0 &&
                (std::abs(b.uv.x - a.split.uv.x) > 0.5f || std::abs(b.uv.y - a.split.uv.y) > 0.5f))
                return false;
            if (a.split.reflTexture >= 0 && (std::abs(b.reflUv.x - a.split.reflUv.x) > 0.5f ||
                                             std::abs(b.reflUv.y - a.split.reflUv.y) > 0.5f))
                return false;
        }
    }
    if (options_.grid.idTest && resolver_.ids()) {
        // Every buffered ID inside names the corners' object, and (id-exact) no pixel inside
        // is one whose buffered ID could be wrong.
        const int w = options_.width;
        const int xe = std::min(sq.x + sq.size, w), ye = std::min(sq.y + sq.size, options_.height);
        const bool exact = options_.primary == PrimaryMode::IdExact;
        for (int y = sq.y; y < ye; ++y) {
            const size_t row = size_t(y) * size_t(w);
            for (int x = sq.x; x < xe; ++x) {
                if (resolver_.ids()->ids[row + size_t(x)] != a.pixel.id) return false;
                if (exact && resolver_.band()[row + size_t(x)]) return false;
            }
        }
    }
    return true;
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
    for (int y = sq.y; y < ye; ++y)
        for (int x = sq.x; x < xe; ++x)
            buffers_.fill[size_t(y) * size_t(width) + size_t(x)] =
                mark | ((outline && (x == sq.x || y == sq.y)) ? kGridBorder : 0);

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
        const GridSample& a = *c[0];
        const SquareRamp ramp(sq, c, width, height);
        const bool cpu = options_.grid.fill == GridFill::Cpu;
        for (int y = sq.y; y < ye; ++y)
            for (int x = sq.x; x < xe; ++x) {
                PixelSample s = a.pixel;
                s.tests = 0;
                // The gl fill leaves the colour to the presenter.
                s.color =
                    cpu ? gridColor(*scene_, ramp.at(x, y), a.split.texture, a.split.reflTexture)
                        : Rgb(0.0f);
                store(x, y, s);
            }
        return;
    }
    // Exact and traced squares: every pixel traced, but the square's own corners (its top left,
    // and those clamped into it at the image's edges) are reused. Only these: whether another
    // square's corner inside this one is traced yet depends on the threads' timing, and an
    // exact-filled pixel may differ from a fully traced one.
    w.state.beginTile();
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
