// The adaptive grid's interpolating fill over SIMD lanes (FrameRenderer::fillInterpolated): for
// kFillLanes pixels of one square, the terms of SquareRamp::at (base + u dx + v dy on the pixel's
// triangle), the texture coordinates divided out of their q terms, and after the texels the
// colour tex * mod + reflTex * reflMod + add. Lane for lane gridColor's operations in its order,
// with no fused multiply-add: the same bits as the scalar fill at every target
// (tests/render/test_lanes.cpp).
#pragma once

#include <cstdint>

namespace paprsek {

constexpr int kFillLanes = 16;
constexpr int kFillTerms = 15;  // adaptive_grid.h's kGridTerms

struct alignas(64) FillLanes {
    // In: the two triangles' terms (0: the upper-right one, 1: the lower-left one): each term's
    // value at corner A and its change per pixel along x and y.
    float base[2][kFillTerms], dx[2][kFillTerms], dy[2][kFillTerms];
    // Per lane: the pixel's offset from corner A, and -1 where it lies on the upper triangle
    // (fillPixelLanes also gives the pixel's column and row in the square).
    float u[kFillLanes], v[kFillLanes];
    std::int32_t upper[kFillLanes];
    std::int32_t column[kFillLanes], row[kFillLanes];
    // Out of fillTermLanes: mod, add, reflMod (3 each; terms 0-8) and the two texture
    // coordinates (uv[unit][0 or 1]); bit k of valid[unit] where lane k's q is positive.
    float mod[3][kFillLanes], add[3][kFillLanes], reflMod[3][kFillLanes];
    float uv[2][2][kFillLanes];
    std::uint32_t valid[2] = {0, 0};
    // In to fillColourLanes: the texels (white where none), then out: the colour.
    float texel[2][3][kFillLanes];
    float colour[3][kFillLanes];
};

// The lanes of the square's pixels first, first + 1, ... in row-major order (`width` x
// `height` pixels, corner A at its top left; lanes at and past `count` repeat pixel count - 1):
// column, row, u and v (their floats), and upper as SquareRamp::upper says it.
void fillPixelLanes(FillLanes& f, int first, int count, int width, int height);
// Every lane: the terms, the divided texture coordinates (0 where q is not positive) and valid.
void fillTermLanes(FillLanes& f);
// Every lane: colour = texel[0] * mod + texel[1] * reflMod + add.
void fillColourLanes(FillLanes& f);

}  // namespace paprsek
