// Model files made by the tests (OBJ+MTL with a concave polygon, PLY, STL, a glTF with a node
// hierarchy, a camera, a light and a textured material), rendered through the loader and compared
// with JSON scenes of the same triangles that the tests derive by hand.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <glm/gtc/quaternion.hpp>

#include "core/image.h"
#include "frame/adaptive_grid.h"
#include "frame/frame_renderer.h"
#include "frame_test_util.h"
#include "lanes/simd.h"
#include "scene/model_import.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace paprsek {
namespace {

// The tests' frame: 96 x 72, the trace.
FrameOptions smallFrame() {
    FrameOptions opt;
    opt.width = 96;
    opt.height = 72;
    return opt;
}

Rgba8Image renderScene(const SceneDesc& desc) {
    auto scene = std::make_shared<const Scene>(buildRenderableScene(desc));
    FrameRenderer r(scene, smallFrame());
    const FrameBuffers& b = r.render();
    EXPECT_EQ(test::nonFinitePixels(b.color), 0u);
    return toRgba8(b.color);
}

// The largest difference of any channel, and the pixels that differ at all.
struct Difference {
    int max = 0;
    int pixels = 0;
};
Difference compare(const Rgba8Image& a, const Rgba8Image& b) {
    Difference d;
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    for (size_t p = 0; p + 3 < std::min(a.bytes.size(), b.bytes.size()); p += 4) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.bytes[p + c]) - b.bytes[p + c]));
        d.max = std::max(d.max, m);
        d.pixels += m > 0;
    }
    return d;
}

// Pixels that are not the background (the scenes' background is black).
int covered(const Rgba8Image& img) {
    int n = 0;
    for (size_t p = 0; p < img.bytes.size(); p += 4)
        n += img.bytes[p] + img.bytes[p + 1] + img.bytes[p + 2] > 0;
    return n;
}

std::string vec3(const Vec3& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return buf;
}

// An inline mesh object: the triangles as given.
std::string meshObject(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& tris,
                       const std::string& material, const std::vector<Vec3>& normals = {},
                       const std::vector<Vec2>& uvs = {}) {
    std::string s = "{\"type\": \"mesh\", \"vertices\": [";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + vec3(v[i]);
    s += "], \"triangles\": [";
    for (size_t i = 0; i < tris.size(); ++i)
        s += (i ? ", [" : "[") + std::to_string(tris[i][0]) + ", " + std::to_string(tris[i][1]) +
             ", " + std::to_string(tris[i][2]) + "]";
    s += "]";
    if (!normals.empty()) {
        s += ", \"normals\": [";
        for (size_t i = 0; i < normals.size(); ++i) s += (i ? ", " : "") + vec3(normals[i]);
        s += "]";
    }
    if (!uvs.empty()) {
        s += ", \"uvs\": [";
        for (size_t i = 0; i < uvs.size(); ++i)
            s += (i ? ", [" : "[") + std::to_string(uvs[i].x) + ", " + std::to_string(uvs[i].y) +
                 "]";
        s += "]";
    }
    if (!material.empty()) s += ", \"material\": \"" + material + "\"";
    return s + "}";
}

const char* kFront = R"("camera": {"position": [1.5, 1, 8], "look_at": [1.5, 1, 0], "fov": 40},
    "background": [0, 0, 0], "lights": [{"position": [1.5, 1, 10]}])";

SceneDesc parse(const std::string& json, const std::filesystem::path& dir) {
    return parseSceneDesc(json, (dir / "s.json").string(), dir.string());
}

