#include "pipeline/mode_choice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/clock.h"
#include "core/image_compare.h"

namespace paprsek {

namespace {

// The median of a few frames' times: each frame's ID pass and trace, timed around the render
// (with frames in flight, each frame queueing the next one's pass, as the caller will run them).
double medianFrameMs(FramePipeline& pipeline, int frames, bool inFlight) {
    const Camera camera = pipeline.camera();
    const Camera* next = inFlight ? &camera : nullptr;
    pipeline.render(next);  // warm-up: shaders, uploads, the first plan
    std::vector<double> ms;
    for (int f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        pipeline.render(next);
        ms.push_back(msSince(start));
    }
    return median(std::move(ms));
}

}  // namespace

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
                             int frames, bool inFlight, FrameSetup& chosen, double minPsnrDb) {
    struct Candidate {
        const char* name;
        PrimaryMode primary;
        bool grid;
    };
    const Candidate candidates[] = {{"trace", PrimaryMode::Trace, false},
                                    {"id-exact", PrimaryMode::IdExact, false},
                                    {"subsampled", PrimaryMode::IdExact, true}};
    ModeChoice choice;
    std::vector<FrameSetup> setups;
    Rgba8Image reference;
    for (const Candidate& c : candidates) {
        FrameSetup s = base;
        s.frame.primary = c.primary;
        s.frame.spp = 1;
        s.frame.pixelSize = 1;
        s.frame.grid.square = c.grid ? gridSquare : 0;
        if (c.grid) s.frame.grid.minSquare = std::min(s.frame.grid.minSquare, gridSquare);
        pipeline.reconfigure(s);
        ModeTrial t;
        t.name = c.name;
        t.ms = medianFrameMs(pipeline, frames, inFlight);
        if (!c.grid) {
            // The trace's bytes (id-exact equals it by construction, and its tests say so).
            if (c.primary == PrimaryMode::Trace) reference = toRgba8(pipeline.buffers().color);
            t.psnrDb = INFINITY;
            t.eligible = true;
        } else {
            // The window draws a gl fill's squares itself: the quality is the cpu fill's, which
            // interpolates the same planes (the GL tests bound the difference).
            if (s.frame.grid.fill == GridFill::Gl) {
                FrameSetup cpu = s;
                cpu.frame.grid.fill = GridFill::Cpu;
                pipeline.reconfigure(cpu);
                pipeline.render();
            }
            t.psnrDb = compareImages(toRgba8(pipeline.buffers().color), reference).psnr;
            t.eligible = t.psnrDb >= minPsnrDb;
        }
        choice.trials.push_back(t);
        setups.push_back(s);
    }
    for (size_t i = 1; i < choice.trials.size(); ++i)
        if (choice.trials[i].eligible &&
            choice.trials[i].ms < choice.trials[size_t(choice.best)].ms)
            choice.best = int(i);
    pipeline.reconfigure(setups[size_t(choice.best)]);
    chosen = pipeline.setup();
    return choice;
}

}  // namespace paprsek
