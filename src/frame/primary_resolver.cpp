#include "frame/primary_resolver.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace paprsek {

PrimaryMode parsePrimaryMode(const std::string& name) {
    if (name == "trace") return PrimaryMode::Trace;
    if (name == "id-raw") return PrimaryMode::IdRaw;
    if (name == "id-fallback") return PrimaryMode::IdFallback;
    if (name == "id-exact") return PrimaryMode::IdExact;
    throw Error("unknown primary mode \"" + name + "\" (trace, id-raw, id-fallback, id-exact)");
}

const char* primaryModeName(PrimaryMode mode) {
    switch (mode) {
        case PrimaryMode::Trace:
            return "trace";
        case PrimaryMode::IdRaw:
            return "id-raw";
        case PrimaryMode::IdFallback:
            return "id-fallback";
        case PrimaryMode::IdExact:
            return "id-exact";
    }
    return "?";
}

void PrimaryResolver::beginFrame(const IdBuffer* ids, const ProxyPlan* plan, PrimaryMode mode) {
    // In trace mode an ID buffer serves only the grid's uniformity test.
    if (ids && (ids->width != width_ || ids->height != height_))
        throw Error("frame: the ID buffer does not have the frame's size");
    ids_ = ids;
    if (mode == PrimaryMode::Trace) return;
    if (!ids) throw Error("frame: the primary mode needs an ID buffer");
    if (mode != PrimaryMode::IdExact) return;
    if (!plan) throw Error("frame: id-exact needs the ID pass's proxy plan");
    // Rebuilt only when the camera needs a wider depth tolerance than the lists have.
    const float margin = depthMargin(scene_, tracer_.camera());
    if (neighbours_.offsets.empty() || margin > neighbours_.margin)
        neighbours_ = buildNeighbours(scene_, fit_, 2.0f * margin);
    buildBand(*plan);
}

bool PrimaryResolver::doubt(std::uint32_t object, const Ray& ray, const Hit& hit,
                            TestCounter& counter) const {
    // Anything at or before the hit makes the reference's choice uncertain.
    const Interval nearer{0.0f, nextUp(hit.t)};  // hit.t is positive and finite
    Hit other;
    // Case (b), the neighbours (docs/architecture.md, "id-exact: why the image equals the
    // reference").
    for (const std::uint32_t* n = neighbours_.begin(object); n != neighbours_.end(object); ++n)
        if (tracer_.intersectPrimary(*n, ray, nearer, other, counter)) return true;
    if (fit_ != ProxyFit::Inscribed) return false;
    // Case (a), the boxes: the objects whose boxes hold the hit point.
    bool found = false;
    const Vec3 p = ray.at(hit.t);
    const float m = neighbours_.margin;
    scene_.bvh.overlapping(Aabb{p - Vec3(m), p + Vec3(m)}, [&](std::uint32_t k) {
        std::uint32_t b = scene_.bounded[k];
        if (!found && b != object) found = tracer_.intersectPrimary(b, ray, nearer, other, counter);
    });
    for (std::uint32_t pl : scene_.planes) {
        if (found) break;
        const Plane& plane = scene_.plane(pl);
        if (pl != object && std::abs(glm::dot(plane.normal, p) - plane.offset) <= m)
            found = tracer_.intersectPrimary(pl, ray, nearer, other, counter);
    }
    return found;
}

PrimaryResolver::Resolved PrimaryResolver::resolveHit(int x, int y, ObjectId id, PrimaryMode mode,
                                                      Tracer::State& st, PrimaryStats& stats,
                                                      ShadeSplit* split, Ray& ray, Hit& hit,
                                                      ObjectIndex& object, PixelSample& out) const {
    const bool exact = mode == PrimaryMode::IdExact;
    if (exact && band_[index(x, y)]) {
        ++stats.retraced;
        out = tracer_.tracePixel(x, y, st, kAllLights, split);
        return Resolved::Sample;
    }
    if (id == kNoObject) {
        ++stats.trusted;
        ++st.stats.primary;
        if (split) tracer_.splitBackground(*split);
        out = tracer_.background();
        return Resolved::Sample;
    }
    object = indexFromObjectId(id);
    const std::uint64_t before = st.counter.tests;
    ray = tracer_.camera().primaryRay(x, y);
    if (!tracer_.intersectPrimary(object, ray, Interval{}, hit, st.counter)) {
        if (mode == PrimaryMode::IdRaw) {
            ++stats.trusted;
            ++st.stats.primary;
            out = tracer_.background();
            if (split) tracer_.splitBackground(*split);
            out.tests = std::uint32_t(st.counter.tests - before);
            return Resolved::Sample;
        }
        ++stats.fallback;
        out = tracer_.tracePixel(x, y, st, kAllLights, split);
        return Resolved::Sample;
    }
    if (exact && doubt(object, ray, hit, st.counter)) {
        ++stats.retraced;
        out = tracer_.tracePixel(x, y, st, kAllLights, split);
        return Resolved::Sample;
    }
    ++stats.trusted;
    ++st.stats.primary;
    out.tests = std::uint32_t(st.counter.tests - before);
    return Resolved::Shade;
}

