// What the single-ray shading (shade.cpp) and the lane shading (shade_lanes.cpp) share, so that
// both make the same key and the same secondary rays bit for bit. Internal to trace/.
#pragma once

#include <cstdint>

#include "geometry/shapes.h"
#include "scene/scene.h"

namespace paprsek {

// Mixes one value into the secondary key (SplitMix64's finaliser over a running sum).
inline std::uint64_t mixKey(std::uint64_t key, std::uint64_t value) {
    std::uint64_t z = key + 0x9e3779b97f4a7c15ull + value;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// The rays a reflecting or transparent surface sends on, as the shading traces them (the one
// place both the single-ray tree and the lanes make them): the mirror ray, and for a transparent
// material the refracted ray (Snell) unless the light is totally reflected, with Schlick's
// Fresnel weight of the reflected part (1 on total internal reflection). The lanes make the
// mirror rays over lanes (mirrorRayLanes, the same operations) and pass them in.
struct SecondaryRays {
    Ray reflected;
    Ray refracted;
    bool refracts = false;
    float fresnel = 1.0f;
};
SecondaryRays secondaryRays(const Ray& ray, const SurfacePoint& sp, bool outside,
                            const Material& mat, float sceneScale, const Ray* mirrorRay = nullptr);

}  // namespace paprsek
