#include "pipeline/mode_choice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "core/clock.h"
#include "core/image_compare.h"

namespace paprsek {

std::vector<std::vector<double>> timeModeRounds(int candidates, int rounds, int frames,
                                                const std::function<void(int)>& setUp,
                                                const std::function<double()>& frame) {
    std::vector<std::vector<double>> ms(static_cast<size_t>(candidates));
    for (int r = 0; r < rounds; ++r)
        for (int c = 0; c < candidates; ++c) {
            setUp(c);
            frame();  // warm-up: shaders, uploads, the first plan, a rebuilt renderer's buffers
            for (int f = 0; f < frames; ++f) ms[size_t(c)].push_back(frame());
        }
    return ms;
}

int pickFastestMode(const std::vector<std::vector<double>>& frameMs, std::vector<ModeTrial>& trials,
                    double margin) {
    for (size_t c = 0; c < trials.size(); ++c) {
        const std::vector<double>& f = frameMs[c];
        trials[c].ms = f.empty() ? 0.0 : *std::min_element(f.begin(), f.end());
    }
    int best = 0;
    double bestRatio = 1.0 - margin;
    for (size_t c = 0; c < trials.size(); ++c) {
        trials[c].ratio = trials[0].ms > 0.0 ? trials[c].ms / trials[0].ms : 1.0;
        if (c > 0 && trials[c].eligible && trials[c].ratio < bestRatio) {
            best = int(c);
            bestRatio = trials[c].ratio;
        }
    }
    return best;
}

std::string ModeChoice::summary() const {
    if (trials.empty()) return "";
    // "subsampled 7.6 ms at 50.2 dB": the trials' time, and the PSNR of an interpolated one.
    auto describe = [](const ModeTrial& t, const char* unit) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.1f%s", t.ms, unit);
        std::string s = buf;
        if (std::isfinite(t.psnrDb)) {
            std::snprintf(buf, sizeof buf, " at %.1f dB", t.psnrDb);
            s += buf;
        }
        return s;
    };
    const ModeTrial& b = trials[size_t(best)];
    std::string others;
    for (size_t i = 0; i < trials.size(); ++i) {
        if (int(i) == best) continue;
        const ModeTrial& t = trials[i];
        others += (others.empty() ? "" : ", ") + t.name + " " + describe(t, "") +
                  (t.eligible ? "" : ", under the bound");
    }
    const std::string s = b.name + ": " + describe(b, " ms");
    return others.empty() ? s : s + " (" + others + ")";
}

ModeChoice chooseFastestMode(FramePipeline& pipeline, const FrameSetup& base, int gridSquare,
                             int rounds, int frames, bool inFlight, FrameSetup& chosen,
                             double minPsnrDb) {
    struct Candidate {
        const char* name;
        PrimaryMode primary;
        bool grid;
    };
    const Candidate candidates[] = {{"trace", PrimaryMode::Trace, false},
                                    {"id-exact", PrimaryMode::IdExact, false},
                                    {"subsampled", PrimaryMode::IdExact, true}};
    constexpr int kCandidates = int(std::size(candidates));
    ModeChoice choice;
    std::vector<FrameSetup> setups;
    for (const Candidate& c : candidates) {
        FrameSetup s = base;
        s.frame.primary = c.primary;
        s.primaryAuto = false;
        s.frame.spp = 1;
        s.frame.pixelSize = 1;
        s.frame.grid.square = c.grid ? gridSquare : 0;
        if (c.grid) s.frame.grid.minSquare = std::min(s.frame.grid.minSquare, gridSquare);
        setups.push_back(s);
        ModeTrial t;
        t.name = c.name;
        // Trace and id-exact are the trace's bytes (id-exact equals it by construction, and its
        // tests say so); the grid's image is judged below.
        t.psnrDb = c.grid ? 0.0 : INFINITY;
        t.eligible = !c.grid;
        choice.trials.push_back(t);
    }
    const Camera camera = pipeline.camera();
    const Camera* next = inFlight ? &camera : nullptr;
    const std::vector<std::vector<double>> ms = timeModeRounds(
        kCandidates, rounds, frames, [&](int c) { pipeline.reconfigure(setups[size_t(c)]); },
        [&] {
            const auto start = std::chrono::steady_clock::now();
            pipeline.render(next);
            return msSince(start);
        });
    // The quality of the grid's frame against the trace's.
    pipeline.reconfigure(setups[0]);
    pipeline.render();
    const Rgba8Image reference = toRgba8(pipeline.buffers().color);
    for (int c = 0; c < kCandidates; ++c) {
        if (!candidates[c].grid) continue;
        // The window draws a gl fill's squares itself: the quality is the cpu fill's, which
        // interpolates the same planes (the GL tests bound the difference).
        FrameSetup judged = setups[size_t(c)];
        judged.fillAuto = false;
        judged.frame.grid.fill = GridFill::Cpu;
        pipeline.reconfigure(judged);
        pipeline.render();
        ModeTrial& t = choice.trials[size_t(c)];
        t.psnrDb = compareImages(toRgba8(pipeline.buffers().color), reference).psnr;
        t.eligible = t.psnrDb >= minPsnrDb;
    }
    choice.best = pickFastestMode(ms, choice.trials);
    pipeline.reconfigure(setups[size_t(choice.best)]);
    chosen = pipeline.setup();
    return choice;
}

}  // namespace paprsek
