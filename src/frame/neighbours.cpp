#include "frame/neighbours.h"

#include "core/thread_pool.h"

namespace paprsek {

namespace {
constexpr float kDepthRelative = 1.0e-5f;

Aabb widen(Aabb b, float m) {
    b.lo -= Vec3(m);
    b.hi += Vec3(m);
    return b;
}

bool overlap(const Aabb& a, const Aabb& b) {
    return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y &&
           a.lo.z <= b.hi.z && a.hi.z >= b.lo.z;
}

// Does the plane pass through the box (within m)?
bool straddles(const Plane& p, const Aabb& b, float m) {
    float lo = kInfinity, hi = -kInfinity;
    for (int i = 0; i < 8; ++i) {
        Vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        float d = glm::dot(p.normal, c) - p.offset;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return lo <= m && hi >= -m;
}
// A world-space sphere, axis-aligned box or plane, for the convex-pair tests (each kind's
// worldForm says whether it has such a form; WorldForm::convex).
struct Convex {
    enum Kind { None, Sphere, Box, Plane } kind = None;
    Vec3 c{0.0f};
    float r = 0.0f;
    Aabb box;
    paprsek::Plane plane;
};

Convex convex(const Primitive& p) {
    Convex c;
    const WorldForm f = worldForm(p);
    if (f.sphere) {
        c.kind = Convex::Sphere;
        c.c = f.sphere->center;
        c.r = f.sphere->radius;
    } else if (f.box) {
        c.kind = Convex::Box;
        c.box = Aabb{f.box->lo, f.box->hi};
    } else if (f.plane) {
        c.kind = Convex::Plane;
        c.plane = *f.plane;
    }
    return c;
}

float boxDistance(const Aabb& b, const Vec3& p) {
    return glm::length(p - glm::clamp(p, b.lo, b.hi));
}

// Interiors disjoint (touching allowed)?
bool disjoint(const Convex& a, const Convex& b) {
    if (a.kind == Convex::None || b.kind == Convex::None) return false;
    if (a.kind > b.kind) return disjoint(b, a);
    switch (a.kind * 4 + b.kind) {
        case Convex::Sphere * 4 + Convex::Sphere:
            return glm::length(a.c - b.c) >= a.r + b.r;
        case Convex::Sphere * 4 + Convex::Box:
            return boxDistance(b.box, a.c) >= a.r;
        case Convex::Sphere * 4 + Convex::Plane:
            return std::abs(glm::dot(b.plane.normal, a.c) - b.plane.offset) >= a.r;
        case Convex::Box * 4 + Convex::Box:
            return a.box.hi.x <= b.box.lo.x || b.box.hi.x <= a.box.lo.x ||
                   a.box.hi.y <= b.box.lo.y || b.box.hi.y <= a.box.lo.y ||
                   a.box.hi.z <= b.box.lo.z || b.box.hi.z <= a.box.lo.z;
        case Convex::Box * 4 + Convex::Plane: {
            float lo = kInfinity, hi = -kInfinity;
            for (int i = 0; i < 8; ++i) {
                const Aabb& x = a.box;
                Vec3 c((i & 1) ? x.hi.x : x.lo.x, (i & 2) ? x.hi.y : x.lo.y,
                       (i & 4) ? x.hi.z : x.lo.z);
                float d = glm::dot(b.plane.normal, c) - b.plane.offset;
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            return lo >= 0.0f || hi <= 0.0f;
        }
        default:
            return false;  // two planes: they cross unless parallel, handled by the caller
    }
}

}  // namespace

bool interiorsMayOverlap(const Primitive& a, const Primitive& b) {
    return !disjoint(convex(a), convex(b));
}

Aabb neighbourBox(const Primitive& prim, ProxyFit fit) {
    // How far each kind's proxy reaches beyond its bounds (proxy_plan.cpp draws them).
    Aabb b = prim.bounds;
    visitShape(prim.shape, Overloaded{
                               [&](const Sphere&) {
                                   // The coarsest circumscribed icosphere reaches 1/0.7947 - 1 =
                                   // 0.259 radii beyond; an inscribed one stays inside.
                                   if (fit != ProxyFit::Circumscribed) return;
                                   const float r = 0.5f * maxAbs(b.extent());
                                   b = widen(b, 0.26f * r);
                               },
                               [](const Plane&) {},  // the fan lies in the plane
                               [](const Box&) {},    // the cube is the box
                               [](const Mesh&) {},   // the triangles themselves
                               [&](const Csg& c) {   // its children's proxies
                                   b.extend(neighbourBox(*c.a, fit));
                                   b.extend(neighbourBox(*c.b, fit));
                               },
                           });
    return b;
}

float depthMargin(const Scene& scene, const Camera& camera) {
    float far = 0.0f;
    if (!scene.bounds.empty())
        for (int i = 0; i < 8; ++i) {
            const Aabb& b = scene.bounds;
            Vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
            far = std::max(far, glm::length(c - camera.position));
        }
    return kDepthRelative * (far + scene.scale);
}

NeighbourLists buildNeighbours(const Scene& scene, ProxyFit fit, float margin) {
    const size_t n = scene.objects.size();
    std::vector<Aabb> boxes(n);
    std::vector<std::uint8_t> bounded(n, 0), plane(n, 0);
    for (std::uint32_t i : scene.bounded) {
        boxes[i] = widen(neighbourBox(scene.objects[i].prim, fit), margin);
        bounded[i] = 1;
    }
    for (std::uint32_t p : scene.planes) plane[p] = 1;
    auto listed = [&](std::uint32_t a, std::uint32_t b) {
        return fit == ProxyFit::Circumscribed ||
               interiorsMayOverlap(scene.objects[a].prim, scene.objects[b].prim);
    };
    auto planeOf = [&](std::uint32_t p) -> const Plane& { return scene.plane(p); };
    // One object's list, sorted and without repeats: a bounded object's overlapping bounded
    // objects and the planes through its box; a plane's objects through it and the planes it
    // meets (or runs beside within the margin).
    auto listOf = [&](std::uint32_t i, std::vector<std::uint32_t>& l,
                      std::vector<std::uint32_t>& boxed) {
        l.clear();
        boxed.clear();
        if (bounded[i]) {
            scene.bvh.overlapping(boxes[i], [&](std::uint32_t k) {
                std::uint32_t j = scene.bounded[k];
                if (j == i || !overlap(boxes[i], boxes[j])) return;
                if (listed(i, j))
                    l.push_back(j);
                else
                    boxed.push_back(j);
            });
            for (std::uint32_t p : scene.planes)
                if (straddles(planeOf(p), boxes[i], margin) && listed(p, i)) l.push_back(p);
        } else if (plane[i]) {
            const Plane& pl = planeOf(i);
            for (std::uint32_t b : scene.bounded)
                if (straddles(pl, boxes[b], margin) && listed(i, b)) l.push_back(b);
            for (std::uint32_t q : scene.planes) {
                if (q == i) continue;
                const Plane& other = planeOf(q);
                bool parallel = glm::length(glm::cross(pl.normal, other.normal)) < 1e-6f;
                if (!parallel || std::abs(glm::dot(pl.normal, other.normal) * other.offset -
                                          pl.offset) <= margin)
                    l.push_back(q);
            }
        }
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
        std::sort(boxed.begin(), boxed.end());
        boxed.erase(std::unique(boxed.begin(), boxed.end()), boxed.end());
    };
    // Chunks of objects on every core (a million objects take a query each), each into a list
    // of its own, joined in object order: the same lists at any thread count.
    constexpr size_t kChunk = 16384;
    const size_t chunks = std::max<size_t>(1, (n + kChunk - 1) / kChunk);
    std::vector<std::vector<std::uint32_t>> items(chunks), counts(chunks);
    std::vector<std::vector<std::uint32_t>> boxItems(chunks), boxCounts(chunks);
    std::vector<std::uint8_t> boxQueries(n, 1);
    auto fill = [&](size_t c) {
        std::vector<std::uint32_t> l, boxed;
        for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
            listOf(std::uint32_t(i), l, boxed);
            items[c].insert(items[c].end(), l.begin(), l.end());
            counts[c].push_back(std::uint32_t(l.size()));
            // Circumscribed proxies list every overlapping object above: nothing is boxed.
            const bool listable = bounded[i] && boxed.size() <= NeighbourLists::kMostBoxed;
            boxQueries[i] = std::uint8_t(!listable);
            if (!listable) boxed.clear();
            boxItems[c].insert(boxItems[c].end(), boxed.begin(), boxed.end());
            boxCounts[c].push_back(std::uint32_t(boxed.size()));
        }
    };
    if (chunks > 1) {
        ThreadPool pool;
        pool.run(chunks, [&](size_t c, unsigned) { fill(c); });
    } else {
        fill(0);
    }
    // The chunks' lists joined in object order, with each object's offset.
    auto join = [&](const std::vector<std::vector<std::uint32_t>>& chunkItems,
                    const std::vector<std::vector<std::uint32_t>>& chunkCounts,
                    std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& joined) {
        offsets.reserve(n + 1);
        offsets.push_back(0);
        size_t total = 0;
        for (const auto& chunk : chunkItems) total += chunk.size();
        joined.reserve(total);
        for (size_t c = 0; c < chunks; ++c) {
            joined.insert(joined.end(), chunkItems[c].begin(), chunkItems[c].end());
            for (std::uint32_t k : chunkCounts[c]) offsets.push_back(offsets.back() + k);
        }
    };
    NeighbourLists out;
    out.margin = margin;
    join(items, counts, out.offsets, out.items);
    join(boxItems, boxCounts, out.boxOffsets, out.boxItems);
    out.boxQueries = std::move(boxQueries);
    return out;
}

}  // namespace paprsek
