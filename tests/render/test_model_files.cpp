// Model files as their authors saw them (docs/scene-format.md, "Model files"): textures found
// where other tools find them, or the material drawn untextured with a warning; every format
// assimp reads; cameras that frame the model; glTF's emission and texture transform. The files
// are made here, small, with what each case needs.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "core/image.h"
#include "frame/frame_renderer.h"
#include "scene/model_import.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace paprsek {
namespace {

namespace fs = std::filesystem;

Rgba8Image render(const SceneDesc& desc, bool lanes = true) {
    auto scene = std::make_shared<const Scene>(buildRenderableScene(desc));
    FrameOptions opt;
    opt.width = 96;
    opt.height = 72;
    opt.trace.primaryPackets = lanes;  // off: one ray at a time through the scalar reference
    FrameRenderer r(scene, opt);
    return toRgba8(r.render().color);
}

// Pixels that differ from the top-left corner's (the background in these frames).
int covered(const Rgba8Image& img) {
    int n = 0;
    for (size_t p = 0; p + 3 < img.bytes.size(); p += 4)
        n += img.bytes[p] != img.bytes[0] || img.bytes[p + 1] != img.bytes[1] ||
             img.bytes[p + 2] != img.bytes[2];
    return n;
}

int maxDifference(const Rgba8Image& a, const Rgba8Image& b) {
    EXPECT_EQ(a.bytes.size(), b.bytes.size());
    int m = 0;
    for (size_t p = 0; p < std::min(a.bytes.size(), b.bytes.size()); ++p)
        m = std::max(m, std::abs(int(a.bytes[p]) - int(b.bytes[p])));
    return m;
}

// A 2x2 texture of four strong colours.
void writeTexture(const fs::path& file) {
    writePng(file.string(), Rgba8Image{2,
                                       2,
                                       {230, 20, 20, 255, 20, 230, 20, 255,  //
                                        20, 20, 230, 255, 230, 230, 20, 255}});
}

// A textured quad facing +z, 3 x 3, as OBJ with the material `mtl` in q.mtl.
void writeQuad(const fs::path& dir, const std::string& mtl) {
    std::ofstream(dir / "q.mtl") << "newmtl paint\nKd 1 1 1\n" << mtl;
    std::ofstream(dir / "q.obj") << "mtllib q.mtl\nv 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\n"
                                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl paint\n"
                                    "f 1/1 2/2 3/3 4/4\n";
}

TEST(ModelFiles, TexturePathsResolveAsOtherToolsResolveThem) {
    const fs::path dir = test::tempDir("texture-paths");
    fs::create_directories(dir / "sub");
    writeTexture(dir / "tex.png");
    writeTexture(dir / "sub" / "Inner.PNG");
    const std::string beside = (dir / "tex.png").string(), inner = (dir / "sub/Inner.PNG").string();
    EXPECT_EQ(findModelTexture(dir, "tex.png"), beside);
    EXPECT_EQ(findModelTexture(dir, ".\\tex.png"), beside) << "a backslash separates";
    EXPECT_EQ(findModelTexture(dir, "sub\\Inner.PNG"), inner);
    EXPECT_EQ(findModelTexture(dir, "..\\LWO\\tex.png"), beside) << "the bare name beside";
    EXPECT_EQ(findModelTexture(dir, "D:\\art\\Inner.PNG"), inner) << "in a subfolder";
    EXPECT_EQ(findModelTexture(dir, "C:\\ART\\INNER.png"), inner) << "ignoring case, last";
    EXPECT_EQ(findModelTexture(dir, "TEX.PNG"), beside);
    EXPECT_EQ(findModelTexture(dir, "missing.png"), "");
    EXPECT_EQ(findModelTexture(dir, "..\\"), "");
}

TEST(ModelFiles, AWindowsTexturePathRendersAsAPlainOne) {
    const fs::path dir = test::tempDir("windows-texture");
    writeTexture(dir / "tex.png");
    writeQuad(dir, "map_Kd .\\tex.png\n");
    const SceneDesc windows = loadSceneDesc((dir / "q.obj").string());
    EXPECT_TRUE(windows.warnings.empty());
    ASSERT_EQ(windows.textures.size(), 1u);
    const Rgba8Image a = render(windows);
    writeQuad(dir, "map_Kd tex.png\n");
    const Rgba8Image b = render(loadSceneDesc((dir / "q.obj").string()));
    writeQuad(dir, "");
    const Rgba8Image plain = render(loadSceneDesc((dir / "q.obj").string()));
    EXPECT_EQ(maxDifference(a, b), 0);
    EXPECT_GT(maxDifference(a, plain), 100) << "textured";
}

TEST(ModelFiles, ATextureThatCannotBeHadIsAWarningAndTheMaterialUntextured) {
    const fs::path dir = test::tempDir("missing-texture");
    writeQuad(dir, "");
    const Rgba8Image plain = render(loadSceneDesc((dir / "q.obj").string()));
    std::ofstream(dir / "junk.dds") << "DDS this is no image paprsek decodes";
    for (const char* map : {"nothere.png", "junk.dds"}) {
        SCOPED_TRACE(map);
        writeQuad(dir, std::string("map_Kd ") + map + "\n");
        const SceneDesc d = loadSceneDesc((dir / "q.obj").string());
        ASSERT_EQ(d.warnings.size(), 1u);
        const std::string& w = d.warnings[0];
        EXPECT_NE(w.find(map), std::string::npos) << w;
        EXPECT_NE(w.find("material \"q/paint\" drawn untextured"), std::string::npos) << w;
        EXPECT_EQ(w.find('\n'), std::string::npos) << w;
        EXPECT_TRUE(d.textures.empty());
        EXPECT_EQ(maxDifference(render(d), plain), 0);
    }
    // --no-textures: none is looked for, so none is missing.
    writeQuad(dir, "map_Kd nothere.png\n");
    const SceneDesc none = loadSceneDesc((dir / "q.obj").string(), ModelOptions{false, false});
    EXPECT_TRUE(none.warnings.empty());
    EXPECT_TRUE(none.textures.empty());
    // A scene file's own texture stays an error.
    EXPECT_THROW(buildRenderableScene(parseSceneDesc(
                     R"({"textures": {"t": {"type": "image", "file": "nothere.png"}},
                         "materials": {"m": {"texture": "t"}},
                         "objects": [{"type": "sphere", "material": "m"}]})",
                     (dir / "s.json").string(), dir.string())),
                 SceneError);
}

