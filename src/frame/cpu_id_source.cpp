#include "frame/cpu_id_source.h"
#include "core/clock.h"

#include <algorithm>
#include <chrono>

namespace paprsek {

void primaryHits(const Tracer& tracer, ThreadPool& pool, std::vector<ObjectId>& objects) {
    const int w = tracer.camera().width, h = tracer.camera().height;
    const int side = Tracer::kPacketSide;
    objects.assign(size_t(w) * size_t(h), kNoObject);
    // A row of 16x16 tiles a task, their whole packets walked together, the rest one by one.
    const int tileSide = 4 * side;
    pool.run(size_t((h + tileSide - 1) / tileSide), [&](std::size_t row, unsigned) {
        TestCounter counter;
        Tracer::PrimaryTile tile;
        PrimaryClosest packet;
        const int ty = int(row) * tileSide;
        for (int tx = 0; tx < w; tx += tileSide) {
            std::uint32_t tiled = tracer.wholeTilePackets(tx, ty, w, h);
            if (tiled && !tracer.closestHitsPrimaryTile(tx, ty, tiled, tile, counter)) tiled = 0;
            for (int p = 0; p < kTilePackets; ++p) {
                const int x0 = tx + side * (p % 4), y0 = ty + side * (p / 4);
                if (x0 >= w || y0 >= h) continue;
                const ObjectId* hit = packet.objects;
                if (tiled >> p & 1u) {
                    hit = tile.hits[p].objects;
                } else {
                    tracer.closestHitsPrimaryPacket(x0, y0, packet, counter);
                }
                for (int k = 0; k < side * side; ++k) {
                    const int x = x0 + k % side, y = y0 + k / side;
                    if (x < w && y < h) objects[size_t(y) * size_t(w) + size_t(x)] = hit[k];
                }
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
    stats_.submitMs = stats_.renderMs = msSince(start);
}

void CpuIdSource::collect(IdBuffer& out) {
    out.width = width_;
    out.height = height_;
    out.ids.assign(hits_.begin(), hits_.end());
}

}  // namespace paprsek
