// The scene loader: a good file loads as written; every bad input names file:line:column and
// what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "scene/glb_check.h"
#include "scene/ply_check.h"
#include "test_util.h"

namespace paprsek {
namespace {

TEST(SceneLoader, ReadsEveryPartOfAScene) {
    SceneDesc d = parseSceneDesc(R"({
      "camera": {"position": [1, 2, 3], "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 60,
                 "resolution": [320, 200]},
      "background": [0.1, 0.2, 0.3], "ambient": 0.5, "max_depth": 7,
      "lights": [{"position": [0, 9, 0], "color": [1, 0, 0], "intensity": 2}],
      "textures": {"c": {"type": "checker", "scale": 3}, "img": {"type": "image", "file": "x.png", "wrap": "clamp"}},
      "materials": {"m": {"diffuse": [0.1, 0.2, 0.3], "specular": 1, "shininess": 5,
                          "reflect": 0.25, "transparency": 0.5, "ior": 1.33, "texture": "c"}},
      "objects": [
        {"type": "sphere", "center": [0, 1, 0], "radius": 2, "material": "m",
         "transform": {"translate": [1, 0, 0], "rotate": [0, 90, 0], "scale": 2}},
        {"type": "plane", "point": [0, -1, 0], "normal": [0, 2, 0], "uv_scale": 4},
        {"type": "box", "min": [0, 0, 0], "max": [1, 2, 3]},
        {"type": "mesh", "vertices": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]], "uvs": [[0,0],[1,0],[0,1]]},
        {"type": "csg", "op": "difference", "children": [{"type": "sphere"}, {"type": "box", "size": [1, 1, 1]}]}
      ]})",
                                 "s.json", "/base");
    EXPECT_EQ(d.camera.width, 320);
    EXPECT_EQ(d.camera.height, 200);
    EXPECT_FLOAT_EQ(d.camera.fovY, 60.0f);
    EXPECT_EQ(d.background, Rgb(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(d.ambient, Rgb(0.5f));
    EXPECT_EQ(d.maxDepth, 7);
    ASSERT_EQ(d.lights.size(), 1u);
    EXPECT_FLOAT_EQ(d.lights[0].intensity, 2.0f);
    ASSERT_EQ(d.textures.size(), 2u);
    EXPECT_EQ(d.textures[1].path, "/base/x.png");
    EXPECT_TRUE(d.textures[1].clamp);
    ASSERT_EQ(d.materials.size(), 1u);
    EXPECT_EQ(d.materials[0].texture, "c");
    EXPECT_FLOAT_EQ(d.materials[0].ior, 1.33f);
    ASSERT_EQ(d.objects.size(), 5u);
    EXPECT_EQ(d.objects[0].transform->scale, Vec3(2.0f));
    EXPECT_FLOAT_EQ(d.objects[1].offset, -1.0f);
    EXPECT_EQ(d.objects[1].normal, Vec3(0, 1, 0));
    EXPECT_EQ(d.objects[2].hi, Vec3(1, 2, 3));
    EXPECT_EQ(d.objects[3].mesh->indices.size(), 3u);
    EXPECT_EQ(d.objects[4].children.size(), 2u);
    EXPECT_EQ(d.objects[4].op, CsgOp::Difference);
}

TEST(SceneLoader, PivotedTransformRotatesAboutTheObjectsCentre) {
    // A sphere at (5, 0, 0) rotated 90 degrees about y stays where it is.
    auto scene = test::sceneFromText(R"({"objects": [
        {"type": "sphere", "center": [5, 0, 0], "radius": 1, "transform": {"rotate": [0, 90, 0]}}]})");
    Aabb b = scene->objects[0].prim.bounds;
    EXPECT_NEAR(b.center().x, 5.0f, 1e-5f);
    EXPECT_NEAR(b.center().z, 0.0f, 1e-5f);
    // With the pivot at the origin it swings round to z = -5.
    auto swung = test::sceneFromText(R"({"objects": [
        {"type": "sphere", "center": [5, 0, 0], "radius": 1,
         "transform": {"rotate": [0, 90, 0], "pivot": [0, 0, 0]}}]})");
    EXPECT_NEAR(swung->objects[0].prim.bounds.center().z, -5.0f, 1e-5f);
}

