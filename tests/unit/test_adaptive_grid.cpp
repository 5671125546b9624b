// The adaptive grid's logic on synthetic key fields (no tracer): which squares split, how many
// corner rays are cast, and the interpolation shared by the CPU fill and the GL quads.
#include <gtest/gtest.h>

#include <map>

#include "core/error.h"
#include "core/rng.h"
#include "frame/adaptive_grid.h"

namespace paprsek {
namespace {

// A synthetic image: per pixel an object ID and a light key. Corner samples are read from it
// and counted once per distinct pixel, as the renderer's lattice does.
struct Field {
    int w, h;
    std::vector<ObjectId> id;
    std::vector<std::uint64_t> lights;
    std::map<std::pair<int, int>, GridSample> samples;

    Field(int w_, int h_)
        : w(w_), h(h_), id(size_t(w_ * h_), kNoObject), lights(size_t(w_ * h_), 1) {}
    size_t at(int x, int y) const { return size_t(y) * size_t(w) + size_t(x); }
    const GridSample& corner(int x, int y) {
        x = std::min(x, w - 1);
        y = std::min(y, h - 1);
        auto [it, added] = samples.try_emplace({x, y});
        if (added) {
            it->second.pixel.id = id[at(x, y)];
            it->second.split.lights = lights[at(x, y)];
        }
        return it->second;
    }
};

struct Leaf {
    GridSquare sq;
    bool uniform;
};

struct GridRun {
    std::vector<Leaf> leaves;
    int splits = 0;
    int levels = 0;  // times the subdivision offered a level
    const Leaf* leafAt(int x, int y) const {
        for (const Leaf& l : leaves)
            if (x >= l.sq.x && x < l.sq.x + l.sq.size && y >= l.sq.y && y < l.sq.y + l.sq.size)
                return &l;
        return nullptr;
    }
};

// The renderer's uniformity test: equal corner keys and, with idTest, every pixel inside
// naming the corners' object.
GridRun runGrid(Field& f, int square, int minSquare, bool idTest) {
    GridRun run;
    std::vector<GridSquare> level, next;
    for (int y = 0; y < f.h; y += square)
        for (int x = 0; x < f.w; x += square) level.push_back(GridSquare{x, y, square});
    subdivideLevels(
        level, next, minSquare, f.w, f.h,
        [&](const std::vector<GridSquare>& squares) {
            // Each level is offered whole before it is decided.
            for (const GridSquare& sq : squares) EXPECT_TRUE(sq.x < f.w && sq.y < f.h);
            ++run.levels;
        },
        [&](int cx, int cy) -> const GridSample& { return f.corner(cx, cy); },
        [&](const GridSquare& sq, const GridSample* const c[4]) {
            for (int k = 1; k < 4; ++k)
                if (!sameKey(*c[0], *c[k])) return SquareVerdict::Split;
            if (idTest)
                for (int py = sq.y; py < std::min(sq.y + sq.size, f.h); ++py)
                    for (int px = sq.x; px < std::min(sq.x + sq.size, f.w); ++px)
                        if (f.id[f.at(px, py)] != c[0]->pixel.id) return SquareVerdict::Split;
            return SquareVerdict::Uniform;
        },
        [&](const GridSquare& sq, bool uniform, const GridSample* const*) {
            run.leaves.push_back({sq, uniform});
        },
        [&](const GridSquare&) { ++run.splits; });
    EXPECT_TRUE(level.empty() && next.empty());
    return run;
}

int pixelsCovered(const GridRun& r, int w, int h) {
    int n = 0;
    for (const Leaf& l : r.leaves)
        n +=
            (std::min(l.sq.x + l.sq.size, w) - l.sq.x) * (std::min(l.sq.y + l.sq.size, h) - l.sq.y);
    return n;
}

TEST(AdaptiveGrid, UniformImageCastsOnlyTheTopLevelCorners) {
    Field f(64, 48);
    GridRun r = runGrid(f, 16, 1, true);
    EXPECT_EQ(r.leaves.size(), 12u);
    EXPECT_EQ(r.splits, 0);
    for (const Leaf& l : r.leaves) EXPECT_TRUE(l.uniform);
    // Corners at x = 0, 16, 32, 48 and the last column 63; y = 0, 16, 32 and 47.
    EXPECT_EQ(f.samples.size(), 5u * 4u);
    EXPECT_EQ(pixelsCovered(r, 64, 48), 64 * 48);
}

TEST(AdaptiveGrid, OnePixelObjectIsMissedByTheCornersAndFoundByTheIdBuffer) {
    Field f(64, 48);
    f.id[f.at(5, 6)] = 7;
    GridRun corners = runGrid(f, 16, 1, false);
    EXPECT_EQ(corners.splits, 0);  // the thesis's own finding with coarse grids
    EXPECT_TRUE(corners.leafAt(5, 6)->uniform);
    EXPECT_EQ(f.samples.size(), 20u);

    Field g(64, 48);
    g.id[g.at(5, 6)] = 7;
    GridRun ids = runGrid(g, 16, 1, true);
    // Squares (0,0,16), (0,0,8), (4,4,4) and (4,6,2) split; each split adds its edge midpoints
    // and centre: 5 corner rays.
    EXPECT_EQ(ids.splits, 4);
    EXPECT_EQ(ids.levels, 5);  // the top level and one per depth of division
    EXPECT_EQ(g.samples.size(), 20u + 4u * 5u);
    EXPECT_EQ(ids.leaves.size(), 11u + 3u + 3u + 3u + 4u);
    const Leaf* l = ids.leafAt(5, 6);
    EXPECT_EQ(l->sq.size, 1);
    EXPECT_FALSE(l->uniform);
    // The only other traced square is the one whose corner is the object's pixel.
    int traced = 0;
    for (const Leaf& leaf : ids.leaves) traced += !leaf.uniform;
    EXPECT_EQ(traced, 2);
    EXPECT_FALSE(ids.leafAt(4, 6)->uniform);
    EXPECT_EQ(pixelsCovered(ids, 64, 48), 64 * 48);
}

TEST(AdaptiveGrid, EdgeThroughSquaresSplitsThemDownToTheMinimumAlongTheEdgeOnly) {
    Field f(64, 48);
    for (int y = 0; y < 48; ++y)
        for (int x = 21; x < 64; ++x) f.id[f.at(x, y)] = 3;
    GridRun r = runGrid(f, 16, 4, true);
    EXPECT_EQ(pixelsCovered(r, 64, 48), 64 * 48);
    for (const Leaf& l : r.leaves) {
        if (l.uniform) {
            // A uniform square holds one object.
            for (int y = l.sq.y; y < l.sq.y + l.sq.size; ++y)
                for (int x = l.sq.x; x < l.sq.x + l.sq.size; ++x)
                    EXPECT_EQ(f.id[f.at(x, y)], f.id[f.at(l.sq.x, l.sq.y)]);
        } else {
            // Traced squares are the minimum-size ones that hold the edge: x in [20, 24).
            EXPECT_EQ(l.sq.size, 4);
            EXPECT_EQ(l.sq.x, 20) << l.sq.x << "," << l.sq.y;
        }
    }
    int traced = 0;
    for (const Leaf& l : r.leaves) traced += !l.uniform;
    EXPECT_EQ(traced, 12);  // one 4-pixel column of squares (x = 20), 12 rows
    EXPECT_LT(f.samples.size(), size_t(64 * 48) / 8);
}

TEST(AdaptiveGrid, ShadowBoundarySplitsByTheLightKey) {
    Field f(64, 48);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) f.lights[f.at(x, y)] = x + y < 40 ? 3u : 1u;
    GridRun r = runGrid(f, 16, 2, true);
    EXPECT_GT(r.splits, 0);
    for (const Leaf& l : r.leaves) {
        if (!l.uniform) {
            EXPECT_EQ(l.sq.size, 2);
            // Traced squares lie on the boundary: their corners see both keys.
            const int x1 = std::min(l.sq.x + 2, 63), y1 = std::min(l.sq.y + 2, 47);
            EXPECT_TRUE(l.sq.x + l.sq.y < 40 && x1 + y1 >= 40) << l.sq.x << "," << l.sq.y;
        }
    }
    // Far from the diagonal, the 16-pixel squares stay whole.
    EXPECT_EQ(r.leafAt(60, 44)->sq.size, 16);
}

GridSample linearSample(int x, int y) {
    GridSample s;
    // Each term its own linear function of the pixel.
    s.split.mod = Rgb(0.1f + 0.01f * x, 0.2f - 0.005f * y, 0.3f + 0.002f * (x + y));
    s.split.add = Rgb(0.01f * y, 0.5f, 0.003f * x);
    s.split.reflMod = Rgb(0.25f, 0.001f * x * 2.0f, 0.0f);
    s.split.uv = Vec2(0.02f * x, 0.5f + 0.01f * y);
    s.split.reflUv = Vec2(-0.01f * y, 0.03f * x);
    s.split.q = 1.0f;  // constant: u*q stays linear
    s.split.reflQ = 1.0f;
    return s;
}

TEST(AdaptiveGrid, AWholeVerdictTracesTheSquareWithoutSplittingIt) {
    // Object 7 fills the left half (and the column its squares' right corners sample); its
    // squares are said to be traced whole (as a refracting
    // material's are), the rest splits along the edge down to the minimum.
    Field f(64, 32);
    for (int y = 0; y < f.h; ++y)
        for (int x = 0; x < f.w; ++x) f.id[f.at(x, y)] = x <= 32 ? 7 : (x < 45 ? 1 : 2);
    std::vector<GridSquare> level, next;
    for (int y = 0; y < f.h; y += 16)
        for (int x = 0; x < f.w; x += 16) level.push_back(GridSquare{x, y, 16});
    std::vector<Leaf> leaves;
    int splits = 0;
    subdivideLevels(
        level, next, 2, f.w, f.h, [](const std::vector<GridSquare>&) {},
        [&](int cx, int cy) -> const GridSample& { return f.corner(cx, cy); },
        [&](const GridSquare&, const GridSample* const c[4]) {
            for (int k = 1; k < 4; ++k)
                if (!sameKey(*c[0], *c[k])) return SquareVerdict::Split;
            return c[0]->pixel.id == 7 ? SquareVerdict::Whole : SquareVerdict::Uniform;
        },
        [&](const GridSquare& sq, bool uniform, const GridSample* const*) {
            leaves.push_back({sq, uniform});
        },
        [&](const GridSquare&) { ++splits; });
    int whole = 0, small = 0;
    for (const Leaf& l : leaves) {
        if (l.sq.x < 32) {
            EXPECT_EQ(l.sq.size, 16) << l.sq.x << "," << l.sq.y;
            EXPECT_FALSE(l.uniform);
            ++whole;
        } else if (!l.uniform) {
            EXPECT_EQ(l.sq.size, 2);
            ++small;
        }
    }
    EXPECT_EQ(whole, 4);
    EXPECT_GT(small, 0);  // the 1|2 edge at x = 45 still splits
    EXPECT_GT(splits, 0);
}

// The Phong factor r.v at points between a square's corners lies within mirrorCosineRange, on
// sphere patches and plane squares seen from random eyes and lit from random lights; and the
// range is narrow where no highlight is near, so it splits only where one may be.
TEST(MirrorRange, BoundsThePhongFactorBetweenTheCorners) {
    Rng rng(20261217);
    auto unit = [&] {
        for (;;) {
            Vec3 v(rng.uniform() * 2 - 1, rng.uniform() * 2 - 1, rng.uniform() * 2 - 1);
            if (glm::length(v) > 0.1f && glm::length(v) < 1.0f) return glm::normalize(v);
        }
    };
    int narrow = 0, cases = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const bool sphere = trial % 2 == 0;
        const Vec3 centre(rng.uniform() * 4 - 2, rng.uniform() * 4 - 2, rng.uniform() * 4 - 2);
        const float radius = 0.5f + rng.uniform() * 2.0f;
        const Vec3 d0 = unit();
        const Vec3 e1 = glm::normalize(glm::cross(d0, unit())), e2 = glm::cross(d0, e1);
        const float size = 0.01f + rng.uniform() * 0.3f;
        // The surface point and normal at (u, v) in [0, 1]^2 of the square.
        auto at = [&](float u, float v, Vec3& p, Vec3& n) {
            if (sphere) {
                n = glm::normalize(d0 + (u - 0.5f) * size * e1 + (v - 0.5f) * size * e2);
                p = centre + radius * n;
            } else {
                n = d0;
                p = centre + (u - 0.5f) * size * radius * e1 + (v - 0.5f) * size * radius * e2;
            }
        };
        const Vec3 eye = centre + d0 * (radius + 0.5f + rng.uniform() * 8.0f) + unit() * 2.0f;
        const Vec3 light = centre + unit() * (radius + 1.0f + rng.uniform() * 10.0f);
        Vec3 normals[4], points[4];
        for (int k = 0; k < 4; ++k) at(float(k & 1), float(k >> 1), points[k], normals[k]);
        const MirrorRange range = mirrorCosineRange(normals, points, eye, light);
        ASSERT_LE(range.lo, range.hi);
        float lo = 1.0f, hi = -1.0f;
        for (int j = 0; j <= 8; ++j)
            for (int i = 0; i <= 8; ++i) {
                Vec3 p, n;
                at(float(i) / 8.0f, float(j) / 8.0f, p, n);
                const Vec3 v = glm::normalize(eye - p), l = glm::normalize(light - p);
                if (glm::dot(n, v) < 0.0f) n = -n;
                const float rv = glm::dot(glm::reflect(-l, n), v);
                lo = std::min(lo, rv);
                hi = std::max(hi, rv);
            }
        EXPECT_GE(lo, range.lo - 1e-4f) << "trial " << trial;
        EXPECT_LE(hi, range.hi + 1e-4f) << "trial " << trial;
        ++cases;
        const float spread = specularPower(std::max(range.hi, 0.0f), 40.0f) -
                             specularPower(std::max(range.lo, 0.0f), 40.0f);
        if (spread < kGridHighlight) ++narrow;
    }
    // Squares away from their highlight are the common case: for a shininess of 40 most
    // squares' ranges leave them unsplit.
    EXPECT_GT(narrow, cases / 2) << narrow << " of " << cases;
}

