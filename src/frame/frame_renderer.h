// FrameRenderer: one frame of the CPU pipeline. The image is cut into tiles that a thread pool
// traces; every pixel is independent and each tile starts with a fresh shadow cache, so the
// output is the same at any thread count.
#pragma once

#include <memory>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"
#include "trace/tracer.h"

namespace paprsek {

struct FrameOptions {
    int width = 640;
    int height = 480;
    unsigned threads = 0;  // 0: all cores
    int tileSize = 16;
    TraceOptions trace;
};

// Everything a frame produces: the colour image and the per-pixel data of the debug views.
// Row 0 is the top row.
struct FrameBuffers {
    Image color;
    std::vector<ObjectId> ids;
    std::vector<Vec3> normals;
    std::vector<float> depth;
    std::vector<std::uint32_t> cost;
};

struct FrameStats {
    int width = 0, height = 0;
    unsigned threads = 0;
    double traceMs = 0.0;
    RayStats rays;
};

class FrameRenderer {
  public:
    FrameRenderer(std::shared_ptr<const Scene> scene, const FrameOptions& options);

    // Renders with the scene's camera (or the last one set).
    const FrameBuffers& render();
    void setCamera(const Camera& camera) { tracer_.setCamera(camera); }
    const FrameBuffers& buffers() const { return buffers_; }
    const FrameStats& stats() const { return stats_; }
    const Tracer& tracer() const { return tracer_; }
    unsigned threads() const { return pool_.size(); }

  private:
    void traceTile(std::size_t tile, Tracer::State& st);

    std::shared_ptr<const Scene> scene_;
    FrameOptions options_;
    Tracer tracer_;
    ThreadPool pool_;
    std::vector<Tracer::State> states_;  // one per worker, allocated once
    FrameBuffers buffers_;
    FrameStats stats_;
};

}  // namespace paprsek
