// No allocation per frame: once a FrameRenderer has rendered a frame of a given size and mode,
// the next frame allocates nothing (buffers, tiles, the grid's lattice and mesh, per-thread
// states are all kept), nor do the proxy plan and the CPU ID pass before it. This binary replaces
// the global operator new (every form) and wraps malloc, calloc, realloc, aligned_alloc and
// posix_memalign at link time, to count, only while a frame is measured.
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

// The C allocation functions, wrapped at link time (tests/CMakeLists.txt: -Wl,--wrap=...): every
// call from paprsek's code and the other objects linked into this binary comes here and is
// counted; calls from shared libraries (libstdc++'s own, a GL driver's) are not.
extern "C" {
void* __real_malloc(std::size_t n);
void* __real_calloc(std::size_t count, std::size_t n);
void* __real_realloc(void* p, std::size_t n);
void* __real_aligned_alloc(std::size_t align, std::size_t n);
int __real_posix_memalign(void** out, std::size_t align, std::size_t n);
}

namespace {
void count() noexcept {
    if (g_counting.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __wrap_malloc(std::size_t n) {
    count();
    return __real_malloc(n);
}
void* __wrap_calloc(std::size_t count_, std::size_t n) {
    count();
    return __real_calloc(count_, n);
}
void* __wrap_realloc(void* p, std::size_t n) {
    count();
    return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(std::size_t align, std::size_t n) {
    count();
    return __real_aligned_alloc(align, n);
}
int __wrap_posix_memalign(void** out, std::size_t align, std::size_t n) {
    count();
    return __real_posix_memalign(out, align, n);
}
}

// Every form of operator new is replaced, so that whatever allocates (a library's nothrow new,
// an alignas type's aligned new) is counted and every block goes back the way it came (malloc and
// free; under AddressSanitizer a block from its own nothrow new freed here was a reported
// mismatch).
namespace {
void* counted(std::size_t n, std::size_t align = 0) noexcept {
    count();
    if (n == 0) n = 1;
    if (align <= alignof(std::max_align_t)) return __real_malloc(n);
    return __real_aligned_alloc(align, (n + align - 1) / align * align);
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
        const bool hybrid = m.primary != PrimaryMode::Trace;
        // A frame as the pipeline runs it: the proxy plan and the ID pass (here the CPU's ID
        // source; a GL driver's own allocations are not paprsek's), then the CPU frame.
        auto frame = [&](FrameRenderer& r) {
            if (hybrid) {
                planProxies(*scene, cam, TessOptions{}, plan);
                cpu.render(cam, plan, ids);
            }
            r.render(hybrid ? &ids : nullptr, hybrid ? &plan : nullptr);
        };
        g_allocations = 0;
        g_counting = true;
        FrameRenderer r(scene, opt);
        frame(r);  // the first frame sizes everything
        g_counting = false;
        EXPECT_GT(g_allocations.load(), 0) << "setting up allocates: the counter counts";
        g_allocations = 0;
        g_counting = true;
        void* volatile block = std::malloc(24);  // through the link-time wrapper (volatile:
        std::free(block);                        // the pair is not optimised away)
        g_counting = false;
        EXPECT_EQ(g_allocations.load(), 1) << "malloc is counted";
        g_allocations = 0;
        g_counting = true;
        frame(r);  // the next one allocates nothing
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