TEST(SquareRamp, ReproducesLinearTermsInsideAndAtTheQuadVertices) {
    const int w = 40, h = 30;
    // An interior square and one clipped by the image's last column and row.
    for (GridSquare sq : {GridSquare{8, 8, 8, SquareFill::Interpolated},
                          GridSquare{32, 24, 8, SquareFill::Interpolated}}) {
        GridSample c[4] = {
            linearSample(sq.x, sq.y), linearSample(std::min(sq.x + sq.size, w - 1), sq.y),
            linearSample(sq.x, std::min(sq.y + sq.size, h - 1)),
            linearSample(std::min(sq.x + sq.size, w - 1), std::min(sq.y + sq.size, h - 1))};
        const GridSample* cp[4] = {&c[0], &c[1], &c[2], &c[3]};
        SquareRamp ramp(sq, cp, w, h);
        for (int y = ramp.ys; y < ramp.ye; ++y)
            for (int x = ramp.xs; x < ramp.xe; ++x) {
                GridTerms want = termsOf(linearSample(x, y).split), got = ramp.at(x, y);
                for (int k = 0; k < kGridTerms; ++k) EXPECT_NEAR(got[k], want[k], 1e-5f);
            }
        std::vector<GridVertex> quad;
        appendQuad(ramp, quad);
        ASSERT_EQ(quad.size(), 6u);
        for (const GridVertex& v : quad) {
            // A linear function extended to the pixel edges (centres are at +0.5).
            GridTerms want = termsOf(linearSample(0, 0).split);
            GridTerms dx = termsOf(linearSample(1, 0).split),
                      dy = termsOf(linearSample(0, 1).split);
            for (int k = 0; k < kGridTerms; ++k) {
                float f =
                    want[k] + (v.x - 0.5f) * (dx[k] - want[k]) + (v.y - 0.5f) * (dy[k] - want[k]);
                EXPECT_NEAR(v.terms[k], f, 1e-4f);
            }
        }
    }
}

