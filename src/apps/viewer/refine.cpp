// The viewer at rest and at a new scene: progressive refinement (jittered samples averaged
// while nothing moves) and the measured default mode.
#include "apps/viewer/viewer.h"

namespace paprsek::viewer {

// The scene's fastest mode within the quality bound, measured at the camera now (three rounds
// of two frames each of the trace, id-exact and the grid over it, kModeMargin to beat the
// trace), with the frames in flight the frames will have; the HUD and stdout say what was
// measured.
void Viewer::chooseMode(const Camera& camera, int w, int h) {
    chooseMode_ = false;
    pipeline_->setCamera(camera);
    FrameSetup chosen;
    const ModeChoice c = chooseFastestMode(*pipeline_, frameSetup(w, h), gridSquare_, 3, 2,
                                           framesInFlight(), chosen);
    setup_.frame.primary = chosen.frame.primary;
    subsample_ = chosen.frame.grid.enabled();
    modeSummary_ = c.summary();
    std::printf("view: the fastest mode within %.0f dB of the trace, measured: %s\n",
                kModeMinPsnrDb, modeSummary_.c_str());
}

bool Viewer::refineAtRest() {
    const FrameSetup& setup = pipeline_->setup();
    RestKey key{setup.frame,  setup.tess, camera_.position, camera_.lookAt, camera_.up,
                camera_.fovY, view_,      sceneGeneration_, animate_};
    const bool rest = restKeyValid_ && key == restKey_;
    restKey_ = key;
    restKeyValid_ = true;
    // The shaded view only, of a scene at rest; an animated one never rests.
    if (!rest || refineMax_ == 0 || kViews[view_] != View::Shaded || animate_) {
        refine_.clear();
        return false;
    }
    if (refine_.count() == 0) refine_.reset(setup.frame.width, setup.frame.height);
    if (refine_.count() >= refineMax_) {  // converged: shown again, nothing traced
        idMs_ = traceMs_ = 0.0;
        return true;
    }
    FrameRenderer& renderer = pipeline_->renderer();
    refine_.add(renderer.renderSample(unsigned(refine_.count())).color);
    stats_ = renderer.stats();
    idMs_ = 0.0;
    traceMs_ = stats_.traceMs;
    return true;
}

}  // namespace paprsek::viewer
