// Helpers of the render and GL tests: exact first-hit IDs and grid options for a scene.
#pragma once

#include <gtest/gtest.h>

#include "frame/cpu_id_source.h"
#include "frame/frame_renderer.h"

namespace paprsek::test {

// No NaN or infinity in a rendered image: the number of non-finite pixels (0 expected).
inline size_t nonFinitePixels(const Image& image) {
    size_t n = 0;
    for (const Rgb& c : image.pixels()) n += !finiteRgb(c);
    return n;
}

// A rendered frame, checked for non-finite pixels on its way (a test failure, not an exit).
inline const FrameBuffers& finite(const FrameBuffers& frame) {
    EXPECT_EQ(nonFinitePixels(frame.color), 0u) << "a rendered frame has NaN or infinite pixels";
    return frame;
}

// The exact first-hit object of every pixel (the CPU ID source).
inline IdBuffer exactIds(const Scene& scene, const Camera& cam) {
    ThreadPool pool(2);
    CpuIdSource cpu(scene, pool);
    IdBuffer ids;
    ProxyPlan unused;
    cpu.render(cam, unused, ids);
    return ids;
}

// Frame options at the scene's size with an adaptive grid (square 0: none).
inline FrameOptions gridOptions(const Scene& scene, int square, int minSquare, GridFill fill,
                                bool idTest = true) {
    FrameOptions opt;
    opt.width = scene.cameraDesc.width;
    opt.height = scene.cameraDesc.height;
    opt.grid.square = square;
    opt.grid.minSquare = minSquare;
    opt.grid.fill = fill;
    opt.grid.idTest = idTest;
    return opt;
}

}  // namespace paprsek::test
