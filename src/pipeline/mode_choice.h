// The fastest frame that is good enough, measured: the viewer's default mode. A few frames of
// each candidate -- the reference trace, id-exact, and id-exact subsampled on the grid -- are
// rendered through the caller's pipeline at its camera, and the fastest whose image is within
// the quality bound of the trace's is kept (trace and id-exact are the trace's bytes; the
// subsampled frame is compared by PSNR). Which mode wins depends on the machine: on a GPU the
// ID pass is nearly free, on llvmpipe it shares the tracer's cores (docs/performance.md).
#pragma once

#include <string>
#include <vector>

#include "pipeline/frame_pipeline.h"

namespace paprsek {

struct ModeTrial {
    std::string name;     // "trace", "id-exact", "subsampled"
    double ms = 0.0;      // the median frame: ID pass and trace (the window's present apart)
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

// `base`'s setup in each candidate mode (the grid on `gridSquare`-pixel squares for the
// subsampled one), `frames` frames each after a warm-up frame, at the pipeline's camera (with
// `inFlight`, each frame queueing the next one's ID pass, as the caller will render them); the
// pipeline is left reconfigured to the chosen mode's setup, which `chosen` receives.
ModeChoice chooseFastestMode(FramePipeline& pipeline, const FrameSetup& base, int gridSquare,
                             int frames, bool inFlight, FrameSetup& chosen,
                             double minPsnrDb = kModeMinPsnrDb);

}  // namespace paprsek
