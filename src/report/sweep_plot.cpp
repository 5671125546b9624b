#include "report/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/image.h"
#include "report/plot.h"
#include "report/raster_text.h"
#include "report/text_out.h"

namespace paprsek {

namespace {

constexpr SweepFamily kFamilies[] = {SweepFamily::Icosphere, SweepFamily::UvSphere,
                                     SweepFamily::PixelError, SweepFamily::Impostor};

const char* familyColour(SweepFamily f) {
    switch (f) {
        case SweepFamily::Icosphere:
            return "#1f5fb4";
        case SweepFamily::UvSphere:
            return "#2a9a3c";
        case SweepFamily::PixelError:
            return "#d2561c";
        case SweepFamily::Impostor:
            return "#8e44ad";
        case SweepFamily::Reference:
            break;
    }
    return "#000000";
}

// Point types of the pngcairo terminal: filled square, filled triangle, open circle (exact).
int modePoint(const std::string& mode) {
    if (mode == "id-raw") return 5;
    if (mode == "id-fallback") return 9;
    if (mode == "id-exact") return 6;
    return 3;
}

std::string countText(double v) {
    char b[32];
    if (v >= 1e6)
        std::snprintf(b, sizeof b, "%.3gM", v / 1e6);
    else if (v >= 1e3)
        std::snprintf(b, sizeof b, "%.3gk", v / 1e3);
    else
        std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}

// A log axis of pixel counts that can show zero: the decades of the positive values and, when
// some are zero, one more decade below a dashed break where the zeros sit, its tic "0".
struct CountScale {
    PlotAxis axis;
    bool zeros = false;
    double zeroAt = 0, breakAt = 0;
    double y(double v) const { return v > 0 ? v : zeroAt; }
    std::string tics() const {
        std::ostringstream t;
        t << "set ytics (";
        const char* sep = "";
        if (zeros) {
            t << "\"0\" " << plotNumber(zeroAt);
            sep = ", ";
        }
        for (double d = zeros ? axis.lo * 10 : axis.lo; d <= axis.hi * 1.0001; d *= 10) {
            t << sep << "\"" << countText(d) << "\" " << plotNumber(d);
            sep = ", ";
        }
        t << ")\nunset mytics\n";
        if (zeros)
            t << "set arrow from graph 0, first " << plotNumber(breakAt) << " to graph 1, first "
              << plotNumber(breakAt) << " nohead dt 2 lc rgb '#888888'\n";
        return t.str();
    }
};

CountScale countScale(const std::vector<double>& values) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    CountScale s;
    for (double v : values) {
        if (v > 0) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        } else {
            s.zeros = true;
        }
    }
    if (!std::isfinite(lo)) lo = hi = 1;
    // A point on a decade's line would sit on the frame: some room either side.
    s.axis = PlotAxis::logFit(lo / 1.4, hi * 1.4);
    if (s.zeros) {
        const double d = s.axis.lo;
        s.axis.lo = d / 10;
        s.zeroAt = d * std::pow(10.0, -0.6);
        s.breakAt = d * std::pow(10.0, -0.25);
    }
    return s;
}

// PSNR in dB, and above a dashed break the band of identical images (infinite PSNR).
struct PsnrScale {
    PlotAxis axis;
    double identicalAt = 0, breakAt = 0;
    double y(double psnr) const { return std::isinf(psnr) ? identicalAt : psnr; }
    std::string tics() const {
        std::ostringstream t;
        t << "set ytics (";
        for (double v = axis.lo; v <= identicalAt - axis.step + 1e-9; v += axis.step)
            t << "\"" << plotNumber(v) << "\" " << plotNumber(v) << ", ";
        t << "\"identical\" " << plotNumber(identicalAt) << ")\nunset mytics\n"
          << "set arrow from graph 0, first " << plotNumber(breakAt) << " to graph 1, first "
          << plotNumber(breakAt) << " nohead dt 2 lc rgb '#888888'\n";
        return t.str();
    }
};

