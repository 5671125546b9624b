#include "frame/views.h"

#include <cstdio>
#include <tuple>

#include "core/error.h"

namespace paprsek {

View parseView(const std::string& name) {
    if (name == "shaded") return View::Shaded;
    if (name == "id") return View::Id;
    if (name == "normal") return View::Normal;
    if (name == "depth") return View::Depth;
    if (name == "cost") return View::Cost;
    if (name == "grid") return View::Grid;
    throw Error("view: unknown view \"" + name + "\" (shaded, id, normal, depth, cost, grid)");
}

Rgb idColor(ObjectId id) {
    if (id == kNoObject) return Rgb(0.0f);
    // A hash of the ID picks a hue; saturation and value stay high so neighbours differ.
    std::uint32_t h = id * 0x9E3779B1u;
    h ^= h >> 15;
    h *= 0x85EBCA77u;
    h ^= h >> 13;
    float hue = float(h & 0xffffu) / 65536.0f * 6.0f;
    float v = 0.65f + 0.35f * float((h >> 16) & 0xffu) / 255.0f;
    float f = hue - std::floor(hue);
    float p = v * 0.25f, q = v * (1.0f - 0.75f * f), t = v * (0.25f + 0.75f * f);
    switch (int(hue)) {
        case 0:
            return Rgb(v, t, p);
        case 1:
            return Rgb(q, v, p);
        case 2:
            return Rgb(p, v, t);
        case 3:
            return Rgb(p, q, v);
        case 4:
            return Rgb(t, p, v);
        default:
            return Rgb(v, p, q);
    }
}

namespace {
Rgb heat(float x) {
    // Black, blue, red, yellow, white.
    x = std::clamp(x, 0.0f, 1.0f) * 4.0f;
    const Rgb stops[5] = {Rgb(0, 0, 0), Rgb(0, 0, 1), Rgb(1, 0, 0), Rgb(1, 1, 0), Rgb(1, 1, 1)};
    int i = std::min(int(x), 3);
    return glm::mix(stops[i], stops[i + 1], x - float(i));
}
}  // namespace

bool needsViewData(View view) {
    return view == View::Normal || view == View::Depth || view == View::Cost;
}

Image makeViewImage(const FrameBuffers& b, View view, const Image* shaded,
                    const std::vector<std::uint8_t>* bounded, std::string* legend) {
    if (legend) legend->clear();
    if (needsViewData(view) && b.depth.size() != b.ids.size())
        throw Error("frame: this view needs the frame's view data (FrameOptions::viewData)");
    const Image& color = shaded ? *shaded : b.color;
    Image out(color.width(), color.height());
    std::vector<Rgb>& px = out.pixels();
    switch (view) {
        case View::Shaded:
            return color;
        case View::Grid: {
            // Each square tinted by its fill (exact green, interpolated blue, traced red) and
            // outlined; without a grid, the shaded image.
            if (b.fill.size() != px.size()) return color;
            const Rgb tint[3] = {Rgb(0.2f, 1.0f, 0.2f), Rgb(0.3f, 0.5f, 1.0f),
                                 Rgb(1.0f, 0.25f, 0.2f)};
            for (size_t i = 0; i < px.size(); ++i) {
                const std::uint8_t f = b.fill[i];
                if (f == 0) {
                    px[i] = color.pixels()[i];
                } else if (f & kGridBorder) {
                    px[i] = Rgb(1.0f, 1.0f, 0.0f);
                } else {
                    px[i] = glm::mix(color.pixels()[i], tint[(f & 0x7f) - 1], 0.35f);
                }
            }
            break;
        }
        case View::Id:
            for (size_t i = 0; i < px.size(); ++i) px[i] = idColor(b.ids[i]);
            break;
        case View::Normal:
            for (size_t i = 0; i < px.size(); ++i)
                px[i] = b.ids[i] == kNoObject ? Rgb(0.0f) : 0.5f * (b.normals[i] + Vec3(1.0f));
            break;
        case View::Depth: {
            // The range of the bounded objects seen, where there are any; else of every hit.
            auto range = [&](bool boundedOnly) {
                float lo = kInfinity, hi = 0.0f;
                for (size_t i = 0; i < px.size(); ++i) {
                    const float d = b.depth[i];
                    if (!std::isfinite(d) || b.ids[i] == kNoObject) continue;
                    const std::size_t object = indexFromObjectId(b.ids[i]);
                    if (boundedOnly && !(object < bounded->size() && (*bounded)[object])) continue;
                    lo = std::min(lo, d), hi = std::max(hi, d);
                }
                return std::pair{lo, hi};
            };
            auto [lo, hi] = range(bounded != nullptr);
            if (lo > hi) std::tie(lo, hi) = range(false);
            const float span = hi > lo ? hi - lo : 1.0f;
            for (size_t i = 0; i < px.size(); ++i) {
                const float d = b.depth[i];
                px[i] = std::isfinite(d)
                            ? Rgb(1.0f - 0.9f * std::clamp((d - lo) / span, 0.0f, 1.0f))
                            : Rgb(0.0f);
            }
            if (legend && lo <= hi) {
                char text[160];
                std::snprintf(text, sizeof text,
                              "depth %.3g (white) to %.3g (dark grey); nearer white, farther "
                              "dark grey, no hit black",
                              double(lo), double(hi));
                *legend = text;
            }
            break;
        }
        case View::Cost: {
            std::uint32_t hi = 1;
            for (std::uint32_t c : b.cost) hi = std::max(hi, c);
            for (size_t i = 0; i < px.size(); ++i) px[i] = heat(float(b.cost[i]) / float(hi));
            if (legend)
                *legend = "cost 0 (black) through blue, red and yellow to " + std::to_string(hi) +
                          " intersection tests (white)";
            break;
        }
    }
    return out;
}

std::vector<std::uint8_t> boundedObjects(const Scene& scene) {
    std::vector<std::uint8_t> out(scene.objects.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = scene.objects[i].prim.bounded() ? 1 : 0;
    return out;
}

Rgba8Image rawIdImage(const FrameBuffers& b) {
    Rgba8Image out{b.color.width(), b.color.height(), {}};
    out.bytes.resize(b.ids.size() * 4);
    for (size_t i = 0; i < b.ids.size(); ++i)
        for (int k = 0; k < 4; ++k)
            out.bytes[4 * i + size_t(k)] = std::uint8_t(b.ids[i] >> (8 * k));
    return out;
}

}  // namespace paprsek
