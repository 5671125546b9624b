// The fastest frame that is good enough, measured: the viewer's default mode. A few frames of
// each candidate -- the reference trace, id-exact, and id-exact subsampled on the grid -- are
// rendered through the caller's pipeline at its camera, and the fastest whose image is within
// the quality bound of the trace's is kept (trace and id-exact are the trace's bytes; the
// subsampled frame is compared by PSNR). Which mode wins depends on the machine: on a GPU the
// ID pass is nearly free, on llvmpipe it shares the tracer's cores (docs/performance.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/frame_pipeline.h"

namespace paprsek {

struct ModeTrial {
    std::string name;     // "trace", "id-exact", "subsampled"
    double ms = 0.0;      // its fastest frame: ID pass and trace (the window's present apart)
    double ratio = 1.0;   // ms over the trace's
    double psnrDb = 0.0;  // against the trace's image; infinite where the bytes are the same
    bool eligible = false;
};

struct ModeChoice {
    std::vector<ModeTrial> trials;  // in the order tried
    int best = 0;                   // index into trials
    // "subsampled: 7.6 ms at 50.2 dB (trace 5.5, id-exact 7.7)".
    std::string summary() const;
};

// The quality the viewer's default must keep: PSNR against the reference trace.
constexpr double kModeMinPsnrDb = 40.0;

// How much faster than the trace another mode must measure to be chosen: a mode within this of
// the trace is a tie, kept as the trace (the reference, and the mode with no ID pass).
constexpr double kModeMargin = 0.1;

// How the trials are timed so that a busy machine (another process's bursts, a second render
// loop beside) moves every candidate alike: `rounds` rounds, each candidate in turn in every
// round (setUp(c), one untimed warm-up frame, then `frames` timed ones, frame() returning its
// ms), so that each candidate's frames are spread over the whole measurement. Returns
// ms[c]: candidate c's timed frames in order.
std::vector<std::vector<double>> timeModeRounds(int candidates, int rounds, int frames,
                                                const std::function<void(int)>& setUp,
                                                const std::function<double()>& frame);

// The choice from the frames: a candidate's cost is its fastest frame (load only ever adds
// time, and with the frames spread over the rounds one of each ran with the least), its ratio
// that over candidate 0's (the trace's); the eligible candidate of the least ratio if below
// 1 - margin, else candidate 0. Fills each trial's ms and ratio.
int pickFastestMode(const std::vector<std::vector<double>>& frameMs, std::vector<ModeTrial>& trials,
                    double margin = kModeMargin);

// `base`'s setup in each candidate mode (the grid on `gridSquare`-pixel squares for the
// subsampled one), timed by timeModeRounds (`rounds` rounds of `frames` frames) and chosen by
// pickFastestMode, at the pipeline's camera (with `inFlight`, each frame queueing the next
// one's ID pass, as the caller will render them); the pipeline is left reconfigured to the
// chosen mode's setup, which `chosen` receives.
ModeChoice chooseFastestMode(FramePipeline& pipeline, const FrameSetup& base, int gridSquare,
                             int rounds, int frames, bool inFlight, FrameSetup& chosen,
                             double minPsnrDb = kModeMinPsnrDb);

}  // namespace paprsek
