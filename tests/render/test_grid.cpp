// The adaptive grid on the CPU pipeline: the exact fill loses nothing but where a square's light
// key misses a shadow edge (and each such pixel is accounted for), the corner-only test misses
// small objects as the thesis found, interpolation is close on smooth surfaces, the split of a
// pixel's colour reconstructs it, and the thread count changes nothing.
#include <gtest/gtest.h>

#include "core/image_compare.h"
#include "frame/cpu_id_source.h"
#include "frame/frame_renderer.h"
#include "frame_test_util.h"
#include "test_util.h"

namespace paprsek {
namespace {

std::string shipped(const std::string& name) {
    if (name.rfind("spheres", 0) == 0)
        return std::string(PAPRSEK_BUILD_DIR) + "/scenes/" + name + ".json";
    return test::sourcePath("assets/scenes/" + name + ".json");
}

FrameBuffers reference(const std::shared_ptr<const Scene>& scene) {
    FrameOptions opt;
    opt.width = scene->cameraDesc.width;
    opt.height = scene->cameraDesc.height;
    FrameRenderer r(scene, opt);
    FrameBuffers b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    return b;
}

// Per pixel, the leaf square that filled it.
std::vector<const GridSquare*> squareOfPixel(const FrameRenderer& r) {
    const int w = r.options().width, h = r.options().height;
    std::vector<const GridSquare*> out(size_t(w) * size_t(h), nullptr);
    for (const GridSquare& sq : r.gridSquares())
        for (int y = sq.y; y < std::min(sq.y + sq.size, h); ++y)
            for (int x = sq.x; x < std::min(sq.x + sq.size, w); ++x)
                out[size_t(y) * size_t(w) + size_t(x)] = &sq;
    return out;
}

class GridShipped : public ::testing::TestWithParam<std::string> {};

// The exact fill traces every pixel of a uniform square against its one object and towards
// the lights of its key. With the ID-buffer test the object is right everywhere; a pixel can
// only differ where a shadow edge crosses the square between its corners, so that the pixel's
// own light key differs from the square's.
TEST_P(GridShipped, ExactFillDiffersOnlyWherePixelsLightKeyDiffersFromItsSquares) {
    auto scene = test::cachedScene(shipped(GetParam()));
    const FrameBuffers ref = reference(scene);
    const Camera cam = scene->camera();
    const IdBuffer ids = test::exactIds(*scene, cam);
    for (auto [square, minSquare] : {std::pair{8, 1}, std::pair{32, 4}}) {
        FrameRenderer r(scene, test::gridOptions(*scene, square, minSquare, GridFill::Exact));
        const FrameBuffers& b = r.render(&ids, nullptr);
        EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
        const auto squareOf = squareOfPixel(r);
        Tracer::State st = r.tracer().makeState();
        const int w = r.options().width;
        size_t differing = 0, unexplained = 0;
        for (size_t i = 0; i < ref.ids.size(); ++i) {
            ASSERT_NE(squareOf[i], nullptr);
            ASSERT_EQ(b.ids[i], ref.ids[i]) << "pixel " << i;
            if (b.color.pixels()[i] == ref.color.pixels()[i]) continue;
            ++differing;
            const GridSquare& sq = *squareOf[i];
            ShadeSplit own;
            r.tracer().tracePixel(int(i % size_t(w)), int(i / size_t(w)), st, kAllLights, &own);
            if (sq.fill != SquareFill::Exact || own.lights == r.gridSample(sq.x, sq.y).split.lights)
                ++unexplained;
        }
        EXPECT_EQ(unexplained, 0u) << GetParam() << " grid " << square << " min " << minSquare;
        // Measured: how much the light-key assumption costs (docs/results.md).
        std::printf("[ measured ] %s grid %d px min %d: %zu of %zu pixels differ (%.3f%%)\n",
                    GetParam().c_str(), square, minSquare, differing, ref.ids.size(),
                    100.0 * double(differing) / double(ref.ids.size()));
        EXPECT_LT(double(differing), 0.02 * double(ref.ids.size()));
    }
}

TEST_P(GridShipped, SplitOfEveryPixelReconstructsItsColour) {
    auto scene = test::cachedScene(shipped(GetParam()));
    FrameOptions opt;
    Tracer tracer(*scene, opt.trace);
    Tracer::State st = tracer.makeState();
    const int w = scene->cameraDesc.width, h = scene->cameraDesc.height;
    for (int y = 0; y < h; y += 3)
        for (int x = 0; x < w; x += 7) {
            ShadeSplit split;
            PixelSample s = tracer.tracePixel(x, y, st, kAllLights, &split);
            PixelSample plain = tracer.tracePixel(x, y, st);
            ASSERT_EQ(s.color, plain.color) << "the split changes nothing it shades";
            // uv comes back as (u*q)/q: on a far plane (u in the hundreds) float rounding moves
            // the texel lookup by a hundredth of a texel, well under an 8-bit step.
            Rgb c = gridColor(*scene, termsOf(split), split.texture, split.reflTexture);
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(c[k], s.color[k], 1e-3f * (1.0f + std::abs(s.color[k])))
                    << GetParam() << " " << x << "," << y;
        }
}

TEST_P(GridShipped, OneTwoAndThreeThreadsGiveTheSameBytes) {
    auto scene = test::cachedScene(shipped(GetParam()));
    const IdBuffer ids = test::exactIds(*scene, scene->camera());
    for (GridFill fill : {GridFill::Exact, GridFill::Cpu}) {
        Rgba8Image first;
        for (unsigned threads : {1u, 2u, 3u}) {
            FrameOptions opt = test::gridOptions(*scene, 16, 2, fill);
            opt.threads = threads;
            FrameRenderer r(scene, opt);
            const FrameBuffers& b = r.render(&ids, nullptr);
            EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
            Rgba8Image img = toRgba8(b.color);
            if (threads == 1)
                first = img;
            else
                EXPECT_EQ(img.bytes, first.bytes)
                    << GetParam() << " " << gridFillName(fill) << " at " << threads << " threads";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GridShipped,
                         ::testing::Values("default", "scene1", "scene2", "scene3", "csg", "glass",
                                           "spheres1000", "spheres10000"),
                         [](const auto& info) { return info.param; });

// A small sphere that falls between the corners of 32-pixel squares.
const char* kSmallSphere = R"({
  "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 40, "resolution": [128, 96]},
  "lights": [{"position": [-5, 5, -10]}],
  "objects": [
    {"type": "plane", "normal": [0, 0, -1], "offset": -3},
    {"type": "sphere", "center": [0.45, 0.3, 0], "radius": 0.12}]})";

TEST(GridThesis, CornersOnlyMissASmallObjectAndTheIdTestFindsIt) {
    auto scene = test::sceneFromText(kSmallSphere);
    const FrameBuffers ref = reference(scene);
    const ObjectId sphere = objectIdFromIndex(1);
    const size_t spherePixels = size_t(std::count(ref.ids.begin(), ref.ids.end(), sphere));
    ASSERT_GT(spherePixels, 4u);
    FrameOptions opt = test::gridOptions(*scene, 32, 1, GridFill::Exact, false);
    opt.primary = PrimaryMode::Trace;
    {
        FrameRenderer corners(scene, opt);
        const FrameBuffers& b = corners.render();
        EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
        EXPECT_EQ(std::count(b.ids.begin(), b.ids.end(), sphere), 0) << "the corners saw it";
    }
    const IdBuffer ids = test::exactIds(*scene, scene->camera());
    opt.grid.idTest = true;
    FrameRenderer withIds(scene, opt);
    const FrameBuffers& b = withIds.render(&ids, nullptr);
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    EXPECT_EQ(b.ids, ref.ids);
    EXPECT_EQ(toRgba8(b.color).bytes, toRgba8(ref.color).bytes);
}

// The shadow of a small sphere on a plane falls between the corners of a 32-pixel square, all
// four lit: the corners' light key cannot see it, the pyramid from the light over the square
// can (FrameRenderer::shadowBetween), so the square splits and the shadow is traced.
TEST(GridShadows, ASmallShadowBetweenLitCornersIsKept) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "fov": 40, "resolution": [128, 96]},
      "lights": [{"position": [-5, 5, -10]}],
      "objects": [
        {"type": "plane", "normal": [0, 0, -1], "offset": -3},
        {"type": "sphere", "center": [-4.5, 3.2, -4], "radius": 0.15}]})");
    const FrameBuffers ref = reference(scene);
    const IdBuffer ids = test::exactIds(*scene, scene->camera());
    FrameOptions opt = test::gridOptions(*scene, 32, 1, GridFill::Cpu, true);
    opt.primary = PrimaryMode::Trace;
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render(&ids, nullptr);
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    // The shadow is there in the reference: some plane pixels are much darker than the rest.
    const Rgba8Image want = toRgba8(ref.color), got = toRgba8(b.color);
    std::size_t shadowed = 0;
    const int w = want.width;
    for (std::size_t i = 0; i < ref.ids.size(); ++i)
        shadowed += ref.ids[i] == objectIdFromIndex(0) &&
                    want.bytes[4 * i] + 40 < want.bytes[4 * (std::size_t(w) * 48 + 64)];
    ASSERT_GT(shadowed, 2u) << "the test's shadow must fall on the plane";
    const ImageDiff d = compareImages(got, want);
    EXPECT_LE(d.maxAbs, 8) << "the shadow between the corners was interpolated away";
}

