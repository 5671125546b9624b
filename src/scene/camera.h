// The camera: one source for the primary rays of the CPU tracer and, later, the GL matrices of
// the ID pass, so both see the same pixels. Pixel (x, y) has its centre at (x + 0.5, y + 0.5);
// y grows downwards, as in the output image.
#pragma once

#include "scene/scene_desc.h"

namespace paprsek {

struct Camera {
    Vec3 position{0.0f};
    Vec3 forward{0.0f, 0.0f, 1.0f};  // unit, world
    Vec3 right{-1.0f, 0.0f, 0.0f};   // unit, world
    Vec3 up{0.0f, 1.0f, 0.0f};       // unit, world
    float tanHalfFovY = 0.41421356f;
    int width = 640;
    int height = 480;

    static Camera fromDesc(const CameraDesc& d, int width, int height);
    bool operator==(const Camera&) const = default;

    // Unnormalised direction through image point (px, py) in pixels.
    Vec3 rayDirection(float px, float py) const {
        float aspect = float(width) / float(height);
        float sx = (2.0f * px / float(width) - 1.0f) * tanHalfFovY * aspect;
        float sy = (1.0f - 2.0f * py / float(height)) * tanHalfFovY;
        return forward + sx * right + sy * up;
    }
    Ray primaryRay(int x, int y) const { return rayThrough(float(x) + 0.5f, float(y) + 0.5f); }
    // The ray through image point (px, py) in pixels (a sample of an anti-aliased pixel).
    Ray rayThrough(float px, float py) const {
        return Ray{position, glm::normalize(rayDirection(px, py))};
    }
};

}  // namespace paprsek
