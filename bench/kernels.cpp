// Microbenchmarks of the kernels: the thesis's primary-ray sphere test against the robust
// secondary-ray form, a shadow ray against a sphere, BVH closest-hit and any-hit traversal over
// random spheres, the adaptive grid's split logic, and the GL ID pass's readback.
#include <benchmark/benchmark.h>

#include <map>

#include "core/rng.h"
#include "frame/adaptive_grid.h"
#include "geometry/bvh.h"
#include "geometry/shapes.h"
#include "gl/gl_id_source.h"
#include "platform/gl_context.h"
#include "scene/scene_loader.h"

namespace paprsek {
namespace {

struct Rays {
    std::vector<Vec3> dirs;
    explicit Rays(int n) {
        Rng rng(5);
        for (int i = 0; i < n; ++i)
            dirs.push_back(
                glm::normalize(Vec3(rng.uniform(-0.3f, 0.3f), rng.uniform(-0.3f, 0.3f), 1.0f)));
    }
};

void SphereThesisForm(benchmark::State& state) {
    Rays rays(4096);
    Vec3 oc(0.1f, -0.2f, -5.0f);
    float c = sphereConstant(oc, 1.0f);
    size_t i = 0;
    for (auto _ : state) {
        float t;
        benchmark::DoNotOptimize(
            intersectSpherePrimary(oc, c, 1.0f, rays.dirs[i++ & 4095], Interval{}, t));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SphereThesisForm);

void SphereRobustForm(benchmark::State& state) {
    Rays rays(4096);
    Vec3 oc(0.1f, -0.2f, -5.0f);
    size_t i = 0;
    for (auto _ : state) {
        float t0, t1;
        benchmark::DoNotOptimize(sphereRootsUnit(oc, 1.0f, rays.dirs[i++ & 4095], t0, t1));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SphereRobustForm);

void SphereShadow(benchmark::State& state) {
    Rays rays(4096);
    Primitive p;
    p.shape = Sphere{Vec3(0.1f, -0.2f, 5.0f), 1.0f};
    p.bounds = shapeBounds(p.shape, p.worldFromObject);
    TestCounter counter;
    size_t i = 0;
    for (auto _ : state) {
        Ray r{Vec3(0.0f), rays.dirs[i++ & 4095]};
        benchmark::DoNotOptimize(occluded(p, r, Interval{0.0f, 100.0f}, counter));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SphereShadow);

struct SphereField {
    std::vector<Primitive> prims;
    Bvh bvh;
    explicit SphereField(int n) {
        Rng rng(3);
        float side = 1.6f * std::cbrt(float(n));
        std::vector<Aabb> boxes;
        for (int i = 0; i < n; ++i) {
            Primitive p;
            p.shape = Sphere{
                Vec3(rng.uniform(-side, side), rng.uniform(-side, side), rng.uniform(0, 2 * side)),
                rng.uniform(0.15f, 0.4f)};
            p.bounds = shapeBounds(p.shape, p.worldFromObject);
            boxes.push_back(p.bounds);
            prims.push_back(p);
        }
        bvh = Bvh(boxes);
    }
};

// Rays from in front of a field of n spheres, into it.
struct BvhBench {
    SphereField field;
    Rays rays{4096};
    Vec3 origin;
    TestCounter counter;
    explicit BvhBench(int n) : field(n), origin(0.0f, 0.0f, -2.0f * std::cbrt(float(n))) {}
    Ray ray(size_t i) const { return Ray{origin, rays.dirs[i & 4095]}; }
};

void BvhClosestHit(benchmark::State& state) {
    BvhBench b(int(state.range(0)));
    size_t i = 0;
    for (auto _ : state) {
        Ray r = b.ray(i++);
        Interval iv;
        Hit best;
        b.field.bvh.traverse(r, iv, [&](std::uint32_t k, Interval& range) {
            Hit h;
            if (intersect(b.field.prims[k], r, range, h, b.counter)) range.tMax = h.t, best = h;
            return false;
        });
        benchmark::DoNotOptimize(best.t);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BvhClosestHit)->Arg(1000)->Arg(10000)->Arg(100000);

void BvhAnyHit(benchmark::State& state) {
    BvhBench b(int(state.range(0)));
    size_t i = 0;
    for (auto _ : state) {
        Ray r = b.ray(i++);
        Interval iv{0.0f, 1e4f};
        bool any = false;
        b.field.bvh.traverse(r, iv, [&](std::uint32_t k, Interval& range) {
            any = occluded(b.field.prims[k], r, range, b.counter);
            return any;
        });
        benchmark::DoNotOptimize(any);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BvhAnyHit)->Arg(1000)->Arg(10000)->Arg(100000);

// The grid's subdivision over a 640x480 key field with discs of other objects: corner look-ups
// into a lattice, the uniformity test, the splits. Items: pixels.
void GridSplit(benchmark::State& state) {
    const int w = 640, h = 480, square = int(state.range(0));
    std::vector<ObjectId> id(size_t(w) * h, 1);
    Rng rng(11);
    for (int k = 0; k < 60; ++k) {
        const float cx = rng.uniform(0, w), cy = rng.uniform(0, h), r = rng.uniform(3, 40);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) < r * r)
                    id[size_t(y) * w + x] = 2 + k;
    }
    const size_t stride = size_t(w) + 1;
    std::vector<GridSample> lattice(stride * (h + 1));
    std::vector<std::uint8_t> seen(lattice.size());
    std::vector<GridSquare> level, next;
    for (auto _ : state) {
        std::fill(seen.begin(), seen.end(), 0);
        std::size_t leaves = 0;
        for (int y = 0; y < h; y += square)
            for (int x = 0; x < w; x += square) level.push_back(GridSquare{x, y, square});
        subdivideLevels(
            level, next, 1, w, h, [](const std::vector<GridSquare>&) {},
            [&](int cx, int cy) -> const GridSample& {
                cx = std::min(cx, w - 1);
                cy = std::min(cy, h - 1);
                GridSample& g = lattice[size_t(cy) * stride + size_t(cx)];
                if (!seen[size_t(cy) * stride + size_t(cx)]) {
                    seen[size_t(cy) * stride + size_t(cx)] = 1;
                    g.pixel.id = id[size_t(cy) * w + size_t(cx)];
                }
                return g;
            },
            [&](const GridSquare&, const GridSample* const c[4]) {
                return sameKey(*c[0], *c[1]) && sameKey(*c[0], *c[2]) && sameKey(*c[0], *c[3])
                           ? SquareVerdict::Uniform
                           : SquareVerdict::Split;
            },
            [&](const GridSquare&, bool, const GridSample* const*) { ++leaves; },
            [](const GridSquare&) {});
        benchmark::DoNotOptimize(leaves);
    }
    state.SetItemsProcessed(state.iterations() * w * h);
}
BENCHMARK(GridSplit)->Arg(8)->Arg(32);

// The GL ID pass of thesis scene 1 at 640x480 (draw and readback), on the headless context.
void IdPassAndReadback(benchmark::State& state) {
    std::unique_ptr<GlContext> context;
    try {
        context = createHeadlessContext(GlBackend::Auto);
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    auto scene = loadScene(std::string(PAPRSEK_SOURCE_DIR) + "/assets/scenes/scene1.json");
    const Camera cam = scene->camera(640, 480);
    TessOptions tess;
    tess.errorPx = 1.0f;
    ProxyPlan plan;
    planProxies(*scene, cam, tess, plan);
    GlIdSource source;
    IdBuffer ids;
    source.render(cam, plan, ids);  // compiles, uploads
    double readback = 0.0;
    for (auto _ : state) {
        source.render(cam, plan, ids);
        readback += source.stats().readbackMs;
    }
    state.counters["readback_ms"] = readback / double(state.iterations());
    state.counters["triangles"] = double(plan.triangles);
}
BENCHMARK(IdPassAndReadback)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace paprsek

BENCHMARK_MAIN();
