// The object-ID buffer: one ObjectId per pixel, row 0 at the top (the GL pass flips its
// bottom-up rows once, when it reads them back), and the sources that fill it.
#pragma once

#include <string>
#include <vector>

#include "core/object_id.h"
#include "frame/proxy_plan.h"

namespace paprsek {

struct IdBuffer {
    int width = 0, height = 0;
    std::vector<ObjectId> ids;
    void resize(int w, int h) {
        width = w;
        height = h;
        ids.assign(size_t(w) * size_t(h), kNoObject);
    }
    ObjectId at(int x, int y) const { return ids[size_t(y) * size_t(width) + size_t(x)]; }
};

// Timings of one ID pass.
struct IdPassStats {
    double renderMs = 0.0;    // draw, until the GPU has finished
    double readbackMs = 0.0;  // glReadPixels
    std::size_t triangles = 0;
};

// Fills an ID buffer for a camera. One virtual call per frame; nothing per pixel.
class IdSource {
  public:
    virtual ~IdSource() = default;
    // The IDs the camera sees of what the plan draws (its source's scene).
    virtual void render(const Camera& camera, const ProxyPlan& plan, IdBuffer& out) = 0;
    virtual std::string name() const = 0;
    const IdPassStats& stats() const { return stats_; }

  protected:
    IdPassStats stats_;
};

}  // namespace paprsek