TEST(Models, ConcaveObjWithMaterialsRendersAsItsHandTriangulation) {
    const auto dir = test::tempDir("obj-mtl");
    // A U: one 8-corner polygon whose fan from its first corner would cover the notch, and a
    // blue quad under it, each with its MTL material; a line the renderer skips.
    std::ofstream(dir / "u.mtl") << "newmtl red\nKd 0.9 0.1 0.1\nKs 0.2 0.2 0.2\nNs 50\n"
                                    "newmtl blue\nKd 0.1 0.1 0.9\n";
    std::ofstream(dir / "u.obj") << "mtllib u.mtl\nv 0 0 0\nv 3 0 0\nv 3 3 0\nv 2 3 0\nv 2 1 0\n"
                                    "v 1 1 0\nv 1 3 0\nv 0 3 0\nv 0 -1 0\nv 3 -1 0\n"
                                    "usemtl red\nf 1 2 3 4 5 6 7 8\nusemtl blue\nf 9 10 2 1\n"
                                    "l 1 3\n";
    const SceneDesc model = parse(
        std::string("{") + kFront + R"(, "objects": [{"type": "mesh", "file": "u.obj"}]})", dir);
    ASSERT_EQ(model.objects.size(), 2u) << "one object per material";
    ASSERT_EQ(model.notes.size(), 1u);
    EXPECT_NE(model.notes[0].find("1 line skipped"), std::string::npos) << model.notes[0];
    // The same U as three rectangles, by hand.
    const std::vector<Vec3> u = {{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0, 1, 0}, {0, 3, 0},
                                 {1, 3, 0}, {1, 1, 0}, {2, 1, 0}, {2, 3, 0}, {3, 3, 0}};
    const std::string byHand =
        std::string("{") + kFront + R"(, "materials": {
        "red": {"diffuse": [0.9, 0.1, 0.1], "specular": [0.2, 0.2, 0.2], "shininess": 50},
        "blue": {"diffuse": [0.1, 0.1, 0.9], "specular": [0, 0, 0]}}, "objects": [)" +
        meshObject(u, {{0, 1, 2}, {0, 2, 3}, {3, 6, 5}, {3, 5, 4}, {7, 2, 9}, {7, 9, 8}}, "red") +
        ", " +
        meshObject({{0, -1, 0}, {3, -1, 0}, {3, 0, 0}, {0, 0, 0}}, {{0, 1, 2}, {0, 2, 3}}, "blue") +
        "]}";
    const Rgba8Image a = renderScene(model), b = renderScene(parse(byHand, dir));
    const Difference d = compare(a, b);
    EXPECT_LE(d.max, 1) << "different pixels: " << d.pixels;
    EXPECT_GT(covered(a), 1000) << "the model is in view";
}

TEST(Models, PlyAndStlRenderAsTheirTriangles) {
    const auto dir = test::tempDir("ply-stl");
    std::ofstream(dir / "q.ply") << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0\n3 0 0\n3 3 0\n0 3 0\n4 0 1 2 3\n";
    std::ofstream(dir / "t.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 3 0 0\nvertex 3 3 0\nendloop\nendfacet\nendsolid t\n";
    const std::string quad =
        meshObject({{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}}, {{0, 1, 2}, {0, 2, 3}}, "");
    const std::string tri = meshObject({{0, 0, 0}, {3, 0, 0}, {3, 3, 0}}, {{0, 1, 2}}, "");
    auto scene = [&](const std::string& object) {
        return parse(std::string("{") + kFront + ", \"objects\": [" + object + "]}", dir);
    };
    for (const auto& [file, byHand] :
         {std::pair{std::string("q.ply"), quad}, std::pair{std::string("t.stl"), tri}}) {
        SCOPED_TRACE(file);
        const Rgba8Image a = renderScene(scene(R"({"type": "mesh", "file": ")" + file + "\"}"));
        const Difference d = compare(a, renderScene(scene(byHand)));
        EXPECT_LE(d.max, 1) << "different pixels: " << d.pixels;
        EXPECT_GT(covered(a), 500);
    }
}

