#include "frame/cpu_id_source.h"

#include <chrono>

namespace paprsek {

void CpuIdSource::render(const Scene& scene, const Camera& camera, const ProxyPlan&,
                         IdBuffer& out) {
    auto start = std::chrono::steady_clock::now();
    out.resize(camera.width, camera.height);
    if (!tracer_ || tracerScene_ != &scene) {
        tracer_ = std::make_unique<Tracer>(scene, TraceOptions{});
        tracerScene_ = &scene;
    }
    Tracer& tracer = *tracer_;
    tracer.setCamera(camera);
    pool_.run(size_t(camera.height), [&](std::size_t row, unsigned) {
        TestCounter counter;
        int y = int(row);
        for (int x = 0; x < camera.width; ++x) {
            Hit hit;
            std::uint32_t object = 0;
            out.ids[size_t(y) * size_t(camera.width) + size_t(x)] =
                tracer.closestHitPrimary(camera.primaryRay(x, y), hit, object, counter)
                    ? scene.objects[object].id
                    : kNoObject;
        }
    });
    stats_ = IdPassStats{};
    stats_.renderMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace paprsek