PixelSample PrimaryResolver::resolve(int x, int y, ObjectId id, PrimaryMode mode, Tracer::State& st,
                                     PrimaryStats& stats, std::uint64_t lights,
                                     ShadeSplit* split) const {
    Ray ray;
    Hit hit;
    ObjectIndex object = 0;
    PixelSample s;
    const std::uint64_t before = st.counter.tests;
    if (resolveHit(x, y, id, mode, st, stats, split, ray, hit, object, s) == Resolved::Sample)
        return s;
    s = tracer_.shadePrimary(ray, hit, object, st, lights, split);
    s.tests = std::uint32_t(st.counter.tests - before);
    return s;
}

std::uint32_t PrimaryResolver::doubtLanes(std::uint32_t object, const Tracer::PacketRays& rays,
                                          std::uint32_t lanes, const float t[],
                                          TestCounter& counter) const {
    constexpr int kLanes = Tracer::kPacketSide * Tracer::kPacketSide;
    alignas(64) float nearer[kLanes], scratch[kLanes];
    for (int k = 0; k < kLanes; ++k) nearer[k] = lanes >> k & 1u ? nextUp(t[k]) : 0.0f;
    std::uint32_t doubtful = 0;
    // Case (b), the neighbours (docs/architecture.md, "id-exact: why the image equals the
    // reference").
    for (const std::uint32_t* n = neighbours_.begin(object); n != neighbours_.end(object); ++n) {
        const std::uint32_t live = lanes & ~doubtful;
        if (!live) return doubtful;
        doubtful |= tracer_.intersectPrimaryLanes(*n, rays, live, nearer, scratch, counter);
    }
    if (fit_ != ProxyFit::Inscribed) return doubtful;
    // Case (a), the boxes: the objects whose boxes hold a hit point; one query for the box
    // around every lane's point.
    const float m = neighbours_.margin;
    const Vec3 eye = tracer_.camera().position;
    // Every lane's point (Ray::at's operations), over whole arrays: t is defined in every lane.
    alignas(64) float px[kLanes], py[kLanes], pz[kLanes];
    for (int k = 0; k < kLanes; ++k) {
        px[k] = eye.x + t[k] * rays.dx[k];
        py[k] = eye.y + t[k] * rays.dy[k];
        pz[k] = eye.z + t[k] * rays.dz[k];
    }
    // The lanes of `live` whose point lies in [lo, hi] (branch-free over all lanes).
    auto inside = [&](const Vec3& lo, const Vec3& hi, std::uint32_t live) {
        std::uint32_t in = 0;
        for (int k = 0; k < kLanes; ++k)
            in |= std::uint32_t(px[k] >= lo.x && py[k] >= lo.y && pz[k] >= lo.z && px[k] <= hi.x &&
                                py[k] <= hi.y && pz[k] <= hi.z)
                  << k;
        return in & live;
    };
    // The box around the live points, widened by m (rounding is monotone: the least of p - m
    // is the least p, less m).
    const std::uint32_t live = lanes & ~doubtful;
    if (!live) return doubtful;
    Vec3 lo(kInfinity), hi(-kInfinity);
    for (std::uint32_t bits = live; bits; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        lo = Vec3(std::min(lo.x, px[k]), std::min(lo.y, py[k]), std::min(lo.z, pz[k]));
        hi = Vec3(std::max(hi.x, px[k]), std::max(hi.y, py[k]), std::max(hi.z, pz[k]));
    }
    const Aabb around{lo - Vec3(m), hi + Vec3(m)};
    if (!neighbours_.boxQuery(object)) {
        // A bounded object's few box neighbours, each tested on the lanes whose point its box
        // holds (within m): each pixel's own doubt, without a query.
        for (const std::uint32_t* b = neighbours_.boxBegin(object); b != neighbours_.boxEnd(object);
             ++b) {
            const Aabb& box = scene_.objects[*b].prim.bounds;
            const std::uint32_t close =
                inside(box.lo - Vec3(m), box.hi + Vec3(m), lanes & ~doubtful);
            if (close)
                doubtful |=
                    tracer_.intersectPrimaryLanes(*b, rays, close, nearer, scratch, counter);
        }
    } else {
        scene_.bvh.overlapping(around, [&](std::uint32_t k) {
            const std::uint32_t b = scene_.bounded[k];
            const std::uint32_t live = lanes & ~doubtful;
            if (b != object && live)
                doubtful |= tracer_.intersectPrimaryLanes(b, rays, live, nearer, scratch, counter);
        });
    }
    for (std::uint32_t pl : scene_.planes) {
        if (pl == object) continue;
        const Plane& plane = scene_.plane(pl);
        const Vec3 n = plane.normal;
        std::uint32_t close = 0;
        for (int k = 0; k < kLanes; ++k)  // glm::dot's sum, (x + y) + z
            close |=
                std::uint32_t(std::abs(n.x * px[k] + n.y * py[k] + n.z * pz[k] - plane.offset) <= m)
                << k;
        close &= lanes & ~doubtful;
        doubtful |= tracer_.intersectPrimaryLanes(pl, rays, close, nearer, scratch, counter);
    }
    return doubtful;
}