// A PLY's vertex colours multiply the material's colour as a texture would: the same image as
// the inline mesh with those colours; the lanes shade them as the scalar tracer does, bit for
// bit; and the grid's split of a pixel (under a checker texture too) rebuilds its colour.
TEST(Models, VertexColoursShadeAsTheirInlineMeshOverLanesAndInTheGridsSplit) {
    const auto dir = test::tempDir("vertex-colours");
    std::ofstream(dir / "c.ply") << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                    "property float y\nproperty float z\nproperty uchar red\n"
                                    "property uchar green\nproperty uchar blue\nelement face 2\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0 255 0 0\n3 0 0 0 255 0\n3 3 0 0 0 255\n"
                                    "0 3 0 255 255 51\n3 0 1 2\n3 0 2 3\n";
    const std::string inline_ =
        R"({"type": "mesh", "vertices": [[0, 0, 0], [3, 0, 0], [3, 3, 0], [0, 3, 0]],
            "triangles": [[0, 1, 2], [0, 2, 3]],
            "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0.2]])";
    for (const std::string& material : {std::string(""), std::string("checked")}) {
        SCOPED_TRACE(material.empty() ? "plain" : "checker texture");
        const std::string materials =
            R"(, "textures": {"c": {"type": "checker", "scale": 4}},
               "materials": {"checked": {"texture": "c", "specular": [0.3, 0.3, 0.3]}})";
        const std::string use = material.empty() ? "" : R"(, "material": "checked")";
        auto scene = [&](const std::string& object) {
            return parse(
                std::string("{") + kFront + materials + ", \"objects\": [" + object + use + "}]}",
                dir);
        };
        const SceneDesc fromFile = scene(R"({"type": "mesh", "file": "c.ply")");
        const Rgba8Image a = renderScene(fromFile), b = renderScene(scene(inline_));
        const Difference d = compare(a, b);
        EXPECT_LE(d.max, 1) << "different pixels: " << d.pixels;

        auto built = std::make_shared<const Scene>(buildRenderableScene(fromFile));
        const FrameOptions opt = smallFrame();
        FrameRenderer lanes(built, opt);
        const FrameBuffers& frame = lanes.render();
        TraceOptions scalar = opt.trace;
        scalar.shadowPackets = false;
        Tracer tracer(*built, scalar);
        tracer.setCamera(built->camera(opt.width, opt.height));
        Tracer::State st = tracer.makeState();
        int wrong = 0, wrongSplit = 0, coloured = 0;
        for (int y = 0; y < opt.height; ++y)
            for (int x = 0; x < opt.width; ++x) {
                ShadeSplit split;
                const PixelSample s = tracer.tracePixel(x, y, st, kAllLights, &split);
                wrong += !(s.color == frame.color.pixels()[size_t(y) * 96 + size_t(x)]);
                if (s.id == kNoObject) continue;
                ++coloured;
                const Rgb c = gridColor(*built, termsOf(split), split.texture, split.reflTexture);
                for (int k = 0; k < 3; ++k)
                    wrongSplit += std::abs(c[k] - s.color[k]) > 1e-3f * (1.0f + s.color[k]);
            }
        EXPECT_EQ(wrong, 0) << "lanes against the scalar tracer";
        EXPECT_EQ(wrongSplit, 0);
        EXPECT_GT(coloured, 1000);
    }
    // The colours are there: the red corner's pixels are red, the blue corner's blue.
    const Rgba8Image img = renderScene(parse(
        std::string("{") + kFront + R"(, "objects": [)" + R"({"type": "mesh", "file": "c.ply"}]})",
        dir));
    auto at = [&](int x, int y) { return &img.bytes[(size_t(y) * 96 + size_t(x)) * 4]; };
    // kFront's camera: 8 units away, 40 degrees: 12.4 pixels a unit about pixel (48, 36) at
    // (1.5, 1); the red corner's (0.2, 0.2) falls on (32, 46), the blue's (2.8, 2.8) on (64, 14).
    const int redX = 32, redY = 46, blueX = 64, blueY = 14;
    EXPECT_GT(at(redX, redY)[0], 2 * at(redX, redY)[2]) << "red";
    EXPECT_GT(at(blueX, blueY)[2], 2 * at(blueX, blueY)[0]) << "blue";
}

// A glTF written the way an exporter writes one: a parent node translated, a child rotated and
// scaled, a second child with a textured material, a camera node and a point light node.
std::string gltfJson();