struct BadCase {
    const char* name;
    const char* json;
    const char* where;  // line:column
    const char* what;   // a part of the message
};

class SceneErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneErrors, NameLineColumnAndTheProblem) {
    const BadCase& c = GetParam();
    try {
        buildScene(parseSceneDesc(c.json, "bad.json", test::sourcePath("assets/scenes")));
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.loc().str(), std::string("bad.json:") + c.where) << e.what();
        EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
}

const BadCase kBadCases[] = {
    {"malformed", "{\n  \"objects\": [\n    {\"type\": \"sphere\",}\n  ]\n}", "3:23",
     "malformed JSON"},
    {"unknown_key", "{\"objects\": [\n  {\"type\": \"sphere\", \"radiuss\": 1}]}", "2:22",
     "unknown key \"radiuss\" in object (did you mean \"radius\"?)"},
    {"unknown_top_key", "{\"objects\": [],\n \"lihgts\": []}", "2:2", "did you mean \"lights\""},
    {"wrong_type", "{\"objects\": [{\"type\": \"sphere\", \"radius\": \"big\"}]}", "1:43",
     "\"radius\" must be a number, not a string"},
    {"wrong_vector", "{\"objects\": [{\"type\": \"sphere\", \"center\": [1, 2]}]}", "1:43",
     "\"center\" must be an array of 3 numbers"},
    {"missing_objects", "{\"lights\": []}", "1:1", "the scene needs \"objects\""},
    {"missing_type", "{\"objects\": [{\"radius\": 1}]}", "1:14", "object needs \"type\""},
    {"missing_light_position", "{\"lights\": [{\"color\": 1}], \"objects\": []}", "1:13",
     "light needs \"position\""},
    {"non_finite", "{\"objects\": [{\"type\": \"sphere\", \"radius\": 1e400}]}", "1:43",
     "not finite"},
    {"zero_radius", "{\"objects\": [{\"type\": \"sphere\", \"radius\": 0}]}", "1:43",
     "\"radius\" must be > 0, got 0"},
    {"negative_radius", "{\"objects\": [{\"type\": \"sphere\", \"radius\": -2}]}", "1:43",
     "\"radius\" must be > 0, got -2"},
    {"zero_box", "{\"objects\": [{\"type\": \"box\", \"size\": [1, 0, 1]}]}", "1:38",
     "\"size\" must be > 0"},
    {"inverted_box",
     "{\"objects\": [{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, -1, 1]}]}", "1:55",
     "must exceed"},
    {"unknown_type", "{\"objects\": [{\"type\": \"sphre\"}]}", "1:23",
     "unknown object type \"sphre\" (did you mean \"sphere\"?)"},
    {"unknown_material",
     "{\"materials\": {\"red\": {}},\n \"objects\": [{\"type\": \"sphere\", \"material\": "
     "\"rde\"}]}",
     "2:45", "unknown material \"rde\" (did you mean \"red\"?)"},
    {"unknown_texture", "{\"materials\": {\"m\": {\"texture\": \"wood\"}}, \"objects\": []}",
     "1:33", "unknown texture \"wood\""},
    {"missing_texture_file",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"nowhere.png\"}}, \"objects\": []}",
     "1:46", "cannot read texture"},
    {"unreadable_texture_file",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"scene1.json\"}}, \"objects\": []}",
     "1:46", "cannot read texture"},
    {"missing_obj_file", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"nothing.obj\"}]}", "1:39",
     "cannot read OBJ file"},
    {"plane_in_csg",
     "{\"objects\": [{\"type\": \"csg\", \"op\": \"union\", \"children\": [{\"type\": \"sphere\"}, "
     "{\"type\": \"plane\"}]}]}",
     "1:78", "unbounded"},
    {"bad_csg_op", "{\"objects\": [{\"type\": \"csg\", \"op\": \"unoin\", \"children\": []}]}",
     "1:36", "did you mean \"union\""},
    {"degenerate_triangle",
     "{\"objects\": [{\"type\": \"mesh\", \"vertices\": [[0,0,0],[1,0,0],[0,1,0]], \"triangles\": "
     "[[0,1,1]]}]}",
     "1:84", "degenerate triangle"},
    {"index_out_of_range",
     "{\"objects\": [{\"type\": \"mesh\", \"vertices\": [[0,0,0],[1,0,0],[0,1,0]], \"triangles\": "
     "[[0,1,3]]}]}",
     "1:89", "vertex index must be a whole number from 0 to 2"},
    {"bad_resolution", "{\"camera\": {\"resolution\": [640, 0]}, \"objects\": []}", "1:33",
     "height must be a whole number from 1"},
    {"camera_up_parallel",
     "{\"camera\": {\"position\": [0, 5, 0], \"look_at\": [0, 0, 0], \"up\": [0, 1, 0]}, "
     "\"objects\": []}",
     "1:12", "parallel"},
    {"duplicate_key", "{\"objects\": [], \"objects\": []}", "1:17", "duplicate key"},
    {"ior_too_low", "{\"materials\": {\"g\": {\"ior\": 0.5}}, \"objects\": []}", "1:29",
     "\"ior\" must be between 1 and 10"},
};

