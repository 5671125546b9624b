#include "frame/frame_renderer.h"

#include <chrono>

#include "core/error.h"

namespace paprsek {

PrimaryMode parsePrimaryMode(const std::string& name) {
    if (name == "trace") return PrimaryMode::Trace;
    if (name == "id-raw") return PrimaryMode::IdRaw;
    if (name == "id-fallback") return PrimaryMode::IdFallback;
    if (name == "id-exact") return PrimaryMode::IdExact;
    throw Error("render: unknown primary mode \"" + name +
                "\" (trace, id-raw, id-fallback, id-exact)");
}

const char* primaryModeName(PrimaryMode mode) {
    switch (mode) {
        case PrimaryMode::Trace:
            return "trace";
        case PrimaryMode::IdRaw:
            return "id-raw";
        case PrimaryMode::IdFallback:
            return "id-fallback";
        default:
            return "id-exact";
    }
}

FrameRenderer::FrameRenderer(std::shared_ptr<const Scene> scene, const FrameOptions& options)
    : scene_(std::move(scene)),
      options_(options),
      tracer_(*scene_, options.trace),
      pool_(options.threads),
      workers_(pool_.size()) {
    if (options.pixelSize < 1 || options.tileSize % options.pixelSize != 0)
        throw Error("render: the pixel size must divide the tile size (" +
                    std::to_string(options.tileSize) + ")");
    tracer_.setCamera(scene_->camera(options.width, options.height));
    for (Worker& w : workers_) w.state = tracer_.makeState();
    size_t n = size_t(options.width) * size_t(options.height);
    buffers_.color = Image(options.width, options.height);
    buffers_.ids.assign(n, kNoObject);
    buffers_.normals.assign(n, Vec3(0.0f));
    buffers_.depth.assign(n, kInfinity);
    buffers_.cost.assign(n, 0u);
    setGrid(options.grid);
}

PixelSample FrameRenderer::primaryPixel(int x, int y, Worker& w, std::uint64_t lights,
                                        ShadeSplit* split) const {
    return options_.primary == PrimaryMode::Trace ? tracer_.tracePixel(x, y, w.state, lights, split)
                                                  : hybridPixel(x, y, w, lights, split);
}

PixelSample FrameRenderer::hybridPixel(int x, int y, Worker& w, std::uint64_t lights,
                                       ShadeSplit* split) const {
    return pixelOn(x, y, ids_->ids[size_t(y) * size_t(options_.width) + size_t(x)],
                   options_.primary, w, lights, split);
}

// The primary pixel through the object `id` names (the ID buffer's, or a uniform square's), as
// `mode` resolves it. `lights` restricts only a trusted hit's shading (the grid's exact fill);
// whatever is traced fully is traced with every light.
PixelSample FrameRenderer::pixelOn(int x, int y, ObjectId id, PrimaryMode mode, Worker& w,
                                   std::uint64_t lights, ShadeSplit* split) const {
    Tracer::State& st = w.state;
    const bool exact = mode == PrimaryMode::IdExact;
    if (exact && band_[size_t(y) * size_t(options_.width) + size_t(x)]) {
        ++w.primary.retraced;
        return tracer_.tracePixel(x, y, st, kAllLights, split);
    }
    if (id == kNoObject) {
        ++w.primary.trusted;
        ++st.stats.primary;
        if (split) tracer_.splitBackground(*split);
        return tracer_.background();
    }
    const std::uint32_t object = indexFromObjectId(id);
    std::uint64_t before = st.counter.tests;
    Ray ray = tracer_.camera().primaryRay(x, y);
    Hit hit;
    if (!tracer_.intersectPrimary(object, ray, Interval{}, hit, st.counter)) {
        if (mode == PrimaryMode::IdRaw) {
            ++w.primary.trusted;
            ++st.stats.primary;
            PixelSample s = tracer_.background();
            if (split) tracer_.splitBackground(*split);
            s.tests = std::uint32_t(st.counter.tests - before);
            return s;
        }
        ++w.primary.fallback;
        return tracer_.tracePixel(x, y, st, kAllLights, split);
    }
    if (exact) {
        // Anything at or before the hit makes the reference's choice uncertain: trace fully.
        Interval nearer{0.0f, nextUp(hit.t)};  // hit.t is positive and finite
        Hit other;
        bool doubt = false;
        for (const std::uint32_t* n = neighbours_.begin(object);
             n != neighbours_.end(object) && !doubt; ++n)
            doubt = tracer_.intersectPrimary(*n, ray, nearer, other, st.counter);
        if (!doubt && options_.fit == ProxyFit::Inscribed) {
            // The objects whose boxes hold the hit point (docs/architecture.md, case i).
            const Vec3 p = ray.at(hit.t);
            const float m = neighbours_.margin;
            scene_->bvh.overlapping(Aabb{p - Vec3(m), p + Vec3(m)}, [&](std::uint32_t k) {
                std::uint32_t b = scene_->bounded[k];
                if (!doubt && b != object)
                    doubt = tracer_.intersectPrimary(b, ray, nearer, other, st.counter);
            });
            for (std::uint32_t pl : scene_->planes) {
                if (doubt) break;
                const Plane& plane = *std::get_if<Plane>(&scene_->objects[pl].prim.shape);
                if (pl != object && std::abs(glm::dot(plane.normal, p) - plane.offset) <= m)
                    doubt = tracer_.intersectPrimary(pl, ray, nearer, other, st.counter);
            }
        }
        if (doubt) {
            ++w.primary.retraced;
            return tracer_.tracePixel(x, y, st, kAllLights, split);
        }
    }
    ++w.primary.trusted;
    ++st.stats.primary;
    PixelSample s = tracer_.shadePrimary(ray, hit, object, st, lights, split);
    s.tests = std::uint32_t(st.counter.tests - before);
    return s;
}

void FrameRenderer::traceTile(std::size_t tile, Worker& w) {
    const int ts = options_.tileSize;
    const int tilesX = (options_.width + ts - 1) / ts;
    const int x0 = int(tile % size_t(tilesX)) * ts, y0 = int(tile / size_t(tilesX)) * ts;
    const int x1 = std::min(x0 + ts, options_.width), y1 = std::min(y0 + ts, options_.height);
    const int ps = options_.pixelSize;  // divides the tile size
    w.state.beginTile();
    if (ps == 1 &&
        (options_.primary == PrimaryMode::Trace || options_.primary == PrimaryMode::IdExact)) {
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

// The pixels that trace their primary ray fully (all of them in trace mode, id-exact's band)
// take it from a packet of Tracer::kPacketSide^2 rays, which finds each ray's closestHitPrimary
// hit bit for bit; the rest go through pixelOn. Objects whose hit needs more than a distance
// (meshes, CSG, transformed shapes) are traced again singly.
void FrameRenderer::tracePackets(int x0, int y0, int x1, int y1, Worker& w) {
    const int side = Tracer::kPacketSide;
    const bool trace = options_.primary == PrimaryMode::Trace;
    const size_t width = size_t(options_.width);
    Tracer::State& st = w.state;
    std::uint32_t objects[Tracer::kPacketSide * Tracer::kPacketSide];
    float dist[Tracer::kPacketSide * Tracer::kPacketSide];
    for (int by = y0; by < y1; by += side)
        for (int bx = x0; bx < x1; bx += side) {
            const int ex = std::min(bx + side, x1), ey = std::min(by + side, y1);
            bool packet = trace;
            for (int y = by; y < ey && !packet; ++y)
                for (int x = bx; x < ex && !packet; ++x)
                    packet = band_[size_t(y) * width + size_t(x)];
            std::uint64_t tests = 0;
            if (packet) {
                const std::uint64_t before = st.counter.tests;
                tracer_.closestHitsPrimaryPacket(bx, by, objects, dist, st.counter);
                tests = (st.counter.tests - before) / std::uint64_t(side * side);
            }
            for (int y = by; y < ey; ++y)
                for (int x = bx; x < ex; ++x) {
                    if (!trace && !band_[size_t(y) * width + size_t(x)]) {
                        store(x, y,
                              pixelOn(x, y, ids_->ids[size_t(y) * width + size_t(x)],
                                      options_.primary, w, kAllLights, nullptr));
                        continue;
                    }
                    if (!trace) ++w.primary.retraced;
                    const int k = (y - by) * side + (x - bx);
                    PixelSample s;
                    Hit hit;
                    if (objects[k] == 0) {
                        ++st.stats.primary;
                        s = tracer_.background();
                    } else if (tracer_.primaryHitAt(objects[k] - 1, dist[k], hit)) {
                        ++st.stats.primary;
                        s = tracer_.shadePrimary(tracer_.camera().primaryRay(x, y), hit,
                                                 objects[k] - 1, st);
                    } else {
                        s = tracer_.tracePixel(x, y, st);
                    }
                    s.tests = std::uint32_t(tests);
                    store(x, y, s);
                }
        }
}

void FrameRenderer::store(int x, int y, const PixelSample& s) {
    size_t i = size_t(y) * size_t(options_.width) + size_t(x);
    buffers_.color.pixels()[i] = s.color;
    buffers_.ids[i] = s.id;
    buffers_.normals[i] = s.normal;
    buffers_.depth[i] = s.depth;
    buffers_.cost[i] = s.tests;
}

// Marks every pixel within r of an ID edge, where r covers the proxies' silhouette error and a
// pixel of rasterization tolerance, and the rectangles of objects too small to trust.
void FrameRenderer::buildBand(const ProxyPlan& plan) {
    const int w = options_.width, h = options_.height;
    const std::vector<ObjectId>& id = ids_->ids;
    band_.assign(size_t(w) * size_t(h), 0);
    scratch_.assign(size_t(w) * size_t(h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * size_t(w) + size_t(x);
            if ((x + 1 < w && id[i] != id[i + 1]) || (y + 1 < h && id[i] != id[i + size_t(w)])) {
                scratch_[i] = 1;
                if (x + 1 < w && id[i] != id[i + 1]) scratch_[i + 1] = 1;
                if (y + 1 < h && id[i] != id[i + size_t(w)]) scratch_[i + size_t(w)] = 1;
            }
        }
    const int r = int(std::ceil(std::min(plan.maxErrorPx, float(w + h)))) + 1;
    // Separable square dilation by r: rows into band_, then columns back into scratch_.
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* src = &scratch_[size_t(y) * size_t(w)];
        std::uint8_t* dst = &band_[size_t(y) * size_t(w)];
        int last = -1 - 2 * r;  // the last marked column seen so far
        for (int x = 0; x < std::min(w, r); ++x)
            if (src[x]) last = x;
        for (int x = 0; x < w; ++x) {
            if (x + r < w && src[x + r]) last = x + r;
            dst[x] = std::uint8_t(last >= x - r);
        }
    }
    for (int x = 0; x < w; ++x) {
        int last = -1 - 2 * r;
        for (int y = 0; y < std::min(h, r); ++y)
            if (band_[size_t(y) * size_t(w) + size_t(x)]) last = y;
        for (int y = 0; y < h; ++y) {
            if (y + r < h && band_[size_t(y + r) * size_t(w) + size_t(x)]) last = y + r;
            scratch_[size_t(y) * size_t(w) + size_t(x)] = std::uint8_t(last >= y - r);
        }
    }
    band_.swap(scratch_);
    for (const PixelRect& rect : plan.smallObjects)
        for (int y = rect.y0; y < rect.y1; ++y)
            std::fill(&band_[size_t(y) * size_t(w) + size_t(rect.x0)],
                      &band_[size_t(y) * size_t(w) + size_t(rect.x1)], std::uint8_t(1));
}

const FrameBuffers& FrameRenderer::render(const IdBuffer* ids, const ProxyPlan* plan) {
    auto start = std::chrono::steady_clock::now();
    // In trace mode an ID buffer serves only the grid's uniformity test.
    if (ids && (ids->width != options_.width || ids->height != options_.height))
        throw Error("render: the ID buffer does not have the frame's size");
    ids_ = ids;
    if (options_.primary != PrimaryMode::Trace) {
        if (!ids) throw Error("render: the primary mode needs an ID buffer");
        if (options_.primary == PrimaryMode::IdExact) {
            if (!plan) throw Error("render: id-exact needs the ID pass's proxy plan");
            // Rebuilt only when the camera needs a wider depth tolerance than the lists have.
            float margin = depthMargin(*scene_, tracer_.camera());
            if (neighbours_.offsets.empty() || margin > neighbours_.margin)
                neighbours_ = buildNeighbours(*scene_, options_.fit, 2.0f * margin);
            buildBand(*plan);
        }
    }
    for (Worker& w : workers_) {
        w.state.stats = RayStats{};
        w.state.counter = TestCounter{};
        w.primary = PrimaryStats{};
        w.grid = GridStats{};
    }
    if (options_.grid.enabled()) {
        renderGrid();
    } else {
        const int ts = options_.tileSize;
        size_t tiles =
            size_t((options_.width + ts - 1) / ts) * size_t((options_.height + ts - 1) / ts);
        pool_.run(tiles,
                  [&](std::size_t tile, unsigned worker) { traceTile(tile, workers_[worker]); });
    }
    stats_ = FrameStats{options_.width, options_.height, pool_.size(), 0.0,
                        RayStats{},     PrimaryStats{},  GridStats{}};
    for (Worker& w : workers_) {
        w.state.stats.tests = w.state.counter.tests;
        stats_.rays += w.state.stats;
        stats_.primary += w.primary;
        stats_.grid += w.grid;
    }
    stats_.traceMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return buffers_;
}

}  // namespace paprsek
