// The SIMD targets of paprsek's lane kernels (src/lanes): which instruction sets the binary holds,
// which one the CPU runs, and forcing one for measurements and tests (`--simd`).
//
// Each kernel in this folder is written once against Google Highway and compiled for every x86-64
// target Highway generates (its EMU128 fallback, SSSE3, SSE4, AVX2, AVX-512); the best one the CPU
// supports is chosen at run time (docs/architecture.md, "Lanes"). The choice is process-wide: set
// it before rendering starts.
#pragma once

#include <string>
#include <vector>

namespace paprsek {

struct SimdTarget {
    std::string name;  // the --simd name: emu128, ssse3, sse4, avx2, avx512
    int floatLanes = 0;
    bool supported = false;  // by this CPU
};

// Every target compiled into this binary, the widest first.
std::vector<SimdTarget> simdTargets();
// The --simd names, "auto" first.
std::vector<std::string> simdNames();
// Throws Error unless `name` is "auto" or a target of simdTargets() that this CPU supports.
void checkSimd(const std::string& name);
// Selects the target of every lane kernel: "auto" (the best the CPU supports) or a name of
// simdTargets(). Throws Error for an unknown name or one the CPU lacks.
void selectSimd(const std::string& name);
// The target the kernels run now, e.g. "avx512 (16 float lanes)".
std::string simdInUse();
// The name alone, e.g. "avx512".
std::string simdInUseName();

}  // namespace paprsek