INSTANTIATE_TEST_SUITE_P(Bad, SceneErrors, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

// A scene of `count` spheres, one a line from line 3 on; `bad` (if any) has a negative radius.
std::string manySpheres(int count, int bad) {
    std::string text = "{\"lights\": [{\"position\": [0, 9, 0]}],\n \"objects\": [\n";
    for (int i = 0; i < count; ++i) {
        text += "  {\"type\": \"sphere\", \"center\": [" + std::to_string(i % 100) + ", 0, " +
                std::to_string(i / 100) + "], \"radius\": " + (i == bad ? "-0.25" : "0.25") + "}";
        text += i + 1 < count ? ",\n" : "\n";
    }
    return text + " ]}\n";
}

TEST(SceneLoader, AnErrorNearTheEndOfALargeSceneNamesItsLineAndColumn) {
    // The objects are streamed (the fast path): the error still names its exact place.
    const std::string text = manySpheres(100000, 99990);
    try {
        parseSceneDesc(text, "big.json", "");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        // Line 3 holds sphere 0; the bad radius's value starts after `"radius": `.
        const std::string line = "  {\"type\": \"sphere\", \"center\": [90, 0, 999], \"radius\": ";
        EXPECT_EQ(e.loc().str(),
                  "big.json:" + std::to_string(3 + 99990) + ":" + std::to_string(line.size() + 1));
        EXPECT_NE(std::string(e.what()).find("\"radius\" must be > 0"), std::string::npos)
            << e.what();
    }
    const SceneDesc good = parseSceneDesc(manySpheres(100000, -1), "big.json", "");
    ASSERT_EQ(good.objects.size(), 100000u);
    EXPECT_EQ(good.objects[99990].loc.str(), "big.json:99993:3");
    EXPECT_EQ(good.objects[99990].center, Vec3(90, 0, 999));
}

TEST(SceneLoader, StreamedObjectsReportErrorsInTheOrderOfTheWholeFileRead) {
    auto errorOf = [](const std::string& text) {
        try {
            parseSceneDesc(text, "s.json", "");
        } catch (const SceneError& e) {
            return e.loc().str() + " " + e.message();
        }
        return std::string("no error");
    };
    // A syntax error after a bad object wins, as the file is read whole first.
    EXPECT_EQ(errorOf("{\"objects\": [{\"type\": \"sphere\", \"radius\": -1}],\n \"lights\": [}"),
              errorOf(std::string("{\"objects\": [{\"type\": \"sphere\", \"radius\": 1}],\n ") +
                      "\"lights\": [}"));
    EXPECT_NE(errorOf("{\"objects\": [], \"lights\": [}").find("s.json:1:28 malformed JSON"),
              std::string::npos);
    // The camera is read before the objects, wherever the file puts them.
    EXPECT_EQ(
        errorOf(
            "{\"objects\": [{\"type\": \"sphere\", \"radius\": -1}], \"camera\": {\"fov\": 0}}"),
        "s.json:1:67 \"fov\" must be between 0 and 180 degrees");
    // The first bad object of several is the one named.
    EXPECT_EQ(
        errorOf("{\"objects\": [{\"type\": \"cube\"}, {\"type\": \"sphere\", \"radius\": -1}]}"),
        "s.json:1:23 unknown object type \"cube\"");
    // A duplicate key inside a streamed object is found by the careful path, at its place.
    EXPECT_EQ(errorOf("{\"objects\": [{\"type\": \"sphere\", \"type\": \"box\"}]}"),
              "s.json:1:33 duplicate key \"type\"");
}

// A far scene is read relative to its camera's origin whether the camera comes before its
// objects (the fast path streams them at that origin) or after them (read again, carefully):
// the same origin and the same coordinates; near the origin nothing moves.
TEST(SceneLoader, AFarSceneReadsAtItsOriginInEitherOrderOfItsMembers) {
    const std::string camera =
        R"("camera": {"position": [20000, 1, 29990], "look_at": [20000, 1, 30003]})";
    const std::string rest = R"("lights": [{"position": [20003, 5, 29994]}],
        "objects": [{"type": "sphere", "center": [20000.25, 1, 30003], "radius": 1},
                    {"type": "box", "center": [19998, 0, 30001], "size": [1, 2, 3],
                     "transform": {"rotate": [0, 30, 0]}},
                    {"type": "plane", "normal": [0, 1, 0], "offset": -1}])";
    const SceneDesc first = parseSceneDesc("{" + camera + ", " + rest + "}", "a.json", "");
    const SceneDesc last = parseSceneDesc("{" + rest + ", " + camera + "}", "b.json", "");
    EXPECT_EQ(first.origin, glm::dvec3(20032.0, 0.0, 30016.0));
    EXPECT_EQ(last.origin, first.origin);
    EXPECT_EQ(first.camera.position, Vec3(-32.0f, 1.0f, -26.0f));
    ASSERT_EQ(last.objects.size(), 3u);
    EXPECT_EQ(first.objects[0].center, Vec3(-31.75f, 1.0f, -13.0f));
    EXPECT_EQ(last.objects[0].center, first.objects[0].center);
    EXPECT_EQ(last.objects[1].transform->translate, first.objects[1].transform->translate);
    EXPECT_EQ(first.objects[1].transform->translate, Vec3(-34.0f, 0.0f, -15.0f));
    EXPECT_EQ(last.objects[2].offset, first.objects[2].offset);
    EXPECT_EQ(first.objects[2].offset, -1.0f);
    const SceneDesc near = parseSceneDesc(
        R"({"camera": {"position": [0, 1, -9]}, "lights": [{"position": [3, 5, -6]}],
            "objects": [{"type": "sphere", "center": [0.1, 0.2, 0.3], "radius": 1}]})",
        "c.json", "");
    EXPECT_EQ(near.origin, glm::dvec3(0.0));
    EXPECT_EQ(near.objects[0].center, Vec3(0.1f, 0.2f, 0.3f));
}

