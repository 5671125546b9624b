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
    double submitMs = 0.0;    // queueing the draw and the readback (the caller's time)
    double renderMs = 0.0;    // submitMs and the wait, in collect, until the GPU has finished
    double readbackMs = 0.0;  // the IDs copied out of the read-back buffer
    std::size_t triangles = 0;
};

// Fills an ID buffer for a camera. One virtual call per frame; nothing per pixel.
//
// A pass is submitted, then collected. A source that can run it apart from the caller (a GPU,
// or GL on the CPU with its own threads) only queues it in submit, so that the caller's work
// between the two calls (the trace of the frame before: frames in flight) overlaps it; the
// others do it in submit. One pass is in flight at a time: collect before the next submit.
class IdSource {
  public:
    virtual ~IdSource() = default;
    // Starts the pass of the camera's view of what the plan draws (its source's scene). The
    // plan may change once submit returns.
    virtual void submit(const Camera& camera, const ProxyPlan& plan) = 0;
    // Waits for the pass submitted last and writes its IDs.
    virtual void collect(IdBuffer& out) = 0;
    // Whether the pass runs while the caller works on between submit and collect.
    virtual bool overlaps() const { return false; }
    // submit, then collect.
    void render(const Camera& camera, const ProxyPlan& plan, IdBuffer& out) {
        submit(camera, plan);
        collect(out);
    }
    virtual std::string name() const = 0;
    const IdPassStats& stats() const { return stats_; }

  protected:
    IdPassStats stats_;
};

}  // namespace paprsek