PsnrScale psnrScale(const std::vector<SweepRow>& rows) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const SweepRow& r : rows)
        if (std::isfinite(r.psnr)) {
            lo = std::min(lo, r.psnr);
            hi = std::max(hi, r.psnr);
        }
    if (!std::isfinite(lo)) lo = 20, hi = 40;
    PsnrScale s;
    s.axis = PlotAxis::linearFit(lo, hi, false);
    s.breakAt = s.axis.hi + s.axis.step / 2;
    s.identicalAt = s.axis.hi + s.axis.step;
    s.axis.hi += 1.5 * s.axis.step;
    return s;
}

// The script under construction: data blocks first, then the panels.
struct Script {
    std::ostringstream data, panels;
    int blocks = 0;
    // A data block of (x, y) rows, sorted by x; returns its name.
    std::string block(std::vector<std::pair<double, double>> xy) {
        std::stable_sort(xy.begin(), xy.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        const std::string name = "$s" + std::to_string(++blocks);
        data << name << " << EOD\n";
        for (const auto& [x, y] : xy) data << plotNumber(x) << " " << plotNumber(y) << "\n";
        data << "EOD\n";
        return name;
    }
};

struct Labelled {
    double x, y;  // data
    std::string text;
};

// A panel's labels where they fit, after all its points (data coordinates) are blocked.
void placeLabels(std::ostringstream& g, const PlotPanel& panel, const std::vector<Labelled>& labels,
                 const std::vector<std::pair<double, double>>& points) {
    LabelPlacer placer(panel.area);
    for (const auto& [x, y] : points) placer.blockPoint(panel.px(x), panel.py(y));
    for (const Labelled& l : labels) placer.blockPoint(panel.px(l.x), panel.py(l.y));
    for (const Labelled& l : labels) {
        PixelBox at;
        if (placer.place(panel.px(l.x), panel.py(l.y), l.text, at))
            g << "set label " << gnuplotQuote(l.text) << " at screen "
              << panel.screen(at.x0, (at.y0 + at.y1) / 2)
              << " left front font ',9' tc rgb '#303030'\n";
    }
}

// A panel's frame: its area and key position, title and axis labels.
PlotPanel panelAt(int column, int row, int canvasW, int canvasH) {
    PlotPanel p;
    p.canvasW = canvasW;
    p.canvasH = canvasH;
    p.area.x0 = 115 + column * 800;
    p.area.x1 = p.area.x0 + 420;
    p.area.y0 = 90 + row * 470;
    p.area.y1 = p.area.y0 + 320;
    return p;
}

void beginPanel(std::ostringstream& g, const PlotPanel& p, const std::string& title,
                const std::string& xlabel, const std::string& ylabel) {
    g << "reset\nset grid lc rgb '#dddddd'\n" << p.setup();
    g << "set title " << gnuplotQuote(title) << " font ',11'\n";
    g << "set xlabel " << gnuplotQuote(xlabel) << "\nset ylabel " << gnuplotQuote(ylabel) << "\n";
    g << "set key at screen " << p.screen(p.area.x1 + 20, p.area.y0)
      << " left top Left reverse samplen 2 font ',9' box lc rgb '#cccccc'\n";
}

// The level of each family as one ID-mode row (wrong IDs do not depend on the mode).
std::map<SweepFamily, std::vector<const SweepRow*>> levelRows(const std::vector<SweepRow>& rows) {
    std::map<SweepFamily, std::vector<const SweepRow*>> out;
    for (const char* mode : {"id-raw", "id-fallback", "id-exact"})
        for (const SweepRow& r : rows) {
            if (r.mode != mode || sweepFamily(r.level) == SweepFamily::Reference) continue;
            auto& list = out[sweepFamily(r.level)];
            if (std::none_of(list.begin(), list.end(),
                             [&](const SweepRow* o) { return o->level == r.level; }))
                list.push_back(&r);
        }
    return out;
}

const SweepRow* referenceRow(const std::vector<SweepRow>& rows) {
    for (const SweepRow& r : rows)
        if (r.mode == "trace") return &r;
    return nullptr;
}

PlotAxis triangleAxis(const std::vector<SweepRow>& rows) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (const SweepRow& r : rows)
        if (r.triangles > 0) {
            lo = std::min(lo, double(r.triangles));
            hi = std::max(hi, double(r.triangles));
        }
    return PlotAxis::logFit(lo / 1.4, hi * 1.4);
}

