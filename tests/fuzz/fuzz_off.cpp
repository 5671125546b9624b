// Fuzz target: OFF files (Object File Format) as mesh objects (tests/fuzz/fuzz_model.h), through
// paprsek's count check (scene/off_check.h) and assimp's reader.
#include "fuzz_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return paprsek::fuzz::meshFile("mesh.off", data, size);
}
