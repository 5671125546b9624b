// Triangle meshes: world-space triangles (the object's transform is baked in when the scene is
// built), optional vertex normals and texture coordinates, and a BVH over the triangles; the
// mesh kind's kernels, surface point and spawn-error bound.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/math.h"
#include "core/rgb.h"
#include "geometry/bvh.h"
#include "geometry/hit.h"

namespace paprsek {

struct MeshData {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;           // per vertex; empty: flat shading
    std::vector<Vec2> uvs;               // per vertex; empty: planar coordinates from the bounds
    std::vector<Rgb> colors;             // per vertex, in [0, 1]; empty: none (white)
    std::vector<std::uint32_t> indices;  // three per triangle
    Aabb bounds;
    Bvh bvh;
    int uAxis = 0, vAxis = 2;  // planar fallback axes
    // Per triangle, a bound on the error of a hit point b0 p0 + b1 p1 + b2 p2 (per axis) and on
    // what the intersection test needs to see a ray leave it (surfaceAt's pError): pbrt's
    // gamma(7) |b0 p0| + |b1 p1| + |b2 p2|, at most gamma(7) max |p_i| (the weights sum to 1 within
    // 2u), plus gamma(8) longest edge / sin(smallest angle): Moller-Trumbore's distance is a
    // triple product of o - p0 and the edges, exact to gamma(8) |o - p0| |e1| |e2|, against the
    // exact |e1 x e2| times the distance from the plane. 0 for a degenerate triangle (never hit).
    std::vector<float> spawnError;
    // The triangles in the BVH's leaf order (slot s is triangle bvh.indices()[s]), structure of
    // arrays with what Moller-Trumbore needs (p0, e1 = p1 - p0, e2 = p2 - p0, as
    // intersectTriangle computes them), each array padded by kLeafPad so that a leaf's four
    // slots load as one vector: the leaf kernel tests a ray against a leaf's triangles at once
    // (hitTriangleSlots).
    static constexpr std::size_t kLeafPad = 4;
    struct LeafTriangles {
        std::vector<float> p0[3], e1[3], e2[3];
    } leaf;

    std::size_t triangleCount() const { return indices.size() / 3; }
    // Computes bounds and the BVH; drops no triangle (degenerate ones are never hit).
    void finalize();
};

// Makes the file's vertex normals the authority on which side of a triangle is outside: a
// triangle wound against the mean of its corners' normals is turned around (two corners
// swapped), so that the tracer, which turns a hit's normals toward the ray by the winding, keeps
// them; a normal that cannot be normalised is replaced by the area-weighted mean of the face
// normals of the triangles that use it (the rest of the mesh keeps its smooth normals).
void orientToNormals(MeshData& m);

// Möller–Trumbore; returns t and barycentrics.
bool intersectTriangle(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Ray& ray,
                       const Interval& iv, float& t, float& b1, float& b2);
// intersectTriangle for up to four triangles at once: the leaf slots first .. first + n - 1
// (n <= 4) of MeshData::leaf against one ray within iv, each as its own call would find it, bit
// for bit (the same operations in the same order, four lanes of SSE2; one call per slot where
// there is no SSE2). Bit i of the result: slot first + i hit, at t[i] with b1[i], b2[i].
std::uint32_t hitTriangleSlots(const MeshData& m, std::uint32_t first, std::uint32_t n,
                               const Ray& ray, const Interval& iv, float t[4], float b1[4],
                               float b2[4]);

// The shape: a mesh's data, shared by the primitives that show it.
struct Mesh {
    std::shared_ptr<const MeshData> data;
};

// How far before its leaf's box (as a factor of its distance) a triangle's hit may lie and still
// be taken, and how far beyond the closest hit so far boxes are still entered: a hit's distance
// and a box's entry are rounded apart (a triangle in a face of its box, a sliver), and a hit
// that no box around it is culled for (every one is entered within this factor of it) is found
// whatever order the leaves come in -- the single ray's and the packet's alike.
constexpr float kMeshBoxSlack = 1.0f + 1.0f / 65536.0f;

// The closest hit of a mesh walk so far, as intersectMesh keeps it (and a packet's lane that
// walks a subtree alone, lanes/mesh_lanes.cpp): the nearest triangle, and of several at one
// distance the one of the lowest leaf slot, whatever order the leaves come in -- once there is
// a hit the triangles' interval ends just above it (testMax), so one as near is still tested
// and taken only from a lower slot, and the boxes are culled at it times kMeshBoxSlack
// (boxMax).
struct MeshClosest {
    static constexpr std::uint32_t kNone = ~0u;
    float t = kInfinity, b1 = 0.0f, b2 = 0.0f;
    std::uint32_t slot = kNone;  // into the BVH's leaf order; kNone: no hit yet
    float testMax = kInfinity, boxMax = kInfinity;
};
// One ray through the subtree of the mesh BVH's wide node `root` (0: the whole mesh) over iv
// (iv.tMax the caller's end, which no box passes), taken into c.
void closestInMesh(const MeshData& mesh, std::uint32_t root, const Ray& ray, const Interval& iv,
                   MeshClosest& c, TestCounter& counter);
// Whether a triangle under wide node `root` meets the ray within iv (occludedMesh's rule).
bool occludedInMesh(const MeshData& mesh, std::uint32_t root, const Ray& ray, const Interval& iv,
                    TestCounter& counter);

// Closest hit of the mesh's triangles within iv (through its BVH).
bool intersectMesh(const MeshData& mesh, const Primitive* self, const Ray& ray, const Interval& iv,
                   Hit& hit, TestCounter& counter);
// Any hit of a mesh within iv (stops at the first triangle found).
bool occludedMesh(const MeshData& mesh, const Ray& ray, const Interval& iv, TestCounter& counter);
// Spans of a closed mesh: crossings sorted along the line; entering where the ray runs against
// the outward normal.
bool meshSpans(const MeshData& mesh, const Primitive* self, const Ray& ray, SpanList& out,
               TestCounter& counter);

// The kind's kernels. A mesh is in world space (its transform baked in).
inline bool intersectShape(const Mesh& m, const Placed& at, const Ray& ray, const Interval& iv,
                           Hit& hit, TestCounter& counter) {
    return intersectMesh(*m.data, at.self, ray, iv, hit, counter);
}
inline bool occludedShape(const Mesh& m, const Placed&, const Ray& ray, const Interval& iv,
                          TestCounter& counter) {
    return occludedMesh(*m.data, ray, iv, counter);
}
inline bool shapeSpans(const Mesh& m, const Placed& at, const Ray& ray, SpanList& out,
                       TestCounter& counter) {
    return meshSpans(*m.data, at.self, ray, out, counter);
}
// po is b0 p0 + b1 p1 + b2 p2, within MeshData::spawnError's bound for the triangle; normals,
// uvs and vertex colours interpolated (planar uvs from the bounds without a file's own).
void surfaceInObject(const Mesh& m, const Hit& hit, bool wantUv, ObjectSurface& out);
inline Aabb worldBounds(const Mesh& m, const Transform& xf) {
    return xf.boundsToWorld(m.data->bounds);
}
// Not convex in general.
inline bool convexSolid(const Mesh&) {
    return false;
}
inline WorldForm worldForm(const Mesh& m, const Transform& worldFromObject) {
    WorldForm f;
    if (worldFromObject.isIdentity()) f.mesh = m.data.get();
    return f;
}

}  // namespace paprsek
