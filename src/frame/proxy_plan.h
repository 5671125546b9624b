// Which proxy each object gets in the ID pass, and how far each proxy's silhouette can lie from
// the true one on screen. The GL pass draws the plan; the hybrid tracer derives from the same
// plan where a buffered ID can be wrong. No GL here.
#pragma once

#include <vector>

#include "core/thread_pool.h"
#include "geometry/mesh.h"
#include "geometry/tessellate.h"
#include "scene/scene.h"

namespace paprsek {

// Inscribed proxies have their vertices on the surface (the thesis's choice) and lie inside the
// object; circumscribed ones contain it.
enum class ProxyFit : std::uint8_t { Inscribed, Circumscribed };

struct TessOptions {
    SphereTessellation sphere;  // the global level
    float errorPx = 0.0f;       // > 0: per object, the coarsest icosphere within this error
    ProxyFit fit = ProxyFit::Inscribed;
    // Spheres as impostors: a quad whose fragments intersect the true sphere and write its depth
    // (no tessellation error; spheres under a transform, or around the camera, stay meshes).
    bool impostors = false;
    bool operator==(const TessOptions&) const = default;
};

struct ProxyPart {
    enum class Kind : std::uint8_t { Sphere, Cube, Plane, Mesh, Impostor };
    Kind kind = Kind::Sphere;
    SphereTessellation tess;         // spheres
    const MeshData* mesh = nullptr;  // meshes (world space)
    Mat4 worldFromProxy{1.0f};       // impostors: column 3 the centre, [0][0] the radius
    ObjectId id = kNoObject;
};

// A screen rectangle [x0, x1) x [y0, y1) in pixels.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct ProxyPlan {
    std::vector<ProxyPart> parts;
    std::vector<float> errorPx;  // per object: how far its proxy's silhouette may fall short
    float maxErrorPx = 0.0f;     // over all objects: the re-trace band's width
    // Screen rectangles traced whatever the buffer says: of objects too small to trust, and of
    // BVH subtrees whose objects are all that small (planThroughBvh).
    std::vector<PixelRect> tracedRects;
    std::vector<std::uint8_t> undrawn;  // per object: off the screen (or small), so not drawn
    // Scratch of the planning, per chunk of objects (kept for the next frame's plan).
    std::vector<float> chunkMaxError;
    std::vector<std::uint8_t> chunkTooNear;
    std::vector<std::vector<PixelRect>> chunkSmall;
    std::vector<PixelRect> rects;      // per object: its box on the screen (x1 < x0: none)
    std::vector<std::uint32_t> drawn;  // the BVH walk's objects to draw (kept for the next plan)
    std::size_t triangles = 0;
    // id-exact's plan of a large scene walks the BVH: the nodes it visited (0: every object was
    // planned).
    std::size_t walkedNodes = 0;
    float nearPlane = 1e-3f;  // of the GL projection; nothing is nearer (else all is re-traced)
};

// Objects wholly off the screen are never drawn. With `smallTraced` (id-exact, which traces
// every pixel of a small object's rectangle whatever the buffer says) small objects are not drawn
// either: the pass then costs what is seen, not what the scene holds.
// With `smallTraced` and thousands of bounded objects the plan walks the BVH instead: a subtree
// off the screen is not drawn, and one that covers a few dozen pixels or fewer is traced over its
// screen rectangle instead of drawn, so the plan and the pass cost what is on the screen.
// With a pool the objects are visited on its threads; the plan is the same.
void planProxies(const Scene& scene, const Camera& camera, const TessOptions& options,
                 ProxyPlan& plan, bool smallTraced = false, ThreadPool* pool = nullptr);

}  // namespace paprsek
