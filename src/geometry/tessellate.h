// Tessellation of the exact shapes into the proxy meshes that the GL ID pass draws (thesis
// sections 3.1.4 and 3.2.2.2), and the bounds on how far a proxy's silhouette lies from the true
// one. No GL here: the same numbers decide the GL draw and the CPU's re-trace band.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"

namespace paprsek {

// A triangle mesh in its own frame: a unit sphere, unit cube, unit quad, or a mesh as it is.
struct ProxyMesh {
    std::vector<Vec3> positions;
    std::vector<std::uint32_t> indices;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// How spheres are tessellated.
struct SphereTessellation {
    enum class Kind : std::uint8_t { Icosphere, UvSphere };
    Kind kind = Kind::Icosphere;
    int level = 3;                // icosphere: 20 * 4^level triangles, level 0..7
    int slices = 16, stacks = 8;  // UV sphere: 2 * slices * (stacks - 1) triangles
    bool operator==(const SphereTessellation&) const = default;
    std::size_t triangles() const;
    std::string name() const;  // "ico3", "uv:40x21"
};
// Parses "N" (icosphere level N, 0..7), its triangle count ("320": level 2) or "uv:SxT";
// throws Error("tess: ...").
SphereTessellation parseSphereTessellation(const std::string& text);

// Vertices on the unit sphere (inscribed). Deterministic: the same mesh on every run.
ProxyMesh icosphere(int level);
ProxyMesh uvSphere(int slices, int stacks);
ProxyMesh sphereProxy(const SphereTessellation& t);
// The axis-aligned cube [-0.5, 0.5]^3.
ProxyMesh unitCube();
// The plane y = 0 as rings of radii 2^k (k = -20..40) around the origin: vertices near the
// centre stay small numbers, so the rasterized depth near the camera keeps float precision, while
// the outer ring reaches far beyond any pixel's distance to the horizon.
ProxyMesh planeFan();

// The smallest distance from the origin to the plane of any face of a unit-sphere proxy: the
// inscribed proxy's silhouette can fall short of the sphere's by 1 - d (times the radius); the
// circumscribed proxy (the inscribed one scaled by 1 / d) contains the sphere and reaches at most
// 1 / d - 1 beyond it.
float proxyInradius(const ProxyMesh& unitSphereProxy);
float proxyInradius(const SphereTessellation& t);  // cached per tessellation

}  // namespace paprsek