TEST(ModelFiles, EveryFormatAssimpReadsIsAModelAndOtherNamesAreSaidToBeNeither) {
    for (const char* name : {"a.obj", "b.3MF", "c.ac", "d.blend", "e.mesh.xml", "f.x", "g.ogex"})
        EXPECT_TRUE(isModelFile(name)) << name;
    for (const char* name : {"s.json", "notes.txt", "picture.tif", "xml", "mesh"})
        EXPECT_FALSE(isModelFile(name)) << name;
    EXPECT_GE(allModelExtensions().size(), 40u);
    const fs::path dir = test::tempDir("ac3d");
    std::ofstream(dir / "t.ac") << "AC3Db\nMATERIAL \"red\" rgb 1 0 0  amb 0.2 0.2 0.2  emis 0 0 0"
                                   "  spec 0.5 0.5 0.5  shi 10  trans 0\nOBJECT world\nkids 1\n"
                                   "OBJECT poly\nname \"tri\"\nnumvert 3\n0 0 0\n3 0 0\n0 3 0\n"
                                   "numsurf 1\nSURF 0x10\nmat 0\nrefs 3\n0 0 0\n1 1 0\n2 0 1\n"
                                   "kids 0\n";
    EXPECT_GT(covered(render(loadSceneDesc((dir / "t.ac").string()))), 300) << "AC3D renders";
    std::ofstream(dir / "notes.txt") << "{}";
    try {
        loadSceneDesc((dir / "notes.txt").string());
        ADD_FAILURE() << "a .txt read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      ".txt is neither a scene file (.json) nor a model format paprsek reads"),
                  std::string::npos)
            << e.what();
    }
}

// A vertex that is not finite (NaN, or a number past float's range) is refused, naming the
// file, the vertex and what it holds.
TEST(ModelFiles, ANonFiniteVertexIsRefusedByNumber) {
    const fs::path dir = test::tempDir("nan-vertex");
    const std::pair<const char*, const char*> cases[] = {{"nan 1 1", "is (nan, 1, 1)"},
                                                         {"1e39 1 1", "is (inf, 1, 1)"}};
    for (const auto& [vertex, shown] : cases) {
        std::ofstream(dir / "n.obj") << "v 0 0 0\nv 1 0 0\nv " << vertex << "\nf 1 2 3\n";
        try {
            loadSceneDesc((dir / "n.obj").string());
            ADD_FAILURE() << "read " << vertex;
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("n.obj"), std::string::npos) << what;
            EXPECT_NE(what.find("a vertex is not finite: vertex 3 of mesh"), std::string::npos)
                << what;
            EXPECT_NE(what.find(shown), std::string::npos) << what;
        }
    }
}

