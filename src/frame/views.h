// Debug views of a frame (after Embree's viewer): false-colour object IDs, normals, depth and
// the cost heat map (intersection tests per pixel), plus the raw-ID image.
#pragma once

#include <string>

#include "core/image.h"
#include "frame/frame_renderer.h"

namespace paprsek {

enum class View { Shaded, Id, Normal, Depth, Cost, Grid };

// Parses "shaded", "id", "normal", "depth", "cost", "grid"; throws Error otherwise.
View parseView(const std::string& name);
// Whether a view reads the frame's view data (FrameOptions::viewData): normal, depth and cost.
bool needsViewData(View view);
// `shaded` replaces the buffers' colour image (the GL-composed frame of the gl fill). Throws
// Error for a view whose data the frame did not keep.
// The depth view spans the bounded objects' depths where `bounded` is given (bit per object
// index: 1 for an object with bounds; planes run to the horizon and would wash out the rest),
// the farther plane pixels shown as the farthest; `legend`, if given, receives what the view's
// shades mean ("depth 2.31 (white) to 14.7 (dark grey)", "cost 0 (black) to 57 tests (white)",
// empty for the other views).
Image makeViewImage(const FrameBuffers& buffers, View view, const Image* shaded = nullptr,
                    const std::vector<std::uint8_t>* bounded = nullptr,
                    std::string* legend = nullptr);
// Per object index: 1 for an object with bounds (everything but planes), for the depth view.
std::vector<std::uint8_t> boundedObjects(const Scene& scene);
// A stable, well-spread colour per ID; the background is black.
Rgb idColor(ObjectId id);
// Raw IDs as an RGBA PNG: each pixel holds the 32-bit ID, least significant byte in red.
Rgba8Image rawIdImage(const FrameBuffers& buffers);

}  // namespace paprsek
