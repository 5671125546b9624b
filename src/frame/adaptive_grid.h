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

// The CLI's smallest square: a square that is not uniform at this size is traced as one packet
// of Tracer::kPacketSide^2 pixels (cheaper than subdividing it into corners; docs/performance.md).
constexpr int kDefaultMinSquare = 4;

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

// A bound on the spread of a square's Phong factor r.v (r: the light direction mirrored about the
// normal, v: toward the eye) from its four corners' normals (any orientation) and points: every
// point whose normal, light and eye directions lie within the cones of the corners' has r.v in
// [lo, hi]. With h the half vector of l and v, r.v = 1 - 2 sin^2(n,h) (cos^2(l,v)/2 + p^2) for
// some 0 <= p^2 <= sin^2(l,v)/2, which gives hi from the nearest the normals come to h and lo
// (cos 2(n,h)) from the farthest. The fill's interpolation cannot show a highlight that lies
// between the corners; a wide range says one may.
struct MirrorRange {
    float lo = 0.0f, hi = 0.0f;
};
MirrorRange mirrorCosineRange(const Vec3 normals[4], const Vec3 points[4], const Vec3& eye,
                              const Vec3& light);
// A uniform square whose specular term (the material's specular times a light's colour times
// the spread of r.v to the shininess) may vary by more than this is split as if its keys
// differed: about 5 of 255 levels.
constexpr float kGridHighlight = 0.02f;

enum class SquareFill : std::uint8_t { Exact = 0, Interpolated = 1, Traced = 2 };
constexpr int kSquareFills = 3;
const char* squareFillName(SquareFill fill);

struct GridSquare {
    int x = 0, y = 0, size = 0;  // pixels [x, min(x+size, W)) x [y, min(y+size, H))
    SquareFill fill = SquareFill::Traced;
};

// Where a grid frame's time goes, summed over the threads: its corners (traced as packets,
// and the waits for corners another thread traces), the uniformity tests, the squares traced
// pixel by pixel, and the uniform squares' fill (interpolated, or exact).
enum class GridPhase : std::uint8_t { Corners, Tests, Traced, Fill };
inline constexpr int kGridPhases = 4;
const char* gridPhaseName(GridPhase phase);  // "corners", "tests", "traced", "fill"

struct GridStats {
    std::uint64_t samples = 0;                    // corner rays (each lattice point once)
    std::uint64_t squares[kSquareFills] = {};     // leaf squares by fill
    std::uint64_t pixels[kSquareFills] = {};      // pixels by the fill of their square
    std::uint64_t splits = 0;                     // squares divided into four
    std::uint64_t phaseCycles[kGridPhases] = {};  // cycleCount() ticks per GridPhase
    double phaseMs[kGridPhases] = {};  // the same in ms of a core (FrameRenderer's frame stats)
    GridStats& operator+=(const GridStats& o) {
        samples += o.samples;
        splits += o.splits;
        for (int i = 0; i < kSquareFills; ++i) {
            squares[i] += o.squares[i];
            pixels[i] += o.pixels[i];
        }
        for (int i = 0; i < kGridPhases; ++i) {
            phaseCycles[i] += o.phaseCycles[i];
            phaseMs[i] += o.phaseMs[i];
        }
        return *this;
    }
};

// What uniform(square, corners) may say of a square: split it (or trace it at the minimum
// size), fill it as uniform, or trace it whole without splitting (nothing inside it could be
// filled).
enum class SquareVerdict : std::uint8_t { Split, Uniform, Whole };

// The grid's subdivision, level by level, of the squares in `level` (top-level squares; both
// vectors are scratch, left empty). Before a level is decided, sample(level) is given all its
// squares, so that the corners they need can be traced together (as packets); then for each
// square corner(x, y) returns the sample at an (unclamped) lattice point, uniform(square,
// corners) decides (a SquareVerdict), leaf(square, uniform, corners) fills, and split(square) is
// told of each division into four. Squares at x >= w or y >= h are dropped; corners at x >= w or y
// >= h are sampled at the last column or row. Leaves come in level order, each level in the order
// of its parents.
template <class Sample, class Corner, class Uniform, class Leaf, class Split>
void subdivideLevels(std::vector<GridSquare>& level, std::vector<GridSquare>& next, int minSize,
                     int w, int h, Sample&& sample, Corner&& corner, Uniform&& uniform, Leaf&& leaf,
                     Split&& split) {
    while (!level.empty()) {
        sample(static_cast<const std::vector<GridSquare>&>(level));
        next.clear();
        for (const GridSquare& sq : level) {
            const GridSample* c[4] = {&corner(sq.x, sq.y), &corner(sq.x + sq.size, sq.y),
                                      &corner(sq.x, sq.y + sq.size),
                                      &corner(sq.x + sq.size, sq.y + sq.size)};
            const SquareVerdict verdict = uniform(sq, c);
            if (verdict == SquareVerdict::Uniform) {
                leaf(sq, true, c);
                continue;
            }
            if (verdict == SquareVerdict::Whole || sq.size <= minSize) {
                leaf(sq, false, c);
                continue;
            }
            split(sq);
            const int half = sq.size / 2;
            for (int k = 0; k < 4; ++k) {
                const int x = sq.x + (k & 1) * half, y = sq.y + (k >> 1) * half;
                if (x < w && y < h) next.push_back(GridSquare{x, y, half, SquareFill::Traced});
            }
        }
        level.swap(next);
    }
    next.clear();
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
    GridTerms at(int px, int py) const {
        GridTerms t;
        at(px, py, t);
        return t;
    }
    // The same written in place (a fill's array of terms: a copy of the returned value through
    // memory just written float by float stalls the store buffer, docs/performance.md).
    void at(int px, int py, GridTerms& t) const {
        const Linear& l = upper(px, py) ? upper_ : lower_;
        const float u = float(px) - float(x0_), v = float(py) - float(y0_);
        for (int k = 0; k < kGridTerms; ++k) t[size_t(k)] = l.base[k] + u * l.dx[k] + v * l.dy[k];
    }
    // The two planes (upper first) as the fill's lanes take them (lanes/fill_lanes.h), and the
    // pixel offsets are from (xs, ys), corner A.
    void planes(float base[2][kGridTerms], float dx[2][kGridTerms], float dy[2][kGridTerms]) const {
        for (int k = 0; k < kGridTerms; ++k) {
            base[0][k] = upper_.base[k], dx[0][k] = upper_.dx[k], dy[0][k] = upper_.dy[k];
            base[1][k] = lower_.base[k], dx[1][k] = lower_.dx[k], dy[1][k] = lower_.dy[k];
        }
    }
    // Terms at a window position (pixel edges; pixel centres are at +0.5) on a triangle.
    GridTerms atWindow(float wx, float wy, bool upper) const;
    bool upper(int px, int py) const {
        // Is the pixel centre on or above the diagonal from (xs, ys) to (xe, ye)? In integers.
        return (2LL * (px - xs) + 1) * (ye - ys) >= (2LL * (py - ys) + 1) * (xe - xs);
    }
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
