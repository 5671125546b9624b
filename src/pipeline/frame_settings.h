// FrameSettings: everything that configures a frame, as the command line spells it, bound to a
// subcommand in one place (bindFrameSettings) and validated in one place (resolve). Every
// subcommand that renders (render, view, sweep, bench) binds the whole set, so an option added
// here reaches all of them; each error names the subcommand and then says the same words
// whichever subcommand took the option.
#pragma once

#include <cstdint>
#include <string>

#include "frame/frame_renderer.h"
#include "frame/proxy_plan.h"

namespace CLI {
class App;
}

namespace paprsek {

// The command-line form. A subcommand may change a default before binding (the viewer
// subsamples unless told otherwise; the bench measures at 640x480).
// The commands' primary mode where --primary is not given: auto, the fastest mode that is exact
// (autoPrimaryMode). The viewer measures its own (pipeline/mode_choice.h).
inline constexpr const char* kCommandPrimaryMode = "auto";

// What --primary auto stands for: the fastest exact primary mode, trace or id-exact, by the rule
// measured in docs/performance.md ("--primary auto"). Without a grid, the trace: id-exact's CPU
// side alone (one object's test a pixel, the proof's neighbours, the re-traced pixels) took
// 8% to 2.3x longer than the whole trace on every scene measured but the million-triangle
// terrain, where it was 2% shorter, so even a GPU's free ID pass would not make it faster by
// more than the noise. With a grid whose uniformity test reads the ID buffer, id-exact: the
// buffer is drawn either way, the frame costs the same, and the test then knows which buffered
// IDs are proven (50.0 dB against the trace's 47.5 on scene 1).
PrimaryMode autoPrimaryMode(const FrameOptions& frame);
// Why, in a few words, for -v and the viewer's HUD.
inline constexpr const char* kAutoPrimaryReason =
    "auto: the fastest exact mode, as measured in docs/performance.md";

struct FrameSettings {
    std::string size;  // WIDTHxHEIGHT; empty: the scene's
    unsigned threads = 0;
    int depth = -1;
    float minWeight = TraceOptions{}.minWeight;
    bool noPrecompute = false, noCameraSpace = false, noAnyHit = false, noShadowCache = false;
    bool noPrimaryPackets = false;
    bool noBvh = false, noTextures = false, noShadowPackets = false, noOccluderLists = false;
    std::string simd = "auto";
    std::string primary = kCommandPrimaryMode;
    std::string gl = "auto";
    std::string tess = "impostor";  // or auto (per-object levels from tessError), N, uv:SxT
    float tessError = 1.0f;
    std::string proxy = "inscribed";
    std::string subsample;  // empty or "off": no subsampling
    int minSquare = 0;      // 0: kDefaultMinSquare, or the square size if smaller
    std::string gridTest = "ids";
    std::string fill = "auto";
    int pixelSize = 1;
    int spp = 1;
    bool adaptiveSpp = false;
    std::string framesInFlight = "auto";
    bool embree = false;
    std::string shaderDir;
    // The camera: --camera takes the JSON the viewer's C key prints (the whole camera but its
    // resolution); --eye, --look-at, --up, --fov then change one part each.
    std::string camera, eye, lookAt, up;
    float fov = 0.0f;  // 0: the scene's
};

// What the command line changes of a scene's camera.
struct CameraEdit {
    bool replace = false;  // --camera: `whole` replaces the scene's camera (resolution kept)
    CameraDesc whole;
    bool eye = false, lookAt = false, up = false;
    Vec3 eyeAt{0.0f}, lookAtPoint{0.0f}, upDir{0.0f};
    float fov = 0.0f;    // 0: unchanged
    bool frame = false;  // --camera auto: framed from the scene's bounds, before the rest
    bool any() const { return replace || frame || eye || lookAt || up || fov > 0.0f; }
};

enum class FramesInFlight : std::uint8_t { Auto, On, Off };

// The resolved form: what the frame pipeline runs.
struct FrameSetup {
    FrameOptions frame;
    TessOptions tess;
    std::string gl = "auto";   // auto, egl, osmesa (GlBackend's names)
    bool fillAuto = true;      // the grid's fill is gl on a GPU's context, else cpu
    bool primaryAuto = false;  // --primary auto chose frame.primary (autoPrimaryMode)
    bool embree = false;       // closest hits and shadow rays through the Embree peer
    // Of a run of frames, each queues the next one's ID pass before its own trace
    // (FramePipeline::render(next)); off: each frame draws its own; auto: the subcommand decides
    // where it pays (render --frames: always; view: on a GPU, docs/performance.md).
    FramesInFlight framesInFlight = FramesInFlight::Auto;
    std::string shaderDir;
    CameraEdit camera;
    std::string simd = "auto";  // the lane kernels' target (lanes/simd.h), checked by resolve
};

// The scene's camera as the command line changes it; throws Error("<command>: ...") when the
// result is not a camera (the eye on the look-at point, up along the view).
// `bounds` are the scene's, for --camera auto; `origin` its SceneDesc::origin, which --eye and
// --look-at (the file's coordinates) are taken less.
void applyCamera(const CameraEdit& edit, CameraDesc& camera, const std::string& command,
                 const Aabb& bounds, const glm::dvec3& origin);

// Adds every frame option to `cmd`, writing into `settings` (which must outlive the parse).
void bindFrameSettings(CLI::App& cmd, FrameSettings& settings);

// Checks and resolves the settings for a scene whose own image size is sceneWidth x
// sceneHeight. Throws Error("<command>: ...").
FrameSetup resolve(const FrameSettings& settings, const std::string& command, int sceneWidth,
                   int sceneHeight);

// "640x480" into w and h. Refuses sizes whose frame buffers could not be allocated, saying how
// much they would need. Throws Error("--size ...").
void parseSize(const std::string& text, int& width, int& height);

// The settings' tessellation option ("impostor", "auto", "N", "uv:SxT") as TessOptions.
TessOptions parseTess(const std::string& tess, float errorPx, ProxyFit fit);
// The tessellation as the summaries and the viewer's display name it.
std::string tessName(const TessOptions& tess);

}  // namespace paprsek
