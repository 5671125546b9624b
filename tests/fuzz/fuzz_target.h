// What every paprsek fuzz target shares: the libFuzzer entry point they define, and the rule
// they check. An input may be rejected with paprsek::Error (that is the one clear line a user
// sees); anything else — a crash, a sanitizer report, another exception, a non-finite pixel —
// is a bug. Under clang with PAPRSEK_FUZZ the targets link libFuzzer; otherwise replay_main.cpp
// runs them over the seed corpus and the kept regressions as ordinary tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace paprsek {
struct Scene;
}

namespace paprsek::fuzz {

// Stops the run where a property fails: abort() is what libFuzzer and the replay both report.
[[noreturn]] inline void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
}

// What the last input came to: "accepted", or "refused: " and the error's words. The replay
// checks it against a kept regression's expectations (replay_main.cpp).
std::string& outcome();
inline int accepted() {
    outcome() = "accepted";
    return 0;
}
inline int refused(const std::exception& e) {
    outcome() = std::string("refused: ") + e.what();
    return 0;
}
// An input the target leaves alone (and says why), neither accepted nor refused.
inline int skipped(const char* why) {
    outcome() = std::string("skipped: ") + why;
    return 0;
}

// A file of this process's own holding `bytes` (the OBJ and texture paths read files).
std::string writeScratch(const char* name, const std::uint8_t* data, std::size_t size);

// Traces a 12x9 frame of the scene on one thread; fails if a pixel is not finite.
void traceSmallFrame(std::shared_ptr<const Scene> scene);

}  // namespace paprsek::fuzz
