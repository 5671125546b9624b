// Tracer's shadow rays: one at a time (shadow cache, occluder lists, BVH) and as packets over
// SIMD lanes.
#include "trace/tracer.h"

namespace paprsek {

bool Tracer::occluded(const Ray& ray, float maxT, int light, State& st,
                      std::uint32_t object) const {
    Interval iv{0.0f, maxT};
    if (queries_) return queries_->occluded(ray, iv, st.counter);
    if (!options_.anyHitShadows) {
        Hit h;
        std::uint32_t obj;
        return closestHit(ray, iv, h, obj, st.counter);
    }
    ObjectId cached = kNoObject;
    if (options_.shadowCache && light >= 0) {
        cached = st.shadowCache[size_t(light)];
        if (cached != kNoObject &&
            paprsek::occluded(scene_.objects[indexFromObjectId(cached)].prim, ray, iv, st.counter))
            return true;
    }
    ObjectId blocker = kNoObject;
    auto test = [&](ObjectIndex obj) {
        if (objectIdFromIndex(obj) == cached) return false;
        if (paprsek::occluded(scene_.objects[obj].prim, ray, iv, st.counter)) {
            blocker = objectIdFromIndex(obj);
            return true;
        }
        return false;
    };
    bool found = false;
    for (std::uint32_t p : scene_.planes)
        if (test(p)) {
            found = true;
            break;
        }
    const std::uint32_t *listed = nullptr, *listEnd = nullptr;
    if (!found && light >= 0 && object != kNoObjectIndex &&
        lists_.find(std::size_t(light), object, listed, listEnd)) {
        for (; listed != listEnd; ++listed)
            if (test(*listed)) {
                found = true;
                break;
            }
    } else if (!found) {
        if (options_.useBvh) {
            scene_.bvh.traverse(ray, iv, [&](std::uint32_t k, Interval&) {
                found = test(scene_.bounded[k]);
                return found;
            });
        } else {
            for (std::uint32_t b : scene_.bounded)
                if (test(b)) {
                    found = true;
                    break;
                }
        }
    }
    if (found && options_.shadowCache && light >= 0) st.shadowCache[size_t(light)] = blocker;
    return found;
}

std::uint32_t Tracer::occludedLanes(const ShadowPacket& packet, std::size_t light,
                                    const std::uint32_t objects[], TestCounter& counter,
                                    std::uint64_t aside) const {
    if (queries_) return queries_->occludedLanes(packet, packet.active, counter);
    if (lists_.kept() == 0)
        return occludedPacket(shadowScene_, packet, packet.active, aside, counter);
    std::uint32_t done = 0, traverse = 0;
    for (std::uint32_t left = packet.active; left;) {
        const std::uint32_t object = objects[__builtin_ctz(left)];
        std::uint32_t same = 0;  // branch-free over all lanes: the compiler's vector compare
        for (int k = 0; k < kShadowLanes; ++k) same |= std::uint32_t(objects[k] == object) << k;
        same &= left;
        left &= ~same;
        const std::uint32_t *begin, *end;
        if (lists_.find(light, object, begin, end))
            done |= occludedListed(shadowScene_, packet, same, begin, std::uint32_t(end - begin),
                                   aside, counter);
        else
            traverse |= same;
    }
    if (traverse) done |= occludedPacket(shadowScene_, packet, traverse, aside, counter);
    return done;
}

}  // namespace paprsek
