// The paprsek executable as a user runs it: a good render, --compare, and every bad input
// giving one clear line, a non-zero exit and no output file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "test_util.h"

namespace paprsek {
namespace {

struct Result {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

Result run(const std::string& args) {
    std::string cmd = std::string(PAPRSEK_EXE) + " " + args + " 2>&1";
    Result r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

int lineCount(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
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
    EXPECT_EQ(lineCount(out), 1) << out;
    EXPECT_NE(out.find("640x480"), std::string::npos) << out;
    EXPECT_NE(out.find("Mrays/s"), std::string::npos) << out;
    EXPECT_NE(out.find("primary"), std::string::npos) << out;
    EXPECT_TRUE(std::filesystem::exists(dir_ / "render.png"));
}

TEST_F(Cli, WritesIntoAMissingFolderWithTheRequestedSizeAndView) {
    std::string out = path("a/b/c.png");
    Result r =
        run("render " + test::sourcePath("assets/scenes/csg.json") +
            " --size 160x120 --threads 1 --view normal --ids " + path("ids.png") + " -o " + out);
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
};

class CliErrors : public Cli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliErrors, OneLineNonZeroExitAndNoOutputFile) {
    const BadInput& c = GetParam();
    std::string args = c.args;
    if (*c.scene) args = write("bad.json", c.scene) + " " + args;
    std::string out = path("out.png");
    Result r = run("render " + args + " -o " + out);
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_EQ(lineCount(r.output), 1) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    for (auto& e : std::filesystem::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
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
    {"missing_scene", "", "/nonexistent/scene.json", "scene: cannot read /nonexistent/scene.json"},
    {"bad_size", "", "--size 640by480", "--size must be WIDTHxHEIGHT"},
    {"huge_size", "", "--size 100000x100000", "too large"},
    {"bad_view", "", "--view bogus", "unknown view \"bogus\""},
    {"unknown_option", "", "--frobnicate", "frobnicate"},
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

TEST_F(Cli, EverySubcommandHasHelp) {
    for (const char* sub : {"render", "info", "generate", "generate spheres"}) {
        Result r = run(std::string(sub) + " --help");
        EXPECT_EQ(r.exitCode, 0) << sub;
        EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub << r.output;
    }
}

TEST_F(Cli, GeneratedSphereScenesAreDeterministicAndRender) {
    ASSERT_EQ(run("generate spheres --count 50 --seed 9 -o " + path("a.json")).exitCode, 0);
    ASSERT_EQ(run("generate spheres --count 50 --seed 9 -o " + path("b.json")).exitCode, 0);
    std::ifstream a(path("a.json")), b(path("b.json"));
    std::string ta((std::istreambuf_iterator<char>(a)), {}),
        tb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(ta, tb);
    auto scene = loadScene(path("a.json"));
    EXPECT_EQ(scene->objects.size(), 51u);  // 50 spheres and the ground
    EXPECT_EQ(run("render " + path("a.json") + " --size 64x48 -q -o " + path("a.png")).exitCode, 0);
}

}  // namespace
}  // namespace paprsek