TEST(SquareRamp, SplitsAlongTheDiagonalFromTopLeftToBottomRight) {
    GridSample c[4];
    c[1].split.mod = Rgb(1.0f);  // only the top-right corner is lit
    const GridSample* cp[4] = {&c[0], &c[1], &c[2], &c[3]};
    SquareRamp ramp(GridSquare{0, 0, 4, SquareFill::Interpolated}, cp, 100, 100);
    // Below the diagonal the plane through A, C, D is zero; above it rises towards B.
    EXPECT_EQ(ramp.at(0, 3)[0], 0.0f);
    EXPECT_EQ(ramp.at(1, 2)[0], 0.0f);
    EXPECT_NEAR(ramp.at(3, 0)[0], 0.75f, 1e-6f);
    EXPECT_EQ(ramp.at(2, 2)[0], 0.0f);  // on the diagonal both planes agree
}

TEST(GridOptions, SquareSpecsAndTheirErrors) {
    EXPECT_EQ(parseGridSquare("80x60", 640, 480), 8);
    EXPECT_EQ(parseGridSquare("20x15", 640, 480), 32);
    EXPECT_EQ(parseGridSquare("320x240", 640, 480), 2);
    EXPECT_EQ(parseGridSquare("16", 100, 70), 16);
    EXPECT_THROW(parseGridSquare("30x20", 640, 480), Error);  // not square cells
    EXPECT_THROW(parseGridSquare("64x48", 640, 480), Error);  // 10 px: not a power of two
    EXPECT_THROW(parseGridSquare("6", 640, 480), Error);
    EXPECT_THROW(parseGridSquare("0", 640, 480), Error);
    EXPECT_THROW(parseGridSquare("8x", 640, 480), Error);
    EXPECT_THROW(parseGridSquare("big", 640, 480), Error);
    EXPECT_NO_THROW(checkMinSquare(4, 8));
    EXPECT_THROW(checkMinSquare(3, 8), Error);
    EXPECT_THROW(checkMinSquare(16, 8), Error);
    EXPECT_EQ(parseGridFill("gl"), GridFill::Gl);
    EXPECT_THROW(parseGridFill("fast"), Error);
}

}  // namespace
}  // namespace paprsek