// The sphere families' shadows fall between corners everywhere: on the floor, with lit corners
// (a sphere's whole shadow) and unlit ones (light between two shadows).
TEST(GridShadows, TheSphereFamilysShadowsSurviveTheGrid) {
    auto scene = test::cachedScene(shipped("spheres1000"));
    const IdBuffer ids = test::exactIds(*scene, scene->camera());
    FrameOptions opt = test::gridOptions(*scene, 8, 4, GridFill::Cpu, true);
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render(&ids, nullptr);
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    const ImageDiff d = compareImages(toRgba8(b.color), toRgba8(reference(scene).color));
    EXPECT_GT(d.psnr, 50.0) << "without the shadow bound: 36 dB";
}

TEST(GridInterpolation, SmoothDiffuseSurfaceIsCloseToTheReferenceWithFewRays) {
    auto scene = test::sceneFromText(R"({
      "camera": {"position": [0, 8, -3], "look_at": [0, 0, 0], "fov": 50, "resolution": [160, 120]},
      "lights": [{"position": [3, 30, -4]}],
      "materials": {"matte": {"diffuse": [0.7, 0.6, 0.5]}},
      "objects": [{"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "matte"}]})");
    FrameRenderer r(scene, test::gridOptions(*scene, 16, 1, GridFill::Cpu, false));
    const FrameBuffers& b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    ImageDiff d = compareImages(toRgba8(b.color), toRgba8(reference(scene).color));
    EXPECT_GT(d.psnr, 45.0);
    EXPECT_LE(d.maxAbs, 2);
    const GridStats& g = r.stats().grid;
    EXPECT_GT(g.pixels[int(SquareFill::Interpolated)], 160u * 120u * 9 / 10);
    EXPECT_LT(g.samples, 160u * 120u / 50);
    EXPECT_EQ(r.stats().rays.primary, g.samples);
}

TEST(PixelSize, EachBlockRepeatsItsTopLeftPixel) {
    auto scene = test::cachedScene(shipped("scene3"));
    const FrameBuffers ref = reference(scene);
    FrameOptions opt;
    opt.width = scene->cameraDesc.width;
    opt.height = scene->cameraDesc.height;
    opt.pixelSize = 4;
    FrameRenderer r(scene, opt);
    const FrameBuffers& b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    EXPECT_EQ(r.stats().rays.primary, std::uint64_t(opt.width / 4) * std::uint64_t(opt.height / 4));
    for (int y = 0; y < opt.height; ++y)
        for (int x = 0; x < opt.width; ++x)
            ASSERT_EQ(b.color.at(x, y), ref.color.at(x - x % 4, y - y % 4)) << x << "," << y;
}

}  // namespace
}  // namespace paprsek
