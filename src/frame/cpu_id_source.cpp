#include "frame/cpu_id_source.h"

#include <algorithm>
#include <chrono>

namespace paprsek {

void primaryHits(const Tracer& tracer, ThreadPool& pool, std::vector<ObjectId>& objects) {
    const int w = tracer.camera().width, h = tracer.camera().height;
    const int side = Tracer::kPacketSide;
    objects.assign(size_t(w) * size_t(h), kNoObject);
    pool.run(size_t((h + side - 1) / side), [&](std::size_t row, unsigned) {
        TestCounter counter;
        ObjectId packet[Tracer::kPacketSide * Tracer::kPacketSide];
        float t[Tracer::kPacketSide * Tracer::kPacketSide];
        const int y0 = int(row) * side;
        for (int x0 = 0; x0 < w; x0 += side) {
            tracer.closestHitsPrimaryPacket(x0, y0, packet, t, counter);
            for (int k = 0; k < side * side; ++k) {
                const int x = x0 + k % side, y = y0 + k / side;
                if (x < w && y < h) objects[size_t(y) * size_t(w) + size_t(x)] = packet[k];
            }
        }
    });
}

void CpuIdSource::submit(const Camera& camera, const ProxyPlan&) {
    auto start = std::chrono::steady_clock::now();
    if (!tracer_) tracer_ = std::make_unique<Tracer>(scene_, TraceOptions{});
    Tracer& tracer = *tracer_;
    tracer.setCamera(camera);
    primaryHits(tracer, pool_, hits_);
    width_ = camera.width;
    height_ = camera.height;
    stats_ = IdPassStats{};
    stats_.submitMs = stats_.renderMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void CpuIdSource::collect(IdBuffer& out) {
    out.width = width_;
    out.height = height_;
    out.ids.assign(hits_.begin(), hits_.end());
}

}  // namespace paprsek