// A header line without "comment" (Blender 2.47's PLY export) is read as assimp reads it.
TEST(ModelFiles, APlyHeaderLineOfNoKnownKindIsAComment) {
    const fs::path dir = test::tempDir("ply-header");
    const std::string body =
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0\n"
        "0 3 0\n3 0 1 2\n";
    std::ofstream(dir / "a.ply") << "ply\nformat ascii 1.0\n" << body;
    std::ofstream(dir / "b.ply") << "ply\nformat ascii 1.0\nCreated by Blender3D 247 - "
                                    "www.blender.org, source file: 'x.blend'\n"
                                 << body;
    EXPECT_EQ(maxDifference(render(loadSceneDesc((dir / "a.ply").string())),
                            render(loadSceneDesc((dir / "b.ply").string()))),
              0);
}

TEST(ModelFiles, AnOffFileDeclaringMoreThanItsBytesHoldIsRefusedAtOnce) {
    const fs::path dir = test::tempDir("off-count");
    std::ofstream(dir / "big.off") << "OFF\n# vertices past the file\n353535235358 6 0\n0 0 0\n"
                                      "1 0 0\n0 1 0\n3 0 1 2\n";
    // Past the reader's 32 bits; within them but past the file; glued to the keyword, as
    // assimp's reader reads it (found by fuzz_off).
    std::ofstream(dir / "file.off") << "OFF\n3000000000 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    std::ofstream(dir / "glued.off") << "OFF300000 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    const auto start = std::chrono::steady_clock::now();
    for (const auto& [file, words] :
         {std::pair{"big.off",
                    "it declares 353535235358 vertices and 6 faces, more than 4 billion"},
          std::pair{"file.off",
                    "it declares 3000000000 vertices and 6 faces, more than its 45 bytes can hold"},
          std::pair{"glued.off",
                    "it declares 300000 vertices and 6 faces, more than its 40 bytes can hold"}}) {
        try {
            loadSceneDesc((dir / file).string());
            ADD_FAILURE() << file << " read";
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    std::ofstream(dir / "ok.off") << "OFF\n3 1 0\n0 0 0\n3 0 0\n0 3 0\n3 0 1 2\n";
    EXPECT_GT(covered(render(loadSceneDesc((dir / "ok.off").string()))), 300);
}

// Without a camera a model is framed from a three-quarter view above it, or, where that view
// would see it edge-on, from the side that sees most of it: a flat model in any axis plane fills
// a good part of the frame, and it is lit from the side the camera sees.
TEST(ModelFiles, AFlatModelIsNeverFramedEdgeOn) {
    const fs::path dir = test::tempDir("flat");
    const char* planes[] = {"v 2 0 0\nv 2 3 0\nv 2 3 3\nv 2 0 3\n",   // x = 2
                            "v 0 2 0\nv 3 2 0\nv 3 2 3\nv 0 2 3\n",   // y = 2
                            "v 0 0 2\nv 3 0 2\nv 3 3 2\nv 0 3 2\n"};  // z = 2
    for (const char* plane : planes) {
        SCOPED_TRACE(plane);
        std::ofstream(dir / "p.obj") << plane << "f 1 2 3 4\n";
        const SceneDesc d = loadSceneDesc((dir / "p.obj").string());
        EXPECT_FALSE(d.camera.given);
        const Rgba8Image img = render(d);
        EXPECT_GT(covered(img), 96 * 72 / 5) << "a fifth of the frame at least";
        int lit = 0;
        for (size_t p = 0; p < img.bytes.size(); p += 4) lit += img.bytes[p] > 100;
        EXPECT_GT(lit, 96 * 72 / 8) << "the side seen is lit";
    }
}

// A minimal glTF 2 file, its buffers inline (data URIs): one quad facing +z at the origin,
// 2 x 2, with uvs; `extra` is spliced into the root (cameras, nodes), `material` is the quad's.
std::string base64(const std::string& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned n = (unsigned(std::uint8_t(bytes[i])) << 16) |
                           (i + 1 < bytes.size() ? unsigned(std::uint8_t(bytes[i + 1])) << 8 : 0) |
                           (i + 2 < bytes.size() ? unsigned(std::uint8_t(bytes[i + 2])) : 0);
        out += k[n >> 18 & 63];
        out += k[n >> 12 & 63];
        out += i + 1 < bytes.size() ? k[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? k[n & 63] : '=';
    }
    return out;
}

std::string quadGltf(const std::string& material, const std::string& nodes, float uShift = 0.0f,
                     const std::string& cameras = "") {
    const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const float uv[] = {uShift, 1, 1 + uShift, 1, 1 + uShift, 0, uShift, 0};
    const std::uint16_t idx[] = {0, 1, 2, 0, 2, 3};
    std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(uv), sizeof uv);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "extensionsUsed": ["KHR_texture_transform"],
      "nodes": [{"mesh": 0, "children": [)" +
           std::string(nodes.empty() ? "" : "1") + "]}" + (nodes.empty() ? "" : ", " + nodes) +
           "]," + cameras + R"(
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                                  "material": 0}]}],
      "materials": [)" +
           material + R"(],
      "textures": [{"source": 0}], "images": [{"uri": "tex.png"}],
      "buffers": [{"uri": "data:application/octet-stream;base64,)" +
           base64(bin) + R"(", "byteLength": 92}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                      {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
}

// KHR_texture_transform's offset, rotation and scale are the file's uvs moved by hand.
TEST(ModelFiles, GltfTextureTransformIsTheUvsMovedByHand) {
    const fs::path dir = test::tempDir("uv-transform");
    writeTexture(dir / "tex.png");
    const std::string plain = R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                  "metallicFactor": 0}})";
    auto load = [&](const std::string& gltf) {
        std::ofstream(dir / "q.gltf") << gltf;
        const SceneDesc d = loadSceneDesc((dir / "q.gltf").string());
        EXPECT_EQ(d.objects.size(), 1u);
        return d;
    };
    const SceneDesc moved = load(quadGltf(R"({"pbrMetallicRoughness": {"baseColorTexture": {
        "index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0]}}},
        "metallicFactor": 0}})",
                                          ""));
    const SceneDesc byHand = load(quadGltf(plain, "", 0.5f));
    const SceneDesc still = load(quadGltf(plain, ""));
    const auto& uvs = moved.objects[0].mesh->uvs;
    ASSERT_EQ(uvs.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(uvs[i], byHand.objects[0].mesh->uvs[i]) << i;
    EXPECT_EQ(maxDifference(render(moved), render(byHand)), 0);
    EXPECT_GT(maxDifference(render(moved), render(still)), 100) << "the texture moved";
    // Rotation and scale, as the extension's matrix T R S: (u, v) -> (c sx u + s sy v + ox,
    // -s sx u + c sy v + oy), checked on the first corner, uv (0, 1).
    const SceneDesc turned = load(quadGltf(R"({"pbrMetallicRoughness": {"baseColorTexture": {
        "index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.25, -0.5],
        "rotation": 0.5, "scale": [2, 3]}}}, "metallicFactor": 0}})",
                                           ""));
    const Vec2 t = turned.objects[0].mesh->uvs[0];
    EXPECT_NEAR(t.x, std::sin(0.5) * 3.0 + 0.25, 1e-5);
    EXPECT_NEAR(t.y, std::cos(0.5) * 3.0 - 0.5, 1e-5);
}