const char* kTrianglesLabel = "triangles the ID pass draws (whole scene, log scale)";

void wrongIdPanel(Script& s, const std::vector<SweepRow>& rows, int W, int H) {
    PlotPanel p = panelAt(0, 0, W, H);
    const auto levels = levelRows(rows);
    std::vector<double> counts;
    for (const auto& [f, list] : levels)
        for (const SweepRow* r : list) counts.push_back(double(r->wrongIds));
    const CountScale scale = countScale(counts);
    p.x = triangleAxis(rows);
    p.y = scale.axis;
    std::ostringstream& g = s.panels;
    beginPanel(g, p, "Wrong IDs: pixels whose buffered object is not the exact first hit",
               kTrianglesLabel, "wrong-ID pixels (log scale; 0 below the break)");
    g << "set format x '%.0s%c'\n" << scale.tics();
    std::vector<Labelled> labels;
    std::string plot;
    for (SweepFamily f : kFamilies) {
        auto it = levels.find(f);
        if (it == levels.end()) continue;
        std::vector<std::pair<double, double>> xy;
        for (const SweepRow* r : it->second) {
            xy.push_back({double(r->triangles), scale.y(double(r->wrongIds))});
            labels.push_back(
                {double(r->triangles), scale.y(double(r->wrongIds)), sweepLevelLabel(r->level)});
        }
        plot += std::string(plot.empty() ? "plot " : ", ") + s.block(xy) +
                " using 1:2 with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '" + familyColour(f) +
                "' title " + gnuplotQuote(sweepFamilyTitle(f));
    }
    placeLabels(g, p, labels, {});
    g << (plot.empty() ? "plot NaN notitle" : plot) << "\n";
}