TEST(SceneLoader, UnreadableFileIsAnErrorNotACrash) {
    EXPECT_THROW(loadSceneDesc("/nonexistent/scene.json"), Error);
    EXPECT_THROW(loadSceneDesc(test::sourcePath("assets")), Error);
}

TEST(SceneLoader, EveryShippedSceneLoads) {
    for (const char* name : {"default", "scene1", "scene2", "scene3", "csg", "glass"}) {
        auto scene = loadScene(test::sourcePath(std::string("assets/scenes/") + name + ".json"));
        EXPECT_FALSE(scene->objects.empty()) << name;
        EXPECT_FALSE(scene->lights.empty()) << name;
    }
}

TEST(SceneLoader, ObjSliversAreDroppedAndAnUnusableNormalGivesWayToItsFacesNormal) {
    auto dir = test::tempDir("slivers");
    std::ofstream(dir / "m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                                    "vn 0 0 1\nvn 0 0 0\n"
                                    "f 1//1 2//1 3//2\nf 1//1 2//1 4//1\n";
    SceneDesc d = parseSceneDesc(R"({"objects": [{"type": "mesh", "file": "m.obj"}]})", "s.json",
                                 dir.string());
    Scene s = buildScene(d);
    const MeshData& m = *std::get<Mesh>(s.objects[0].prim.shape).data;
    EXPECT_EQ(m.triangleCount(), 1u) << "the collinear face 1 2 4 is gone";
    // The zero normal of the face that stays is its face's normal; the other normals are kept.
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (const Vec3& n : m.normals) EXPECT_EQ(n, Vec3(0, 0, 1));
    std::filesystem::remove_all(dir);
}

TEST(SceneLoader, ObjMeshLoadsWithItsTextureCoordinates) {
    const SceneDesc desc = loadSceneDesc(test::sourcePath("assets/scenes/scene3.json"));
    auto scene = std::make_shared<const Scene>(buildRenderableScene(desc));
    const SceneObject* pyramid = nullptr;
    for (size_t i = 0; i < desc.objects.size(); ++i)
        if (desc.objects[i].name == "pyramid") pyramid = &scene->objects[i];
    ASSERT_NE(pyramid, nullptr);
    const Mesh* m = std::get_if<Mesh>(&pyramid->prim.shape);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->data->triangleCount(), 6u);
    EXPECT_EQ(m->data->uvs.size(), m->data->positions.size());
    // Scaled by 0.9 about the origin of its file: the apex stands 1.35 high.
    EXPECT_NEAR(m->data->bounds.hi.y, 1.35f, 1e-5f);
}

}  // namespace
}  // namespace paprsek

