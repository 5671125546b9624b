// The target list and the run-time choice; the probe kernel below is compiled once per target,
// so that the dispatch itself says which target it picks.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lanes/simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "core/error.h"
#include "lanes/simd.h"

HWY_BEFORE_NAMESPACE();
namespace paprsek {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// This target's bit and its number of float lanes.
std::int64_t ProbeTarget(int* lanes) {
    *lanes = int(hn::Lanes(hn::ScalableTag<float>()));
    return HWY_TARGET;
}

}  // namespace HWY_NAMESPACE
}  // namespace paprsek
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace paprsek {

HWY_EXPORT(ProbeTarget);

namespace {

struct Known {
    std::int64_t bit;
    const char* name;
    int lanes;
};
// Highway's x86-64 targets under paprsek's names, the widest first.
constexpr Known kKnown[] = {
    {HWY_AVX3, "avx512", 16}, {HWY_AVX2, "avx2", 8},     {HWY_SSE4, "sse4", 4},
    {HWY_SSSE3, "ssse3", 4},  {HWY_EMU128, "emu128", 4}, {HWY_SCALAR, "scalar", 1},
};

// The targets this CPU supports, read once, before any --simd choice narrows what Highway reports.
std::int64_t cpuTargets() {
    static const std::int64_t targets = [] {
        hwy::SetSupportedTargetsForTest(0);
        return hwy::SupportedTargets();
    }();
    return targets;
}

std::string nameOf(std::int64_t bit) {
    for (const Known& k : kKnown)
        if (k.bit == bit) return k.name;
    return hwy::TargetName(bit);
}

}  // namespace

std::vector<SimdTarget> simdTargets() {
    std::vector<SimdTarget> out;
    const std::int64_t supported = cpuTargets();
    for (const Known& k : kKnown)
        if (HWY_TARGETS & k.bit) out.push_back({k.name, k.lanes, (supported & k.bit) != 0});
    return out;
}

std::vector<std::string> simdNames() {
    std::vector<std::string> out{"auto"};
    for (const SimdTarget& t : simdTargets()) out.push_back(t.name);
    return out;
}

namespace {

// The target's bit, or 0 for auto; throws for a name unknown or unsupported.
std::int64_t targetBit(const std::string& name) {
    if (name == "auto") return 0;
    for (const Known& k : kKnown) {
        if (name != k.name || !(HWY_TARGETS & k.bit)) continue;
        if (!(cpuTargets() & k.bit))
            throw Error("--simd " + name + ": this CPU does not support it");
        return k.bit;
    }
    std::string known;
    for (const std::string& n : simdNames()) {
        if (!known.empty()) known += ", ";
        known += n;
    }
    throw Error("--simd " + name + ": unknown target (" + known + ")");
}

}  // namespace

void checkSimd(const std::string& name) {
    static_cast<void>(targetBit(name));
}

void selectSimd(const std::string& name) {
    const std::int64_t bit = targetBit(name);
    cpuTargets();                          // read before the first choice narrows it
    hwy::SetSupportedTargetsForTest(bit);  // 0: the CPU's own choice
}

std::string simdInUseName() {
    int lanes = 0;
    return nameOf(HWY_DYNAMIC_DISPATCH(ProbeTarget)(&lanes));
}

std::string simdInUse() {
    int lanes = 0;
    const std::string name = nameOf(HWY_DYNAMIC_DISPATCH(ProbeTarget)(&lanes));
    return name + " (" + std::to_string(lanes) + (lanes == 1 ? " float lane)" : " float lanes)");
}

}  // namespace paprsek
#endif  // HWY_ONCE
