// The sweep's and the bench's pictures and page: label placement, series order, the data read
// back, the contact sheet and the text drawn into it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "core/image.h"
#include "report/bench_data.h"
#include "report/bench_plot.h"
#include "report/plot.h"
#include "report/raster_text.h"
#include "report/sweep_data.h"
#include "report/sweep_plot.h"
#include "report/text_out.h"
#include "test_util.h"

namespace paprsek {
namespace {

TEST(Report, PlacedLabelsOverlapNothingAndStayInTheirArea) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const PixelBox area{100, 50, 500, 350};
    for (int trial = 0; trial < 20; ++trial) {
        LabelPlacer placer(area);
        std::vector<PixelBox> points;
        std::vector<std::pair<double, double>> xy;
        for (int i = 0; i < 40; ++i) {
            // Clustered points, as a sweep's levels cluster at small triangle counts.
            const double x = 100 + 400 * u(rng) * u(rng), y = 50 + 300 * u(rng);
            xy.push_back({x, y});
            placer.blockPoint(x, y);
            points.push_back({x - 5, y - 5, x + 5, y + 5});
        }
        int placed = 0;
        for (const auto& [x, y] : xy) {
            PixelBox at;
            if (!placer.place(x, y, "0.25 px error", at)) continue;
            ++placed;
            EXPECT_TRUE(at.inside(area));
            // Near its point: it touches a box a label's height around it.
            const double h = textHeightPx();
            EXPECT_LE(std::max(at.x0 - x, x - at.x1), 8.0);
            EXPECT_LE(std::max(at.y0 - y, y - at.y1), h + 3);
            for (const PixelBox& p : points) EXPECT_FALSE(at.overlaps(p));
        }
        const auto& boxes = placer.placed();
        EXPECT_EQ(int(boxes.size()), placed);
        EXPECT_GT(placed, 5) << "a crowded panel still gets labels";
        for (size_t i = 0; i < boxes.size(); ++i)
            for (size_t j = i + 1; j < boxes.size(); ++j)
                EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << i << " and " << j;
    }
}

TEST(Report, AxesCoverTheirData) {
    const PlotAxis l = PlotAxis::logFit(114, 19254);
    EXPECT_EQ(l.lo, 100);
    EXPECT_EQ(l.hi, 100000);
    EXPECT_NEAR(l.unit(1000), 1.0 / 3.0, 1e-12);
    const PlotAxis z = PlotAxis::linearFit(21.6, 43.8, false);
    EXPECT_LE(z.lo, 21.6);
    EXPECT_GE(z.hi, 43.8);
    EXPECT_GT(z.step, 0);
    EXPECT_LE((z.hi - z.lo) / z.step, 6.0 + 1e-9);
    const PlotAxis f = PlotAxis::linearFit(3, 760, true);
    EXPECT_EQ(f.lo, 0);
    EXPECT_GE(f.hi, 760);
}

TEST(Report, SweepLevelsFallIntoTheirFamiliesWithUnits) {
    EXPECT_EQ(sweepFamily("reference"), SweepFamily::Reference);
    EXPECT_EQ(sweepFamily("1280"), SweepFamily::Icosphere);
    EXPECT_EQ(sweepFamily("uv:8x6"), SweepFamily::UvSphere);
    EXPECT_EQ(sweepFamily("0.5px"), SweepFamily::PixelError);
    EXPECT_EQ(sweepLevelLabel("1280"), "1280 tri/sphere");
    EXPECT_EQ(sweepLevelLabel("uv:30x22"), "UV 30x22");
    EXPECT_EQ(sweepLevelLabel("0.5px"), "0.5 px error");
}

std::vector<SweepRow> someRows() {
    std::vector<SweepRow> rows;
    auto add = [&](std::string level, std::string mode, std::size_t tris, double ms,
                   std::size_t wrong, double psnr) {
        SweepRow r;
        r.level = std::move(level);
        r.mode = std::move(mode);
        r.triangles = tris;
        r.idMs = ms / 4;
        r.readbackMs = 0.2;
        r.cpuMs = ms;
        r.totalMs = ms + ms / 4 + 0.2;
        r.wrongIds = wrong;
        r.retraced = mode == "id-exact" ? 5000 : 0;
        r.psnr = mode == "id-exact" ? INFINITY : psnr;
        rows.push_back(r);
    };
    add("reference", "trace", 0, 20, 0, INFINITY);
    // In the sweep's order: the levels as given, not by triangles.
    for (const char* mode : {"id-raw", "id-exact"}) {
        add("5120", mode, 615368, 70, 114, 43.8);
        add("20", mode, 3368, 22, 19254, 21.6);
        add("1px", mode, 22328, 23, 2885, 30.5);
        add("320", mode, 39368, 23, 1498, 33.4);
        add("4px", mode, 4328, 21, 14910, 22.9);
        add("uv:30x22", mode, 152168, 22, 448, 38.4);
        add("0.25px", mode, 98888, 27, 0, 37.1);
        add("uv:8x6", mode, 10568, 22, 5678, 27.5);
    }
    return rows;
}

TEST(Report, EverySweepSeriesIsInTheOrderOfItsTriangles) {
    std::vector<SweepRow> rows = someRows();
    std::shuffle(rows.begin(), rows.end(), std::mt19937(3));
    const std::vector<SweepSeries> series = sweepSeries(rows);
    std::size_t total = 0;
    for (const SweepSeries& s : series) {
        total += s.rows.size();
        for (size_t i = 1; i < s.rows.size(); ++i)
            EXPECT_LE(s.rows[i - 1]->triangles, s.rows[i]->triangles) << s.mode;
        for (const SweepRow* r : s.rows) {
            EXPECT_EQ(sweepFamily(r->level), s.family);
            EXPECT_EQ(r->mode, s.mode);
        }
    }
    EXPECT_EQ(total, rows.size());
    EXPECT_EQ(series.size(), 1u + 3u * 2u);  // the reference, three families in two modes
}

// A bench run's machine and size, and a row of it, for the JSON and plot tests.
BenchRun someBenchRun() {
    BenchRun run;
    run.machine = {"CPU", "avx2", "llvmpipe", "Embree 3", 2, 8};
    run.width = 64;
    run.height = 48;
    return run;
}
BenchRecord someBenchRecord(const std::string& scene, const std::string& config, double psnr) {
    BenchRecord r;
    r.scene = scene;
    r.config = config;
    r.fps = 50;
    r.totalMs = 20;
    r.minMs = 19;
    r.maxMs = 25;
    r.psnr = psnr;
    return r;
}

TEST(Report, SweepAndBenchJsonReadBackAsWritten) {
    const auto dir = test::tempDir("report-json");
    const std::vector<SweepRow> rows = someRows();
    SweepInfo info{"a \"quoted\"\tscene.json", "machine", "paprsek sweep x", 640, 480, 3};
    writeFileAtomic((dir / "sweep.json").string(), sweepJson(info, rows));
    SweepInfo back;
    const std::vector<SweepRow> read = readSweepJson((dir / "sweep.json").string(), back);
    EXPECT_EQ(back.scene, info.scene);
    EXPECT_EQ(back.command, info.command);
    EXPECT_EQ(back.frames, 3);
    ASSERT_EQ(read.size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(read[i].level, rows[i].level);
        EXPECT_EQ(read[i].wrongIds, rows[i].wrongIds);
        EXPECT_NEAR(read[i].totalMs, rows[i].totalMs, 1e-4);
        EXPECT_EQ(std::isinf(read[i].psnr), std::isinf(rows[i].psnr)) << i;
    }

    BenchRun run = someBenchRun();
    run.command = "paprsek bench";
    BenchRecord r = someBenchRecord("scene1", "trace", INFINITY);
    run.records = {r, r};
    run.records[1].lightSeries = true;
    run.records[1].lights = 4;
    run.records[1].psnr = 31.5;
    BenchRecord kernel = r;
    kernel.config = "shadow rays";
    kernel.psnr = NAN;
    run.records.push_back(kernel);
    writeFileAtomic((dir / "b.json").string(), benchJson(run));
    const BenchRun b = readBenchJson((dir / "b.json").string());
    EXPECT_EQ(b.machine.line(), run.machine.line());
    EXPECT_EQ(b.command, run.command);
    ASSERT_EQ(b.records.size(), 3u);
    EXPECT_FALSE(b.records[0].lightSeries);
    EXPECT_TRUE(b.records[1].lightSeries);
    EXPECT_EQ(b.records[1].label(), "trace (lights 4)");
    EXPECT_TRUE(std::isinf(b.records[0].psnr));
    EXPECT_NEAR(b.records[1].psnr, 31.5, 1e-9);
    EXPECT_TRUE(std::isnan(b.records[2].psnr));
    EXPECT_TRUE(b.records[2].kernelOnly());
    // Below kAccurateDb a row is approximate; identical and imageless rows are not.
    EXPECT_FALSE(b.records[0].approximate());
    EXPECT_TRUE(b.records[1].approximate());
    EXPECT_FALSE(b.records[2].approximate());
    EXPECT_TRUE(b.records[0].gridMs.empty());
    EXPECT_EQ(b.records[0].maxMs, 25);

    // A file from before light_series: a configuration seen again in a scene is one.
    {
        std::ofstream old(dir / "old.json");
        old << R"({"machine": {"cpu": "c", "threads": 2, "simd": "avx2", "gl_renderer": "g"},
            "width": 8, "height": 6, "records": [
            {"scene": "s", "config": "trace", "lights": 1, "frames": 3, "fps": 9,
             "ms": {"total": 1}, "mrays": {}, "psnr_db": null},
            {"scene": "s", "config": "trace", "lights": 2, "frames": 3, "fps": 8,
             "ms": {"total": 1}, "mrays": {}, "psnr_db": 40}]})";
    }
    const BenchRun o = readBenchJson((dir / "old.json").string());
    ASSERT_EQ(o.records.size(), 2u);
    EXPECT_FALSE(o.records[0].lightSeries);
    EXPECT_TRUE(o.records[1].lightSeries);
    EXPECT_TRUE(std::isinf(o.records[0].psnr)) << "null meant identical then";
    EXPECT_THROW(readBenchJson((dir / "sweep.json").string()), Error);
}

