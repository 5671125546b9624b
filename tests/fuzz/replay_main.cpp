// Runs a fuzz target over files and folders of inputs, as libFuzzer would run one input: a
// crash or abort fails the test. Used where libFuzzer is not linked (GCC builds), so the seed
// corpus and every kept regression input run in the ordinary test suite.
//
// After `--expectations DIR`, every input must have a file in DIR named as it is plus ".expect"
// (kept apart, so that libFuzzer, which reads the regressions as its corpus, never sees them),
// whose lines say what the input must come to, each checked:
//   outcome TEXT     the target's outcome ("accepted", or "refused: " and the error) contains TEXT
//   seconds S        the input runs in at most S seconds (wall clock)
//   rss_mb M         the process's peak resident memory grows by at most M MiB while it runs
// `--print` prints each input's outcome, time and memory (what an expect file is written from).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_target.h"

namespace {

namespace fs = std::filesystem;

// A field of /proc/self/status in KiB: VmRSS, the resident set, or VmHWM, its peak since the
// last reset (Linux: clear_refs 5).
long statusKiB(const std::string& field) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
    return -1;
}
void resetPeak() {
    std::ofstream("/proc/self/clear_refs") << "5";
}

// Runs one input; returns the number of broken expectations (0 without an expect file).
bool g_print = false;

int runFile(const fs::path& p, const fs::path& expectations) {
    std::ifstream in(p, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path expectPath = expectations / (p.filename().string() + ".expect");
    std::ifstream expect;
    if (!expectations.empty()) expect.open(expectPath);
    if (!expectations.empty() && !expect) {
        std::fprintf(stderr, "replay: %s has no %s\n", p.c_str(), expectPath.c_str());
        return 1;
    }
    paprsek::fuzz::outcome() = "not run (too large for the target)";
    resetPeak();
    const long before = statusKiB("VmRSS");
    const auto start = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double grownMiB = double(statusKiB("VmHWM") - before) / 1024.0;
    const std::string& outcome = paprsek::fuzz::outcome();
    if (g_print)
        std::printf("%s: %s, %.3f s, peak memory +%.1f MiB\n", p.c_str(), outcome.c_str(), seconds,
                    grownMiB);
    int broken = 0;
    for (std::string line; std::getline(expect, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string key;
        words >> key;
        std::string rest;
        std::getline(words >> std::ws, rest);
        bool ok = true;
        if (key == "outcome")
            ok = outcome.find(rest) != std::string::npos;
        else if (key == "seconds")
            ok = seconds <= std::stod(rest);
        else if (key == "rss_mb")
            ok = grownMiB <= std::stod(rest);
        else
            ok = false;
        if (!ok) {
            std::fprintf(stderr,
                         "replay: %s: expected \"%s\"; outcome \"%s\", %.3f s, peak memory "
                         "+%.1f MiB\n",
                         p.c_str(), line.c_str(), outcome.c_str(), seconds, grownMiB);
            ++broken;
        }
    }
    return broken;
}

}  // namespace

int main(int argc, char** argv) {
    int inputs = 0, broken = 0;
    fs::path expectations;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--print") {
            g_print = true;
            continue;
        }
        if (arg == "--expectations" && i + 1 < argc) {
            expectations = argv[++i];
            continue;
        }
        std::vector<fs::path> files;
        if (fs::is_directory(arg)) {
            for (const auto& e : fs::recursive_directory_iterator(arg))
                if (e.is_regular_file()) files.push_back(e.path());
            std::sort(files.begin(), files.end());
        } else if (fs::is_regular_file(arg)) {
            files.push_back(arg);
        } else {
            std::fprintf(stderr, "replay: no such input %s\n", arg.c_str());
            return 2;
        }
        for (const fs::path& f : files) {
            broken += runFile(f, expectations);
            ++inputs;
        }
    }
    if (inputs == 0) {
        std::fprintf(stderr, "replay: no inputs\n");
        return 2;
    }
    if (broken) {
        std::fprintf(stderr, "replay: %d of the expectations broken\n", broken);
        return 1;
    }
    std::printf("replay: %d inputs, no failure, every expectation met\n", inputs);
    return 0;
}
