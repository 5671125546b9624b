// What paprsek's plots share: panels whose pixel geometry is fixed (so that text can be placed
// where it collides with nothing), axes with a break for values a log axis cannot show, and
// gnuplot, which draws them (scripts/setup.sh installs gnuplot-nox).
#pragma once

#include <string>
#include <vector>

namespace paprsek {

// A rectangle in canvas pixels, y down.
struct PixelBox {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool overlaps(const PixelBox& o) const {
        return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
    }
    bool inside(const PixelBox& o) const {
        return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1;
    }
};

struct PlotAxis {
    double lo = 0, hi = 1;
    bool log = false;
    double step = 0;              // linear: the tic step linearFit chose
    double unit(double v) const;  // 0 at lo, 1 at hi
    // Decades around [minPositive, max] (log), or rounded ends from 0 or the data (linear).
    static PlotAxis logFit(double minPositive, double max);
    static PlotAxis linearFit(double min, double max, bool fromZero);
};

// The text size of the plots' font ("Sans,9" on the pngcairo terminal), for placement.
constexpr double kPlotFontPt = 9.0;
double textWidthPx(const std::string& s, double pt = kPlotFontPt);
double textHeightPx(double pt = kPlotFontPt);

// One panel of a multiplot: its plot area in pixels of a canvas, and its axes.
struct PlotPanel {
    int canvasW = 0, canvasH = 0;
    PixelBox area;
    PlotAxis x, y;
    double px(double v) const { return area.x0 + x.unit(v) * (area.x1 - area.x0); }
    double py(double v) const { return area.y1 - y.unit(v) * (area.y1 - area.y0); }
    // gnuplot lines that fix the area (margins at screen positions) and the ranges and scales.
    std::string setup() const;
    // Screen coordinates (0..1, y up) of a pixel, for gnuplot's "at screen".
    std::string screen(double xPx, double yPx) const;
};

// Labels that do not collide: each is tried at a few places around its point, in order, and
// kept at the first where its box overlaps nothing placed or blocked and lies within the bounds;
// a label that fits nowhere is left out (its point still has the key and the tables).
class LabelPlacer {
  public:
    explicit LabelPlacer(PixelBox bounds) : bounds_(bounds) {}
    void block(const PixelBox& b) { taken_.push_back(b); }
    void blockPoint(double x, double y, double radius = 5.0) {
        block({x - radius, y - radius, x + radius, y + radius});
    }
    // The label's box if placed (its text starts at x0 and is centred on (y0 + y1) / 2).
    bool place(double x, double y, const std::string& text, PixelBox& where,
               double pt = kPlotFontPt);
    const std::vector<PixelBox>& placed() const { return placed_; }

  private:
    PixelBox bounds_;
    std::vector<PixelBox> taken_, placed_;
};

// A number as the plots' scripts write it (six significant digits).
std::string plotNumber(double v);

// A gnuplot string literal: single-quoted, its quotes doubled.
std::string gnuplotQuote(const std::string& s);
// Lines of text as one double-quoted gnuplot string ("\n" between them).
std::string gnuplotLines(const std::vector<std::string>& lines);

// Writes `script` to `scriptPath` and runs gnuplot on it. Returns "" or what went wrong in one
// line (gnuplot missing, or its first error).
std::string runGnuplot(const std::string& scriptPath, const std::string& script);

}  // namespace paprsek