// The file's bytes.
std::string bytesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeGltf(const std::filesystem::path& dir) {
    const float pos[] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float uv[] = {0, 1, 1, 1, 1, 0, 0, 0};
    const std::uint16_t idx[] = {0, 1, 2, 0, 2, 3};
    std::ofstream bin(dir / "q.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.write(reinterpret_cast<const char*>(nrm), sizeof nrm);
    bin.write(reinterpret_cast<const char*>(uv), sizeof uv);
    bin.write(reinterpret_cast<const char*>(idx), sizeof idx);
    bin.close();
    Rgba8Image tex{4, 4, std::vector<std::uint8_t>(64)};
    for (int p = 0; p < 16; ++p) {
        const bool dark = ((p % 4) + (p / 4)) % 2;
        tex.bytes[size_t(p) * 4 + 0] = dark ? 40 : 230;
        tex.bytes[size_t(p) * 4 + 1] = dark ? 40 : 200;
        tex.bytes[size_t(p) * 4 + 2] = dark ? 120 : 60;
        tex.bytes[size_t(p) * 4 + 3] = 255;
    }
    writePng((dir / "tex.png").string(), tex);
    std::ofstream(dir / "m.gltf") << gltfJson();
}

std::string gltfJson() {
    return R"({"asset": {"version": "2.0"}, "scene": 0,
  "scenes": [{"nodes": [0, 3, 4]}],
  "nodes": [
    {"name": "parent", "translation": [1, 0, 0], "children": [1, 2]},
    {"name": "red", "mesh": 0, "rotation": [0, 0, 0.38268343, 0.92387953], "scale": [2, 2, 2]},
    {"name": "tiles", "mesh": 1, "translation": [0, -2.5, 0.5]},
    {"name": "cam", "camera": 0, "translation": [0.5, -0.5, 7]},
    {"name": "lamp", "translation": [0, 2, 5], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "aspectRatio": 1.5, "znear": 0.1}}],
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1, 0.5, 0.5], "intensity": 3}]}},
  "meshes": [
    {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 3, "material": 0}]},
    {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 1}]}],
  "materials": [
    {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1], "metallicFactor": 0, "roughnessFactor": 1}},
    {"name": "tiles", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0, "roughnessFactor": 0.5}}],
  "textures": [{"source": 0}], "images": [{"uri": "tex.png"}],
  "buffers": [{"uri": "q.bin", "byteLength": 140}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32}, {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
}

// The same scene as one binary .glb: the JSON chunk, then one buffer holding the geometry and
// the texture's PNG (an image in a buffer view, as exporters embed them).
void writeGlb(const std::filesystem::path& dir) {
    writeGltf(dir);  // q.bin and tex.png, whose bytes go in
    std::string bin = bytesOf(dir / "q.bin");
    const std::string png = bytesOf(dir / "tex.png");
    const std::size_t pngAt = bin.size();
    bin += png;
    while (bin.size() % 4) bin += '\0';
    std::string json = gltfJson();
    auto replace = [&](const std::string& from, const std::string& to) {
        const std::size_t at = json.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        json.replace(at, from.size(), to);
    };
    replace(R"("images": [{"uri": "tex.png"}])",
            R"("images": [{"bufferView": 4, "mimeType": "image/png"}])");
    replace(R"("buffers": [{"uri": "q.bin", "byteLength": 140}])",
            R"("buffers": [{"byteLength": )" + std::to_string(bin.size()) + "}]");
    replace(R"({"buffer": 0, "byteOffset": 128, "byteLength": 12}])",
            R"({"buffer": 0, "byteOffset": 128, "byteLength": 12}, {"buffer": 0, "byteOffset": )" +
                std::to_string(pngAt) + R"(, "byteLength": )" + std::to_string(png.size()) + "}]");
    while (json.size() % 4) json += ' ';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = u32(0x46546c67) + u32(2) +
                            u32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size())) +
                            u32(std::uint32_t(json.size())) + u32(0x4e4f534a) + json +
                            u32(std::uint32_t(bin.size())) + u32(0x004e4942) + bin;
    std::ofstream(dir / "m.glb", std::ios::binary) << glb;
    std::filesystem::remove(dir / "tex.png");  // the .glb must not find it beside itself
}

