// Textures: checker parity, bilinear filtering with repeat and clamp, the noise's range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "scene/texture.h"

namespace paprsek {
namespace {

Texture twoByTwo(bool clamp) {
    Image img(2, 2);
    img.at(0, 0) = Rgb(0.0f);
    img.at(1, 0) = Rgb(1.0f);
    img.at(0, 1) = Rgb(1.0f);
    img.at(1, 1) = Rgb(0.0f);
    return Texture::bitmap(img, clamp);
}

TEST(Texture, BilinearHitsTexelCentresExactlyAndBlendsBetween) {
    Texture t = twoByTwo(false);
    EXPECT_FLOAT_EQ(t.eval({0.25f, 0.25f}, {}).r, 0.0f);  // centre of texel (0, 0)
    EXPECT_FLOAT_EQ(t.eval({0.75f, 0.25f}, {}).r, 1.0f);  // centre of texel (1, 0)
    EXPECT_FLOAT_EQ(t.eval({0.5f, 0.25f}, {}).r, 0.5f);   // halfway
    EXPECT_FLOAT_EQ(t.eval({0.5f, 0.5f}, {}).r, 0.5f);
}

TEST(Texture, RepeatWrapsAndClampHoldsTheEdge) {
    Texture repeat = twoByTwo(false), clamp = twoByTwo(true);
    EXPECT_FLOAT_EQ(repeat.eval({1.25f, 0.25f}, {}).r, 0.0f);
    EXPECT_FLOAT_EQ(repeat.eval({-0.25f, 0.25f}, {}).r, 1.0f);
    // At u = 0 the repeat blends texel 0 with its wrapped neighbour; clamp keeps texel 0.
    EXPECT_FLOAT_EQ(repeat.eval({0.0f, 0.25f}, {}).r, 0.5f);
    EXPECT_FLOAT_EQ(clamp.eval({0.0f, 0.25f}, {}).r, 0.0f);
    EXPECT_FLOAT_EQ(clamp.eval({5.0f, 0.25f}, {}).r, 1.0f);
}

// An oracle that shares no code with Texture::bilinear: a 3x2 image whose every texel and
// channel differs (a swap of u and v, a flip or an RGB/BGR swap changes the answer), sampled at
// random coordinates on both axes far outside [0, 1], against the bilinear weights worked out in
// double precision, for repeat and clamp.
TEST(Texture, BilinearMatchesAnIndependentOracleInEveryWrapModeOnBothAxes) {
    const int w = 3, h = 2;
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = Rgb(0.1f * float(1 + x + w * y), 0.05f * float(7 - x - w * y),
                               x == 1 ? 0.9f : 0.2f * float(y + 1));
    auto texel = [&](int x, int y, int c) { return double(img.at(x, y)[c]); };
    for (bool clamp : {false, true}) {
        const Texture t = Texture::bitmap(img, clamp);
        std::uint64_t state = 12345;
        auto uniform = [&] {  // [-3, 3)
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return -3.0 + 6.0 * double(state >> 11) / double(1ull << 53);
        };
        auto axis = [&](double c, int size, int& i0, int& i1, double& f) {
            double x = c * size - 0.5;
            if (clamp) {
                x = std::min(std::max(x, 0.0), double(size - 1));
                i0 = std::min(int(std::floor(x)), size - 1);
                i1 = std::min(i0 + 1, size - 1);
            } else {
                x -= size * std::floor(x / size);
                i0 = std::min(int(std::floor(x)), size - 1);
                i1 = (i0 + 1) % size;
            }
            f = x - i0;
        };
        int worst = 0;
        double maxErr = 0.0;
        for (int i = 0; i < 4000; ++i) {
            const float u = float(uniform()), v = float(uniform());
            int x0, x1, y0, y1;
            double fx, fy;
            axis(double(u), w, x0, x1, fx);
            axis(double(v), h, y0, y1, fy);
            const Rgb got = t.eval({u, v}, {});
            for (int c = 0; c < 3; ++c) {
                const double want =
                    (1 - fy) * ((1 - fx) * texel(x0, y0, c) + fx * texel(x1, y0, c)) +
                    fy * ((1 - fx) * texel(x0, y1, c) + fx * texel(x1, y1, c));
                const double err = std::abs(double(got[c]) - want);
                if (err > maxErr) maxErr = err, worst = i;
            }
        }
        EXPECT_LT(maxErr, 2e-6) << (clamp ? "clamp" : "repeat") << ", sample " << worst;
    }
    // The layout by hand: x across, y down, red first.
    const Texture t = Texture::bitmap(img, true);
    const Rgb corner = t.eval({1.0f / 6.0f, 0.75f}, {});  // texel (0, 1)'s centre
    EXPECT_FLOAT_EQ(corner.r, 0.4f);
    EXPECT_FLOAT_EQ(corner.g, 0.2f);
    EXPECT_FLOAT_EQ(corner.b, 0.4f);
}

TEST(Texture, CheckerAlternatesPerSquare) {
    TextureDesc d;
    d.kind = TextureKind::Checker;
    d.colorA = Rgb(1.0f);
    d.colorB = Rgb(0.0f);
    d.scale = 2.0f;
    Texture t = Texture::procedural(d);
    EXPECT_EQ(t.eval({0.1f, 0.1f}, {}), Rgb(1.0f));
    EXPECT_EQ(t.eval({0.6f, 0.1f}, {}), Rgb(0.0f));
    EXPECT_EQ(t.eval({0.6f, 0.6f}, {}), Rgb(1.0f));
    EXPECT_EQ(t.eval({-0.1f, 0.1f}, {}), Rgb(0.0f));  // negative coordinates keep the pattern
}

TEST(Texture, MarbleAndWoodStayBetweenTheirColours) {
    for (TextureKind kind : {TextureKind::Marble, TextureKind::Wood}) {
        TextureDesc d;
        d.kind = kind;
        d.colorA = Rgb(0.2f, 0.4f, 0.6f);
        d.colorB = Rgb(0.8f, 0.6f, 0.4f);
        Texture t = Texture::procedural(d);
        float lo = 1, hi = 0;
        for (int i = 0; i < 1000; ++i) {
            Rgb c = t.eval({}, Vec3(float(i) * 0.037f, float(i % 17) * 0.11f, float(i % 5) * 0.3f));
            EXPECT_GE(c.r, 0.2f - 1e-5f);
            EXPECT_LE(c.r, 0.8f + 1e-5f);
            lo = std::min(lo, c.r);
            hi = std::max(hi, c.r);
        }
        EXPECT_GT(hi - lo, 0.3f) << "the pattern varies";
    }
}

TEST(Noise, IsBoundedAndZeroAtLatticePoints) {
    for (int i = 0; i < 5000; ++i) {
        Vec3 p(float(i) * 0.173f, float(i) * 0.071f, float(i) * 0.029f);
        float n = gradientNoise(p);
        EXPECT_GE(n, -1.5f);
        EXPECT_LE(n, 1.5f);
    }
    EXPECT_FLOAT_EQ(gradientNoise(Vec3(3, 4, 5)), 0.0f);
}

}  // namespace
}  // namespace paprsek

