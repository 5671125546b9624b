// Adaptive subsampling (thesis section 3.2.1): rays go only to the corners of an image grid; a
// square whose four corner keys agree (object, combined light key, secondary key) is filled
// cheaply, one whose keys differ is split at its edge midpoints and centre, down to a minimum
// size, where it is traced pixel by pixel.
//
// The pieces here are the grid's pure logic (no tracer, no GL): options, the corner samples and
// their keys, the subdivision, and the interpolation that both the CPU fill and the GL
// presenter use, so that the two fills agree to float rounding (docs/architecture.md).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/object_id.h"
#include "trace/tracer.h"

namespace paprsek {

// Who fills a uniform square: `exact` traces every pixel against the square's object only and
// only towards the lights its key says reach it; `cpu` and `gl` interpolate the corner terms
// (Gouraud over two triangles, textures read at interpolated uv) on the CPU or through OpenGL.
enum class GridFill : std::uint8_t { Exact, Cpu, Gl };
GridFill parseGridFill(const std::string& name);
const char* gridFillName(GridFill fill);

struct GridOptions {
    int square = 0;      // top-level square size in pixels (a power of two); 0: no subsampling
    int minSquare = 1;   // subdivision stops at this size (a power of two, <= square)
    bool idTest = true;  // uniform also needs every ID-buffer pixel inside to name the object
    GridFill fill = GridFill::Exact;
    bool enabled() const { return square > 0; }
    bool operator==(const GridOptions&) const = default;
};

// The top-level square size of a grid spec: "80x60" (squares across and down; both must give
// the same power-of-two size for the image) or "8" (pixels). Throws Error otherwise.
int parseGridSquare(const std::string& spec, int width, int height);
// Checks a minimum square size against the square size; throws Error when it cannot be used.
void checkMinSquare(int minSquare, int square);

// One corner ray: the pixel it produced and its split (terms and keys).
struct GridSample {
    PixelSample pixel;
    ShadeSplit split;
};

// The thesis's uniformity test on keys: one integer per kind of information.
inline bool sameKey(const GridSample& a, const GridSample& b) {
    return a.pixel.id == b.pixel.id && a.split.lights == b.split.lights &&
           a.split.secondary == b.split.secondary;
}

// Interpolated squares need corner normals within about 37 degrees of each other.
constexpr float kGridCrease = 0.8f;

enum class SquareFill : std::uint8_t { Exact = 0, Interpolated = 1, Traced = 2 };
constexpr int kSquareFills = 3;
const char* squareFillName(SquareFill fill);

struct GridSquare {
    int x = 0, y = 0, size = 0;  // pixels [x, min(x+size, W)) x [y, min(y+size, H))
    SquareFill fill = SquareFill::Traced;
};

struct GridStats {
    std::uint64_t samples = 0;                 // corner rays (each lattice point once)
    std::uint64_t squares[kSquareFills] = {};  // leaf squares by fill
    std::uint64_t pixels[kSquareFills] = {};   // pixels by the fill of their square
    std::uint64_t splits = 0;                  // squares divided into four
    GridStats& operator+=(const GridStats& o) {
        samples += o.samples;
        splits += o.splits;
        for (int i = 0; i < kSquareFills; ++i) {
            squares[i] += o.squares[i];
            pixels[i] += o.pixels[i];
        }
        return *this;
    }
};

// The grid's recursion over one square. corner(x, y) returns the sample at an (unclamped)
// lattice point; uniform(square, corners) decides; leaf(square, uniform) fills; split(square)
// is told of each division. Corners at x >= w or y >= h are sampled at the last column or row.
template <class Corner, class Uniform, class Leaf, class Split>
void subdivideSquare(int x, int y, int size, int minSize, int w, int h, Corner&& corner,
                     Uniform&& uniform, Leaf&& leaf, Split&& split) {
    if (x >= w || y >= h) return;
    const GridSample* c[4] = {&corner(x, y), &corner(x + size, y), &corner(x, y + size),
                              &corner(x + size, y + size)};
    GridSquare sq{x, y, size, SquareFill::Traced};
    if (uniform(sq, c)) {
        leaf(sq, true, c);
        return;
    }
    if (size <= minSize) {
        leaf(sq, false, c);
        return;
    }
    split(sq);
    const int half = size / 2;
    subdivideSquare(x, y, half, minSize, w, h, corner, uniform, leaf, split);
    subdivideSquare(x + half, y, half, minSize, w, h, corner, uniform, leaf, split);
    subdivideSquare(x, y + half, half, minSize, w, h, corner, uniform, leaf, split);
    subdivideSquare(x + half, y + half, half, minSize, w, h, corner, uniform, leaf, split);
}

// The interpolated terms of a pixel: mod, add, reflMod (3 each), then u*q, v*q, q and the same
// for the reflection (perspective-correct texture coordinates: uv = (u*q, v*q) / q).
constexpr int kGridTerms = 15;
using GridTerms = std::array<float, kGridTerms>;
GridTerms termsOf(const ShadeSplit& split);

// The linear functions over a square's two triangles. The square's pixel rectangle is split
// along its diagonal from the top-left to the bottom-right pixel edge (the two triangles GL
// draws); over the upper-right triangle the terms are the plane through corners A (top left),
// B (top right) and D (bottom right), over the lower-left one the plane through A, C and D,
// with the corners at their pixel centres. Evaluating these planes is the CPU fill; evaluating
// them at the rectangle's vertices gives the GL quad, whose interpolation then matches.
class SquareRamp {
  public:
    SquareRamp(const GridSquare& sq, const GridSample* const corners[4], int width, int height);
    // Terms at pixel (px, py) of the square.
    GridTerms at(int px, int py) const;
    // Terms at a window position (pixel edges; pixel centres are at +0.5) on a triangle.
    GridTerms atWindow(float wx, float wy, bool upper) const;
    bool upper(int px, int py) const;
    int xs, ys, xe, ye;  // the pixel rectangle [xs, xe) x [ys, ye)

  private:
    struct Linear {
        GridTerms base, dx, dy;  // value at corner A, and per pixel along x and y
    };
    GridTerms eval(const Linear& l, float px, float py) const;
    int x0_, y0_;  // corner A's pixel
    Linear upper_, lower_;
};

// The interpolated colour: texel(texture, uv) * mod + texel(reflTexture, reflUv) * reflMod + add,
// with uv and reflUv divided out of their q terms.
Rgb gridColor(const Scene& scene, const GridTerms& t, int texture, int reflTexture);

// Squares for GL: two triangles each, vertices in window pixels (y down) with their terms,
// grouped by the pair of textures they read (one draw per pair).
struct GridVertex {
    float x, y;
    GridTerms terms;
};
struct GridBatch {
    int texture = -1, reflTexture = -1;
    std::size_t first = 0, count = 0;  // vertices
};
struct GridMesh {
    std::vector<GridVertex> vertices;
    std::vector<GridBatch> batches;
    void clear() {
        vertices.clear();
        batches.clear();
    }
    std::size_t quads() const { return vertices.size() / 6; }
};
// Appends the six vertices of one interpolated square.
void appendQuad(const SquareRamp& ramp, std::vector<GridVertex>& out);

}  // namespace paprsek
