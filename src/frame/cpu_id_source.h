// The CPU ID source: casts every primary ray through the BVH and keeps the first hit's object.
// It stands in for the GL pass where no GL context can be made, and makes exact IDs for --check.
#pragma once

#include <memory>
#include <vector>

#include "core/thread_pool.h"

#include "frame/id_buffer.h"
#include "trace/tracer.h"

namespace paprsek {

// The closest hit of every primary ray of the tracer's camera (object index + 1, 0 for a miss),
// in packets of Tracer::kPacketSide^2 pixels, a row of packets per task.
void primaryHits(const Tracer& tracer, ThreadPool& pool, std::vector<std::uint32_t>& objects);

class CpuIdSource : public IdSource {
  public:
    explicit CpuIdSource(ThreadPool& pool) : pool_(pool) {}
    void render(const Scene& scene, const Camera& camera, const ProxyPlan& plan,
                IdBuffer& out) override;
    std::string name() const override { return "cpu"; }

  private:
    ThreadPool& pool_;
    // Kept between frames: building a tracer allocates its per-object constants.
    std::unique_ptr<Tracer> tracer_;
    const Scene* tracerScene_ = nullptr;
    std::vector<std::uint32_t> hits_;
};

}  // namespace paprsek