// glTF's emission: a factor, and an emissive map where the base colour has none (the labels of
// ClearCoatTest.gltf, on a black base).
TEST(ModelFiles, GltfEmissionShowsItsMapWithoutLight) {
    const fs::path dir = test::tempDir("emissive");
    writeTexture(dir / "tex.png");
    std::ofstream(dir / "e.gltf") << quadGltf(
        R"({"emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0},
            "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0}})",
        "");
    const SceneDesc d = loadSceneDesc((dir / "e.gltf").string());
    ASSERT_EQ(d.materials.size(), 1u);
    EXPECT_EQ(d.materials[0].emission, Rgb(1.0f));
    EXPECT_FALSE(d.materials[0].texture.empty()) << "the emissive map";
    std::ofstream(dir / "dark.gltf") << quadGltf(
        R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0}})", "");
    const SceneDesc dark = loadSceneDesc((dir / "dark.gltf").string());
    EXPECT_EQ(dark.materials[0].emission, Rgb(0.0f));
    // Black without it (a highlight at most), the map's colours with it.
    auto bright = [](const Rgba8Image& img) {
        int n = 0;
        for (size_t p = 0; p < img.bytes.size(); p += 4)
            n += std::max({img.bytes[p], img.bytes[p + 1], img.bytes[p + 2]}) > 150;
        return n;
    };
    EXPECT_GT(bright(render(d)), 1000);
    EXPECT_LT(bright(render(dark)), 100);
}

