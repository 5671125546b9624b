// The paprsek executable as a user runs it: a good render, --compare, and every bad input
// giving one clear line, a non-zero exit and no output file.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/image.h"
#include "core/image_compare.h"
#include "core/image_file.h"
#include "core/rng.h"
#include "pipeline/frame_pipeline.h"
#include "pipeline/frame_settings.h"
#include "pipeline/mode_choice.h"
#include "platform/gl_context.h"
#include "scene/animation.h"

#include "test_util.h"

namespace paprsek {
namespace {

struct Result {
    int exitCode = -1;   // -1: ended by a signal (see `signal`)
    int signal = 0;      // the signal that ended the process, or 0
    std::string output;  // stdout and stderr together
};

// The display for tests that start the viewer (set up by scripts/setup.sh): a wrapper that runs
// paprsek as its child.
const char* kXvfbPrefix = "xvfb-run -a -s '-screen 0 1024x768x24'";

// Runs paprsek with `args`. `env` is assignments ("NAME=value ...", set for that run only), an
// env(1) command ("env -u NAME") or kXvfbPrefix. The shell execs paprsek (through env(1), which
// execs too), so the status is paprsek's own: a crash is its signal, not a shell's report of it.
// Under xvfb-run the status is the wrapper's, which gives a signal as 128 + N.
// `before` is shell text run first; its $$ is paprsek's pid (the shell becomes paprsek).
Result run(const std::string& args, const std::string& env = "", const std::string& before = "") {
    const bool wrapped = env.find("xvfb-run") != std::string::npos;
    const bool envCommand = env.rfind("env ", 0) == 0;  // "env -u NAME"
    const std::string launcher = env.empty() ? "" : envCommand ? env + " " : "env " + env + " ";
    std::string cmd =
        before + " exec " + launcher + std::string(PAPRSEK_EXE) + " " + args + " 2>&1";
    Result r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (wrapped && r.exitCode > 128) r.signal = r.exitCode - 128;
    return r;
}

bool diedBySignal(const Result& r) {
    return r.signal != 0 || r.exitCode < 0;
}

int lineCount(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

std::string fileBytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = test::tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
        return path(name);
    }
    std::filesystem::path dir_;
};

TEST_F(Cli, RendersTheBuiltInSceneWithNoArgumentsAndPrintsOneSummaryLine) {
    // Result in the temporary folder: the default output is render.png in the working directory.
    std::string cmd = "cd " + dir_.string() + " && " + PAPRSEK_EXE + " render 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::string out;
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ASSERT_EQ(WEXITSTATUS(pclose(p)), 0) << out;
    // The short report: size, mode, time a frame, fps, Mrays/s; then the process's stages.
    EXPECT_EQ(lineCount(out), 2) << out;
    // --primary auto: the trace, the fastest exact mode (no GL context opened for it).
    EXPECT_EQ(out.rfind("render: 640x480, trace (auto), ", 0), 0u) << out;
    EXPECT_NE(out.find(" ms a frame ("), std::string::npos) << out;
    EXPECT_NE(out.find(" fps), "), std::string::npos) << out;
    EXPECT_NE(out.find("Mrays/s"), std::string::npos) << out;
    EXPECT_NE(out.find("\ntime: load "), std::string::npos) << out;
    EXPECT_NE(out.find(", write "), std::string::npos) << out;
    EXPECT_LT(out.find('\n'), 120u) << "one short line: " << out;
    EXPECT_TRUE(std::filesystem::exists(dir_ / "render.png"));
}

TEST_F(Cli, WritesIntoAMissingFolderWithTheRequestedSizeAndView) {
    std::string out = path("a/b/c.png");
    Result r =
        run("render " + test::sourcePath("assets/scenes/csg.json") +
            " --size 160x120 --threads 1 --view normal -v --ids " + path("ids.png") + " -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(out));
    EXPECT_TRUE(std::filesystem::exists(path("ids.png")));
    EXPECT_NE(r.output.find("160x120, 1 threads"), std::string::npos) << r.output;
}

TEST_F(Cli, CompareAgainstItselfPassesAndAgainstAnotherViewFails) {
    std::string scene = test::sourcePath("assets/scenes/scene1.json");
    ASSERT_EQ(run("render " + scene + " --size 80x60 -q -o " + path("ref.png")).exitCode, 0);
    Result same = run("render " + scene + " --size 80x60 --no-shadow-cache -o " + path("x.png") +
                      " --compare " + path("ref.png"));
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_NE(same.output.find("compare: pass"), std::string::npos) << same.output;
    Result other = run("render " + scene + " --size 80x60 --view id -o " + path("y.png") +
                       " --compare " + path("ref.png") + " --threshold 0.5");
    EXPECT_EQ(other.exitCode, 3) << other.output;
    EXPECT_NE(other.output.find("compare: FAIL"), std::string::npos) << other.output;
    Result sized = run("render " + scene + " --size 40x30 -o " + path("z.png") + " --compare " +
                       path("ref.png"));
    EXPECT_EQ(sized.exitCode, 1) << sized.output;
    EXPECT_NE(sized.output.find("sizes differ"), std::string::npos) << sized.output;
}

struct BadInput {
    const char* name;
    const char* scene;     // written to bad.json; empty: use `args` as is
    const char* args;      // extra arguments
    const char* expected;  // part of the one line
    int code = 1;          // docs/errors.md: 1 bad input, 2 a command line the parser refuses
};

class CliErrors : public Cli, public ::testing::WithParamInterface<BadInput> {};

// Files the bad scenes name: an OBJ whose every face has zero area, a PNG cut in half, bytes
// that are no image, and a valid PNG header that claims 100000 x 100000 pixels.
void writeBadFiles(const std::function<void(const std::string&, const std::string&)>& write) {
    write("flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\nf 1 2 3\nf 2 3 4\n");
    const std::string png = fileBytes(test::sourcePath("assets/textures/bricks.png"));
    write("half.png", png.substr(0, png.size() / 2));
    std::string noise;
    for (int i = 0; i < 4096; ++i) noise += char((i * 7919 + 13) & 0xff);
    write("noise.png", noise);
    const unsigned char huge[] = {0x89, 'P',  'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0, 0,
                                  13,   'I',  'H', 'D', 'R',  0,    1,    0x86, 0xa0, 0, 1,
                                  0x86, 0xa0, 8,   2,   0,    0,    0,    0,    0,    0, 0};
    write("huge.png", std::string(reinterpret_cast<const char*>(huge), sizeof huge));
    write("forged.ppm", std::string("P6\n200 260227\n255\n\0\0", 20));
    write("deep.ppm", std::string("P6 # 16-bit\n2 2\n65535\n") + std::string(24, '\x7f'));
    write("picture.glb", png);  // an image under a model's name
    write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
    write("big.off", "OFF\n353535235358 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    write("noprop.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
          "property float y\nproperty float z\nelement face 1\n"
          "mroperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n"
          "0 1 0\n3 0 1 2\n");
    write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 1\nf 1 2 3\n");
    write("notes.txt", "{}");
    write("deep.json", "{\"a\": " + std::string(2000, '[') + std::string(2000, ']') + "}");
}

TEST_P(CliErrors, OneLineNonZeroExitAndNoOutputFile) {
    const BadInput& c = GetParam();
    writeBadFiles([&](const std::string& n, const std::string& t) { write(n, t); });
    std::string args = c.args;
    if (*c.scene) args = write("bad.json", c.scene) + " " + args;
    std::string out = path("out.png");
    // From the test's folder, so that a case may name a file written there (notes.txt).
    Result r = run("render " + args + " -o " + out, "", "cd " + dir_.string() + " &&");
    // docs/errors.md: exit 1 for bad input, 2 for a command line the parser refuses; never a
    // signal; one line, "paprsek: " first.
    EXPECT_FALSE(diedBySignal(r)) << "signal " << r.signal << ": " << r.output;
    EXPECT_EQ(r.exitCode, c.code) << r.output;
    EXPECT_EQ(r.output.rfind("paprsek: ", 0), 0u) << r.output;
    EXPECT_EQ(lineCount(r.output), 1) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    for (auto& e : std::filesystem::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// The harness itself: a paprsek that dies by a signal (an abort, as a failed assertion raises,
// sent half a second in) is seen as that signal, and the render it cut short left no file.
TEST_F(Cli, AProcessEndedByASignalIsSeenAsOne) {
    const std::string out = path("slow.png");
    const Result r =
        run("render --size 1920x1080 --spp 1024 -q -o " + out, "", "(sleep 0.5; kill -ABRT $$) &");
    EXPECT_TRUE(diedBySignal(r)) << "exit " << r.exitCode << ": " << r.output;
    EXPECT_EQ(r.signal, SIGABRT) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    const Result fine = run("info");
    EXPECT_FALSE(diedBySignal(fine));
    EXPECT_EQ(fine.exitCode, 0);
}

// The scene checks are the same in every subcommand that reads a scene: one line, the file's
// line and column, exit 1, no signal.
TEST_F(Cli, EverySubcommandReportsABadSceneInOneLine) {
    const std::string bad = write("bad.json", "{\"objects\": [],\n  \"backgrund\": 1}");
    for (const std::string& cmd :
         {"sweep " + bad + " --levels 1 -o " + path("sweep"), "bench " + bad + " --seconds 0",
          "view " + bad + " --frames 1"}) {
        Result r = run(cmd, cmd.rfind("view", 0) == 0 ? kXvfbPrefix : "");
        EXPECT_FALSE(diedBySignal(r)) << cmd << ": exit " << r.exitCode;
        EXPECT_EQ(r.exitCode, 1) << cmd << ": " << r.output;
        EXPECT_EQ(lineCount(r.output), 1) << cmd << ": " << r.output;
        EXPECT_EQ(r.output.rfind("paprsek: ", 0), 0u) << r.output;
        EXPECT_NE(r.output.find("bad.json:2:3: scene: unknown key \"backgrund\""),
                  std::string::npos)
            << cmd << ": " << r.output;
    }
}

const BadInput kBadInputs[] = {
    {"malformed_json", "{\"objects\": [\n  {\"type\": \"sphere\"\n  ]}", "",
     "bad.json:3:3: scene: malformed JSON"},
    {"unknown_key", "{\"objects\": [],\n  \"backgrund\": 1}", "",
     "bad.json:2:3: scene: unknown key \"backgrund\" in the scene (did you mean \"background\"?)"},
    {"wrong_type", "{\"objects\": [{\"type\": \"sphere\", \"radius\": true}]}", "",
     "bad.json:1:43: scene: \"radius\" must be a number, not a boolean"},
    {"missing_field", "{\"objects\": [{\"type\": \"csg\", \"op\": \"union\"}]}", "",
     "bad.json:1:14: scene: object needs \"children\""},
    {"non_finite", "{\"objects\": [{\"type\": \"sphere\", \"center\": [0, -1e999, 0]}]}", "",
     "bad.json:1:47: scene: number is not finite"},
    {"zero_radius", "{\"objects\": [{\"type\": \"sphere\", \"radius\": 0.0}]}", "",
     "bad.json:1:43: scene: \"radius\" must be > 0"},
    {"negative_size", "{\"objects\": [{\"type\": \"box\", \"size\": [1, 1, -1]}]}", "",
     "bad.json:1:38: scene: \"size\" must be > 0"},
    {"unknown_material", "{\"objects\": [{\"type\": \"sphere\", \"material\": \"gold\"}]}", "",
     "bad.json:1:45: scene: unknown material \"gold\""},
    {"unknown_texture", "{\"materials\": {\"m\": {\"texture\": \"oak\"}}, \"objects\": []}", "",
     "bad.json:1:33: scene: unknown texture \"oak\""},
    {"missing_texture",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"gone.png\"}}, \"objects\": []}", "",
     "bad.json:1:46: scene: cannot read texture"},
    {"missing_obj", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"gone.obj\"}]}", "",
     "bad.json:1:39: scene: cannot read OBJ file"},
    {"nan_literal", "{\"objects\": [{\"type\": \"sphere\", \"radius\": NaN}]}", "",
     "bad.json:1:43: scene: malformed JSON"},
    {"huge_resolution", "{\"camera\": {\"resolution\": [16384, 16384]}, \"objects\": []}", "",
     "bad.json:1:27: scene: \"resolution\" 16384x16384 is too large: it would need 9216 MiB"},
    {"no_objects", "{\"lights\": [{\"position\": [0, 5, 0]}],\n \"objects\": []}", "",
     "bad.json:2:13: scene: the scene has no objects"},
    {"no_lights", "{\"objects\": [{\"type\": \"sphere\"}]}", "",
     "bad.json:1:1: scene: the scene has no lights"},
    {"empty_lights", "{\"lights\": [],\n \"objects\": [{\"type\": \"sphere\"}]}", "",
     "bad.json:1:12: scene: the scene has no lights"},
    {"camera_inside",
     "{\"camera\": {\"position\": [0, 0, 0.5], \"look_at\": [0, 0, -5]},\n"
     " \"lights\": [{\"position\": [0, 5, 0]}],\n"
     " \"objects\": [{\"type\": \"box\"}, {\"type\": \"sphere\", \"name\": \"ball\", \"radius\": "
     "2}]}",
     "", "bad.json:1:12: scene: the camera at (0, 0, 0.5) is inside the sphere \"ball\" at "},
    {"object_beyond_reach",
     "{\"lights\": [{\"position\": [0, 5, 0]}],\n"
     " \"objects\": [{\"type\": \"sphere\"}, {\"type\": \"sphere\", \"center\": [0, -3e9, 0]}]}",
     "", "bad.json:2:34: scene: the sphere reaches 3e+09 units from the origin, beyond the 1e9"},
    {"light_beyond_reach",
     "{\"lights\": [{\"position\": [0, 5, 0]}, {\"position\": [0, 5, 2e10]}],\n"
     " \"objects\": [{\"type\": \"sphere\"}]}",
     "", "bad.json:1:38: scene: a light reaches 2e+10 units from the origin"},
    {"collinear_triangle",
     "{\"objects\": [{\"type\": \"mesh\", \"vertices\": [[0,0,0], [1,1,1], [2,2,2]],\n"
     "  \"triangles\": [[0, 1, 2]]}]}",
     "", "bad.json:2:17: scene: degenerate triangle (its vertices are collinear: zero area)"},
    {"zero_normal",
     "{\"objects\": [{\"type\": \"mesh\", \"vertices\": [[0,0,0], [1,0,0], [0,1,0]],\n"
     "  \"triangles\": [[0, 1, 2]], \"normals\": [[0,0,1], [0,0,0], [0,0,1]]}]}",
     "", "bad.json:2:50: scene: a normal must not be zero"},
    {"image_as_model", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"picture.glb\"}]}", "",
     "picture.glb: a PNG image, not a model format paprsek reads"},
    {"lines_only_obj", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"lines.obj\"}]}", "",
     "lines.obj: no faces (2 lines, which paprsek does not render)"},
    {"degenerate_obj", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"flat.obj\"}]}", "",
     "bad.json:1:39: scene: cannot read OBJ file"},
    {"off_count_past_the_file", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"big.off\"}]}", "",
     "big.off: not an OFF file paprsek reads: it declares 353535235358 vertices and 6 faces"},
    {"ply_element_without_properties",
     "{\"objects\": [{\"type\": \"mesh\", \"file\": \"noprop.ply\"}]}", "",
     "noprop.ply: not a PLY file paprsek reads: the element \"face\" has no properties"},
    {"non_finite_vertex", "{\"objects\": [{\"type\": \"mesh\", \"file\": \"nan.obj\"}]}", "",
     "nan.obj: a vertex is not finite: vertex 3 of mesh"},
    {"neither_scene_nor_model", "", "notes.txt",
     "notes.txt: .txt is neither a scene file (.json) nor a model format paprsek reads"},
    {"nested_too_deep", "", "deep.json",
     "deep.json:1:1030: scene: malformed JSON: arrays and objects nested deeper than 1024 levels"},
    {"truncated_texture",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"half.png\"}}, \"objects\": []}", "",
     "half.png: truncated (the file ends early)"},
    {"corrupt_texture",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"noise.png\"}}, \"objects\": []}", "",
     "noise.png: not an image"},
    {"enormous_texture",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"huge.png\"}}, \"objects\": []}", "",
     "100000x100000 is too large"},
    {"forged_texture",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"forged.ppm\"}}, \"objects\": []}",
     "", "forged.ppm: claims 200x260227 pixels, more than its 20 bytes can hold (truncated?)"},
    {"sixteen_bit_pnm",
     "{\"textures\": {\"t\": {\"type\": \"image\", \"file\": \"deep.ppm\"}}, \"objects\": []}", "",
     "deep.ppm: a 16-bit PNM (maximum value 65535); paprsek reads 8-bit PNM only"},
    {"binary_scene", "\x89PNG\r\n\x1a\n\x01\x02", "", "bad.json:1:1: scene: malformed JSON"},
    {"folder_scene", "", "/", "scene: / is a folder, not a scene file"},
    {"missing_scene", "", "/nonexistent/scene.json", "scene: cannot read /nonexistent/scene.json"},
    {"bad_size", "", "--size 640by480", "--size must be WIDTHxHEIGHT"},
    {"huge_size", "", "--size 100000x100000", "too large"},
    {"negative_image_size", "", "--size -3x2", "--size must be WIDTHxHEIGHT"},
    {"size_past_the_limit", "", "--size 8193x8193", "too large"},
    {"bad_view", "", "--view bogus", "unknown view \"bogus\""},
    {"bad_primary", "", "--primary fast", "unknown primary mode \"fast\""},
    {"bad_gl", "", "--gl vulkan", "unknown backend \"vulkan\""},
    {"bad_tess_level", "", "--tess 9", "icosphere level 0..7"},
    {"bad_uv_tess", "", "--tess uv:2x1", "uv:SLICESxSTACKS"},
    {"bad_proxy", "", "--proxy outside", "--proxy must be inscribed or circumscribed"},
    {"missing_shader_dir", "", "--primary id-exact --shader-dir /nonexistent",
     "GL: cannot read shader"},
    {"unknown_option", "", "--frobnicate", "frobnicate", 2},
    {"not_a_number", "", "--threads abc", "--threads: needs a number from 0 to 1024, not \"abc\"",
     2},
    {"negative_threads", "", "--threads -1", "--threads: needs a number from 0 to 1024, not", 2},
    {"out_of_range", "", "--depth 99", "--depth: needs a number from 0 to 64, not 99", 2},
    // A float bound in its shortest words, not std::to_string's "179.899994".
    {"float_out_of_range", "", "--fov 200", "--fov: needs a number from 0.1 to 179.9, not 200 (",
     2},
    {"zero_fov", "", "--fov 0", "--fov: needs a number from 0.1 to 179.9, not 0 (", 2},
    {"far_eye", "", "--eye 1e30,0,0",
     "--eye 1e30,0,0 is too far from the origin: each coordinate at most 1e7"},
    {"far_look_at", "", "--look-at 0,-2e8,0", "--look-at 0,-2e8,0 is too far from the origin"},
    {"negative_tess_error", "", "--tess-error -1",
     "--tess-error: needs a number from 0.01 to 1000, not -1 (", 2},
    {"zero_min_square", "", "--min-square 0", "--min-square: needs a number from 1 to 1024", 2},
    {"negative_threshold", "", "--threshold -1", "--threshold: needs a number from 0 to 255", 2},
    {"zero_spp", "", "--spp 0", "--spp: needs a number from 1 to 1024, not 0", 2},
    {"huge_pixel_size", "", "--pixel-size 99", "--pixel-size: needs a number from 1 to 16", 2},
    {"extra_argument", "", "one.json two.json", "not expected: two.json", 2},
    // An option without its value takes the next option as it ("--depth -o out.png").
    {"option_as_value", "", "--depth", "--depth: needs a number from 0 to 64, not the option -o",
     2},
    {"word_as_number", "", "--fov wide", "--fov: needs a number from 0.1 to 179.9, not \"wide\"",
     2},
    {"bad_grid", "", "--subsample 30x20", "does not cut 640x480 into square cells"},
    {"grid_not_power_of_two", "", "--subsample 12", "must be a power of two"},
    {"bad_grid_spec", "", "--subsample fine", "--subsample must be COLUMNSxROWS"},
    {"bad_min_square", "", "--subsample 80x60 --min-square 3", "--min-square 3 must be a power"},
    {"min_square_too_large", "", "--subsample 80x60 --min-square 16", "no larger than"},
    {"bad_fill", "", "--subsample 80x60 --fill fast", "unknown fill \"fast\""},
    {"bad_grid_test", "", "--subsample 80x60 --grid-test edges", "--grid-test must be ids"},
    {"bad_pixel_size", "", "--pixel-size 3", "--pixel-size must be 1, 2, 4, 8 or 16"},
    {"pixel_size_and_grid", "", "--pixel-size 2 --subsample 80x60", "cannot be combined"},
    {"spp_not_square", "", "--spp 3", "--spp must be a square from 1 to 1024"},
    {"bad_progress", "", "--progress sometimes", "--progress must be auto, always or never"},
    {"grid_view_without_grid", "", "--view grid", "--view grid shows the adaptive grid's squares"},
    {"spp_and_grid", "", "--spp 4 --subsample 8", "--spp traces every sample"},
    {"adaptive_spp_without_spp", "", "--adaptive-spp", "--adaptive-spp chooses the pixels"},
};

INSTANTIATE_TEST_SUITE_P(Bad, CliErrors, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(Cli, UnwritableOutputIsOneLineAndNonZero) {
    std::filesystem::create_directories(dir_ / "taken.png");
    Result r = run("render --size 32x24 -o " + path("taken.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(lineCount(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("output: cannot write"), std::string::npos) << r.output;
}

// glvnd finds no EGL vendor with this, and OSMesa's softpipe has no GL 4.5 core profile.
const char* kNoEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent";
const char* kNoOsMesa = "GALLIUM_DRIVER=softpipe";

// A model file is a scene of its own: framed and lit without any JSON, its skipped lines said.
TEST_F(Cli, RendersAModelFileGivenAsTheScene) {
    const std::string model =
        write("tri.obj", "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 -1 0\nf 1 2 3\nl 1 4\n");
    const std::string out = path("tri.png");
    const Result r = run("render " + model + " --size 64x48 -o " + out);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("note: model " + model + ": 1 line skipped"), std::string::npos)
        << r.output;
    const Rgba8Image img = readImage8(out);
    ASSERT_EQ(img.width, 64);
    // The triangle fills a good part of the frame (framed from its bounds) and is lit.
    int lit = 0;
    for (size_t p = 0; p < img.bytes.size(); p += 4) lit += img.bytes[p] > 100;
    EXPECT_GT(lit, 200);
}

// --model-up reads a model file the same way in every command that renders one: render, bench
// and sweep give one image of a Z-up wall (and render's without it is another).
TEST_F(Cli, RenderBenchAndSweepReadAModelUpTheSameWay) {
    const std::string model =
        write("wall.obj", "v 0 0 0\nv 2 0 0\nv 0 0 1.5\nv 2 0 1.5\nf 1 2 4\nf 1 4 3\n");
    const std::string common = model + " --model-up z --size 64x48 --primary trace ";
    ASSERT_EQ(run("render " + common + "-q -o " + path("render.png")).exitCode, 0);
    const Result b =
        run("bench " + common + "--only trace --seconds 0 --warmup 0 --lights none --images " +
            path("bench"));
    ASSERT_EQ(b.exitCode, 0) << b.output;
    const Result w = run("sweep " + common + "--levels 20 --modes trace --frames 1 --images -o " +
                         path("sweep"));
    ASSERT_EQ(w.exitCode, 0) << w.output;
    ASSERT_EQ(
        run("render " + model + " --size 64x48 --primary trace -q -o " + path("y.png")).exitCode,
        0);
    const std::string z = fileBytes(path("render.png"));
    EXPECT_EQ(fileBytes(path("bench/wall-trace.png")), z);
    EXPECT_EQ(fileBytes(path("sweep/render-reference-trace.png")), z);
    EXPECT_NE(fileBytes(path("y.png")), z);
}

// A model whose texture cannot be found renders all the same: one warning names the texture and
// its material, exit 0, the image written.
TEST_F(Cli, AModelsMissingTextureIsAWarningAndTheModelRenders) {
    write("q.mtl", "newmtl paint\nKd 1 1 1\nmap_Kd D:\\art\\gone.png\n");
    const std::string model = write("q.obj",
                                    "mtllib q.mtl\nv 0 0 0\nv 3 0 0\nv 3 3 0\nvt 0 0\n"
                                    "vt 1 0\nvt 1 1\nusemtl paint\nf 1/1 2/2 3/3\n");
    const Result r = run("render " + model + " --size 64x48 -q -o " + path("q.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(lineCount(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("warning: model " + model +
                            ": material \"q/paint\" drawn untextured: its texture "
                            "\"D:\\art\\gone.png\" is not found beside the model"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(std::filesystem::exists(path("q.png")));
}

// The bench's large mesh: a generated terrain renders as a model scene, with its colours.
TEST_F(Cli, GeneratedTerrainIsAModelThatRenders) {
    const std::string ply = path("terrain.ply");
    const Result g = run("generate terrain --triangles 5000 -o " + ply);
    ASSERT_EQ(g.exitCode, 0) << g.output;
    EXPECT_NE(g.output.find("(5000 triangles, 51x51 vertices)"), std::string::npos) << g.output;
    const std::string out = path("terrain.png");
    const Result r = run("render " + ply + " --size 64x48 -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image img = readImage8(out);
    int green = 0;  // the lowlands' vertex colour
    for (size_t p = 0; p < img.bytes.size(); p += 4)
        green += img.bytes[p + 1] > img.bytes[p] + 20 && img.bytes[p + 1] > img.bytes[p + 2];
    EXPECT_GT(green, 50);
}

// --primary auto, the default: the trace (the fastest exact mode, as measured), or id-exact under
// a grid whose test reads the ID buffer; -v says it was chosen, and why.
TEST_F(Cli, AutoPrimaryIsTheTraceOrIdExactUnderTheGrid) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json") + " --size 160x120 ";
    // render -v with `flags` to `out` says `words`.
    auto says = [&](const std::string& flags, const std::string& out, const std::string& words) {
        Result r = run("render -v " + scene + flags + " -o " + path(out));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
    };
    says("", "default.png", "primary trace (auto: the fastest exact mode");
    says("--primary trace", "trace.png", "primary trace, rays");
    EXPECT_TRUE(fileBytes(path("default.png")) == fileBytes(path("trace.png")));
    says("--primary auto --subsample 8", "g.png", "primary id-exact (auto: ");
    says("--subsample 8 --grid-test corners", "c.png", "primary trace (auto: ");
}

TEST_F(Cli, IdExactRendersThroughTheGlIdPassAndEqualsTheReference) {
    Result r = run("render -v " + test::sourcePath("assets/scenes/scene1.json") +
                   " --size 160x120 --primary id-exact --check -o " + path("a.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("primary id-exact via egl"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("check: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("; 0 pixels differ from the reference"), std::string::npos) << r.output;
    Result raw = run("render -v " + test::sourcePath("assets/scenes/scene1.json") +
                     " --size 160x120 --check --primary id-raw --tess 0 -o " + path("b.png"));
    ASSERT_EQ(raw.exitCode, 0) << raw.output;
    EXPECT_EQ(raw.output.find("; 0 pixels differ from the reference"), std::string::npos)
        << raw.output;
}

TEST_F(Cli, ForcedBackendThatIsMissingIsAnError) {
    // (The ID pass's backend: the default primary mode, the trace, opens none.)
    Result egl =
        run("render -v --size 32x24 --primary id-exact --gl egl -o " + path("e.png"), kNoEgl);
    EXPECT_EQ(egl.exitCode, 1) << egl.output;
    EXPECT_EQ(lineCount(egl.output), 1) << egl.output;
    EXPECT_NE(egl.output.find("paprsek: EGL: "), std::string::npos) << egl.output;
    EXPECT_FALSE(std::filesystem::exists(path("e.png")));
    Result osmesa =
        run("render -v --size 32x24 --primary id-exact --gl osmesa -o " + path("o.png"), kNoOsMesa);
    EXPECT_EQ(osmesa.exitCode, 1) << osmesa.output;
    EXPECT_NE(osmesa.output.find("paprsek: OSMesa: "), std::string::npos) << osmesa.output;
    Result bogus = run("render -v --size 32x24 --primary id-exact --gl osmesa -o " + path("g.png"),
                       "GALLIUM_DRIVER=bogus");
    EXPECT_EQ(bogus.exitCode, 1) << bogus.output;
    EXPECT_NE(bogus.output.find("not a software driver"), std::string::npos) << bogus.output;
}

TEST_F(Cli, AutoFallsBackToOsMesaThenToTheCpuIdSource) {
    Result osmesa = run("render -v --size 32x24 --primary id-exact -o " + path("a.png"), kNoEgl);
    ASSERT_EQ(osmesa.exitCode, 0) << osmesa.output;
    EXPECT_NE(osmesa.output.find("via osmesa"), std::string::npos) << osmesa.output;
    Result cpu = run("render -v --size 32x24 --primary id-exact -o " + path("b.png"),
                     std::string(kNoEgl) + " " + kNoOsMesa);
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    // The reason, the summary, the camera, the bounds, the stages.
    EXPECT_EQ(lineCount(cpu.output), 5) << cpu.output;
    EXPECT_NE(cpu.output.find("using the CPU ID source"), std::string::npos) << cpu.output;
    EXPECT_NE(cpu.output.find("via cpu"), std::string::npos) << cpu.output;
    EXPECT_TRUE(std::filesystem::exists(path("b.png")));
}

TEST_F(Cli, SubsamplesWithEachFillAndDrawsTheGridView) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    Result gl = run("render -v " + scene +
                    " --size 160x120 --subsample 20x15 --fill gl --check -o " + path("gl.png"));
    ASSERT_EQ(gl.exitCode, 0) << gl.output;
    // The default smallest square is 4 pixels (one packet), or the square where that is smaller.
    EXPECT_NE(gl.output.find("grid 8 px (20x15) min 4, test ids, fill gl"), std::string::npos)
        << gl.output;
    // Where the grid frame's time went, per phase.
    EXPECT_NE(gl.output.find("; ms of a core: corners "), std::string::npos) << gl.output;
    EXPECT_NE(gl.output.find(", tests "), std::string::npos) << gl.output;
    EXPECT_NE(gl.output.find(", traced "), std::string::npos) << gl.output;
    EXPECT_NE(gl.output.find(", fill "), std::string::npos) << gl.output;
    EXPECT_NE(gl.output.find("present "), std::string::npos) << gl.output;
    EXPECT_NE(gl.output.find("0 with a wrong object in the image"), std::string::npos) << gl.output;
    Result exact = run("render -v " + scene +
                       " --size 160x120 --subsample 8 --min-square 2 --fill exact --check -o " +
                       path("exact.png"));
    ASSERT_EQ(exact.exitCode, 0) << exact.output;
    EXPECT_NE(exact.output.find("fill exact"), std::string::npos) << exact.output;
    // The cpu fill draws what the gl fill draws (llvmpipe: 66 pixels one step apart); the grid
    // view of the same frame is another picture.
    Result cpu = run("render -v " + scene + " --size 160x120 --subsample 20x15 --fill cpu -o " +
                     path("cpu.png") + " --compare " + path("gl.png") + " --threshold 0.5");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    EXPECT_NE(cpu.output.find("fill cpu"), std::string::npos) << cpu.output;
    EXPECT_NE(cpu.output.find("compare: pass"), std::string::npos) << cpu.output;
    Result grid =
        run("render " + scene + " --size 160x120 --subsample 20x15 --fill cpu --view grid -o " +
            path("grid.png") + " --compare " + path("gl.png"));
    EXPECT_EQ(grid.exitCode, 3) << grid.output;
    EXPECT_NE(grid.output.find("compare: FAIL"), std::string::npos) << grid.output;
    Result trace = run("render -v " + scene +
                       " --size 160x120 --primary trace --subsample 20x15 --grid-test corners "
                       "--fill cpu -o " +
                       path("t.png"));
    ASSERT_EQ(trace.exitCode, 0) << trace.output;
    EXPECT_NE(trace.output.find("test corners"), std::string::npos) << trace.output;
    Result small = run("render -v " + scene + " --size 160x120 --subsample 2 -o " + path("s.png"));
    ASSERT_EQ(small.exitCode, 0) << small.output;
    EXPECT_NE(small.output.find("grid 2 px (80x60) min 2,"), std::string::npos) << small.output;
    Result blocks =
        run("render -v " + scene + " --size 160x120 --pixel-size 4 -o " + path("p.png"));
    ASSERT_EQ(blocks.exitCode, 0) << blocks.output;
    EXPECT_NE(blocks.output.find("pixel size 4"), std::string::npos) << blocks.output;
}

TEST_F(Cli, GlFillWithoutAContextIsAnErrorAndAutoFillFallsBackToTheCpu) {
    const std::string none = std::string(kNoEgl) + " " + kNoOsMesa;
    Result gl = run("render -v --size 64x48 --subsample 8 --fill gl -o " + path("a.png"), none);
    EXPECT_EQ(gl.exitCode, 1) << gl.output;
    EXPECT_EQ(lineCount(gl.output), 1) << gl.output;
    EXPECT_NE(gl.output.find("--fill gl needs an OpenGL context"), std::string::npos) << gl.output;
    EXPECT_FALSE(std::filesystem::exists(path("a.png")));
    Result autoFill = run("render -v --size 64x48 --subsample 8 -o " + path("b.png"), none);
    ASSERT_EQ(autoFill.exitCode, 0) << autoFill.output;
    EXPECT_NE(autoFill.output.find("fill cpu"), std::string::npos) << autoFill.output;
}

TEST_F(Cli, InfoListsEveryBackend) {
    Result r = run("info");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* b : {"egl", "osmesa", "glfw"})
        EXPECT_NE(r.output.find(b), std::string::npos) << b;
    EXPECT_NE(r.output.find("works"), std::string::npos) << r.output;
}

TEST_F(Cli, GlfwWindowContextWorksUnderXvfbAndSaysWhyWithoutADisplay) {
    Result none = run("info", "env -u DISPLAY");
    ASSERT_EQ(none.exitCode, 0) << none.output;
    EXPECT_NE(none.output.find("glfw     unavailable: GLFW: no DISPLAY"), std::string::npos)
        << none.output;
    // Set up by scripts/setup.sh (xvfb, xauth).
    Result r = run("info", "xvfb-run -a -s '-screen 0 640x480x24'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("glfw     works"), std::string::npos) << r.output;
}

// The viewer under Xvfb (set up by scripts/setup.sh): scripted keys, one per frame.

// Pixels of a screenshot matching a colour within tol per channel, in a rectangle.
int countColour(const Rgba8Image& img, int r, int g, int b, int tol, int x0 = 0, int y0 = 0,
                int x1 = 1 << 20, int y1 = 1 << 20) {
    int n = 0;
    for (int y = y0; y < std::min(y1, img.height); ++y)
        for (int x = x0; x < std::min(x1, img.width); ++x) {
            const std::uint8_t* p = &img.bytes[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
            n +=
                std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
        }
    return n;
}

// Progressive refinement: with the camera at rest the viewer averages jittered traced samples,
// approaching a 256-sample image; any change lets the samples go and starts again.
TEST_F(Cli, ViewRefinesAtRestTowardsTheSupersampledImageAndStartsAgainOnAChange) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    const std::string size = " --size 160x120 --frames 40 ";
    Result refined =
        run("view " + scene + size + "--refine 32 --script o --screenshot " + path("refined.png"),
            kXvfbPrefix);
    ASSERT_EQ(refined.exitCode, 0) << refined.output;
    // The first frame draws the interactive frame; the 39 after it rest: 32 samples, then done.
    EXPECT_NE(refined.output.find("the last frame averages 32 of up to 32 samples a pixel"),
              std::string::npos)
        << refined.output;
    // Under --frames refinement is off unless asked for: the interactive frame is measured.
    Result plain =
        run("view " + scene + size + "--script o --screenshot " + path("plain.png"), kXvfbPrefix);
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_EQ(plain.output.find("samples a pixel"), std::string::npos) << plain.output;
    ASSERT_EQ(run("render " + scene + " --size 160x120 --spp 256 -o " + path("ref.png")).exitCode,
              0);
    const Rgba8Image ref = readImage8(path("ref.png"));
    const double refinedDb = compareImages(readImage8(path("refined.png")), ref).psnr;
    const double plainDb = compareImages(readImage8(path("plain.png")), ref).psnr;
    EXPECT_GT(refinedDb, plainDb + 6.0) << "refined " << refinedDb << " dB, plain " << plainDb;
    EXPECT_GT(refinedDb, 38.0);
    // A change (textures off at frame 20) lets the samples go: frames 21 to 40 rest again.
    std::string script = "o";
    for (int i = 0; i < 18; ++i) script += " h";  // help on and off, hidden: no change
    Result changed =
        run("view " + scene + size + "--refine 32 --script '" + script + " t'", kXvfbPrefix);
    ASSERT_EQ(changed.exitCode, 0) << changed.output;
    EXPECT_NE(changed.output.find("the last frame averages 20 of up to 32 samples a pixel"),
              std::string::npos)
        << changed.output;
}

// Every key and mouse action of the viewer, each checked by what it sets (--state's JSON after a
// --script), against the state of a run without keys.
TEST_F(Cli, ViewKeysAndTheMouseChangeWhatTheyNameAndCycleBack) {
    auto state = [&](const std::string& script, int frames, const std::string& extra = "") {
        const std::string file = path("state.json");
        std::filesystem::remove(file);
        // The mode given (--subsample): no measured choice, so the keys start from it.
        Result r = run("view --size 160x120 --subsample 8 --frames " + std::to_string(frames) +
                           " --script '" + script + "' --state " + file + extra,
                       kXvfbPrefix, "cd " + dir_.string() + " &&");
        EXPECT_EQ(r.exitCode, 0) << script << ": " << r.output;
        nlohmann::json j = nlohmann::json::parse(std::ifstream(file), nullptr, false);
        j["output"] = r.output;
        return j;
    };
    const nlohmann::json base = state("", 2);
    ASSERT_FALSE(base.is_discarded());
    EXPECT_EQ(base["view"], "shaded");
    EXPECT_EQ(base["primary"], "id-exact") << "--primary auto, with a grid";
    EXPECT_EQ(base["grid_square"], 8);
    EXPECT_EQ(base["grid_in_use"], 8);
    EXPECT_EQ(base["subsample"], true);
    EXPECT_EQ(base["textures"], true);
    EXPECT_EQ(base["animation"], false);
    EXPECT_EQ(base["osd"], true);
    EXPECT_EQ(base["window"], nlohmann::json::array({160, 120}));
    // One press each: T M U N F I + V G Space O H B.
    const nlohmann::json one = state("t m u n f i + v g space o h b", 15);
    EXPECT_EQ(one["textures"], false);
    EXPECT_EQ(one["grid_square"], 4) << "32, 16, 8, 4";
    EXPECT_EQ(one["subsample"], false);
    EXPECT_EQ(one["grid_in_use"], 0) << "U turns the grid off";
    EXPECT_NE(one["min_square"], base["min_square"]);
    EXPECT_NE(one["fill"], base["fill"]);
    EXPECT_EQ(one["primary"], "trace") << "trace, id-raw, id-exact";
    EXPECT_NE(one["tessellation"], base["tessellation"]);
    EXPECT_EQ(one["view"], "id");
    EXPECT_EQ(one["show_grid"], true);
    EXPECT_EQ(one["animation"], true);
    EXPECT_GT(one["time"].get<double>(), 0.0) << "the animation's clock runs";
    EXPECT_EQ(one["osd"], false);
    EXPECT_EQ(one["help"], true);
    EXPECT_EQ(one["refine"], 64) << "B: refinement on (off under --frames)";
    EXPECT_EQ(state("b", 2, " --refine 16")["refine"], 0) << "B: off";
    EXPECT_EQ(state("b b", 3, " --refine 16")["refine"], 16) << "B: on again, at --refine's N";
    // Each cycle comes back to where it began.
    const nlohmann::json cycled =
        state("v v v v v i i i m m m m n n n f f f + - t t u u g g space space o o h h b b", 34);
    for (const char* key :
         {"view", "primary", "grid_square", "min_square", "fill", "tessellation", "textures",
          "subsample", "grid_in_use", "show_grid", "animation", "osd", "help", "refine", "camera"})
        EXPECT_EQ(cycled[key], base[key]) << key;
    // The camera: W S A D Q E fly (eye and look-at together), the wheel dollies, a drag orbits,
    // R resets, C prints it, P saves a screenshot.
    auto eye = [](const nlohmann::json& j) {
        const auto& p = j["camera"]["position"];
        return Vec3(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
    };
    auto at = [](const nlohmann::json& j) {
        const auto& p = j["camera"]["look_at"];
        return Vec3(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
    };
    const Vec3 e0 = eye(base), a0 = at(base);
    const float d0 = glm::length(e0 - a0);
    const Vec3 forward = (a0 - e0) / d0;
    for (const auto& [key, dir] : std::vector<std::pair<std::string, int>>{
             {"w", 1}, {"s", -1}, {"e", 2}, {"q", -2}, {"a", 3}, {"d", -3}}) {
        const nlohmann::json j = state(key, 2);
        const Vec3 step = eye(j) - e0;
        EXPECT_GT(glm::length(step), 0.01f * d0) << key;
        EXPECT_NEAR(glm::length(at(j) - a0 - step), 0.0f, 1e-4f * d0) << key << ": flies both";
        const float along = glm::dot(step, forward), up = step.y;
        if (std::abs(dir) == 1) {
            EXPECT_GT(along * float(dir), 0.0f) << key;
        } else if (std::abs(dir) == 2) {
            EXPECT_GT(up * float(dir), 0.0f) << key;
        } else {
            EXPECT_NEAR(along, 0.0f, 1e-4f * d0) << key << ": sideways";
            EXPECT_NEAR(up, 0.0f, 1e-4f * d0) << key << ": level";
        }
    }
    const nlohmann::json closer = state("wheel-up", 2), farther = state("wheel-down", 2);
    EXPECT_NEAR(glm::length(eye(closer) - a0), 0.9f * d0, 1e-3f * d0);
    EXPECT_NEAR(glm::length(eye(farther) - a0), d0 / 0.9f, 1e-3f * d0);
    EXPECT_EQ(closer["camera"]["look_at"], base["camera"]["look_at"]);
    for (const char* drag : {"drag-left", "drag-right", "drag-up", "drag-down"}) {
        const nlohmann::json j = state(drag, 2);
        EXPECT_EQ(j["camera"]["look_at"], base["camera"]["look_at"]) << drag;
        EXPECT_NEAR(glm::length(eye(j) - a0), d0, 1e-3f * d0) << drag << ": an orbit";
        EXPECT_GT(glm::length(eye(j) - e0), 0.1f * d0) << drag;
    }
    EXPECT_NE(state("drag-left", 2)["camera"], state("drag-right", 2)["camera"]);
    const nlohmann::json reset = state("w wheel-up drag-left e r", 6);
    EXPECT_EQ(reset["camera"], base["camera"]) << "R: the scene's camera";
    const nlohmann::json printed = state("c p", 3);
    const std::string& out = printed["output"].get_ref<const std::string&>();
    EXPECT_NE(out.find("\"camera\": {\"position\": [0, 5.5, -9], \"look_at\": [0, 0, 3]"),
              std::string::npos)
        << out;
    EXPECT_EQ(printed["screenshots"], 1);
    EXPECT_NE(out.find("view: screenshot paprsek-1.png"), std::string::npos) << out;
    EXPECT_EQ(readImage8((dir_ / "paprsek-1.png").string()).width, 160);
    // --fullscreen: the primary monitor's size (Xvfb's screen, 1024x768).
    EXPECT_EQ(state("", 2, " --fullscreen")["window"], nlohmann::json::array({1024, 768}));
}

// render --embree: closest hits and shadow rays through Embree give paprsek's image (to within
// a level on a pixel or two: the two engines round their intersections each their own way).
TEST_F(Cli, RenderThroughEmbreeGivesTheOwnTracersImage) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    const std::string own = path("own.png");
    ASSERT_EQ(run("render " + scene + " --size 160x120 --primary trace -o " + own).exitCode, 0);
    Result r = run("render " + scene + " --size 160x120 --primary trace --embree -o " +
                   path("embree.png") + " --compare " + own + " --threshold 0.05");
#ifdef PAPRSEK_HAVE_EMBREE
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::size_t at = r.output.find("PSNR ");
    ASSERT_NE(at, std::string::npos) << r.output;
    if (r.output.find("PSNR inf") == std::string::npos) {
        EXPECT_GT(std::stod(r.output.substr(at + 5)), 60.0) << r.output;
    }
#else
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("this build has no Embree"), std::string::npos) << r.output;
#endif
}

// render --frames queues each frame's ID pass behind the frame before (its summary says so
// where the pass is GL's), and the image is the frame drawn alone. The viewer's frames in
// flight show a camera a frame late and the last frame at its own camera: a scripted walk ends
// on the same image with them on and off (the on-screen display, whose timings differ, hidden).
// Without --primary or --subsample the viewer opens each scene in the fastest of trace, id-exact
// and subsampled id-exact whose image is within 40 dB of the trace's, measured, and says which
// (stdout, the display, --state); a key that picks the mode or the grid keeps the user's choice.
TEST_F(Cli, ViewOpensInTheFastestModeWithinFortyDecibelsMeasured) {
    const std::string file = path("auto.json");
    Result r = run("view --size 160x120 --frames 3 --state " + file, kXvfbPrefix);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string said = "view: the fastest mode within 40 dB of the trace, measured: ";
    const size_t at = r.output.find(said);
    ASSERT_NE(at, std::string::npos) << r.output;
    const std::string chosen =
        r.output.substr(at + said.size(), r.output.find(':', at + said.size()) - at - said.size());
    nlohmann::json j = nlohmann::json::parse(std::ifstream(file), nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["auto_mode"], true);
    EXPECT_EQ(j["mode_choice"].get<std::string>().rfind(chosen + ":", 0), 0u) << j["mode_choice"];
    for (const char* mode : {"trace", "id-exact", "subsampled"})
        EXPECT_NE(j["mode_choice"].get<std::string>().find(mode), std::string::npos) << mode;
    if (chosen == "trace") {
        EXPECT_EQ(j["primary"], "trace");
        EXPECT_EQ(j["grid_in_use"], 0);
    } else {
        ASSERT_TRUE(chosen == "id-exact" || chosen == "subsampled") << chosen;
        EXPECT_EQ(j["primary"], "id-exact");
        EXPECT_EQ(j["grid_in_use"], chosen == "subsampled" ? 8 : 0);
    }
    // U: the user's grid, kept; a given mode is never measured.
    Result u = run("view --size 160x120 --frames 3 --script u --state " + file, kXvfbPrefix);
    ASSERT_EQ(u.exitCode, 0) << u.output;
    j = nlohmann::json::parse(std::ifstream(file), nullptr, false);
    EXPECT_EQ(j["auto_mode"], false);
    EXPECT_EQ(j["mode_choice"], "");
    Result given = run("view --size 160x120 --frames 2 --primary trace", kXvfbPrefix);
    ASSERT_EQ(given.exitCode, 0) << given.output;
    EXPECT_EQ(given.output.find(said), std::string::npos) << given.output;
}

// The window shows the bytes a PNG of the frame holds: the viewer rounds the frame to 8 bits as
// render writes it, uploads the bytes and copies them (no GL conversion of its own between).
TEST_F(Cli, TheWindowShowsThePngsBytes) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    ASSERT_EQ(
        run("render " + scene + " --size 160x120 --primary trace -q -o " + path("r.png")).exitCode,
        0);
    // O hides the on-screen display; the mode is given, so nothing is measured.
    Result v = run("view " + scene +
                       " --size 160x120 --primary trace --subsample off --frames 3 --script o "
                       "--screenshot " +
                       path("v.png"),
                   kXvfbPrefix);
    ASSERT_EQ(v.exitCode, 0) << v.output;
    const Rgba8Image rendered = readImage8(path("r.png")), shown = readImage8(path("v.png"));
    ASSERT_EQ(shown.width, 160);
    EXPECT_TRUE(rendered.bytes == shown.bytes)
        << compareImages(rendered, shown).differingPixels << " pixels differ";
}

TEST_F(Cli, FramesInFlightChangeNoImage) {
    const std::string size = " --size 160x120 --primary id-exact ";
    ASSERT_EQ(run("render" + size + "-o " + path("one.png")).exitCode, 0);
    Result on = run("render" + size + "--frames 3 -v -o " + path("on.png"));
    Result off =
        run("render" + size + "--frames 3 -v --frames-in-flight off -o " + path("off.png"));
    ASSERT_EQ(on.exitCode, 0) << on.output;
    ASSERT_EQ(off.exitCode, 0) << off.output;
    if (on.output.find("via cpu") == std::string::npos) {
        EXPECT_NE(on.output.find("ms in flight"), std::string::npos) << on.output;
    }
    EXPECT_EQ(off.output.find("in flight"), std::string::npos) << off.output;
    const Rgba8Image one = readImage8(path("one.png"));
    EXPECT_EQ(readImage8(path("on.png")).bytes, one.bytes);
    EXPECT_EQ(readImage8(path("off.png")).bytes, one.bytes);
    EXPECT_NE(run("render --frames-in-flight sometimes").output.find("--frames-in-flight"),
              std::string::npos);

    const std::string walk = "view" + size + "--frames 6 --script 'o w w d d a' --screenshot ";
    ASSERT_EQ(run(walk + path("walk_on.png") + " --frames-in-flight on", kXvfbPrefix).exitCode, 0);
    ASSERT_EQ(run(walk + path("walk_off.png") + " --frames-in-flight off", kXvfbPrefix).exitCode,
              0);
    EXPECT_EQ(readImage8(path("walk_on.png")).bytes, readImage8(path("walk_off.png")).bytes);
}

TEST_F(Cli, ViewShowsTheSceneAndItsOnScreenDisplay) {
    Result r = run("view --size 480x360 --frames 3 --screenshot " + path("a.png"), kXvfbPrefix);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // --frames: this many frames and their median, as render and sweep say it.
    EXPECT_NE(r.output.find("view: 3 frames at 480x360, median "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" ms ("), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("% of the frame; medians)"), std::string::npos) << r.output;
    Rgba8Image img = readImage8(path("a.png"));
    ASSERT_EQ(img.width, 480);
    // Not blank: the scene's many colours below the text panel.
    std::set<std::uint32_t> colours;
    for (int y = 200; y < 360; ++y)
        for (int x = 0; x < 480; ++x) {
            const std::uint8_t* p = &img.bytes[(size_t(y) * 480 + size_t(x)) * 4];
            colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
        }
    EXPECT_GT(colours.size(), 500u);
    // The text's colour (1, 1, 0.25): lines on the left, the fps at the top right.
    EXPECT_GT(countColour(img, 255, 255, 64, 2, 0, 0, 300, 140), 500);
    EXPECT_GT(countColour(img, 255, 255, 64, 2, 380, 0, 480, 20), 30);
    // O hides the display: none of its text is left.
    Result hidden =
        run("view --size 480x360 --frames 3 --script o --screenshot " + path("o.png"), kXvfbPrefix);
    ASSERT_EQ(hidden.exitCode, 0) << hidden.output;
    const Rgba8Image bare = readImage8(path("o.png"));
    EXPECT_LT(countColour(bare, 255, 255, 64, 2, 0, 0, 300, 140), 20);
    EXPECT_LT(countColour(bare, 255, 255, 64, 2, 380, 0, 480, 20), 5);
}

TEST_F(Cli, ViewKeysSwitchScenesDrawTheGridAndEscQuits) {
    ASSERT_EQ(
        run("view --size 320x240 --frames 2 --screenshot " + path("one.png"), kXvfbPrefix).exitCode,
        0);
    Result two = run("view --size 320x240 --frames 3 --script 2 --screenshot " + path("two.png"),
                     kXvfbPrefix);
    ASSERT_EQ(two.exitCode, 0) << two.output;
    Rgba8Image a = readImage8(path("one.png")), b = readImage8(path("two.png"));
    EXPECT_GT(compareImages(a, b).meanAbs, 20.0) << "key 2 switches to scene 2";

    // [ and ]: the scene files of the scene's folder in name order, wrapping around.
    const std::string scene3 = test::sourcePath("assets/scenes/scene3.json");
    Result next = run("view " + scene3 + " --size 160x120 --frames 3 --script ']' --screenshot " +
                          path("next.png"),
                      kXvfbPrefix);
    ASSERT_EQ(next.exitCode, 0) << next.output;
    EXPECT_NE(next.output.find("view: opened " + test::sourcePath("assets/scenes/csg.json")),
              std::string::npos)
        << next.output;
    Result back = run("view " + scene3 + " --size 160x120 --frames 3 --script '[ ['", kXvfbPrefix);
    ASSERT_EQ(back.exitCode, 0) << back.output;
    EXPECT_NE(back.output.find("scene1.json"), std::string::npos) << back.output;
    EXPECT_EQ(back.output.find("csg.json"), std::string::npos) << back.output;

    Result grid =
        run("view --size 320x240 --subsample 8 --frames 3 --script g --screenshot " + path("g.png"),
            kXvfbPrefix);
    ASSERT_EQ(grid.exitCode, 0) << grid.output;
    // Grid lines: cyan at 80% over the frame.
    const int before = countColour(a, 0, 230, 230, 30),
              after = countColour(readImage8(path("g.png")), 0, 230, 230, 30);
    EXPECT_GT(after, before + 2000) << before << " -> " << after;

    auto start = std::chrono::steady_clock::now();
    Result esc = run("view --size 160x120 --frames 100000 --script \"h esc\"", kXvfbPrefix);
    EXPECT_EQ(esc.exitCode, 0) << esc.output;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
    Result bad = run("view --size 160x120 --frames 2 --script \"ctrl\"", kXvfbPrefix);
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    EXPECT_NE(bad.output.find("unknown key \"ctrl\""), std::string::npos) << bad.output;
}

TEST_F(Cli, ViewKeepsTheLastGoodSceneAndShowsTheError) {
    // Key 1 opens the built-in scene 1, here a broken copy; the scene on screen stays.
    std::filesystem::create_directories(dir_ / "assets/scenes");
    write("assets/scenes/scene1.json", "{\"objects\": [}");
    const std::string good = test::sourcePath("assets/scenes/scene3.json");
    const std::string env =
        std::string("PAPRSEK_ASSETS=") + (dir_ / "assets").string() + " " + kXvfbPrefix;
    Result r =
        run("view " + good + " --size 480x360 --subsample 8 --frames 3 --script 1 --screenshot " +
                path("e.png"),
            env);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("scene1.json:1:14: scene: malformed JSON"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("keeping the last good scene"), std::string::npos) << r.output;
    ASSERT_EQ(run("view " + good + " --size 480x360 --subsample 8 --frames 3 --screenshot " +
                      path("ok.png"),
                  kXvfbPrefix)
                  .exitCode,
              0);
    Rgba8Image e = readImage8(path("e.png")), ok = readImage8(path("ok.png"));
    // The error in red on screen; below the display, the same scene 3.
    EXPECT_GT(countColour(e, 255, 77, 77, 3, 0, 0, 480, 200), 100);
    EXPECT_EQ(countColour(ok, 255, 77, 77, 3, 0, 0, 480, 200), 0);
    size_t same = 0, total = 0;
    for (size_t i = size_t(240) * 480 * 4; i < e.bytes.size(); ++i, ++total)
        same += e.bytes[i] == ok.bytes[i];
    EXPECT_GT(double(same), 0.99 * double(total));
}

// Thousands of frames that reload the thesis scenes, resize the window and switch every mode
// and view, in a cycle that ends where it began: GL objects and resident memory after the 4th
// cycle equal those at the end. (The sanitizer build checks heap leaks at exit as well.)
TEST_F(Cli, LongViewSessionLeaksNoGlObjectsAndNoMemory) {
    std::string script;
    const char* cycle =
        " 2 g resize u m 3 resize v v v v v i 1 resize t t space space f f f m m m g"
        " u i i + - 2 3 1 n n n";  // 37 frames
    for (int i = 0; i < 40; ++i) script += cycle;
    Result r = run("view --size 128x96 --frames 1500 --leak-check 148 --script '" + script + "'",
                   kXvfbPrefix);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    int glAt = -1, glEnd = -1;
    double memAt = 0, memEnd = 0;
    const size_t at = r.output.find("view: leak check: frame 148 to the last: ");
    ASSERT_NE(at, std::string::npos) << r.output;
    ASSERT_EQ(std::sscanf(r.output.c_str() + at,
                          "view: leak check: frame 148 to the last: %d -> %d", &glAt, &glEnd),
              2);
    const size_t res = r.output.find("resident ", at);
    ASSERT_NE(res, std::string::npos);
    ASSERT_EQ(std::sscanf(r.output.c_str() + res, "resident %lf -> %lf", &memAt, &memEnd), 2);
    EXPECT_GT(glAt, 10) << "the presenter, ID pass and overlay hold GL objects";
    EXPECT_EQ(glEnd, glAt) << r.output;
#ifndef PAPRSEK_SANITIZED  // ASan's quarantine keeps freed memory resident on purpose
    EXPECT_LT(memEnd - memAt, 4.0) << r.output;
#endif
}

// Runs paprsek with `args` (no shell) and returns its exit status and peak resident memory in
// KB, as the kernel counted it for the child.
std::pair<int, long> runForPeakKb(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string exe = PAPRSEK_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        std::FILE* quiet = std::freopen("/dev/null", "w", stdout);
        (void)quiet;
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return {-1, 0};
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

TEST_F(Cli, PeakMemoryGrowsByAFewHundredBytesAnObject) {
    // 100,000 spheres against 1,000, traced: what the objects cost at the peak (the scene file
    // and its parse, the descriptions, the objects, the BVH), over the fixed cost of the process.
    const std::string dir = std::string(PAPRSEK_BUILD_DIR) + "/scenes/";
    auto peak = [&](const std::string& scene) {
        return runForPeakKb({"render", dir + scene, "--primary", "trace", "--size", "160x120", "-q",
                             "-o", path(scene + ".png")});
    };
    const auto [smallExit, smallKb] = peak("spheres1000.json");
    const auto [largeExit, largeKb] = peak("spheres100000.json");
    ASSERT_EQ(smallExit, 0);
    ASSERT_EQ(largeExit, 0);
    const double perObject = double(largeKb - smallKb) * 1024.0 / 99000.0;
    std::printf("peak memory: %ld KB at 1,000 spheres, %ld KB at 100,000: %.0f bytes an object\n",
                smallKb, largeKb, perObject);
    EXPECT_GT(largeKb, smallKb);
#ifndef PAPRSEK_SANITIZED  // the sanitizers' shadow memory and quarantine are not the program's
    // docs/architecture.md, "Large scenes": ~690 bytes an object here, of which the rounding of
    // a dozen buffers to 2 MB pages is ~200 (~480 an object at a million; 2,800 before the
    // streamed parse). 1,000 leaves room for other allocators and page sizes.
    EXPECT_LT(perObject, 1000.0);
#endif
}

// A large scene's id-exact frame plans its ID pass over the BVH (the summary says over how
// many nodes, far fewer than the objects) and is still the trace's image byte for byte.
TEST_F(Cli, LargeScenesPlanTheIdPassOverTheBvhAndStayExact) {
    const std::string scene = std::string(PAPRSEK_BUILD_DIR) + "/scenes/spheres10000.json";
    const Result exact =
        run("render " + scene + " --size 200x150 --primary id-exact -v -o " + path("exact.png"));
    const Result trace =
        run("render " + scene + " --size 200x150 --primary trace -q -o " + path("trace.png"));
    ASSERT_EQ(exact.exitCode, 0) << exact.output;
    ASSERT_EQ(trace.exitCode, 0) << trace.output;
    const std::size_t at = exact.output.find(" planned over ");
    ASSERT_NE(at, std::string::npos) << exact.output;
    const unsigned long nodes = std::stoul(exact.output.substr(at + 14));
    EXPECT_GT(nodes, 0u);
    EXPECT_LT(nodes, 10000u / 4);
    EXPECT_TRUE(fileBytes(path("exact.png")) == fileBytes(path("trace.png")));
}

TEST_F(Cli, ViewWithoutADisplaySaysSoInOneLine) {
    Result r = run("view --frames 1", "env -u DISPLAY");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(lineCount(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("GLFW: no DISPLAY"), std::string::npos) << r.output;
}

std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

TEST_F(Cli, SweepWritesCsvJsonPlotAndImagesAndResumes) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    const std::string args = "sweep " + scene +
                             " --size 96x72 --frames 1 --levels 20,5120,1px --modes "
                             "id-raw,id-exact,trace -o " +
                             path("sw");
    Result r = run(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::vector<std::string> csv = lines(path("sw/sweep.csv"));
    ASSERT_EQ(csv.size(), 1u + 1u + 3u * 2u) << r.output;
    EXPECT_EQ(csv[0].rfind("level,mode,triangles,id_ms", 0), 0u);
    EXPECT_EQ(csv[1].rfind("reference,trace,", 0), 0u);
    auto field = [](const std::string& line, int k) {
        std::stringstream s(line);
        std::string f;
        for (int i = 0; i <= k; ++i) std::getline(s, f, ',');
        return f;
    };
    std::map<std::string, long> wrong;
    for (size_t i = 2; i < csv.size(); ++i) {
        EXPECT_EQ(std::count(csv[i].begin(), csv[i].end(), ','), 11) << csv[i];
        if (field(csv[i], 1) == "id-raw") wrong[field(csv[i], 0)] = std::stol(field(csv[i], 7));
        if (field(csv[i], 1) == "id-exact") {
            EXPECT_EQ(field(csv[i], 10), "inf") << csv[i];
        }
    }
    EXPECT_LT(wrong["5120"], wrong["20"]) << "finer proxies, fewer wrong IDs";
    auto json = nlohmann::json::parse(std::ifstream(path("sw/sweep.json")));
    EXPECT_EQ(json["rows"].size(), 7u);
    EXPECT_EQ(json["width"], 96);
    EXPECT_TRUE(json["rows"][0]["psnr_db"].is_null()) << "the reference is identical to itself";
    EXPECT_TRUE(json["rows"][1]["total_ms"].is_number());
    EXPECT_TRUE(std::filesystem::exists(path("sw/sweep.png")));
    EXPECT_TRUE(std::filesystem::exists(path("sw/wrong-ids-20.png")));
    EXPECT_TRUE(std::filesystem::exists(path("sw/wrong-ids-1px.png")));

    // An interrupted sweep: the last row is lost (and a half-written line left); --resume
    // measures only what is missing.
    {
        std::ofstream out(path("sw/sweep.csv"), std::ios::trunc);
        for (size_t i = 0; i + 1 < csv.size(); ++i) out << csv[i] << "\n";
        out << "1px,id-ex";
    }
    Result resumed = run(args + " --resume");
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_EQ(std::count(resumed.output.begin(), resumed.output.end(), '\n'), 2)
        << "one measured row and the summary:\n"
        << resumed.output;
    std::vector<std::string> again = lines(path("sw/sweep.csv"));
    ASSERT_EQ(again.size(), csv.size());
    for (size_t i = 0; i + 1 < csv.size(); ++i) EXPECT_EQ(again[i], csv[i]);
    EXPECT_EQ(again.back().rfind("1px,id-exact,", 0), 0u);

    // Resuming another sweep's folder: other settings are refused in one line, rows of levels or
    // modes no longer asked for are dropped.
    Result other = run("sweep " + scene +
                       " --size 64x48 --frames 1 --levels 20,5120,1px --modes "
                       "id-raw,id-exact,trace --resume -o " +
                       path("sw"));
    EXPECT_EQ(other.exitCode, 1);
    EXPECT_EQ(lineCount(other.output), 1) << other.output;
    EXPECT_NE(other.output.find("size=96x72, not size=64x48"), std::string::npos) << other.output;
    // Any other setting the rows depend on is refused too, by name: the depth, the camera, an
    // optimisation switch, the SIMD target.
    for (const char* changed :
         {"--depth 2", "--eye 0,3,-9", "--no-shadow-cache", "--simd scalar"}) {
        Result r = run("sweep " + scene + " --size 96x72 --frames 1 --levels 20,1px --modes " +
                       "id-raw,trace --resume -o " + path("sw") + " " + changed);
        EXPECT_EQ(r.exitCode, 1) << changed << ": " << r.output;
        EXPECT_EQ(lineCount(r.output), 1) << r.output;
        const std::string key = std::string(changed).substr(2, std::string(changed).find(' ') - 2);
        EXPECT_NE(r.output.find(", not " + key + "="), std::string::npos) << r.output;
    }
    Result fewer =
        run("sweep " + scene + " --size 96x72 --frames 1 --levels 20,1px --modes id-raw,trace -o " +
            path("sw") + " --resume");
    ASSERT_EQ(fewer.exitCode, 0) << fewer.output;
    const std::vector<std::string> kept = lines(path("sw/sweep.csv"));
    ASSERT_EQ(kept.size(), 1u + 1u + 2u) << fewer.output;
    for (size_t i = 1; i < kept.size(); ++i)
        EXPECT_TRUE(kept[i].rfind("reference,trace,", 0) == 0 ||
                    kept[i].find(",id-raw,") != std::string::npos)
            << kept[i];

    Result bad = run("sweep --levels 21 -o " + path("bad"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("level \"21\": tess: \"21\" must be an icosphere level"),
              std::string::npos)
        << bad.output;
}

// The data blocks of a gnuplot script ("$s1 << EOD" ... "EOD"): each block's rows.
std::vector<std::vector<std::vector<double>>> gnuplotBlocks(const std::string& path) {
    std::vector<std::vector<std::vector<double>>> blocks;
    bool in = false;
    for (const std::string& line : lines(path)) {
        if (line.size() > 1 && line[0] == '$' && line.find("<< EOD") != std::string::npos) {
            blocks.emplace_back();
            in = true;
        } else if (line == "EOD") {
            in = false;
        } else if (in) {
            std::istringstream s(line);
            std::vector<double> row;
            for (double v; s >> v;) row.push_back(v);
            blocks.back().push_back(row);
        }
    }
    return blocks;
}

// The sweep, the bench and the report as a reader gets them: every file, plots of the size
// drawn, series in the order of their x, and a page that parses and links only what exists.
TEST_F(Cli, SweepBenchAndReportWriteEveryFileAndAPageThatLinksOnlyThem) {
    const std::string dir = path("results");
    Result s = run("sweep " + test::sourcePath("assets/scenes/scene1.json") +
                   " --size 96x72 --frames 1 --levels 80,20,uv:8x6,2px,1px --modes "
                   "id-raw,id-exact,trace -o " +
                   dir + "/sweep-scene1");
    ASSERT_EQ(s.exitCode, 0) << s.output;
    EXPECT_NE(s.output.find("sweep.png, contact-sheet.png"), std::string::npos) << s.output;
    Result b = run("bench " + test::sourcePath("assets/scenes/scene3.json") +
                   " --size 64x48 --seconds 0 --warmup 0 --lights 1,2 --json " + dir +
                   "/bench.json --plot " + dir + "/bench.png");
    ASSERT_EQ(b.exitCode, 0) << b.output;
    for (const char* f :
         {"sweep-scene1/sweep.csv", "sweep-scene1/sweep.json", "sweep-scene1/sweep.png",
          "sweep-scene1/sweep.gp", "sweep-scene1/contact-sheet.png",
          "sweep-scene1/wrong-ids-uv_8x6.png", "bench.json", "bench.png", "bench.gp"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
    const Rgba8Image plot = readImage8(dir + "/sweep-scene1/sweep.png");
    EXPECT_EQ(plot.width, 1600);
    EXPECT_EQ(plot.height, 980);
    // Every series of the sweep's plot runs one way in x: no line doubles back.
    const auto blocks = gnuplotBlocks(dir + "/sweep-scene1/sweep.gp");
    EXPECT_GE(blocks.size(), 8u);
    for (const auto& block : blocks)
        for (size_t i = 1; i < block.size(); ++i) {
            ASSERT_EQ(block[i].size(), 2u);
            EXPECT_LE(block[i - 1][0], block[i][0]);
        }
    auto sweepJson = nlohmann::json::parse(std::ifstream(dir + "/sweep-scene1/sweep.json"));
    EXPECT_EQ(sweepJson["command"].get<std::string>().rfind("paprsek sweep ", 0), 0u);
    EXPECT_FALSE(sweepJson["machine"].get<std::string>().empty());
    auto benchJson = nlohmann::json::parse(std::ifstream(dir + "/bench.json"));
    EXPECT_EQ(benchJson["command"].get<std::string>().rfind("paprsek bench ", 0), 0u);

    Result r = run("report " + dir);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("1 sweeps, 1 bench runs, 3 images"), std::string::npos) << r.output;
    const std::string page = dir + "/report.html";
    // Python's html.parser: the page parses, its elements close, and every src and href is a
    // file beside it (no network).
    const std::string check = path("check_html.py");
    {
        std::ofstream py(check);
        py << R"(import html.parser, os, sys
page = sys.argv[1]
void = {"meta", "img", "br", "hr", "link", "input"}
class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.open, self.refs, self.errors = [], [], []
    def handle_starttag(self, tag, attrs):
        if tag not in void: self.open.append(tag)
        for k, v in attrs:
            if k in ("src", "href"): self.refs.append(v)
    def handle_endtag(self, tag):
        if not self.open or self.open.pop() != tag: self.errors.append("unbalanced " + tag)
p = Page()
p.feed(open(page, encoding="utf-8").read())
p.close()
base = os.path.dirname(page)
missing = [r for r in p.refs if "://" in r or not os.path.isfile(os.path.join(base, r))]
print("refs", len(p.refs), "missing", missing, "errors", p.errors, "open", p.open)
sys.exit(1 if missing or p.errors or p.open or not p.refs else 0)
)";
    }
    FILE* py = popen(("python3 " + check + " " + page + " 2>&1").c_str(), "r");
    ASSERT_NE(py, nullptr);
    std::string said;
    char buf[512];
    while (std::fgets(buf, sizeof buf, py)) said += buf;
    EXPECT_EQ(pclose(py), 0) << said;
    std::ifstream html(page);
    const std::string text((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    for (const char* want : {"sweep-scene1/sweep.png", "sweep-scene1/contact-sheet.png",
                             "bench.png", "paprsek sweep ", "paprsek bench ", "<table>"})
        EXPECT_NE(text.find(want), std::string::npos) << want;

    std::filesystem::create_directories(path("empty"));
    Result none = run("report " + path("empty"));
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_EQ(lineCount(none.output), 1) << none.output;
    EXPECT_NE(none.output.find("holds no sweep.json and no bench JSON"), std::string::npos)
        << none.output;
}

TEST_F(Cli, BenchPrintsTheMachineAndWritesOneRecordPerSceneAndConfiguration) {
    const std::string scene = test::sourcePath("assets/scenes/scene3.json");
    Result r = run("bench " + scene + " --size 64x48 --seconds 0 --warmup 0 --lights 1,2 --json " +
                   path("b.json"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.rfind("machine: ", 0), 0u) << r.output;
    auto json = nlohmann::json::parse(std::ifstream(path("b.json")));
    const auto& m = json["machine"];
    EXPECT_GE(m["threads"].get<int>(), 1);
    EXPECT_TRUE(m["simd_lanes"] == 4 || m["simd_lanes"] == 8 || m["simd_lanes"] == 16);
    EXPECT_FALSE(m["cpu"].get<std::string>().empty());
    std::map<std::string, nlohmann::json> byConfig;
    for (const auto& rec : json["records"]) {
        EXPECT_EQ(rec["scene"], "scene3");
        EXPECT_GE(rec["frames"].get<int>(), 3);
        // fps is the median frame's; the phases' medians add up to a time within the frames'
        // range (loosely: a median of sums is not the sum of medians, and three frames on a
        // shared machine move by several times, but a phase in other units fails); rays by kind
        // add up to all rays.
        const auto& ms = rec["ms"];
        const double total = ms["total"].get<double>();
        EXPECT_GT(total, 0.0) << rec;
        EXPECT_NEAR(rec["fps"].get<double>(), 1000.0 / total, 1e-3 * 1000.0 / total) << rec;
        const double phases =
            ms["id_pass"].get<double>() + ms["trace"].get<double>() + ms["present"].get<double>();
        EXPECT_LE(phases, 1.05 * ms["total_max"].get<double>() + 0.05) << rec;
        EXPECT_GE(phases, 0.5 * ms["total_min"].get<double>()) << rec;
        const auto& mr = rec["mrays"];
        const double kinds = mr["primary"].get<double>() + mr["shadow"].get<double>() +
                             mr["reflection"].get<double>() + mr["refraction"].get<double>();
        EXPECT_NEAR(kinds, mr["total"].get<double>(), 1e-3 * mr["total"].get<double>() + 1e-6)
            << rec;
        // A grid row's phases (ms of a core, summed over the threads): each positive (every
        // phase runs on scene 3), together at most the threads' share of the slowest frame.
        const std::string config = rec["config"];
        EXPECT_EQ(rec.contains("grid_core_ms"), config.rfind("subsample", 0) == 0) << rec;
        if (rec.contains("grid_core_ms")) {
            double core = 0.0;
            for (const char* k : {"corners", "tests", "traced", "fill"}) {
                EXPECT_GT(rec["grid_core_ms"][k].get<double>(), 0.0) << k << ": " << rec;
                core += rec["grid_core_ms"][k].get<double>();
            }
            EXPECT_LE(core, m["threads"].get<double>() * ms["total_max"].get<double>() * 1.05)
                << rec;
        }
        // The spread: the fastest and slowest frame around the median.
        EXPECT_LE(rec["ms"]["total_min"].get<double>(), rec["ms"]["total"].get<double>());
        EXPECT_GE(rec["ms"]["total_max"].get<double>(), rec["ms"]["total"].get<double>());
        // PSNR null exactly where the image is identical or there is none; said which.
        const std::string image = rec["image"];
        EXPECT_TRUE(image == "identical" || image == "differs" || image == "none") << image;
        EXPECT_EQ(rec["psnr_db"].is_null(), image != "differs") << rec;
        byConfig[rec["config"].get<std::string>() + " " +
                 std::to_string(rec["lights"].get<int>())] = rec;
    }
    for (const char* c :
         {"trace 2", "id-raw 2", "id-exact 2", "subsample 32 2", "subsample 8 2", "primary rays 2",
          "trace --no-precompute 1", "trace --no-camera-space 2", "trace --no-shadow-cache 1",
          "trace --no-shadow-cache 2", "trace --no-shadow-packets 2", "shadow rays 2"})
        EXPECT_EQ(byConfig.count(c), 1u) << c << "\n" << r.output;
    EXPECT_TRUE(byConfig["trace --no-shadow-packets 2"]["psnr_db"].is_null());
    EXPECT_EQ(byConfig["primary rays 2"]["image"], "none");
    EXPECT_EQ(byConfig["id-exact 2"]["image"], "identical");
    // The number of rows is said before the first, and the table has that many.
    const std::size_t rows = json["records"].size();
    EXPECT_NE(r.output.find("64x48, " + std::to_string(rows) + " rows: "), std::string::npos)
        << r.output;
    std::size_t tableRows = 0;
    for (std::size_t at = r.output.find("\n| scene3 |"); at != std::string::npos;
         at = r.output.find("\n| scene3 |", at + 1))
        ++tableRows;
    EXPECT_EQ(tableRows, rows);
    // What the scene cost to load: parse, build, and the BVH against Embree's (where it is).
    ASSERT_EQ(json["loads"].size(), 1u);
    const auto& load = json["loads"][0];
    EXPECT_EQ(load["scene"], "scene3");
    EXPECT_GT(load["objects"].get<int>(), 3);
    EXPECT_GT(load["ms"]["read_and_parse"].get<double>(), 0.0);
    EXPECT_GT(load["ms"]["build"].get<double>(), load["ms"]["bvh"].get<double>());
    EXPECT_GT(load["ms"]["bvh"].get<double>(), 0.0);
    EXPECT_EQ(load["ms"]["embree_bvh"].is_null(), m["embree"] == "missing");
    EXPECT_NE(r.output.find("\nload: scene3: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("| identical |"), std::string::npos) << "not inf: " << r.output;
    EXPECT_GT(byConfig["shadow rays 2"]["mrays"]["shadow"].get<double>(), 0.0);
    // The machine line names the SIMD target the kernels run.
    EXPECT_NE(r.output.find(m["simd"].get<std::string>() + " ("), std::string::npos) << r.output;
    // Exact configurations give the reference image.
    EXPECT_TRUE(byConfig["id-exact 2"]["psnr_db"].is_null()) << byConfig["id-exact 2"];
    EXPECT_TRUE(byConfig["trace --no-shadow-cache 1"]["psnr_db"].is_null());
    if (m["embree"] != "missing") {
        // The machine says which packet widths Embree runs natively here.
        EXPECT_NE(m["embree"].get<std::string>().find("native packets of "), std::string::npos)
            << m["embree"];
        ASSERT_EQ(byConfig.count("embree 2"), 1u);
        // Embree's own sphere and triangle tests may round a grazing hit the other way: the
        // reference image, or one a rounding away (60 dB: a few pixels one step apart).
        const auto& psnr = byConfig["embree 2"]["psnr_db"];  // null: identical
        EXPECT_TRUE(psnr.is_null() || psnr.get<double>() > 60.0) << "the same image: " << psnr;
        EXPECT_EQ(byConfig.count("embree primary rays x16 2"), 1u);
        EXPECT_GT(byConfig["embree shadow rays x16 2"]["mrays"]["shadow"].get<double>(), 0.0);
    }
    Result bad = run("bench " + scene + " --lights 0");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("--lights must list light counts"), std::string::npos) << bad.output;
}

// --simd forces the lane kernels' target: every target gives the same bytes; one unknown or
// missing on this CPU is refused in one line.
TEST_F(Cli, SimdTargetsAreListedForcedAndGiveTheSameImage) {
    Result info = run("info");
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_NE(info.output.find("SIMD targets (--simd)"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("scalar"), std::string::npos) << info.output;
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    Result def = run("render " + scene + " --size 96x72 -q -o " + path("auto.png"));
    ASSERT_EQ(def.exitCode, 0) << def.output;
    for (const char* simd : {"scalar", "sse4"}) {
        Result r = run("render " + scene + " --size 96x72 -q --simd " + simd + " -o " +
                       path(std::string(simd) + ".png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_TRUE(fileBytes(path(std::string(simd) + ".png")) == fileBytes(path("auto.png")))
            << simd;
    }
    Result bad = run("render " + scene + " --simd mmx -o " + path("bad.png"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(bad.output.rfind("paprsek: render: --simd mmx: unknown target (auto, ", 0), 0u)
        << bad.output;
    EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
}

TEST_F(Cli, BenchRunsOnlyTheConfigurationsAskedFor) {
    const std::string scene = test::sourcePath("assets/scenes/scene3.json");
    Result r = run("bench " + scene +
                   " --size 64x48 --seconds 0 --warmup 0 --lights none --only \"id-exact,primary "
                   "rays\" --json " +
                   path("only.json"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto json = nlohmann::json::parse(std::ifstream(path("only.json")));
    std::vector<std::string> configs;
    for (const auto& rec : json["records"]) configs.push_back(rec["config"]);
    EXPECT_EQ(configs, (std::vector<std::string>{"id-exact", "primary rays"})) << r.output;
    Result bad = run("bench " + scene + " --only id-exakt");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("--only: unknown configuration \"id-exakt\""), std::string::npos)
        << bad.output;
}

// terrain:N benches a generated terrain (the default set's large mesh) under its own name, and
// leaves no file behind; a bad count is one line.
TEST_F(Cli, BenchGeneratesTheTerrainItIsAskedFor) {
    Result r =
        run("bench terrain:2000 --size 64x48 --seconds 0 --warmup 0 --lights none --only "
            "trace --json " +
            path("terrain.json"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto json = nlohmann::json::parse(std::ifstream(path("terrain.json")));
    ASSERT_EQ(json["records"].size(), 1u);
    EXPECT_EQ(json["records"][0]["scene"], "terrain2000");
    EXPECT_EQ(json["records"][0]["psnr_db"], nullptr) << "identical to its reference";
    const std::size_t at = r.output.find("generate: ");
    ASSERT_NE(at, std::string::npos) << r.output;
    const std::string file = r.output.substr(at + 10, r.output.find(' ', at + 10) - at - 10);
    EXPECT_FALSE(std::filesystem::exists(file)) << file;
    Result bad = run("bench terrain:1");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(bad.output,
              "paprsek: bench: terrain:1: a generated terrain is terrain:N, N "
              "triangles from 2 to 100000000\n");
}

// The depth and cost views say what their shades mean; -q says nothing.
TEST_F(Cli, DataViewsPrintTheirLegend) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    Result depth = run("render " + scene + " --size 96x72 --view depth -o " + path("d.png"));
    ASSERT_EQ(depth.exitCode, 0) << depth.output;
    EXPECT_NE(depth.output.find("\nview: depth "), std::string::npos) << depth.output;
    Result cost = run("render " + scene + " --size 96x72 --view cost -o " + path("c.png"));
    EXPECT_NE(cost.output.find("\nview: cost 0 (black)"), std::string::npos) << cost.output;
    Result quiet = run("render " + scene + " --size 96x72 --view depth -q -o " + path("q.png"));
    EXPECT_EQ(quiet.output, "");
}

TEST_F(Cli, EverySubcommandHasHelp) {
    for (const char* sub :
         {"render", "info", "generate", "generate spheres", "view", "sweep", "bench", "report"}) {
        Result r = run(std::string(sub) + " --help");
        EXPECT_EQ(r.exitCode, 0) << sub;
        EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub << r.output;
        // Users' words, not the option library's type and validator labels.
        for (const char* label : {"FLOAT", "INT", ":NONNEGATIVE", ":POSITIVE", " in [", "0.000976"})
            EXPECT_EQ(r.output.find(label), std::string::npos) << sub << ": " << label << "\n"
                                                               << r.output;
    }
    const Result render = run("render --help");
    EXPECT_NE(render.output.find("--depth N "), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("(0 to 64)"), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("--min-weight X=1/1024"), std::string::npos) << render.output;
}

// Where the first decimal fraction of six or more digits starts in `text` (a digit, a point, then
// the digits), or 0 when there is none; std::regex is avoided (GCC 12 warns inside it under the
// sanitizers' -O2).
std::size_t firstLongFraction(const std::string& text) {
    const auto digit = [&](std::size_t i) {
        return i < text.size() && text[i] >= '0' && text[i] <= '9';
    };
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
        if (text[i] != '.' || !digit(i - 1)) continue;
        std::size_t n = 0;
        while (digit(i + 1 + n)) ++n;
        if (n >= 6) return i;
    }
    return 0;
}

// A render longer than a second shows a progress line on stderr when asked (or on a terminal:
// these runs read a pipe, so auto shows none), blanked before the report.
// One tessellation vocabulary: a level or its triangles, Npx as auto within N pixels, the same
// words in render's --tess and sweep's --levels.
TEST_F(Cli, TessellationSpecsMeanTheSameEverywhere) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    auto ids = [&](const std::string& tess, const std::string& name) {
        Result r = run("render " + scene + " --size 96x72 -q --primary id-raw --tess " + tess +
                       " -o " + path(name));
        EXPECT_EQ(r.exitCode, 0) << tess << ": " << r.output;
        return fileBytes(path(name));
    };
    EXPECT_EQ(ids("2", "level.png"), ids("320", "triangles.png"));
    EXPECT_EQ(ids("1px", "px.png"), ids("auto --tess-error 1", "auto.png"));
    EXPECT_NE(ids("0.25px", "fine.png"), ids("4px", "coarse.png"));
    Result sweep = run("sweep " + scene +
                       " --size 96x72 --frames 1 --levels 2,320,impostor,auto --modes id-raw -o " +
                       path("sw"));
    ASSERT_EQ(sweep.exitCode, 0) << sweep.output;
    const std::vector<std::string> csv = lines(path("sw/sweep.csv"));
    ASSERT_EQ(csv.size(), 5u);
    // The level's two names draw the same triangles and miss the same pixels.
    auto fields = [](const std::string& line) {
        std::vector<std::string> f;
        std::stringstream in(line);
        for (std::string x; std::getline(in, x, ',');) f.push_back(x);
        return f;
    };
    EXPECT_EQ(fields(csv[1])[2], fields(csv[2])[2]);
    EXPECT_EQ(fields(csv[1])[7], fields(csv[2])[7]);
    Result bad = run("render " + scene + " --tess 21 -o " + path("bad.png"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(lineCount(bad.output), 1) << bad.output;
    EXPECT_NE(bad.output.find("or a pixel error such as 1px"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
}

TEST_F(Cli, LongRendersShowAProgressLineWhenAsked) {
    // The line appears after a second: the smallest of these frames that takes longer (the
    // first under a sanitizer, which runs ten times slower; a larger one on a fast machine).
    Result shown;
    std::string args, size;
    for (const char* s : {"320x240", "640x480", "1280x960", "2560x1920"}) {
        size = s;
        args = "render --size " + size + " --spp 16 -o " + path("p.png");
        shown = run(args + " --progress always");
        ASSERT_EQ(shown.exitCode, 0) << shown.output;
        if (shown.output.find("\rrender: [") != std::string::npos) break;
    }
    const std::size_t bar = shown.output.find("\rrender: [");
    ASSERT_NE(bar, std::string::npos) << shown.output;
    EXPECT_NE(shown.output.find("%", bar), std::string::npos);
    const std::size_t report = shown.output.find("render: " + size);
    ASSERT_NE(report, std::string::npos) << shown.output;
    EXPECT_LT(bar, report);
    EXPECT_EQ(shown.output[report - 1], '\r') << "the report starts on a blanked line";
    const Result piped = run(args);  // --progress auto, stderr a pipe
    EXPECT_EQ(piped.exitCode, 0) << piped.output;
    EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
    EXPECT_EQ(piped.output.rfind("render: " + size, 0), 0u) << piped.output;
}

// The shipped textures are what `generate textures` makes, byte for byte: the repo's images are
// the project's own, and a change to the generator shows here.
TEST_F(Cli, GeneratedTexturesAreTheShippedOnes) {
    Result r = run("generate textures -o " + path("textures"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    int compared = 0;
    for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("assets/textures"))) {
        const std::string name = e.path().filename().string();
        EXPECT_TRUE(fileBytes(path("textures/" + name)) == fileBytes(e.path().string())) << name;
        ++compared;
    }
    EXPECT_GE(compared, 3);
}

TEST_F(Cli, GeneratedSphereScenesAreDeterministicAndRender) {
    ASSERT_EQ(run("generate spheres --count 50 --seed 9 -o " + path("a.json")).exitCode, 0);
    ASSERT_EQ(run("generate spheres --count 50 --seed 9 -o " + path("b.json")).exitCode, 0);
    EXPECT_EQ(fileBytes(path("a.json")), fileBytes(path("b.json")));
    // Each float written as its shortest decimal ("0.2302"), not as the double it widens to
    // ("0.23019999265670776"): the values are rounded to 4 decimals.
    const std::string text = fileBytes(path("a.json"));
    EXPECT_EQ(firstLongFraction(text), 0u) << text.substr(0, 400);
    auto scene = loadScene(path("a.json"));
    EXPECT_EQ(scene->objects.size(), 51u);  // 50 spheres and the ground
    EXPECT_EQ(run("render " + path("a.json") + " --size 64x48 -q -o " + path("a.png")).exitCode, 0);
}

// The same PNG bytes across runs, thread counts and ID-pass backends, in the modes whose
// output depends on the ID buffer (id-raw shows the tessellation; the grid's GL fill draws).
TEST_F(Cli, SamePngBytesAcrossRunsThreadCountsAndEglAgainstOsMesa) {
    const std::string scene = test::sourcePath("assets/scenes/scene3.json");
    // Each backend's renderer, as `info` names it ("works: VENDOR | RENDERER | VERSION (how)").
    const std::string info = run("info").output;
    auto rendererOf = [&](const std::string& backend) {
        const std::size_t at = info.find("  " + backend + " ");
        if (at == std::string::npos) return std::string();
        const std::string line = info.substr(at, info.find('\n', at) - at);
        const std::size_t from = line.find("works: ");
        return from == std::string::npos ? std::string()
                                         : line.substr(from + 7, line.rfind(" (") - from - 7);
    };
    const std::string egl = rendererOf("egl"), osmesa = rendererOf("osmesa");
    ASSERT_FALSE(egl.empty()) << info;
    ASSERT_FALSE(osmesa.empty()) << info;
    for (const std::string mode :
         {"--primary id-exact", "--primary id-raw --tess 1", "--subsample 20x15 --fill gl"}) {
        SCOPED_TRACE(mode);
        // id-exact's image is the reference's on any renderer; what id-raw shows and what the GL
        // fill draws are the renderer's own rasterization, the same bytes only on the same one
        // (a GPU's EGL against OSMesa's llvmpipe differs there, each backend still with itself).
        const bool acrossBackends = egl == osmesa || mode == "--primary id-exact";
        std::string first;
        int k = 0;
        for (const char* gl : {"egl", "osmesa"})
            for (const char* threads : {"1", "2", "3", "2"}) {
                if (!acrossBackends && threads[0] == '1') first.clear();  // a backend's first
                std::string name = std::to_string(k++);  // (GCC 12 -Wrestrict: not "d" + ...)
                name += ".png";
                const std::string out = path(name);
                Result r = run("render " + scene + " --size 160x120 -q " + mode + " --gl " + gl +
                               " --threads " + threads + " -o " + out);
                ASSERT_EQ(r.exitCode, 0) << r.output;
                const std::string bytes = fileBytes(out);
                ASSERT_GT(bytes.size(), 1000u);
                if (first.empty()) first = bytes;
                EXPECT_TRUE(bytes == first) << gl << " with " << threads << " threads differs";
            }
    }
}

// ---- One settings type, one frame pipeline -------------------------------------------------

// Every option of FrameSettings, as bindFrameSettings adds it.
std::vector<std::string> frameOptionNames() {
    CLI::App app;
    FrameSettings settings;
    bindFrameSettings(app, settings);
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options())
        if (o->get_name() != "--help") names.push_back(o->get_name());
    return names;
}

TEST(FrameSettings, ReachEveryRenderingSubcommand) {
    const std::vector<std::string> names = frameOptionNames();
    EXPECT_GE(names.size(), 20u);  // the whole set, not an empty binding
    for (const char* sub : {"render", "view", "sweep", "bench"}) {
        Result r = run(std::string(sub) + " --help");
        ASSERT_EQ(r.exitCode, 0) << sub;
        for (const std::string& name : names)
            EXPECT_NE(r.output.find(name + " "), std::string::npos) << sub << " lacks " << name;
    }
}

// The grid's auto fill draws through GL only where GL has its own processor: a software
// renderer rasterizes on the tracer's cores, where the lane fill is faster.
TEST(FrameSettings, AutoFillIsGlOnAGpuAndCpuOnASoftwareRenderer) {
    EXPECT_TRUE(softwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(softwareRenderer("softpipe"));
    EXPECT_TRUE(softwareRenderer("Google SwiftShader"));
    EXPECT_FALSE(softwareRenderer("NVIDIA H100 PCIe/PCIe/SSE2"));
    EXPECT_FALSE(softwareRenderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
    EXPECT_FALSE(softwareRenderer("Mesa Intel(R) UHD Graphics 630 (CFL GT2)"));

    FrameSettings s;
    s.subsample = "8";
    const FrameSetup setup = resolve(s, "render", 64, 48);
    ASSERT_TRUE(setup.fillAuto);
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    std::unique_ptr<GlContext> context = makeHeadlessContext("auto");
    if (context) {
        const std::string renderer = currentGlInfo().renderer;
        FramePipeline gl(scene, setup, true, context->name());
        EXPECT_EQ(gl.setup().frame.grid.fill,
                  softwareRenderer(renderer) ? GridFill::Cpu : GridFill::Gl)
            << renderer;
    }
    FramePipeline none(scene, setup, false);
    EXPECT_EQ(none.setup().frame.grid.fill, GridFill::Cpu);
}

// Frames in flight: frames whose camera moves every frame, each queueing the next frame's ID
// pass before its trace, are the frames drawn one at a time, in id-exact and subsampled (whose
// squares read the IDs); a queued pass whose camera is not the next frame's, or that drew the
// scene before it changed, is not used. Without GL the frames are drawn one at a time.
TEST(FramePipeline, FramesInFlightAreTheFramesOfTheirOwnCameras) {
    std::unique_ptr<GlContext> context = makeHeadlessContext("auto");
    if (!context) GTEST_SKIP() << "no GL context can be created here";
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene1.json"));
    for (const char* grid : {"", "8"}) {
        SCOPED_TRACE(*grid ? "subsampled" : "id-exact");
        FrameSettings s;
        s.size = "160x120";
        s.primary = "id-exact";
        s.subsample = grid;
        const FrameSetup setup = resolve(s, "render", 640, 480);
        FramePipeline flight(scene, setup, true, context->name());
        FramePipeline plain(scene, setup, true, context->name());
        std::vector<Camera> cams;
        for (int k = 0; k < 5; ++k) {
            Camera c = flight.camera();
            c.position += (0.3f * float(k)) * c.right;
            cams.push_back(c);
        }
        auto same = [&](const char* what) {
            plain.render();
            EXPECT_EQ(flight.buffers().color.pixels(), plain.buffers().color.pixels()) << what;
            EXPECT_EQ(flight.buffers().ids, plain.buffers().ids) << what;
        };
        for (size_t k = 0; k < cams.size(); ++k) {
            flight.setCamera(cams[k]);
            flight.render(k + 1 < cams.size() ? &cams[k + 1] : nullptr);
            EXPECT_EQ(flight.times().inFlight, k > 0) << "frame " << k;
            plain.setCamera(cams[k]);
            same("a moving camera");
        }
        // The guess was wrong: the frame draws its own pass.
        flight.render(&cams[0]);
        flight.setCamera(cams[2]);
        flight.render();
        EXPECT_FALSE(flight.times().inFlight);
        plain.setCamera(cams[2]);
        same("a queued pass of another camera");
        // The scene changed after the pass was queued (the viewer's animation moves the
        // spheres in place).
        auto moving = std::make_shared<Scene>(*scene);
        const SceneAnimation animation(*moving);
        FramePipeline animated(moving, setup, true, context->name());
        FramePipeline still(moving, setup, true, context->name());
        animated.setCamera(cams[2]);
        still.setCamera(cams[2]);
        animated.render(&cams[2]);
        animation.apply(0.4, *moving);
        animated.sceneChanged();
        still.sceneChanged();
        animated.render();
        EXPECT_FALSE(animated.times().inFlight);
        still.render();
        EXPECT_EQ(animated.buffers().color.pixels(), still.buffers().color.pixels());
        EXPECT_EQ(animated.buffers().ids, still.buffers().ids);
        // The CPU ID source draws in the frame.
        FramePipeline cpu(scene, setup, false);
        cpu.setCamera(cams[1]);
        cpu.render(&cams[1]);
        cpu.render(&cams[1]);
        EXPECT_FALSE(cpu.times().inFlight);
    }
}

// The measured choice keeps the fastest candidate that meets the bound, by kModeMargin: with no
// bound any of the three, with an unreachable one never the subsampled frame (trace and id-exact
// are the trace's bytes); the pipeline is left in the setup it returns.
TEST(ModeChoice, TheFastestCandidateWithinTheBoundIsKept) {
    std::unique_ptr<GlContext> context = makeHeadlessContext("auto");
    auto scene = test::cachedScene(test::sourcePath("assets/scenes/scene3.json"));
    FrameSettings s;
    s.size = "160x120";
    const FrameSetup base = resolve(s, "render", 640, 480);
    FramePipeline pipeline(scene, base, context != nullptr, context ? context->name() : "");
    for (double bound : {0.0, double(INFINITY)}) {
        FrameSetup chosen;
        const ModeChoice c = chooseFastestMode(pipeline, base, 8, 2, 1, false, chosen, bound);
        ASSERT_EQ(c.trials.size(), 3u);
        EXPECT_EQ(c.trials[0].name, "trace");
        EXPECT_TRUE(std::isinf(c.trials[0].psnrDb) && std::isinf(c.trials[1].psnrDb));
        EXPECT_TRUE(std::isfinite(c.trials[2].psnrDb)) << "the grid interpolates";
        EXPECT_GT(c.trials[2].psnrDb, 30.0);
        EXPECT_EQ(c.trials[2].eligible, bound == 0.0);
        const ModeTrial& best = c.trials[size_t(c.best)];
        EXPECT_TRUE(best.eligible);
        for (const ModeTrial& t : c.trials) {
            EXPECT_GT(t.ms, 0.0) << t.name;
            if (t.eligible && c.best != 0) {
                EXPECT_LE(best.ratio, t.ratio) << t.name;
            }
        }
        if (c.best != 0) {
            EXPECT_LT(best.ratio, 1.0 - kModeMargin);
        }
        EXPECT_EQ(chosen.frame.primary,
                  best.name == "trace" ? PrimaryMode::Trace : PrimaryMode::IdExact);
        EXPECT_EQ(chosen.frame.grid.enabled(), best.name == "subsampled");
        EXPECT_TRUE(pipeline.setup().frame == chosen.frame);
        EXPECT_EQ(c.summary().rfind(best.name + ": ", 0), 0u) << c.summary();
    }
}

// A machine that is busy sometimes: candidate c's frames cost cost[c] ms times the load at that
// moment (step: how many frames the machine has drawn).
struct FakeMachine {
    std::vector<double> cost;
    std::function<double(int)> load;
    int current = 0, step = 0;
    int choose(int rounds, int frames, std::vector<ModeTrial> trials) {
        const auto ms = timeModeRounds(
            int(cost.size()), rounds, frames, [&](int c) { current = c; },
            [&] { return cost[size_t(current)] * load(step++); });
        return pickFastestMode(ms, trials);
    }
};

// The viewer's rule holds on a busy machine: with the trials in rounds and each candidate judged
// by its fastest frame, bursts of load (a second render loop beside the viewer) and a load that
// grows leave the choice as on a quiet machine, for costs as measured
// on scene 1 (trace 7.6, id-exact 12.3, subsampled 10.1 ms), the 2CylinderEngine, a scene the
// grid wins and one id-exact wins by 30% (a GPU's ID pass, say); one round of frames one
// candidate after another does not. (A candidate that measures near the margin can go either
// way on any machine: these are clear of it.)
TEST(ModeChoice, ABusyMachineChoosesAsAQuietOne) {
    std::vector<ModeTrial> trials(3);
    for (ModeTrial& t : trials) t.eligible = true;
    const std::vector<std::vector<double>> costs = {
        {7.6, 12.3, 10.1}, {25.6, 91.7, 40.0}, {10.0, 12.0, 6.0}, {10.0, 7.0, 9.5}};
    Rng rng(3);
    std::vector<double> noise(400);
    for (double& n : noise)
        n = rng.uniform(0.0f, 1.0f) < 0.3f ? 2.0 + rng.uniform(0.0f, 1.0f) : 1.0;
    const std::vector<std::function<double(int)>> loads = {
        [](int s) { return s % 7 < 3 ? 2.2 : 1.0; },              // bursts of three frames in seven
        [](int s) { return 1.0 + 0.05 * s; },                     // a loop beside that grows
        [&](int s) { return noise[size_t(s) % noise.size()]; }};  // random bursts
    for (const std::vector<double>& cost : costs) {
        FakeMachine quiet{cost, [](int) { return 1.0; }};
        const int calm = quiet.choose(3, 2, trials);
        for (size_t l = 0; l < loads.size(); ++l) {
            FakeMachine busy{cost, loads[l]};
            EXPECT_EQ(busy.choose(3, 2, trials), calm) << "load " << l << ", trace " << cost[0];
        }
    }
    auto calmChoice = [&](size_t i) {
        FakeMachine m{costs[i], [](int) { return 1.0; }};
        return m.choose(3, 2, trials);
    };
    EXPECT_EQ(calmChoice(0), 0);
    EXPECT_EQ(calmChoice(2), 2);
    EXPECT_EQ(calmChoice(3), 1);
    // Frames of one candidate after another in one round: load while the trace runs makes
    // another mode look faster on scene 1.
    FakeMachine sequential{costs[0], [](int s) { return s < 6 ? 2.0 : 1.0; }};
    EXPECT_NE(sequential.choose(1, 5, trials), 0);
}

// Another mode must beat the trace by kModeMargin, and be eligible.
TEST(ModeChoice, TheTraceIsKeptWithinTheMargin) {
    std::vector<ModeTrial> trials(3);
    for (ModeTrial& t : trials) t.eligible = true;
    const double within = 10.0 * (1.0 - 0.5 * kModeMargin);
    EXPECT_EQ(pickFastestMode({{10.0, 12.0}, {within, 14.0}, {11.0}}, trials), 0);
    EXPECT_NEAR(trials[1].ratio, within / 10.0, 1e-12);
    EXPECT_EQ(pickFastestMode({{10.0}, {within}, {7.0}}, trials), 2);
    trials[2].eligible = false;
    EXPECT_EQ(pickFastestMode({{10.0}, {within}, {7.0}}, trials), 0);
    EXPECT_EQ(pickFastestMode({{10.0}, {9.0, 7.5}, {7.0}}, trials), 1);
    EXPECT_DOUBLE_EQ(trials[1].ms, 7.5);
}

TEST(FrameSettings, ResolveChecksOnceAndNamesTheSubcommand) {
    FrameSettings s;
    FrameSetup setup = resolve(s, "render", 320, 240);
    EXPECT_EQ(setup.frame.width, 320);
    EXPECT_EQ(setup.frame.primary, PrimaryMode::Trace) << "--primary auto";
    EXPECT_TRUE(setup.primaryAuto);
    EXPECT_FALSE(setup.frame.grid.enabled());
    EXPECT_TRUE(setup.tess.impostors);
    s.subsample = "80x60";
    s.size = "640x480";
    s.threads = 3;
    s.noShadowCache = true;
    setup = resolve(s, "render", 320, 240);
    EXPECT_EQ(setup.frame.grid.square, 8);
    EXPECT_EQ(setup.frame.primary, PrimaryMode::IdExact) << "auto, with the grid's ID test";
    EXPECT_EQ(setup.frame.threads, 3u);
    EXPECT_FALSE(setup.frame.trace.shadowCache);
    s.subsample = "off";
    EXPECT_FALSE(resolve(s, "view", 320, 240).frame.grid.enabled());
    s.proxy = "outside";
    try {
        resolve(s, "sweep", 320, 240);
        ADD_FAILURE() << "a bad --proxy resolved";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "sweep: --proxy must be inscribed or circumscribed");
    }
}

TEST_F(Cli, FrameOptionErrorsSayTheSameWordsInEverySubcommand) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    const std::map<std::string, std::string> commands = {
        {"render", "render " + scene + " -o " + path("r.png")},
        {"view", "view " + scene},
        {"sweep", "sweep " + scene + " -o " + path("sweep")},
        {"bench", "bench " + scene},
    };
    for (const auto& [sub, cmd] : commands)
        for (const auto& [bad, words] :
             {std::pair{"--proxy outside", "--proxy must be inscribed or circumscribed"},
              std::pair{"--pixel-size 3", "--pixel-size must be 1, 2, 4, 8 or 16"},
              std::pair{"--primary fast", "unknown primary mode \"fast\""}}) {
            Result r = run(cmd + " " + bad);
            EXPECT_EQ(r.exitCode, 1) << sub << " " << bad << ": " << r.output;
            EXPECT_EQ(lineCount(r.output), 1) << r.output;
            EXPECT_NE(r.output.find("paprsek: " + sub + ": " + words), std::string::npos)
                << r.output;
        }
    EXPECT_FALSE(std::filesystem::exists(path("r.png")));
    // Several samples a pixel: the sweep and the bench measure one, and say so.
    for (const char* sub : {"sweep", "bench"}) {
        Result r = run(commands.at(sub) + " --spp 4");
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find(std::string(sub) + ": --spp: "), std::string::npos) << r.output;
    }
}

// The same settings give the same bytes through render, sweep and bench: one pipeline.
TEST_F(Cli, RenderSweepAndBenchRenderTheSameBytes) {
    const std::string scene = test::sourcePath("assets/scenes/scene3.json");
    const std::string common = " --size 160x120 --threads 2 --depth 2 --no-shadow-cache";
    for (const auto& [mode, level] : {std::pair{"id-raw", "80"}, std::pair{"id-exact", "80"}}) {
        SCOPED_TRACE(mode);
        const std::string m = mode;
        Result r = run("render " + scene + common + " -q --primary " + m + " --tess 1 -o " +
                       path("render-" + m + ".png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        Result s = run("sweep " + scene + common + " --frames 1 --images --levels " + level +
                       " --modes " + m + " -o " + path("sweep"));
        ASSERT_EQ(s.exitCode, 0) << s.output;
        Result b =
            run("bench " + scene + common + " --tess 1 --warmup 0 --seconds 0 --lights none" +
                " --only " + m + " --images " + path("bench"));
        ASSERT_EQ(b.exitCode, 0) << b.output;
        const std::string bytes = fileBytes(path("render-" + m + ".png"));
        ASSERT_GT(bytes.size(), 1000u);
        EXPECT_TRUE(fileBytes(path("sweep/render-" + std::string(level) + "-" + m + ".png")) ==
                    bytes)
            << "sweep differs from render";
        EXPECT_TRUE(fileBytes(path("bench/scene3-" + m + ".png")) == bytes)
            << "bench differs from render";
    }
    // The grid's GL fill too, through render and bench.
    Result r = run("render " + scene + common + " -q --subsample 8 -o " + path("grid.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Result b = run("bench " + scene + common +
                   " --warmup 0 --seconds 0 --lights none --only \"subsample 8\" --images " +
                   path("bench"));
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_TRUE(fileBytes(path("bench/scene3-subsample_8.png")) == fileBytes(path("grid.png")));
}

// ---- Image formats, the camera on the command line -----------------------------------------

TEST_F(Cli, WritesFloatImagesByExtensionAndRefusesOthersBeforeRendering) {
    const std::string scene = test::sourcePath("assets/scenes/scene3.json");
    ASSERT_EQ(run("render " + scene + " --size 64x48 -q -o " + path("a.png")).exitCode, 0);
    Result exr = run("render " + scene + " --size 64x48 -q -o " + path("a.exr"));
    ASSERT_EQ(exr.exitCode, 0) << exr.output;
    const Image linear = readExr(path("a.exr"));
    ASSERT_EQ(linear.width(), 64);
    // The float image is the linear frame: rounded, the PNG's bytes; and brighter than 1 where
    // highlights are (which 8 bits clamp).
    EXPECT_TRUE(toRgba8(linear).bytes == readImage8(path("a.png")).bytes);
    float brightest = 0.0f;
    for (const Rgb& c : linear.pixels()) brightest = std::max({brightest, c.r, c.g, c.b});
    EXPECT_GT(brightest, 0.5f);
    // --compare reads what -o writes.
    Result cmp = run("render " + scene + " --size 64x48 -q -o " + path("b.png") + " --compare " +
                     path("a.exr") + " --threshold 0");
    EXPECT_EQ(cmp.exitCode, 0) << cmp.output;
    for (const char* bad : {"a.jpg", "a.EXRX", "noextension"}) {
        Result r = run("render " + scene + " --size 64x48 -o " + path(bad));
        EXPECT_EQ(r.exitCode, 1) << bad;
        EXPECT_EQ(lineCount(r.output), 1) << r.output;
        EXPECT_NE(r.output.find("paprsek writes .png (8-bit) and .exr (32-bit float)"),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(std::filesystem::exists(path(bad)));
    }
    Result ids =
        run("render " + scene + " --size 64x48 -o " + path("c.png") + " --ids " + path("ids.exr"));
    EXPECT_EQ(ids.exitCode, 1);
    EXPECT_NE(ids.output.find("the raw IDs are written as .png"), std::string::npos) << ids.output;
    EXPECT_FALSE(std::filesystem::exists(path("c.png")));
}

TEST_F(Cli, TakesTheCameraFromTheCommandLine) {
    const std::string scene = test::sourcePath("assets/scenes/scene1.json");
    const std::string base = "render " + scene + " --size 96x72 -q ";
    ASSERT_EQ(run(base + "-o " + path("own.png")).exitCode, 0);
    // The scene's own camera given as the viewer's C key prints it: the same bytes.
    const SceneDesc d = loadSceneDesc(scene);
    const CameraDesc& c = d.camera;
    char json[512];
    std::snprintf(json, sizeof json,
                  "\"camera\": {\"position\": [%.9g, %.9g, %.9g], \"look_at\": [%.9g, %.9g, "
                  "%.9g], \"up\": [%.9g, %.9g, %.9g], \"fov\": %.9g}",
                  double(c.position.x), double(c.position.y), double(c.position.z),
                  double(c.lookAt.x), double(c.lookAt.y), double(c.lookAt.z), double(c.up.x),
                  double(c.up.y), double(c.up.z), double(c.fovY));
    Result same = run(base + "--camera '" + std::string(json) + "' -o " + path("same.png"));
    ASSERT_EQ(same.exitCode, 0) << same.output;
    EXPECT_TRUE(fileBytes(path("same.png")) == fileBytes(path("own.png")));
    // Moved: another image; and the same as a scene file with that camera.
    Result moved = run(base + "--eye 0,6,-9 --fov 30 -o " + path("moved.png"));
    ASSERT_EQ(moved.exitCode, 0) << moved.output;
    EXPECT_GT(compareImages(readImage8(path("moved.png")), readImage8(path("own.png"))).meanAbs,
              2.0);
    // Bad cameras: one line each.
    for (const auto& [flags, words] :
         {std::pair{"--eye 1,2", "--eye must be three numbers X,Y,Z"},
          std::pair{"--camera 'position'", "--camera must be a JSON object"},
          std::pair{"--camera '{\"fov\": 200}'", "--camera:1:20: scene: \"fov\" must be between"},
          std::pair{"--eye 1,1,1 --look-at 1,1,1", "position and look-at point must differ"}}) {
        Result r = run(base + flags + " -o " + path("bad.png"));
        EXPECT_EQ(r.exitCode, 1) << flags << ": " << r.output;
        EXPECT_EQ(lineCount(r.output), 1) << r.output;
        EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
    }
}

// A scene far from the origin is traced relative to an origin of its own (SceneDesc::origin):
// -v prints it, and the camera and bounds in the file's coordinates; --eye and --look-at take
// the file's coordinates, and the sphere they aim at fills the image's centre (its unlit side:
// the ambient term, where the background is black).
TEST_F(Cli, AFarSceneIsTracedRelativeToItsOriginAndSpokenOfInTheFilesCoordinates) {
    const std::string scene =
        write("far.json",
              "{\"camera\": {\"position\": [20000, 0, 29995], \"look_at\": [20000, 0, 30003]}, "
              "\"lights\": [{\"position\": [20003, 5, 29994]}], \"objects\": [{\"type\": "
              "\"sphere\", \"center\": [20000, 0, 30003], \"radius\": 1}]}");
    Result r = run("render -v " + scene + " --size 64x48 -o " + path("far.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("camera: the file's: position 20000,0,29995, look-at 20000,0,30003"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("origin: 20032,0,30016"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bounds: 19999,-1,30002 to 20001,1,30004"), std::string::npos)
        << r.output;
    Result eye =
        run("render -v " + scene + " --size 64x48 --eye 19990,0,30003 --look-at 20000,0,30003 -o " +
            path("side.png"));
    ASSERT_EQ(eye.exitCode, 0) << eye.output;
    EXPECT_NE(eye.output.find("position 19990,0,30003, look-at 20000,0,30003"), std::string::npos)
        << eye.output;
    // The viewer's --state and its C key give the camera in the file's coordinates too.
    const std::string state = path("far-state.json");
    Result view = run("view " + scene + " --size 160x120 --frames 3 --script 'c' --state " + state,
                      kXvfbPrefix);
    ASSERT_EQ(view.exitCode, 0) << view.output;
    EXPECT_NE(view.output.find("\"camera\": {\"position\": [20000, 0, 29995], \"look_at\": "
                               "[20000, 0, 30003]"),
              std::string::npos)
        << view.output;
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(state), nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["camera"]["position"], nlohmann::json::array({20000.0, 0.0, 29995.0}));
    const Rgba8Image img = readImage8(path("side.png"));
    const std::size_t centre = (std::size_t(24) * 64 + 32) * 4;
    EXPECT_GT(int(img.bytes[centre]) + img.bytes[centre + 1] + img.bytes[centre + 2], 30)
        << "the sphere is not at the image's centre";
}

// --camera auto frames a scene from its bounds even where the file has a camera, before the
// other camera flags; -v says which camera the frame used and the scene's bounds.
TEST_F(Cli, CameraAutoFramesFromTheBoundsAndVerboseSaysWhichCamera) {
    const std::string scene =
        write("looks-away.json",
              "{\"camera\": {\"position\": [0, 0, -5], \"look_at\": [0, 0, -10]}, \"lights\": "
              "[{\"position\": [3, 5, -6]}], \"objects\": [{\"type\": \"sphere\", \"center\": "
              "[0, 0, 3], \"radius\": 1}]}");
    Result own = run("render -v " + scene + " --size 64x48 -o " + path("own.png"));
    ASSERT_EQ(own.exitCode, 0) << own.output;
    EXPECT_NE(own.output.find("nothing in view"), std::string::npos) << own.output;
    EXPECT_NE(own.output.find("camera: the file's: position 0,0,-5, look-at 0,0,-10"),
              std::string::npos)
        << own.output;
    EXPECT_NE(own.output.find("bounds: -1,-1,2 to 1,1,4"), std::string::npos) << own.output;
    Result framed = run("render -v " + scene + " --size 64x48 --camera auto -o " + path("a.png"));
    ASSERT_EQ(framed.exitCode, 0) << framed.output;
    EXPECT_EQ(framed.output.find("nothing in view"), std::string::npos) << framed.output;
    EXPECT_NE(framed.output.find("camera: framed from the bounds (--camera auto): "),
              std::string::npos)
        << framed.output;
    EXPECT_NE(framed.output.find("look-at 0,0,3,"), std::string::npos) << framed.output;
    // Framed, then turned by --fov: the flags after it still apply.
    Result narrow =
        run("render -v " + scene + " --size 64x48 --camera auto --fov 20 -o " + path("n.png"));
    ASSERT_EQ(narrow.exitCode, 0) << narrow.output;
    EXPECT_NE(narrow.output.find(", fov 20\n"), std::string::npos) << narrow.output;
}

TEST_F(Cli, FramesASceneWithoutACameraAndWarnsWhenNothingIsInView) {
    const std::string scene =
        write("far.json",
              "{\"lights\": [{\"position\": [100, 80, 0]}], \"objects\": [{\"type\": \"sphere\", "
              "\"center\": [100, 50, 30], \"radius\": 2}, {\"type\": \"box\", \"min\": [96, 46, "
              "26], \"max\": [97, 47, 27]}]}");
    Result framed = run("render " + scene + " --size 80x60 --view id -o " + path("f.png"));
    ASSERT_EQ(framed.exitCode, 0) << framed.output;
    EXPECT_EQ(framed.output.find("nothing in view"), std::string::npos) << framed.output;
    const Rgba8Image img = readImage8(path("f.png"));
    std::size_t covered = 0;
    for (std::size_t i = 0; i < img.bytes.size(); i += 4)
        covered += img.bytes[i] || img.bytes[i + 1] || img.bytes[i + 2];
    EXPECT_GT(covered, 80u * 60u / 20u) << "the objects fill a good part of the frame";
    Result away =
        run("render " + scene + " --size 80x60 --look-at 100,50,-1000 -o " + path("away.png"));
    EXPECT_EQ(away.exitCode, 0) << away.output;
    EXPECT_NE(away.output.find("paprsek: render: warning: nothing in view"), std::string::npos)
        << away.output;
    EXPECT_TRUE(std::filesystem::exists(path("away.png")));
}

}  // namespace
}  // namespace paprsek
