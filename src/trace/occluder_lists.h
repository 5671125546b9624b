// The shadow volume of thesis section 3.1.5.2: per light and bounded object, the bounded objects
// that can lie between the light and some point of the object, so that a shadow ray from that
// object tests only those (and the planes) instead of walking the BVH.
//
// The volume is the cone from the light tangent to the object's bounding sphere, cut off behind
// the sphere; an object belongs to the list when its bounding sphere meets that cone. Both
// spheres are widened by a margin that covers the shadow ray's offset origin and the rounding of
// its points, so every object whose occlusion test could succeed for such a ray is on the list:
// occlusion through a list is occlusion through the BVH, ray for ray (the tests are the same
// functions; only which objects are asked differs).
//
// Lists longer than a limit are not kept (a floor under the whole scene sees everything): the
// BVH answers for those objects, and for planes and objects whose sphere holds the light. Nor
// are any built past kMostObjects bounded objects: the build walks the tree once per object and
// light (2 us an object on one core at 10,000 spheres, 8 us at 100,000, where 0.8 s of setup
// would buy 15% of a frame: docs/performance.md).
#pragma once

#include <cstdint>
#include <vector>

namespace paprsek {

struct Scene;

class OccluderLists {
  public:
    static constexpr std::uint32_t kMostOccluders = 24;
    static constexpr std::size_t kMostObjects = 1u << 15;

    OccluderLists() = default;
    // Builds every light's lists for the scene's objects, on one thread a core.
    explicit OccluderLists(const Scene& scene, std::uint32_t most = kMostOccluders);

    // The occluders of `object` (an index into Scene::objects) toward light `light`: object
    // indices [begin, end), in the BVH's leaf order; false where the object has no list.
    bool find(std::size_t light, std::uint32_t object, const std::uint32_t*& begin,
              const std::uint32_t*& end) const {
        const std::size_t slot = light * objects_ + object;
        if (slot >= kept_.size() || !kept_[slot]) return false;
        begin = items_.data() + first_[slot];
        end = items_.data() + first_[slot + 1];
        return true;
    }
    // How many lists were kept, how many entries they hold, and the build's time.
    std::size_t kept() const { return keptCount_; }
    std::size_t entries() const { return items_.size(); }
    double buildMs() const { return buildMs_; }

  private:
    std::size_t objects_ = 0;
    std::vector<std::uint32_t> first_;  // per light * objects + object, and one past the end
    std::vector<std::uint8_t> kept_;    // per slot: 1 where the list was kept
    std::vector<std::uint32_t> items_;
    std::size_t keptCount_ = 0;
    double buildMs_ = 0.0;
};

}  // namespace paprsek
