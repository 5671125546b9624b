// No allocation per frame: once a FrameRenderer has rendered a frame of a given size and mode,
// the next frames allocate nothing (buffers, tiles, the grid's lattice and mesh, per-thread
// states are all kept). This binary replaces the global operator new (every form) to count, only
// while a frame is measured.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "frame/cpu_id_source.h"
#include "frame/frame_renderer.h"
#include "frame/proxy_plan.h"
#include "test_util.h"

// GCC sees new -> malloc and delete -> free inlined into callers and warns of a mismatch that
// the replacement makes right by definition.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Every form is replaced, so that whatever allocates (a library's nothrow new, an alignas type's
// aligned new) is counted and every block goes back the way it came (malloc and free; under
// AddressSanitizer a block from its own nothrow new freed here was a reported mismatch).
namespace {
void* counted(std::size_t n, std::size_t align = 0) noexcept {
    if (g_counting.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (n == 0) n = 1;
    if (align <= alignof(std::max_align_t)) return std::malloc(n);
    return std::aligned_alloc(align, (n + align - 1) / align * align);
}
void* countedOrThrow(std::size_t n, std::size_t align = 0) {
    if (void* p = counted(n, align)) return p;
    throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) {
    return countedOrThrow(n);
}
void* operator new[](std::size_t n) {
    return countedOrThrow(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return countedOrThrow(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return countedOrThrow(n, std::size_t(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return counted(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return counted(n);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return counted(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return counted(n, std::size_t(a));
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}

namespace paprsek {
namespace {

struct Mode {
    const char* name;
    PrimaryMode primary;
    int square;  // adaptive grid: 0 none
    GridFill fill;
};

class SteadyFrame : public ::testing::TestWithParam<Mode> {};

TEST_P(SteadyFrame, AllocatesNothing) {
    const Mode& m = GetParam();
    for (const char* name : {"scene1", "scene2", "glass"}) {
        SCOPED_TRACE(name);
        auto scene =
            test::cachedScene(test::sourcePath(std::string("assets/scenes/") + name + ".json"));
        FrameOptions opt;
        opt.width = 320;
        opt.height = 240;
        opt.threads = 2;
        opt.primary = m.primary;
        opt.grid.square = m.square;
        opt.grid.minSquare = 1;
        opt.grid.fill = m.fill;
        const Camera cam = scene->camera(opt.width, opt.height);
        ThreadPool pool(2);
        CpuIdSource cpu(*scene, pool);
        IdBuffer ids;
        ProxyPlan plan;
        planProxies(*scene, cam, TessOptions{}, plan);
        cpu.render(cam, plan, ids);
        const bool hybrid = m.primary != PrimaryMode::Trace;
        g_allocations = 0;
        g_counting = true;
        FrameRenderer r(scene, opt);
        r.render(hybrid ? &ids : nullptr, hybrid ? &plan : nullptr);  // sizes everything
        g_counting = false;
        EXPECT_GT(g_allocations.load(), 0) << "setting up allocates: the counter counts";
        r.render(hybrid ? &ids : nullptr, hybrid ? &plan : nullptr);
        g_allocations = 0;
        g_counting = true;
        r.render(hybrid ? &ids : nullptr, hybrid ? &plan : nullptr);
        g_counting = false;
        EXPECT_EQ(g_allocations.load(), 0);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, SteadyFrame,
    ::testing::Values(Mode{"trace", PrimaryMode::Trace, 0, GridFill::Exact},
                      Mode{"id_exact", PrimaryMode::IdExact, 0, GridFill::Exact},
                      Mode{"id_raw", PrimaryMode::IdRaw, 0, GridFill::Exact},
                      Mode{"grid_exact", PrimaryMode::IdExact, 8, GridFill::Exact},
                      Mode{"grid_cpu", PrimaryMode::IdExact, 8, GridFill::Cpu}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace paprsek
