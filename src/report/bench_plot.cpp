#include "report/bench_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "report/plot.h"
#include "report/text_out.h"

namespace paprsek {

namespace {

const char* kOwn = "#1f5fb4";
const char* kPeer = "#e08a1e";
const char* kApproximate = "#b8b8b8";  // a row whose image is below kAccurateDb

// A value and its spread: the row's frames from slowest to fastest, as the same quantity; a
// frame row's accuracy ("50.2 dB", empty where identical or without an image).
struct Bar {
    std::string name;
    double value, lo, hi;
    bool peer;
    std::string accuracy;
    bool approximate = false;
};

Bar frameBar(const BenchRecord& r) {
    const double lo = r.maxMs > 0 ? 1000.0 / r.maxMs : r.fps,
                 hi = r.minMs > 0 ? 1000.0 / r.minMs : r.fps;
    Bar b{r.config, r.fps, lo, hi, r.peer(), "", false};
    if (std::isfinite(r.psnr)) b.accuracy = fixedNumber(r.psnr, 1) + " dB";
    b.approximate = r.approximate();
    if (b.approximate) b.accuracy += ", below " + fixedNumber(kAccurateDb, 0);
    return b;
}

// Mrays/s of a kernel row; the spread scales with its frames' (the rays are the same each time).
Bar kernelBar(const BenchRecord& r) {
    const double v = r.config.find("shadow") != std::string::npos ? r.mraysShadow : r.mraysPrimary;
    const double m = r.totalMs > 0 ? r.totalMs : 1;
    return {r.config,
            v,
            r.maxMs > 0 ? v * m / r.maxMs : v,
            r.minMs > 0 ? v * m / r.minMs : v,
            r.peer(),
            "",
            false};
}

std::string valueText(const Bar& b, const std::string& unit) {
    const std::string v = fixedNumber(b.value, b.value < 10 ? 2 : 1) + " " + unit;
    return b.accuracy.empty() ? v : v + " at " + b.accuracy;
}

struct Layout {
    int W = 1560;
    // A panel's height: 26 pixels a bar, at least 140; a scene's block adds titles and labels.
    static double panelH(std::size_t rows) { return std::max(140.0, double(rows) * 26 + 10); }
    int blockH(std::size_t rows) const { return int(panelH(rows)) + 130; }
};

// Horizontal bars, the first at the top, each with its error bar and its value at the end.
void barPanel(std::ostringstream& g, const PlotPanel& p, const std::vector<Bar>& bars,
              const std::string& title, const std::string& xlabel, const std::string& unit) {
    const int n = int(bars.size());
    g << "reset\nset grid x lc rgb '#dddddd'\n" << p.setup();
    g << "set title " << gnuplotQuote(title) << " font ',11'\nset xlabel " << gnuplotQuote(xlabel)
      << "\nunset ylabel\nunset key\nset ytics (";
    for (int i = 0; i < n; ++i)
        g << (i ? ", " : "") << gnuplotQuote(bars[size_t(i)].name) << " " << n - 1 - i;
    // At most five intervals of tics, whatever room the values took past the bars.
    g << ") scale 0\nset xtics nomirror 0, "
      << plotNumber(PlotAxis::linearFit(0, p.x.hi, true).step) << "\n";
    for (int i = 0; i < n; ++i) {
        const Bar& b = bars[size_t(i)];
        if (!std::isfinite(b.value)) continue;
        g << "set label " << gnuplotQuote(valueText(b, unit)) << " at first "
          << plotNumber(std::max(b.hi, b.value)) << ", first " << n - 1 - i
          << " offset 0.8,0 left front font ',9'\n";
    }
    // Rows below kAccurateDb drawn apart, in grey: their speed is another picture's.
    std::ostringstream own, peer, approximate;
    for (int i = 0; i < n; ++i) {
        const Bar& b = bars[size_t(i)];
        if (!std::isfinite(b.value)) continue;
        (b.approximate ? approximate
         : b.peer      ? peer
                       : own)
            << plotNumber(b.value) << " " << n - 1 - i << " " << plotNumber(b.lo) << " "
            << plotNumber(b.hi) << "\n";
    }
    std::string plot = "plot NaN notitle";
    for (auto [data, colour] : {std::pair{own.str(), kOwn}, std::pair{peer.str(), kPeer},
                                std::pair{approximate.str(), kApproximate}}) {
        if (data.empty()) continue;
        // Inline data, once for the bars and once for their error bars.
        plot +=
            ", '-' using ($1/2):2:(0):1:($2-0.34):($2+0.34) with boxxyerror fs solid 0.85 "
            "noborder lc rgb '" +
            std::string(colour) +
            "' notitle, '-' using 1:2:3:4 with xerrorbars pt 0 lw 1.2 "
            "lc rgb '#202020' notitle";
    }
    g << plot << "\n";
    for (const std::string& data : {own.str(), peer.str(), approximate.str()})
        if (!data.empty()) g << data << "e\n" << data << "e\n";
}

// From zero to past the longest bar, with room for each value's text after its error bar in an
// area `widthPx` wide.
PlotAxis barAxis(const std::vector<Bar>& bars, double widthPx, const std::string& unit) {
    double hi = 0;
    for (const Bar& b : bars)
        if (std::isfinite(b.value)) hi = std::max({hi, b.value, b.hi});
    PlotAxis a = PlotAxis::linearFit(0, hi, true);
    for (const Bar& b : bars) {
        if (!std::isfinite(b.value)) continue;
        const double end = std::max(b.value, b.hi),
                     room = 1 - (textWidthPx(valueText(b, unit)) + 14) / widthPx;
        if (room > 0.2) a.hi = std::max(a.hi, end / room);
    }
    return a;
}

}  // namespace

std::string writeBenchPlot(const std::string& png, const BenchRun& run) {
    // The scenes in the order their rows came.
    std::vector<std::string> scenes;
    for (const BenchRecord& r : run.records)
        if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end())
            scenes.push_back(r.scene);
    const Layout layout;
    std::vector<std::vector<Bar>> frames(scenes.size()), kernels(scenes.size());
    std::vector<std::map<std::string, std::vector<const BenchRecord*>>> series(scenes.size());
    std::vector<int> top(scenes.size() + 1, 70);
    for (size_t s = 0; s < scenes.size(); ++s) {
        for (const BenchRecord& r : run.records) {
            if (r.scene != scenes[s]) continue;
            if (r.lightSeries)
                series[s][r.config].push_back(&r);
            else if (r.kernelOnly())
                kernels[s].push_back(kernelBar(r));
            else
                frames[s].push_back(frameBar(r));
        }
        top[s + 1] = top[s] + layout.blockH(std::max(frames[s].size(), kernels[s].size()));
    }
    const int W = layout.W, H = top.back() + 10;
    std::ostringstream g;
    g << "# paprsek bench's plot, written by paprsek from the bench's rows\n"
      << "set terminal pngcairo size " << W << "," << H
      << " font 'Sans,9' noenhanced background rgb 'white'\nset output " << gnuplotQuote(png)
      << "\nset multiplot title "
      << gnuplotLines({"paprsek bench at " + std::to_string(run.width) + "x" +
                           std::to_string(run.height) +
                           " (medians; error bars: the fastest and the slowest frame)",
                       run.machine.line()})
      << " font ',12'\n";
    for (size_t s = 0; s < scenes.size(); ++s) {
        const std::size_t rows =
            std::max<std::size_t>(1, std::max(frames[s].size(), kernels[s].size()));
        const double y0 = top[s] + 45, y1 = y0 + Layout::panelH(rows);
        // Rows from the top, each as thick as in a panel of five or more.
        auto rowAxis = [](std::size_t n) {
            return PlotAxis{std::min(-0.6, double(n) - 5.4), std::max(0.6, double(n) - 0.4)};
        };
        PlotPanel a{
            W, H, {215, y0, 590, y1}, barAxis(frames[s], 375, "fps"), rowAxis(frames[s].size())};
        barPanel(g, a, frames[s],
                 scenes[s] + ": frames per second (blue paprsek, orange Embree, grey below " +
                     fixedNumber(kAccurateDb, 0) + " dB)",
                 "frames per second", "fps");
        PlotPanel b{W,
                    H,
                    {800, y0, 1010, y1},
                    barAxis(kernels[s], 210, "Mrays/s"),
                    rowAxis(kernels[s].size())};
        barPanel(g, b, kernels[s], scenes[s] + ": ray kernels alone", "million rays per second",
                 "Mrays/s");
        // The optimisations over light counts.
        double lo = 1e300, hi = 0, lmax = 1;
        for (const auto& [config, list] : series[s])
            for (const BenchRecord* r : list) {
                lo = std::min(lo, 1000.0 / std::max(r->maxMs, 1e-9));
                hi = std::max(hi, 1000.0 / std::max(r->minMs, 1e-9));
                lmax = std::max(lmax, double(r->lights));
            }
        PlotPanel c{W,
                    H,
                    {1135, y0, 1335, y1},
                    PlotAxis::logFit(1, lmax),
                    PlotAxis::linearFit(0, hi, true)};
        c.x.lo = 0.8;
        c.x.hi = lmax * 1.25;
        g << "reset\nset grid lc rgb '#dddddd'\n" << c.setup();
        g << "set logscale x 2\nset xtics (";
        std::vector<std::size_t> counts;
        for (const auto& [config, list] : series[s])
            for (const BenchRecord* r : list)
                if (std::find(counts.begin(), counts.end(), r->lights) == counts.end())
                    counts.push_back(r->lights);
        std::sort(counts.begin(), counts.end());
        for (size_t i = 0; i < counts.size(); ++i) g << (i ? ", " : "") << counts[i];
        g << ")\nset title " << gnuplotQuote(scenes[s] + ": the optimisations (graph 4.2)")
          << " font ',11'\nset xlabel 'lights'\nset ylabel 'frames per second'\n"
          << "set key at screen " << c.screen(c.area.x1 + 15, c.area.y0)
          << " left top Left reverse samplen 2 font ',9'\n";
        std::string plot, data;
        int k = 0;
        const char* colours[] = {"#1f5fb4", "#2a9a3c", "#d2561c", "#8e44ad", "#7f7f7f", "#17becf"};
        // "trace" first, then each optimisation switched off, as the table has them.
        std::vector<std::string> order;
        for (const BenchRecord& r : run.records)
            if (r.scene == scenes[s] && r.lightSeries &&
                std::find(order.begin(), order.end(), r.config) == order.end())
                order.push_back(r.config);
        for (const std::string& config : order) {
            std::vector<const BenchRecord*> list = series[s][config];
            std::stable_sort(
                list.begin(), list.end(),
                [](const BenchRecord* x, const BenchRecord* y) { return x->lights < y->lights; });
            plot += std::string(plot.empty() ? "plot " : ", ") +
                    "'-' using 1:2:3:4 with yerrorlines lw 1.5 pt 7 ps 0.7 lc rgb '" +
                    colours[k++ % 6] + "' title " +
                    gnuplotQuote(config == "trace" ? "trace (all on)" : config);
            for (const BenchRecord* r : list)
                data += plotNumber(double(r->lights)) + " " + plotNumber(r->fps) + " " +
                        plotNumber(1000.0 / std::max(r->maxMs, 1e-9)) + " " +
                        plotNumber(1000.0 / std::max(r->minMs, 1e-9)) + "\n";
            data += "e\n";
        }
        if (plot.empty()) {
            g << "unset xtics\nunset ytics\nunset ylabel\nunset xlabel\nunset key\n"
              << "set label 'no light-series rows (--lights none)' at graph 0.05, graph 0.5\n"
              << "plot NaN notitle\n";
            continue;
        }
        g << plot << "\n" << data;
    }
    g << "unset multiplot\n";
    std::filesystem::path script(png);
    script.replace_extension(".gp");
    return runGnuplot(script.string(), g.str());
}

}  // namespace paprsek