// A scene material's "emission" is light of its own: the same on the lane and scalar paths,
// unshadowed, times the texture (none here).
TEST(ModelFiles, EmissionIsUnlitLightOfItsOwnOnEveryPath) {
    const SceneDesc d = parseSceneDesc(
        R"({"camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "fov": 40},
            "ambient": 0, "background": [0, 0, 0],
            "lights": [{"position": [0, 0, 10]}],
            "materials": {"glow": {"diffuse": 0.5, "emission": [0.5, 0.25, 0]}},
            "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1.5,
                         "material": "glow"}]})",
        "e.json", "");
    const Rgba8Image lanes = render(d, true), scalar = render(d, false);
    EXPECT_EQ(maxDifference(lanes, scalar), 0);
    // The centre faces away from the light, which the sphere itself shadows: emission alone.
    const size_t centre = (size_t(36) * 96 + 48) * 4;
    EXPECT_NEAR(int(lanes.bytes[centre]), 128, 1);
    EXPECT_NEAR(int(lanes.bytes[centre + 1]), 64, 1);
    EXPECT_EQ(int(lanes.bytes[centre + 2]), 0);
}

// A file's camera keeps the file's angle (Collada's yfov is the vertical one; assimp hands it
// over as the whole horizontal angle), and its look-at point sits as far along the view as the
// model's centre, so that the viewer orbits about the model.
TEST(ModelFiles, AColladaCameraKeepsItsVerticalAngleAndLooksAtTheModel) {
    const fs::path dir = test::tempDir("collada-camera");
    std::ofstream(dir / "c.dae") << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><up_axis>Y_UP</up_axis></asset>
  <library_cameras><camera id="cam" name="cam"><optics><technique_common><perspective>
    <yfov>30</yfov><aspect_ratio>1.5</aspect_ratio><znear>0.1</znear><zfar>100</zfar>
  </perspective></technique_common></optics></camera></library_cameras>
  <library_geometries><geometry id="tri"><mesh>
    <source id="p"><float_array id="pa" count="9">-1 -1 0 1 -1 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="camnode"><translate>0 0 10</translate><instance_camera url="#cam"/></node>
    <node id="m"><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
    const SceneDesc d = loadSceneDesc((dir / "c.dae").string());
    ASSERT_TRUE(d.camera.given);
    EXPECT_NEAR(d.camera.fovY, 30.0f, 0.01f);
    EXPECT_NEAR(glm::length(d.camera.lookAt - d.camera.position), 10.0f, 1e-3f);
    EXPECT_GT(covered(render(d)), 300);
}

// A camera that sees none of the model (looking away) gives way to framing, with a warning.
TEST(ModelFiles, AFileCameraThatSeesNoneOfTheModelGivesWayToFraming) {
    const fs::path dir = test::tempDir("camera-away");
    writeTexture(dir / "tex.png");
    const std::string material = R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]}})";
    const std::string cameras =
        R"("cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1}}],)";
    // glTF cameras look down their node's -z: at z = 5 turned half a turn, it looks away.
    std::ofstream(dir / "away.gltf") << quadGltf(
        material, R"({"camera": 0, "translation": [0, 0, 5], "rotation": [0, 1, 0, 0]})", 0.0f,
        cameras);
    const SceneDesc away = loadSceneDesc((dir / "away.gltf").string());
    EXPECT_FALSE(away.camera.given) << "framed instead";
    ASSERT_EQ(away.warnings.size(), 1u);
    EXPECT_NE(away.warnings[0].find("the file's camera sees none of the model"), std::string::npos)
        << away.warnings[0];
    EXPECT_GT(covered(render(away)), 500);
    std::ofstream(dir / "toward.gltf")
        << quadGltf(material, R"({"camera": 0, "translation": [0, 0, 5]})", 0.0f, cameras);
    const SceneDesc toward = loadSceneDesc((dir / "toward.gltf").string());
    EXPECT_TRUE(toward.camera.given);
    EXPECT_TRUE(toward.warnings.empty());
}

}  // namespace
}  // namespace paprsek