TEST(Report, DrawnTextKeepsItsLastCharacter) {
    auto inked = [](const std::string& s) {
        Rgba8Image img;
        img.width = 400;
        img.height = 40;
        img.bytes.assign(400 * 40 * 4, 255);
        drawText(img, 2, 2, s, 2, 0, 0, 0);
        int n = 0;
        for (size_t i = 0; i < img.bytes.size(); i += 4) n += img.bytes[i] == 0;
        return n;
    };
    // Each character of a short string is drawn, the last one too (a buffer too small for
    // stb_easy_font's quads drops the end silently).
    EXPECT_GT(inked("UV 8x6"), inked("UV 8x"));
    EXPECT_GT(inked("XXXXXXXX"), inked("XXXXXXX"));
    EXPECT_EQ(textWidth("abc", 2), 2 * textWidth("abc", 1));
}

TEST(Report, ContactSheetKeepsASingleWrongPixelMagentaAndCaptionsEachLevel) {
    const auto dir = test::tempDir("report-sheet");
    const std::vector<SweepRow> rows = someRows();
    int written = 0;
    for (const char* level : {"20", "320", "uv:8x6", "1px"}) {
        Rgba8Image img;
        img.width = 720;  // shown at 1/3
        img.height = 90;
        img.bytes.assign(std::size_t(img.width) * std::size_t(img.height) * 4, 0);
        for (size_t i = 3; i < img.bytes.size(); i += 4) img.bytes[i] = 255;
        std::uint8_t* p = &img.bytes[(std::size_t(40) * 720 + 301) * 4];
        p[0] = 255, p[1] = 0, p[2] = 255;  // one wrong pixel
        writePng((dir / ("wrong-ids-" + fileSafe(level) + ".png")).string(), img);
        ++written;
    }
    SweepInfo info{"s.json", "", "", 720, 90, 1};
    EXPECT_EQ(writeContactSheet(dir.string(), info, rows), written);
    const Rgba8Image sheet = readImage8((dir / "contact-sheet.png").string());
    int magenta = 0;
    for (size_t i = 0; i < sheet.bytes.size(); i += 4)
        magenta += sheet.bytes[i] == 255 && sheet.bytes[i + 1] == 0 && sheet.bytes[i + 2] == 255;
    EXPECT_EQ(magenta, written) << "one thumbnail pixel for each frame's one wrong pixel";
    // Three family rows of 30-pixel thumbnails with captions, not one long strip.
    EXPECT_GT(sheet.height, 3 * 30);
    // Without the images there is no sheet.
    const auto empty = test::tempDir("report-sheet-empty");
    EXPECT_EQ(writeContactSheet(empty.string(), info, rows), 0);
    EXPECT_FALSE(std::filesystem::exists(empty / "contact-sheet.png"));
}

