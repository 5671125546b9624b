// Fuzz target: OBJ files as mesh objects (tests/fuzz/fuzz_model.h).
#include "fuzz_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return paprsek::fuzz::meshFile("mesh.obj", data, size);
}
