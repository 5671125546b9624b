#include "frame/frame_renderer.h"

#include <chrono>

namespace paprsek {

FrameRenderer::FrameRenderer(std::shared_ptr<const Scene> scene, const FrameOptions& options)
    : scene_(std::move(scene)),
      options_(options),
      tracer_(*scene_, options.trace),
      pool_(options.threads) {
    tracer_.setCamera(scene_->camera(options.width, options.height));
    for (unsigned i = 0; i < pool_.size(); ++i) states_.push_back(tracer_.makeState());
    size_t n = size_t(options.width) * size_t(options.height);
    buffers_.color = Image(options.width, options.height);
    buffers_.ids.assign(n, kNoObject);
    buffers_.normals.assign(n, Vec3(0.0f));
    buffers_.depth.assign(n, kInfinity);
    buffers_.cost.assign(n, 0u);
}

void FrameRenderer::traceTile(std::size_t tile, Tracer::State& st) {
    const int ts = options_.tileSize;
    const int tilesX = (options_.width + ts - 1) / ts;
    const int x0 = int(tile % size_t(tilesX)) * ts, y0 = int(tile / size_t(tilesX)) * ts;
    const int x1 = std::min(x0 + ts, options_.width), y1 = std::min(y0 + ts, options_.height);
    st.beginTile();
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            PixelSample s = tracer_.tracePixel(x, y, st);
            size_t i = size_t(y) * size_t(options_.width) + size_t(x);
            buffers_.color.pixels()[i] = s.color;
            buffers_.ids[i] = s.id;
            buffers_.normals[i] = s.normal;
            buffers_.depth[i] = s.depth;
            buffers_.cost[i] = s.tests;
        }
}

const FrameBuffers& FrameRenderer::render() {
    auto start = std::chrono::steady_clock::now();
    for (Tracer::State& st : states_) st.stats = RayStats{}, st.counter = TestCounter{};
    const int ts = options_.tileSize;
    size_t tiles = size_t((options_.width + ts - 1) / ts) * size_t((options_.height + ts - 1) / ts);
    pool_.run(tiles, [&](std::size_t tile, unsigned worker) { traceTile(tile, states_[worker]); });
    stats_ = FrameStats{options_.width, options_.height, pool_.size(), 0.0, RayStats{}};
    for (Tracer::State& st : states_) {
        st.stats.tests = st.counter.tests;
        stats_.rays += st.stats;
    }
    stats_.traceMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return buffers_;
}

}  // namespace paprsek