TEST(Report, TextOutEscapesWhatJsonAndFileNamesCannotHold) {
    EXPECT_EQ(jsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
    EXPECT_EQ(jsonNumber(INFINITY), "null");
    EXPECT_EQ(fileSafe("uv:8x6 a/b"), "uv_8x6_a_b");
    EXPECT_EQ(gnuplotQuote("it's"), "'it''s'");
    EXPECT_EQ(gnuplotLines({"a \"b\"", "c"}), "\"a \\\"b\\\"\\nc\"");
}

// A grid row's phases come back from the JSON, and the plot draws a row below kAccurateDb apart
// (grey) with its PSNR beside its speed, an accurate one in the own colour with its PSNR.
TEST(Report, BenchRowsBelowTheBoundAreMarkedAndTheirPhasesReadBack) {
    const auto dir = test::tempDir("report-accuracy");
    BenchRun run = someBenchRun();
    BenchRecord r = someBenchRecord("scene3", "subsample 20x15", 39.09);
    r.fps = 66.4;
    r.gridMs = {1.5, 2.5, 3.5, 4.5};
    BenchRecord fine = r;
    fine.config = "subsample 80x60";
    fine.psnr = 46.9;
    fine.gridMs.clear();
    run.records = {r, fine};
    writeFileAtomic((dir / "b.json").string(), benchJson(run));
    const BenchRun b = readBenchJson((dir / "b.json").string());
    ASSERT_EQ(b.records.size(), 2u);
    EXPECT_EQ(b.records[0].gridMs, r.gridMs);
    EXPECT_TRUE(b.records[1].gridMs.empty());
    EXPECT_TRUE(b.records[0].approximate());
    EXPECT_FALSE(b.records[1].approximate());

    writeBenchPlot((dir / "b.png").string(), b);  // the script is written whether gnuplot runs
    std::ifstream in(dir / "b.gp");
    const std::string gp((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(gp.find("66.4 fps at 39.1 dB, below 40"), std::string::npos) << gp;
    EXPECT_NE(gp.find("66.4 fps at 46.9 dB"), std::string::npos) << gp;
    EXPECT_NE(gp.find("#b8b8b8"), std::string::npos) << "the grey bars";
}

}  // namespace
}  // namespace paprsek
