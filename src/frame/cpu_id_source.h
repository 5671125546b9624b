// The CPU ID source: casts every primary ray through the BVH and keeps the first hit's object.
// It stands in for the GL pass where no GL context can be made, and makes exact IDs for --check.
#pragma once

#include <memory>
#include <vector>

#include "core/thread_pool.h"

#include "frame/id_buffer.h"
#include "trace/tracer.h"

namespace paprsek {

// The closest hit of every primary ray of the tracer's camera (kNoObject for a miss), in packets
// of Tracer::kPacketSide^2 pixels, a row of packets per task.
void primaryHits(const Tracer& tracer, ThreadPool& pool, std::vector<ObjectId>& objects);

class CpuIdSource : public IdSource {
  public:
    // The plan is not needed: every primary ray is traced against the scene.
    CpuIdSource(const Scene& scene, ThreadPool& pool) : scene_(scene), pool_(pool) {}
    // The rays are traced in submit, on the pool the trace uses too.
    void submit(const Camera& camera, const ProxyPlan& plan) override;
    void collect(IdBuffer& out) override;
    std::string name() const override { return "cpu"; }

  private:
    const Scene& scene_;
    ThreadPool& pool_;
    // Kept between frames: building a tracer allocates its per-object constants.
    std::unique_ptr<Tracer> tracer_;
    std::vector<ObjectId> hits_;
    int width_ = 0, height_ = 0;
};

}  // namespace paprsek