void timePanel(Script& s, const std::vector<SweepRow>& rows, int W, int H) {
    PlotPanel p = panelAt(1, 0, W, H);
    // The exact mode's rows where there are any: the ID pass and the CPU's share of its frame.
    std::map<SweepFamily, std::vector<const SweepRow*>> byFamily;
    const char* mode = "id-exact";
    if (std::none_of(rows.begin(), rows.end(),
                     [](const SweepRow& r) { return r.mode == "id-exact"; }))
        mode = "id-raw";
    for (const SweepRow& r : rows)
        if (r.mode == mode) byFamily[sweepFamily(r.level)].push_back(&r);
    const SweepRow* ref = referenceRow(rows);
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (const auto& [f, list] : byFamily)
        for (const SweepRow* r : list)
            for (double v : {r->idMs + r->readbackMs, r->cpuMs})
                if (v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
    if (ref && ref->totalMs > 0) lo = std::min(lo, ref->totalMs), hi = std::max(hi, ref->totalMs);
    p.x = triangleAxis(rows);
    p.y = PlotAxis::logFit(lo, hi);
    std::ostringstream& g = s.panels;
    beginPanel(g, p, std::string("Frame time against triangles (") + mode + ", medians)",
               kTrianglesLabel, "ms per frame (log scale; ID pass: draw + readback)");
    g << "set format x '%.0s%c'\nset format y '%g'\n";
    std::string plot;
    for (SweepFamily f : kFamilies) {
        auto it = byFamily.find(f);
        if (it == byFamily.end()) continue;
        std::vector<std::pair<double, double>> id, cpu;
        for (const SweepRow* r : it->second) {
            id.push_back({double(r->triangles), std::max(1e-3, r->idMs + r->readbackMs)});
            cpu.push_back({double(r->triangles), std::max(1e-3, r->cpuMs)});
        }
        const std::string colour = familyColour(f), name = sweepFamilyTitle(f);
        plot += std::string(plot.empty() ? "plot " : ", ") + s.block(id) +
                " using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 lc rgb '" + colour + "' title " +
                gnuplotQuote(name + ": ID pass") + ", " + s.block(cpu) +
                " using 1:2 with linespoints lw 1.5 dt 2 pt 4 ps 0.7 lc rgb '" + colour +
                "' title " + gnuplotQuote(name + ": CPU");
    }
    if (ref)
        plot += std::string(plot.empty() ? "plot " : ", ") + plotNumber(ref->totalMs) +
                " with lines lw 2 lc rgb '#000000' title " +
                gnuplotQuote(
                    "trace, no ID pass: " + plotNumber(std::round(ref->totalMs * 10) / 10) + " ms");
    g << (plot.empty() ? "plot NaN notitle" : plot) << "\n";
}

void tradeOffPanel(Script& s, const std::vector<SweepRow>& rows, int W, int H) {
    PlotPanel p = panelAt(0, 1, W, H);
    const PsnrScale scale = psnrScale(rows);
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (const SweepRow& r : rows)
        if (r.totalMs > 0) lo = std::min(lo, r.totalMs), hi = std::max(hi, r.totalMs);
    // Frame times spread over more than a factor of four on a log axis (the fine levels' slow
    // ID pass would squeeze the rest to one side), with tics at 1, 2 and 5 of each decade.
    const bool logTime = std::isfinite(lo) && hi > 4 * lo;
    std::string timeTics;
    if (logTime) {
        p.x = PlotAxis{lo / 1.12, hi * 1.12, true};
        for (double d = std::pow(10.0, std::floor(std::log10(p.x.lo))); d <= p.x.hi; d *= 10)
            for (double m : {1.0, 2.0, 5.0})
                if (d * m >= p.x.lo && d * m <= p.x.hi)
                    timeTics += (timeTics.empty() ? "" : ", ") + plotNumber(d * m);
    } else {
        p.x = PlotAxis::linearFit(lo, hi, false);
    }
    p.y = scale.axis;
    std::ostringstream& g = s.panels;
    beginPanel(g, p, "The trade-off: accuracy against frame time",
               logTime ? "ms per frame (median, ID pass and CPU; log scale)"
                       : "ms per frame (median, ID pass and CPU)",
               "PSNR against the reference (dB)");
    if (logTime) g << "set xtics (" << timeTics << ")\nset mxtics 10\n";
    g << scale.tics();
    // Each level labelled once, at its least exact point (id-raw's where measured).
    std::vector<Labelled> labels;
    for (const auto& [family, list] : levelRows(rows))
        for (const SweepRow* r : list)
            if (!std::isinf(r->psnr))
                labels.push_back({r->totalMs, r->psnr, sweepLevelLabel(r->level)});
    std::string plot;
    std::vector<std::pair<double, double>> points;
    for (const SweepSeries& series : sweepSeries(rows)) {
        std::vector<std::pair<double, double>> xy;
        for (const SweepRow* r : series.rows) xy.push_back({r->totalMs, scale.y(r->psnr)});
        points.insert(points.end(), xy.begin(), xy.end());
        const bool ref = series.family == SweepFamily::Reference;
        const std::string title = ref ? "trace (the exact reference)"
                                      : std::string(sweepFamilyTitle(series.family)) + ", " +
                                            series.mode +
                                            (series.mode == "id-exact" ? " (exact)" : "");
        plot += std::string(plot.empty() ? "plot " : ", ") + s.block(xy) +
                " using 1:2 with points pt " + std::to_string(modePoint(series.mode)) + " ps " +
                (ref                         ? "2.2"
                 : series.mode == "id-exact" ? "1.4"
                                             : "1.0") +
                " lw 1.5 lc rgb '" + familyColour(series.family) + "' title " + gnuplotQuote(title);
    }
    placeLabels(g, p, labels, points);
    g << (plot.empty() ? "plot NaN notitle" : plot) << "\n";
}

void exactnessPanel(Script& s, const std::vector<SweepRow>& rows, int W, int H) {
    PlotPanel p = panelAt(1, 1, W, H);
    std::vector<double> counts;
    for (const SweepRow& r : rows) {
        if (r.mode == "id-exact") counts.push_back(double(r.retraced));
        if (r.mode == "id-fallback") counts.push_back(double(r.fallback));
    }
    const CountScale scale = countScale(counts);
    p.x = triangleAxis(rows);
    p.y = scale.axis;
    std::ostringstream& g = s.panels;
    beginPanel(g, p, "What exactness costs: pixels traced again", kTrianglesLabel,
               "pixels re-traced or fallen back (log; 0 below the break)");
    g << "set format x '%.0s%c'\n" << scale.tics();
    std::string plot;
    for (const SweepSeries& series : sweepSeries(rows)) {
        const bool exact = series.mode == "id-exact";
        if (!exact && series.mode != "id-fallback") continue;
        std::vector<std::pair<double, double>> xy;
        for (const SweepRow* r : series.rows)
            xy.push_back(
                {double(r->triangles), scale.y(double(exact ? r->retraced : r->fallback))});
        plot += std::string(plot.empty() ? "plot " : ", ") + s.block(xy) +
                " using 1:2 with linespoints lw 1.5 pt 7 ps 0.7 " + (exact ? "" : "dt 2 ") +
                "lc rgb '" + familyColour(series.family) + "' title " +
                gnuplotQuote(std::string(sweepFamilyTitle(series.family)) +
                             (exact ? ": id-exact" : ": id-fallback"));
    }
    g << (plot.empty() ? "plot NaN notitle" : plot) << "\n";
}

}  // namespace