void PrimaryResolver::resolveBlock(int x0, int y0, std::uint32_t lanes,
                                   const Tracer::PacketRays& rays, PrimaryMode mode,
                                   Tracer::State& st, PrimaryStats& stats, Block& out,
                                   Tracer::HitLanes& shade) const {
    constexpr int side = Tracer::kPacketSide;
    out.full = out.done = 0;
    shade.hits = out.hit;
    // The block's buffered objects, each with the lanes that name it.
    std::uint32_t groupObject[side * side], groupLanes[side * side];
    int groups = 0;
    // The usual block: every lane on one object whose hit is a distance, one group at once.
    std::uint32_t rest = lanes;
    if (lanes) {
        const int k0 = __builtin_ctz(lanes);
        const ObjectId first = buffered(x0 + k0 % side, y0 + k0 / side);
        bool same = first != kNoObject && tracer_.hasLaneKernels(indexFromObjectId(first));
        for (std::uint32_t bits = lanes; bits && same; bits &= bits - 1) {
            const int k = __builtin_ctz(bits);
            same = buffered(x0 + k % side, y0 + k / side) == first;
        }
        if (same) {
            groupObject[0] = indexFromObjectId(first);
            groupLanes[0] = lanes;
            groups = 1;
            rest = 0;
        }
    }
    for (std::uint32_t bits = rest; bits; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        const int x = x0 + k % side, y = y0 + k / side;
        const ObjectId id = buffered(x, y);
        if (id != kNoObject && tracer_.hasLaneKernels(indexFromObjectId(id))) {
            const std::uint32_t object = indexFromObjectId(id);
            int g = 0;
            while (g < groups && groupObject[g] != object) ++g;
            if (g == groups) {
                groupObject[groups] = object;
                groupLanes[groups++] = 0;
            }
            groupLanes[g] |= 1u << k;
            continue;
        }
        Ray ray;
        ObjectIndex object = 0;
        if (resolveHit(x, y, id, mode, st, stats, nullptr, ray, out.hit[k], object,
                       out.sample[k]) == Resolved::Shade) {
            shade.add(k, out.hit[k].t, out.hit[k].leaf, object);
            shade.fullHits |= 1u << k;
        } else {
            out.done |= 1u << k;
        }
    }
    alignas(64) float t[side * side], open[side * side];
    for (int k = 0; k < side * side; ++k) {
        open[k] = kInfinity;
        t[k] = 0.0f;  // every lane defined (doubtLanes reads whole arrays)
    }
    for (int g = 0; g < groups; ++g) {
        const std::uint32_t object = groupObject[g], mask = groupLanes[g];
        const std::uint32_t hit =
            tracer_.intersectPrimaryLanes(object, rays, mask, open, t, st.counter);
        const std::uint32_t missed = mask & ~hit;
        const std::uint32_t doubted =
            mode == PrimaryMode::IdExact ? doubtLanes(object, rays, hit, t, st.counter) : 0u;
        const std::uint32_t trusted = hit & ~doubted;
        stats.retraced += std::uint64_t(__builtin_popcount(doubted));
        stats.trusted += std::uint64_t(__builtin_popcount(trusted));
        st.stats.primary += std::uint64_t(__builtin_popcount(trusted));
        out.full |= doubted;
        if (mode == PrimaryMode::IdRaw) {
            // id-raw trusts a miss too: the background, as resolveHit gives it.
            stats.trusted += std::uint64_t(__builtin_popcount(missed));
            st.stats.primary += std::uint64_t(__builtin_popcount(missed));
            for (std::uint32_t bits = missed; bits; bits &= bits - 1) {
                const int k = __builtin_ctz(bits);
                out.sample[k] = tracer_.background();
                out.sample[k].tests = 0;
            }
            out.done |= missed;
        } else {
            stats.fallback += std::uint64_t(__builtin_popcount(missed));
            out.full |= missed;
        }
        const Primitive* const leaf = &scene_.objects[object].prim;
        for (std::uint32_t bits = trusted; bits; bits &= bits - 1) {
            const int k = __builtin_ctz(bits);
            shade.add(k, t[k], leaf, object);
            out.sample[k].tests = 0;
        }
    }
}