namespace paprsek {
namespace {

// The PLY check before the model reader (scene/ply_check.h): what fuzz_ply found the reader
// crash on is refused in words, and every well-formed file of each format passes.
TEST(PlyCheck, RefusesWhatTheReaderWouldReadPastAndPassesWellFormedFiles) {
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
        "vertex_indices\n"
        "end_header\n";
    std::string body(36, '\0');
    body += char(3);
    for (int i = 0; i < 3; ++i) body += std::string("\0\0\0\0", 4).replace(0, 1, 1, char(i));
    EXPECT_EQ(plyProblem(header + body), "");
    EXPECT_EQ(plyProblem(header + body.substr(0, body.size() - 1)),
              "the body ends inside the face elements");
    EXPECT_EQ(plyProblem(header + body.substr(0, 20)), "the body ends inside the vertex elements");
    std::string big = header;
    big.replace(big.find("little"), 6, "big");
    EXPECT_EQ(plyProblem(big + body.substr(0, 36) + char(3) + std::string(12, '\0')), "");
    std::string longList = header + body;
    longList[header.size() + 36] = char(200);  // 200 indices where 3 are
    EXPECT_EQ(plyProblem(longList), "the body ends inside the face elements");
    std::string emptyFace = header + body;
    emptyFace[header.size() + 36] = char(0);  // a face of no indices, 12 bytes left over
    EXPECT_EQ(plyProblem(emptyFace), "a face with no vertex indices");
    const std::string ascii =
        "ply\r\nformat ascii 1.0\r\ncomment quad\r\nelement vertex 4\r\nproperty float x\r\n"
        "property float y\r\nproperty float z\r\nelement face 1\r\nproperty list uchar int v\r\n"
        "end_header\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n";
    EXPECT_EQ(plyProblem(ascii), "");
    EXPECT_EQ(plyProblem(ascii.substr(0, ascii.size() - 4)),
              "the body ends inside the face elements");
    std::string type = ascii;
    type.replace(type.find("float y"), 5, "floax");
    EXPECT_EQ(plyProblem(type), "unknown property type \"floax\"");
    std::string asciiEmpty = ascii;
    asciiEmpty.replace(asciiEmpty.find("4 0 1 2 3"), 9, "0");
    EXPECT_EQ(plyProblem(asciiEmpty), "a face with no vertex indices");
    EXPECT_EQ(plyProblem(ascii.substr(0, ascii.find("end_header"))), "no end_header");
    EXPECT_NE(plyProblem("ply\nformat text 1.0\n"), "");
    EXPECT_NE(plyProblem("ply\nformat ascii 1.0\nproperty float x\nend_header\n"), "");
    // A line of no known kind is a comment, as assimp reads it (Blender 2.47 writes one), but an
    // element it leaves without properties is refused (assimp freed a chunk twice on one).
    std::string blender = ascii;
    blender.insert(blender.find("comment"), "Created by Blender3D 247 - www.blender.org\r\n");
    EXPECT_EQ(plyProblem(blender), "");
    std::string misspelt = ascii;
    misspelt.replace(misspelt.find("property list"), 8, "mroperty");
    EXPECT_EQ(plyProblem(misspelt), "the element \"face\" has no properties");
    std::string stray = ascii;
    stray.insert(stray.find("property float y"), "0\r\n");
    EXPECT_EQ(plyProblem(stray),
              "a property line after a comment or other line inside its element (the reader "
              "would leave it out)");
    // A comment among the properties ends them for assimp 5.2's reader too (it read such a
    // vertex as x alone: a triangle of zero area).
    std::string between = ascii;
    between.insert(between.find("property float y"), "comment here\r\n");
    EXPECT_NE(plyProblem(between), "");
    std::string info = ascii;  // obj_info is no comment to assimp's reader either
    info.insert(info.find("property float z"), "obj_info scanned\r\n");
    EXPECT_NE(plyProblem(info), "");
    std::string elements = ascii;  // between elements it is harmless
    elements.insert(elements.find("element face"), "obj_info scanned\r\ncomment x\r\n\r\n");
    EXPECT_EQ(plyProblem(elements), "");
    // An element of a kind assimp's reader skips (it reads none of its records) only last.
    std::string last = ascii + "0\r\n";
    last.insert(last.find("end_header"), "element range_grid 1\r\nproperty uchar n\r\n");
    EXPECT_EQ(plyProblem(last), "");
    std::string first = ascii;
    first.insert(first.find("element vertex"), "element range_grid 1\r\nproperty uchar n\r\n");
    first.insert(first.find("end_header\r\n") + 12, "0\r\n");
    EXPECT_EQ(plyProblem(first),
              "the element \"range_grid\", of a kind the reader skips, comes before others");
    // One record a line, as the reader reads them: a vertex short of a value is refused, not
    // made up from the next line (the reader took that line's first value as a list count).
    std::string shortRow = ascii;
    shortRow.replace(shortRow.find("1 0 0\r\n"), 7, "1 0\r\n");
    EXPECT_EQ(plyProblem(shortRow),
              "a line of the vertex elements holds fewer values than the header declares");
    std::string extra = ascii;  // more values than declared: the rest of the line is left
    extra.replace(extra.find("1 0 0\r\n"), 7, "1 0 0 9 9\r\n");
    EXPECT_EQ(plyProblem(extra), "");
    std::string digits = ascii;
    digits.replace(digits.find("element face"), 12, "element 99999face");
    EXPECT_EQ(plyProblem(digits), "an element's name \"99999face\" does not start with a letter");
    // A last header line without its line break: the body starts at the end, not past it.
    EXPECT_EQ(plyProblem("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty "
                         "float x\nend_header\t\x01\x02"),
              "the body ends inside the vertex elements");
}

}  // namespace
}  // namespace paprsek

