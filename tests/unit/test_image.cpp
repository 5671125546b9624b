// Images: 8-bit conversion, atomic PNG writing, reading back, comparison.
#include <gtest/gtest.h>

#include <fstream>

#include "core/image_compare.h"
#include "test_util.h"

namespace paprsek {
namespace {

TEST(Image, ToBytesRoundsClampsAndMarksNonFinite) {
    Image img(4, 1);
    img.at(0, 0) = Rgb(0.5f, -1.0f, 2.0f);
    img.at(1, 0) = Rgb(NAN, 0.0f, 0.0f);
    img.at(2, 0) = Rgb(INFINITY, 0.0f, 0.0f);
    img.at(3, 0) = Rgb(1.0f / 255.0f, 0.0f, 0.0f);
    Rgba8Image b = toRgba8(img);
    EXPECT_EQ(b.bytes[0], 128);
    EXPECT_EQ(b.bytes[1], 0);
    EXPECT_EQ(b.bytes[2], 255);
    EXPECT_EQ(b.bytes[3], 255);
    EXPECT_EQ(b.bytes[4], 255);  // NaN shows magenta
    EXPECT_EQ(b.bytes[5], 0);
    EXPECT_EQ(b.bytes[6], 255);
    EXPECT_EQ(b.bytes[8], 255);
    EXPECT_EQ(b.bytes[12], 1);
}

TEST(Image, PngRoundTripsIntoANewFolderAndLeavesNoTemporaryFile) {
    auto dir = test::tempDir("png");
    Image img(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) img.at(x, y) = Rgb(float(x) / 2, float(y), 0.25f);
    std::string path = (dir / "deep" / "er" / "out.png").string();
    writePng(path, toRgba8(img));
    Rgba8Image back = readImage8(path);
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.bytes, toRgba8(img).bytes);
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir / "deep" / "er")) {
        ++files;
        EXPECT_EQ(e.path().filename(), "out.png");
    }
    EXPECT_EQ(files, 1);
    std::filesystem::remove_all(dir);
}

TEST(Image, WritingIntoAFileThatIsAFolderFailsCleanly) {
    auto dir = test::tempDir("png-bad");
    std::filesystem::create_directories(dir / "taken.png");
    EXPECT_THROW(writePng((dir / "taken.png").string(), toRgba8(Image(2, 2))), Error);
    // Nothing is left behind but the folder that was there.
    int entries = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) ++entries, (void)e;
    EXPECT_EQ(entries, 1);
    std::filesystem::remove_all(dir);
}

TEST(Image, TruncatedAndCorruptFilesAreErrors) {
    auto dir = test::tempDir("png-corrupt");
    std::string good = (dir / "good.png").string();
    writePng(good, toRgba8(Image(16, 16, Rgb(0.5f))));
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream((dir / "cut.png").string(), std::ios::binary)
        << bytes.substr(0, bytes.size() / 2);
    std::ofstream((dir / "junk.png").string(), std::ios::binary) << "not an image at all";
    EXPECT_THROW(readImage8((dir / "cut.png").string()), Error);
    EXPECT_THROW(readImage8((dir / "junk.png").string()), Error);
    EXPECT_THROW(readImage8((dir / "missing.png").string()), Error);
    std::filesystem::remove_all(dir);
}

TEST(ImageCompare, CountsDifferencesAndPsnr) {
    Rgba8Image a{2, 1, {10, 20, 30, 255, 0, 0, 0, 255}};
    Rgba8Image b = a;
    ImageDiff same = compareImages(a, b);
    EXPECT_EQ(same.differingPixels, 0u);
    EXPECT_TRUE(std::isinf(same.psnr));
    b.bytes[4] = 6;
    ImageDiff d = compareImages(a, b);
    EXPECT_EQ(d.differingPixels, 1u);
    EXPECT_EQ(d.maxAbs, 6);
    EXPECT_DOUBLE_EQ(d.meanAbs, 1.0);
    EXPECT_NEAR(d.psnr, 10.0 * std::log10(255.0 * 255.0 / 6.0), 1e-9);
    EXPECT_THROW(compareImages(a, Rgba8Image{1, 1, {0, 0, 0, 255}}), Error);
}

}  // namespace
}  // namespace paprsek
