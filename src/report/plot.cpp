#include "report/plot.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/image.h"

namespace paprsek {

double PlotAxis::unit(double v) const {
    if (log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
}

PlotAxis PlotAxis::logFit(double minPositive, double max) {
    if (!(minPositive > 0) || !std::isfinite(minPositive)) minPositive = 1;
    if (!(max >= minPositive) || !std::isfinite(max)) max = minPositive;
    PlotAxis a;
    a.log = true;
    a.lo = std::pow(10.0, std::floor(std::log10(minPositive)));
    a.hi = std::pow(10.0, std::ceil(std::log10(max) + 1e-9));
    if (a.hi <= a.lo) a.hi = a.lo * 10;
    return a;
}

PlotAxis PlotAxis::linearFit(double min, double max, bool fromZero) {
    if (!std::isfinite(min) || !std::isfinite(max) || max < min) min = max = 0;
    if (fromZero) min = std::min(0.0, min);
    double span = max - min;
    if (span <= 0) span = std::max(1.0, std::abs(max));
    // The smallest step of 1, 2 or 5 times a power of ten that makes at most five intervals.
    const double raw = span / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / p <= 1 ? p : raw / p <= 2 ? 2 * p : raw / p <= 5 ? 5 * p : 10 * p;
    PlotAxis a;
    a.lo = fromZero ? min : std::floor(min / step) * step;
    a.hi = std::ceil(max / step - 1e-9) * step;
    if (a.hi <= a.lo) a.hi = a.lo + step;
    a.step = step;
    return a;
}

// Measured on pngcairo's Sans at 9 pt: about 6 px a character in words, 7 in digits; the
// wider is taken, so that a box is never smaller than its text.
double textWidthPx(const std::string& s, double pt) {
    return double(s.size()) * 0.78 * pt;
}
double textHeightPx(double pt) {
    return 1.55 * pt;
}

std::string PlotPanel::setup() const {
    std::ostringstream g;
    const double W = canvasW, H = canvasH;
    g << "set lmargin at screen " << area.x0 / W << "\nset rmargin at screen " << area.x1 / W
      << "\nset tmargin at screen " << 1 - area.y0 / H << "\nset bmargin at screen "
      << 1 - area.y1 / H << "\n";
    g << (x.log ? "set logscale x\n" : "unset logscale x\n")
      << (y.log ? "set logscale y\n" : "unset logscale y\n");
    g << "set xrange [" << x.lo << ":" << x.hi << "]\nset yrange [" << y.lo << ":" << y.hi << "]\n";
    return g.str();
}

std::string PlotPanel::screen(double xPx, double yPx) const {
    std::ostringstream s;
    s << xPx / canvasW << "," << 1 - yPx / canvasH;
    return s.str();
}

bool LabelPlacer::place(double x, double y, const std::string& text, PixelBox& where, double pt) {
    const double w = textWidthPx(text, pt), h = textHeightPx(pt), gap = 7;
    // Right of the point, above, below, left, then its four corners; never further, where a
    // label would seem to name another point.
    const double cand[][2] = {{x + gap, y},         {x - w / 2, y - h - 2}, {x - w / 2, y + 3},
                              {x - gap - w, y},     {x + gap, y - h - 2},   {x + gap, y + 3},
                              {x - gap - w, y - h}, {x - gap - w, y + 3}};
    for (const auto& c : cand) {
        const double cy = c[1] + (c[1] == y ? -h / 2 : 0);
        const PixelBox b{c[0], cy, c[0] + w, cy + h};
        if (!b.inside(bounds_)) continue;
        bool free = true;
        for (const PixelBox& t : taken_) free = free && !b.overlaps(t);
        for (const PixelBox& t : placed_) free = free && !b.overlaps(t);
        if (!free) continue;
        placed_.push_back(b);
        where = b;
        return true;
    }
    return false;
}

std::string plotNumber(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string gnuplotQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        out += c;
        if (c == '\'') out += '\'';
    }
    return out + "'";
}

std::string gnuplotLines(const std::vector<std::string>& lines) {
    std::string out = "\"";
    for (size_t i = 0; i < lines.size(); ++i) {
        if (i) out += "\\n";
        for (char c : lines[i]) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
    }
    return out + "\"";
}

std::string runGnuplot(const std::string& scriptPath, const std::string& script) {
    writeFileAtomic(scriptPath, script);
    const std::string cmd = "gnuplot " + gnuplotQuote(scriptPath) + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return "cannot start gnuplot";
    char buf[512];
    std::string out;
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    const int rc = pclose(p);
    if (rc == 0) return "";
    if (out.empty() || rc == 127 << 8)
        return "is gnuplot-nox installed? scripts/setup.sh installs it";
    // gnuplot echoes the failing line first; its message follows.
    std::istringstream lines(out);
    std::string line, message;
    while (std::getline(lines, line))
        if (line.find("line ") != std::string::npos || message.empty()) message = line;
    return message;
}

}  // namespace paprsek
