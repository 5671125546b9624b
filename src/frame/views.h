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
Image makeViewImage(const FrameBuffers& buffers, View view, const Image* shaded = nullptr);
// A stable, well-spread colour per ID; the background is black.
Rgb idColor(ObjectId id);
// Raw IDs as an RGBA PNG: each pixel holds the 32-bit ID, least significant byte in red.
Rgba8Image rawIdImage(const FrameBuffers& buffers);

}  // namespace paprsek