std::string writeSweepPlot(const std::string& dir, const SweepInfo& info,
                           const std::vector<SweepRow>& rows) {
    const int W = 1600, H = 980;
    const std::filesystem::path d(dir);
    Script s;
    wrongIdPanel(s, rows, W, H);
    timePanel(s, rows, W, H);
    tradeOffPanel(s, rows, W, H);
    exactnessPanel(s, rows, W, H);
    std::ostringstream gp;
    gp << "# paprsek sweep's plot, written by paprsek from the sweep's rows\n"
       << s.data.str() << "set terminal pngcairo size " << W << "," << H
       << " font 'Sans,9' noenhanced background rgb 'white'\nset output "
       << gnuplotQuote((d / "sweep.png").string()) << "\nset multiplot title "
       << gnuplotLines({"paprsek sweep of " +
                            std::filesystem::path(info.scene).filename().string() + " at " +
                            std::to_string(info.width) + "x" + std::to_string(info.height) + ", " +
                            std::to_string(info.frames) +
                            (info.frames == 1 ? " frame" : " frames") + " a row (medians)",
                        info.machine})
       << " font ',12'\n"
       << s.panels.str() << "unset multiplot\n";
    return runGnuplot((d / "sweep.gp").string(), gp.str());
}

int writeContactSheet(const std::string& dir, const SweepInfo& info,
                      const std::vector<SweepRow>& rows) {
    const std::filesystem::path d(dir);
    struct Cell {
        const SweepRow* row;
        Rgba8Image image;
    };
    std::map<SweepFamily, std::vector<Cell>> families;
    for (const auto& [family, list] : levelRows(rows)) {
        std::vector<const SweepRow*> sorted = list;
        std::stable_sort(sorted.begin(), sorted.end(), [](const SweepRow* a, const SweepRow* b) {
            return a->triangles < b->triangles;
        });
        for (const SweepRow* r : sorted) {
            const std::filesystem::path file = d / ("wrong-ids-" + fileSafe(r->level) + ".png");
            if (!std::filesystem::exists(file)) continue;
            families[family].push_back({r, readImage8(file.string())});
        }
    }
    if (families.empty()) return 0;
    // Thumbnails at most 240 pixels wide, an integer fraction of the frame.
    int frameW = 0, frameH = 0;
    for (const auto& [f, cells] : families)
        for (const Cell& c : cells)
            frameW = std::max(frameW, c.image.width), frameH = std::max(frameH, c.image.height);
    const int shrink = std::max(1, (frameW + 239) / 240);
    const int tw = (frameW + shrink - 1) / shrink, th = (frameH + shrink - 1) / shrink;
    const int scale = 2, lineH = 20, captionH = 2 * lineH + 6, pad = 12;
    const int titleH = 2 * lineH + 2 * pad;
    auto caption = [](const SweepRow& r) { return countText(double(r.wrongIds)) + " wrong IDs"; };
    int labelW = 0, cellW = tw;
    std::size_t columns = 0;
    for (const auto& [f, cells] : families) {
        labelW = std::max(labelW, textWidth(sweepFamilyTitle(f), scale) + 2 * pad);
        columns = std::max(columns, cells.size());
        for (const Cell& c : cells)
            cellW = std::max({cellW, textWidth(sweepLevelLabel(c.row->level), scale),
                              textWidth(caption(*c.row), scale)});
    }
    const std::string mode = families.begin()->second.front().row->mode;
    const std::string title = "wrong-ID pixels (magenta) of " + mode + " per tessellation level: " +
                              std::filesystem::path(info.scene).filename().string();
    const std::string note = "a thumbnail pixel is magenta where any frame pixel it covers is; " +
                             std::to_string(frameW) + "x" + std::to_string(frameH) +
                             " frames shown at 1/" + std::to_string(shrink);
    Rgba8Image sheet;
    sheet.width = std::max({labelW + int(columns) * (cellW + pad) + pad,
                            textWidth(title, scale) + 2 * pad, textWidth(note, scale) + 2 * pad});
    sheet.height = titleH + int(families.size()) * (th + captionH + pad) + pad;
    sheet.bytes.assign(std::size_t(sheet.width) * std::size_t(sheet.height) * 4, 255);
    drawText(sheet, pad, pad, title, scale, 20, 20, 20);
    drawText(sheet, pad, pad + lineH, note, scale, 110, 110, 110);
    int y = titleH;
    for (const auto& [family, cells] : families) {
        drawText(sheet, pad, y + th / 2 - textHeight(scale) / 2, sweepFamilyTitle(family), scale,
                 20, 20, 20);
        int x = labelW;
        for (const Cell& c : cells) {
            for (int ty = 0; ty < th; ++ty)
                for (int tx = 0; tx < tw; ++tx) {
                    // The block's mean colour, or magenta where any pixel of it is.
                    unsigned sum[3] = {0, 0, 0}, n = 0;
                    bool wrong = false;
                    for (int sy = ty * shrink; sy < std::min(c.image.height, (ty + 1) * shrink);
                         ++sy)
                        for (int sx = tx * shrink; sx < std::min(c.image.width, (tx + 1) * shrink);
                             ++sx) {
                            const std::uint8_t* p =
                                &c.image.bytes[(std::size_t(sy) * std::size_t(c.image.width) +
                                                std::size_t(sx)) *
                                               4];
                            wrong = wrong || (p[0] == 255 && p[1] == 0 && p[2] == 255);
                            for (int k = 0; k < 3; ++k) sum[k] += p[k];
                            ++n;
                        }
                    if (n == 0) continue;
                    std::uint8_t* q = &sheet.bytes[(std::size_t(y + ty) * std::size_t(sheet.width) +
                                                    std::size_t(x + tx)) *
                                                   4];
                    for (int k = 0; k < 3; ++k)
                        q[k] = wrong ? (k == 1 ? 0 : 255) : std::uint8_t(sum[k] / n);
                }
            drawText(sheet, x, y + th + 4, sweepLevelLabel(c.row->level), scale, 20, 20, 20);
            drawText(sheet, x, y + th + 4 + lineH, caption(*c.row), scale, 110, 110, 110);
            x += cellW + pad;
        }
        y += th + captionH + pad;
    }
    writePng((d / "contact-sheet.png").string(), sheet);
    return int(std::accumulate(families.begin(), families.end(), std::size_t(0),
                               [](std::size_t a, const auto& f) { return a + f.second.size(); }));
}

}  // namespace paprsek
