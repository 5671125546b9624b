#include "trace/occluder_lists.h"

#include <chrono>
#include <cmath>

#include "core/clock.h"
#include "core/thread_pool.h"
#include "scene/scene.h"

namespace paprsek {

namespace {

struct Ball {
    glm::dvec3 c{0.0};
    double r = 0.0;
};

Ball ballOf(const Aabb& box, double margin) {
    const glm::dvec3 lo(box.lo), hi(box.hi);
    return Ball{0.5 * (lo + hi), 0.5 * glm::length(hi - lo) + margin};
}

// The cone from a light tangent to a ball, cut off by the plane behind the ball: it holds every
// segment from the light to a point of the ball.
struct ShadowCone {
    glm::dvec3 apex{0.0}, axis{0.0};
    double sinA = 0.0, cosA2 = 1.0, reach = 0.0;  // half-angle A (cos squared); axial extent
    Aabb box;                                     // of the light and the ball
    // False where the light lies in the ball (no cone holds the segments).
    bool make(const glm::dvec3& light, const Ball& b, double margin) {
        const glm::dvec3 v = b.c - light;
        const double d = glm::length(v);
        if (!(d > b.r)) return false;
        apex = light;
        axis = v / d;
        sinA = b.r / d;
        cosA2 = 1.0 - sinA * sinA;
        reach = d + b.r;
        box = Aabb{};
        box.extend(Vec3(light - glm::dvec3(margin)));
        box.extend(Vec3(light + glm::dvec3(margin)));
        box.extend(Vec3(b.c - glm::dvec3(b.r)));
        box.extend(Vec3(b.c + glm::dvec3(b.r)));
        return true;
    }
    // Does the ball meet the cone? The angle t between the ball's centre w (from the apex) and
    // the axis is at most A + B, B the ball's angular radius (sin B = r/|w|), and the ball starts
    // before the cut. Both angles lie in [0, pi), where cos falls, so t <= A + B is
    // cos t >= cos A cos B - sin A sin B; times |w|: axial + r sin A >= cos A sqrt(|w|^2 - r^2),
    // which squares without a root where the left side is not negative.
    bool meets(const Ball& b) const {
        const glm::dvec3 w = b.c - apex;
        const double w2 = glm::dot(w, w), r2 = b.r * b.r;
        if (w2 <= r2) return true;  // the ball holds the apex
        const double axial = glm::dot(w, axis);
        if (axial - b.r > reach) return false;
        const double left = axial + b.r * sinA;
        return left >= 0.0 && left * left >= cosA2 * (w2 - r2);
    }
};

bool overlaps(const Aabb& a, const Aabb& b) {
    return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y &&
           a.lo.z <= b.hi.z && a.hi.z >= b.lo.z;
}

// The scene's boxes as balls, widened by the margin: the tree's nodes and the objects.
struct Balls {
    std::vector<Ball> nodes, objects;
};

// The occluders of one object's cone into `found` (leaves in the tree's order, the child nearer
// the object first); false where more than `most` are found.
bool coneList(const Scene& scene, const Balls& balls, const ShadowCone& cone, std::uint32_t most,
              std::vector<std::uint32_t>& found) {
    const std::vector<BvhNode>& nodes = scene.bvh.nodes();
    found.clear();
    const bool over = scene.bvh.search(
        [&](std::uint32_t node) {
            return overlaps(nodes[node].bounds, cone.box) && cone.meets(balls.nodes[node]);
        },
        // The right child holds the higher coordinates on the split axis: first where the cone
        // runs toward them from the light, so the object's end comes first.
        [&](std::uint32_t node) { return cone.axis[nodes[node].axis] > 0.0; },
        [&](std::uint32_t k) {
            const std::uint32_t o = scene.bounded[k];
            if (overlaps(scene.objects[o].prim.bounds, cone.box) && cone.meets(balls.objects[o]))
                found.push_back(o);
            return found.size() > most;
        });
    return !over;
}

}  // namespace

OccluderLists::OccluderLists(const Scene& scene, std::uint32_t most)
    : objects_(scene.objects.size()) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t slots = scene.lights.size() * objects_;
    first_.assign(slots + 1, 0);
    kept_.assign(slots, 0);
    if (scene.bvh.nodes().empty() || slots == 0 || scene.bounded.size() > kMostObjects) {
        buildMs_ = msSince(start);
        return;
    }
    // The shadow ray leaves its point by its offset (under 1.4e-5 of the scene's scale) and its
    // points are rounded relative to their distance from the origin: a margin of 1e-4 of both
    // holds either many times over.
    double farthest = 0.0;
    for (const Light& light : scene.lights)
        farthest = std::max(farthest, glm::length(glm::dvec3(light.position)));
    const double margin = 1e-4 * (double(scene.scale) + farthest) + 1e-30;
    Balls balls;
    for (const BvhNode& n : scene.bvh.nodes()) balls.nodes.push_back(ballOf(n.bounds, margin));
    for (const SceneObject& o : scene.objects) {
        // A world-space sphere is its own ball; anything else, the ball around its box.
        const Primitive& p = o.prim;
        if (const Sphere* s = worldForm(p).sphere) {
            const Sphere& sp = *s;
            balls.objects.push_back(Ball{glm::dvec3(sp.center), double(sp.radius) + margin});
        } else {
            balls.objects.push_back(ballOf(p.bounds, margin));
        }
    }
    // Slots in contiguous parts, one a thread, each into its own items; then joined in order.
    struct Part {
        std::size_t begin = 0, end = 0;
        std::vector<std::uint32_t> items, counts;
    };
    const std::size_t wanted = std::max<std::size_t>(1, slots / 4096);  // 4,096 slots a part
    ThreadPool pool(unsigned(std::min<std::size_t>(wanted, std::thread::hardware_concurrency())));
    const std::size_t threads = pool.size();
    std::vector<Part> parts(threads);
    for (std::size_t t = 0; t < threads; ++t) {
        parts[t].begin = slots * t / threads;
        parts[t].end = slots * (t + 1) / threads;
    }
    pool.run(threads, [&](std::size_t job, unsigned) {
        Part& part = parts[job];
        std::vector<std::uint32_t> found;
        part.counts.reserve(part.end - part.begin);
        for (std::size_t slot = part.begin; slot < part.end; ++slot) {
            const std::size_t light = slot / objects_, object = slot % objects_;
            const glm::dvec3 l(scene.lights[light].position);
            const Primitive& prim = scene.objects[object].prim;
            ShadowCone cone;
            std::uint32_t count = ~0u;  // not kept
            if (prim.bounded() && !prim.bounds.empty() &&
                cone.make(l, balls.objects[object], margin) &&
                coneList(scene, balls, cone, most, found)) {
                count = std::uint32_t(found.size());
                part.items.insert(part.items.end(), found.begin(), found.end());
            }
            part.counts.push_back(count);
        }
    });
    for (const Part& part : parts) {
        std::size_t at = 0;
        for (std::size_t slot = part.begin; slot < part.end; ++slot) {
            first_[slot] = std::uint32_t(items_.size());
            const std::uint32_t count = part.counts[slot - part.begin];
            if (count == ~0u) continue;
            kept_[slot] = 1;
            ++keptCount_;
            items_.insert(items_.end(), part.items.begin() + std::ptrdiff_t(at),
                          part.items.begin() + std::ptrdiff_t(at + count));
            at += count;
        }
    }
    first_[slots] = std::uint32_t(items_.size());
    buildMs_ = msSince(start);
}

}  // namespace paprsek