TEST(Models, BinaryGltfWithItsTextureEmbeddedRendersAsTheGltf) {
    const auto dir = test::tempDir("glb");
    writeGltf(dir);
    const Rgba8Image gltf = renderScene(loadSceneDesc((dir / "m.gltf").string()));
    const auto glbDir = test::tempDir("glb-only");
    writeGlb(glbDir);
    const SceneDesc glb = loadSceneDesc((glbDir / "m.glb").string());
    ASSERT_EQ(glb.textures.size(), 1u);
    EXPECT_TRUE(glb.textures[0].image) << "decoded from the file's own bytes";
    EXPECT_EQ(compare(gltf, renderScene(glb)).pixels, 0);
}

TEST(Models, GltfAsTheSceneRendersItsNodesCameraLightAndMaterials) {
    const auto dir = test::tempDir("gltf");
    writeGltf(dir);
    const SceneDesc model = loadSceneDesc((dir / "m.gltf").string());
    ASSERT_EQ(model.objects.size(), 2u);
    EXPECT_TRUE(model.camera.given) << "the file's camera";
    ASSERT_EQ(model.lights.size(), 1u) << "the file's light, not the default rig";
    // The same scene derived by hand from glTF's rules: node matrices T * R * S, parent first;
    // the camera at its node's origin looking down -z with glTF's vertical angle; the light's
    // colour times its intensity, scaled so that its brightest channel is 1; metal/rough as
    // docs/scene-format.md maps it (metallic 0: specular 0.04, shininess 2 / r^4 - 2).
    const Mat4 parent = glm::translate(Mat4(1.0f), Vec3(1, 0, 0));
    const Mat4 red = parent * glm::mat4_cast(glm::quat(0.92387953f, 0, 0, 0.38268343f)) *
                     glm::scale(Mat4(1.0f), Vec3(2.0f));
    const Mat4 tiles = parent * glm::translate(Mat4(1.0f), Vec3(0, -2.5f, 0.5f));
    const std::vector<Vec3> corners = {
        {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
    auto placed = [&](const Mat4& m) {
        std::vector<Vec3> out;
        for (const Vec3& c : corners) out.push_back(Vec3(m * glm::vec4(c, 1.0f)));
        return out;
    };
    const std::vector<Vec3> up(4, Vec3(0, 0, 1));
    const double fovY = 0.8 * 180.0 / 3.14159265358979;
    const std::string byHand =
        R"({"camera": {"position": [0.5, -0.5, 7], "look_at": [0.5, -0.5, 6], "fov": )" +
        std::to_string(fovY) + R"(},
        "background": [0.1, 0.12, 0.18], "ambient": [0.15, 0.15, 0.15],
        "lights": [{"position": [0, 2, 5], "color": [1, 0.5, 0.5]}],
        "textures": {"t": {"type": "image", "file": "tex.png"}},
        "materials": {
          "red": {"diffuse": [0.8, 0.1, 0.1], "specular": [0.04, 0.04, 0.04], "shininess": 1},
          "tiles": {"diffuse": [1, 1, 1], "specular": [0.04, 0.04, 0.04], "shininess": 30,
                    "texture": "t"}},
        "objects": [)" +
        meshObject(placed(red), {{0, 1, 2}, {0, 2, 3}}, "red", up) + ", " +
        meshObject(placed(tiles), {{0, 1, 2}, {0, 2, 3}}, "tiles", up,
                   {{0, 1}, {1, 1}, {1, 0}, {0, 0}}) +
        "]}";
    const Rgba8Image a = renderScene(model), b = renderScene(parse(byHand, dir));
    const Difference d = compare(a, b);
    EXPECT_LE(d.max, 1) << "different pixels: " << d.pixels;
    EXPECT_GT(covered(a), 1000);
}

TEST(Models, AModelWithoutCameraOrLightsIsFramedAndLitByTheDefaultRig) {
    const auto dir = test::tempDir("framed");
    std::ofstream(dir / "t.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 3 0 0\nvertex 3 3 0\nendloop\nendfacet\nendsolid t\n";
    const SceneDesc model = loadSceneDesc((dir / "t.stl").string());
    EXPECT_FALSE(model.camera.given);
    EXPECT_EQ(model.lights.size(), 2u);
    EXPECT_GT(covered(renderScene(model)), 300) << "framed: the triangle is in view";
}

// A quad whose file normals say +z, wound clockwise as seen from +z, shades as the
// counter-clockwise one: the normals decide the outside, not the winding.
TEST(Models, FileNormalsDecideTheOutsideWhateverTheWinding) {
    const auto dir = test::tempDir("winding");
    const std::vector<Vec3> v = {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}};
    const std::vector<Vec3> n(4, Vec3(0, 0, 1));
    auto scene = [&](const std::vector<std::array<int, 3>>& tris) {
        return parse(
            std::string("{") + kFront + ", \"objects\": [" + meshObject(v, tris, "", n) + "]}",
            dir);
    };
    const Rgba8Image ccw = renderScene(scene({{0, 1, 2}, {0, 2, 3}}));
    const Rgba8Image cw = renderScene(scene({{0, 2, 1}, {0, 3, 2}}));
    const Difference d = compare(ccw, cw);
    EXPECT_LE(d.max, 1) << "different pixels: " << d.pixels;
    // Lit from the front: bright, not the (20, 20, 20) of a normal turned away.
    const size_t centre = (size_t(36) * 96 + 48) * 4;
    EXPECT_GT(int(cw.bytes[centre]), 150);
}

// One zero normal, used only by a sliver of zero area, leaves the rest of the mesh smooth.
TEST(Models, AnUnusableNormalOfADegenerateFaceKeepsTheMeshSmooth) {
    const auto dir = test::tempDir("zero-normal");
    std::string smooth =
        "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\nvn -0.5 -0.5 1\nvn 0.5 -0.5 1\nvn 0.5 0.5 1\n"
        "vn -0.5 0.5 1\nf 1//1 2//2 3//3\nf 1//1 3//3 4//4\n";
    std::ofstream(dir / "smooth.obj") << smooth;
    std::ofstream(dir / "sliver.obj") << smooth << "v 5 5 0\nvn 0 0 0\nf 5//5 5//5 5//5\n";
    auto scene = [&](const std::string& file) {
        return parse(std::string("{") + kFront + R"(, "objects": [{"type": "mesh", "file": ")" +
                         file + "\"}]}",
                     dir);
    };
    const Rgba8Image a = renderScene(scene("smooth.obj")), b = renderScene(scene("sliver.obj"));
    EXPECT_EQ(compare(a, b).pixels, 0);
    // And smooth it is: a flat-shaded quad would be one colour across.
    const size_t left = (size_t(36) * 96 + 30) * 4, right = (size_t(36) * 96 + 66) * 4;
    EXPECT_NE(a.bytes[left], a.bytes[right]);
}

TEST(Models, FilesThatAreNoModelSayWhatTheyAreInOneLine) {
    const auto dir = test::tempDir("bad-models");
    Rgba8Image px{1, 1, {255, 0, 0, 255}};
    writePng((dir / "image.obj").string(), px);
    std::ofstream(dir / "wide.obj", std::ios::binary) << std::string(
        "\xff\xfev\0 \0"
        "0\0",
        8);
    std::ofstream(dir / "lines.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n";
    std::ofstream(dir / "empty.ply") << "";
    const std::pair<const char*, const char*> cases[] = {
        {"image.obj", "a PNG image, not a model format paprsek reads"},
        {"wide.obj", "UTF-16 text"},
        {"lines.obj", "no faces (1 point and 2 lines, which paprsek does not render)"},
        {"empty.ply", "an empty file"},
        {"missing.glb", "no such file"},
    };
    for (const auto& [file, why] : cases) {
        SCOPED_TRACE(file);
        try {
            parse(R"({"objects": [{"type": "mesh", "file": ")" + std::string(file) + "\"}]}", dir);
            ADD_FAILURE() << "no error";
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(why), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            EXPECT_EQ(e.loc().str(), (dir / "s.json").string() + ":1:39") << what;
        }
    }
}

// A Z-up export stands up with "up": "z" (and --model-up z for a model given as the scene):
// the same triangle written Y-up renders the same bytes.
TEST(Models, AZUpFileStandsUpAsItsYUpTwin) {
    const auto dir = test::tempDir("z-up");
    std::ofstream(dir / "y.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 3 0 0\nvertex 3 3 0\nendloop\nendfacet\nendsolid t\n";
    // (x, y, z) Y-up is (x, -z, y) Z-up.
    std::ofstream(dir / "z.stl") << "solid t\nfacet normal 0 -1 0\nouter loop\nvertex 0 0 0\n"
                                    "vertex 3 0 0\nvertex 3 0 3\nendloop\nendfacet\nendsolid t\n";
    auto scene = [&](const std::string& object) {
        return parse(std::string("{") + kFront + ", \"objects\": [" + object + "]}", dir);
    };
    const Rgba8Image y = renderScene(scene(R"({"type": "mesh", "file": "y.stl"})"));
    EXPECT_EQ(
        compare(y, renderScene(scene(R"({"type": "mesh", "file": "z.stl", "up": "z"})"))).pixels,
        0);
    EXPECT_GT(compare(y, renderScene(scene(R"({"type": "mesh", "file": "z.stl"})"))).pixels, 500)
        << "read Y-up, it lies flat";
    EXPECT_EQ(compare(renderScene(loadSceneDesc((dir / "y.stl").string())),
                      renderScene(loadSceneDesc((dir / "z.stl").string(), ModelOptions{true})))
                  .pixels,
              0);
    EXPECT_THROW(scene(R"({"type": "mesh", "file": "z.stl", "up": "x"})"), SceneError);
}

// Inside a CSG node, and where the object names its material, a file is one mesh of all its
// triangles (a solid must be one primitive), with the scene's material.
TEST(Models, AFileInACsgNodeOrWithAMaterialIsOneMesh) {
    const auto dir = test::tempDir("csg-model");
    std::ofstream(dir / "two.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl a\nf 1 3 2\n"
                                      "f 1 2 4\nusemtl b\nf 1 4 3\nf 2 3 4\n";
    const SceneDesc d = parse(R"({"materials": {"m": {}}, "objects": [
        {"type": "mesh", "file": "two.obj", "material": "m"},
        {"type": "csg", "op": "intersection", "children": [
          {"type": "box", "min": [0, 0, 0], "max": [0.5, 0.5, 0.5]},
          {"type": "mesh", "file": "two.obj"}]}]})",
                              dir);
    ASSERT_EQ(d.objects.size(), 2u);
    EXPECT_EQ(d.objects[0].material, "m");
    // A material whose faces are all slivers makes no object of its own.
    std::ofstream(dir / "sliver.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nusemtl a\nf 1 2 3\n"
                                         "usemtl b\nf 1 2 4\n";
    EXPECT_EQ(parse(R"({"objects": [{"type": "mesh", "file": "sliver.obj"}]})", dir).objects.size(),
              1u);
    EXPECT_TRUE(d.objects[0].mesh->file.empty());
    EXPECT_EQ(d.objects[0].mesh->indices.size(), 12u) << "both materials' triangles";
    ASSERT_EQ(d.objects[1].children.size(), 2u);
    EXPECT_EQ(d.objects[1].children[1].mesh->indices.size(), 12u);
    const Scene s = buildScene(d);
    EXPECT_EQ(s.objects.size(), 2u);
}

}  // namespace
}  // namespace paprsek