// Marks every pixel within r of an ID edge, where r covers the proxies' silhouette error and a
// pixel of rasterization tolerance, and the rectangles of objects too small to trust.
void PrimaryResolver::buildBand(const ProxyPlan& plan) {
    const int w = width_, h = height_;
    const std::vector<ObjectId>& id = ids_->ids;
    const size_t W = size_t(w);
    band_.assign(W * size_t(h), 0);
    scratch_.assign(W * size_t(h), 0);
    // The pixels on either side of an ID change, rows then columns: byte loops the compiler
    // runs over SIMD lanes.
    for (int y = 0; y < h; ++y) {
        const ObjectId* row = &id[size_t(y) * W];
        std::uint8_t* mark = &scratch_[size_t(y) * W];
        for (int x = 0; x + 1 < w; ++x) {
            const std::uint8_t edge = row[x] != row[x + 1];
            mark[x] |= edge;
            mark[x + 1] |= edge;
        }
        if (y + 1 < h) {
            const ObjectId* below = row + W;
            std::uint8_t* markBelow = mark + W;
            for (int x = 0; x < w; ++x) {
                const std::uint8_t edge = row[x] != below[x];
                mark[x] |= edge;
                markBelow[x] |= edge;
            }
        }
    }
    const int r = int(std::ceil(std::min(plan.maxErrorPx, float(w + h)))) + 1;
    if (r <= kDirectDilation) {
        // Separable square dilation by a small r: each row the OR of its 2r + 1 shifted copies,
        // then each row the OR of the 2r + 1 rows around it.
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* src = &scratch_[size_t(y) * W];
            std::uint8_t* dst = &band_[size_t(y) * W];
            for (int s = -r; s <= r; ++s) {
                const int lo = std::max(0, -s), hi = std::min(w, w - s);
                for (int x = lo; x < hi; ++x) dst[x] |= src[x + s];
            }
        }
        std::fill(scratch_.begin(), scratch_.end(), std::uint8_t(0));
        for (int y = 0; y < h; ++y) {
            std::uint8_t* dst = &scratch_[size_t(y) * W];
            for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy) {
                const std::uint8_t* src = &band_[size_t(yy) * W];
                for (int x = 0; x < w; ++x) dst[x] |= src[x];
            }
        }
        band_.swap(scratch_);
    } else {
        // Any r: running distances to the last mark, rows into band_, columns back into scratch_.
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* src = &scratch_[size_t(y) * W];
            std::uint8_t* dst = &band_[size_t(y) * W];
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
                if (band_[size_t(y) * W + size_t(x)]) last = y;
            for (int y = 0; y < h; ++y) {
                if (y + r < h && band_[size_t(y + r) * W + size_t(x)]) last = y + r;
                scratch_[size_t(y) * W + size_t(x)] = std::uint8_t(last >= y - r);
            }
        }
        band_.swap(scratch_);
    }
    for (const PixelRect& rect : plan.tracedRects)
        for (int y = rect.y0; y < rect.y1; ++y)
            std::fill(&band_[size_t(y) * size_t(w) + size_t(rect.x0)],
                      &band_[size_t(y) * size_t(w) + size_t(rect.x1)], std::uint8_t(1));
}

}  // namespace paprsek