namespace paprsek {
namespace {

// The GLB check before the model reader: a container whose chunks leave the file, or whose header
// lies about its length, is refused in words; a well-formed one passes.
TEST(GlbCheck, RefusesChunksPastTheStatedLengthAndPassesAWellFormedContainer) {
    auto u32 = [](std::uint32_t v) {
        std::string s(4, '\0');
        for (int i = 0; i < 4; ++i) s[std::size_t(i)] = char(v >> (8 * i) & 0xff);
        return s;
    };
    const std::string json = "{\"asset\":{\"version\":\"2.0\"}}     ";  // 32 bytes, padded
    const std::string bin(8, '\0');
    auto glb = [&](std::uint32_t length, std::uint32_t jsonSize) {
        return "glTF" + u32(2) + u32(length) + u32(jsonSize) + "JSON" + json + u32(8) +
               std::string("BIN\0", 4) + bin;
    };
    const std::uint32_t total = 12 + 8 + 32 + 8 + 8;
    EXPECT_EQ(glbProblem(glb(total, 32)), "");
    EXPECT_EQ(glbProblem(glb(total, 0x9e000630u)), "the JSON chunk runs past the stated length");
    EXPECT_EQ(glbProblem(glb(total + 2, 32)), "a stated length of 70 bytes in a file of 68");
    EXPECT_EQ(glbProblem(glb(total, 30)), "the second chunk is not of type BIN");
    std::string v1 = glb(total, 32);
    v1[4] = 1;
    EXPECT_EQ(glbProblem(v1), "version 1 (paprsek reads glTF 2)");
    EXPECT_EQ(glbProblem("glTF"), "no 12-byte header opening with \"glTF\"");
    EXPECT_EQ(glbProblem(glb(total, 32) + u32(0) + "BIN"), "");  // bytes past the length: unread
}

}  // namespace
}  // namespace paprsek