namespace {
// The fmod forms that lattice, parity and wrapCoord compute faster: the same results bit for bit.
int latticeByFmod(float f) {
    float m = std::fmod(f, 256.0f);
    if (m < 0.0f) m += 256.0f;
    return m >= 0.0f && m < 256.0f ? int(m) & 255 : 0;
}
int parityByFmod(float v) {
    return std::fmod(std::abs(std::floor(v)), 2.0f) == 1.0f ? 1 : 0;
}
float wrapByFmod(float x, int size) {
    if (!std::isfinite(x)) return 0.0f;
    float m = std::fmod(x, float(size));
    return m < 0.0f ? m + float(size) : m;
}
}  // namespace

TEST(TextureMath, FastWrapParityAndLatticeEqualTheirFmodForms) {
    std::vector<float> values = {0.0f,
                                 -0.0f,
                                 0.5f,
                                 -0.5f,
                                 1e-10f,
                                 -1e-10f,
                                 255.0f,
                                 256.0f,
                                 -256.0f,
                                 -257.0f,
                                 4095.5f,
                                 4096.0f,
                                 -4096.0f,
                                 1e7f,
                                 -1e7f,
                                 3e9f,
                                 -3e9f,
                                 1e12f,
                                 -1e12f,
                                 1e20f,
                                 -1e20f,
                                 1e38f,
                                 paprsek::kInfinity,
                                 -paprsek::kInfinity,
                                 std::nanf("")};
    std::uint32_t state = 12345u;
    for (int i = 0; i < 200000; ++i) {
        state = state * 1664525u + 1013904223u;
        // Floats of every exponent from 2^-30 to 2^60, both signs.
        const float mant = float(state >> 8) / float(1u << 24);
        const int e = int(state % 91u) - 30;
        values.push_back(std::ldexp(1.0f + mant, e) * ((state & 1u) ? -1.0f : 1.0f));
    }
    for (float v : values) {
        const float f = std::floor(v);
        ASSERT_EQ(paprsek::lattice(f), latticeByFmod(f)) << f;
        ASSERT_EQ(paprsek::parity(v), parityByFmod(v)) << v;
        for (int size : {1, 3, 64, 256, 4096, 65536}) {
            const float a = paprsek::wrapCoord(v, size, false), b = wrapByFmod(v, size);
            ASSERT_TRUE(std::memcmp(&a, &b, sizeof a) == 0) << v << " mod " << size;
        }
    }
}
