// Microbenchmarks of the tracing kernels: the thesis's primary-ray sphere test against the
// robust secondary-ray form, and BVH closest-hit and any-hit traversal over random spheres.
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "geometry/bvh.h"
#include "geometry/shapes.h"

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

}  // namespace
}  // namespace paprsek

BENCHMARK_MAIN();
