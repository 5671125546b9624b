// `paprsek generate`: the project's own generated assets: the scaling family of sphere scenes
// and the bitmap textures of the shipped scenes. Deterministic: same seed, same bytes.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image.h"
#include "core/rng.h"
#include "pipeline/cli_range.h"
#include "scene/texture.h"

namespace paprsek {

namespace {

// A float as the file should hold it: the shortest decimal that reads back (as a double, then a
// float, as the loader reads it) to the same float, so 0.2302f is written "0.2302", not
// "0.23019999265670776". Where that double could round to another float, the float's exact
// value instead.
double written(float f) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, f);
    *res.ptr = '\0';
    const double d = std::strtod(buf, nullptr);
    return float(d) == f ? d : double(f);
}

nlohmann::json vec(float x, float y, float z) {
    return nlohmann::json::array({written(x), written(y), written(z)});
}

// Rounds to 4 decimals so the files stay short and diff well.
float r4(float v) {
    return std::round(v * 10000.0f) / 10000.0f;
}

int generateSpheres(int count, std::uint64_t seed, const std::string& out) {
    Rng rng(seed);
    // Density stays constant as the count grows: the cube's side grows with the cube root.
    float side = 1.6f * std::cbrt(float(count));
    nlohmann::json scene;
    scene["description"] = "paprsek generate spheres --count " + std::to_string(count) +
                           " --seed " + std::to_string(seed);
    scene["camera"] = {{"position", vec(0.0f, r4(0.9f * side), r4(-1.25f * side))},
                       {"look_at", vec(0.0f, r4(0.25f * side), 0.0f)},
                       {"fov", 50},
                       {"resolution", {640, 480}}};
    scene["background"] = vec(0.05f, 0.06f, 0.1f);
    scene["ambient"] = vec(0.15f, 0.15f, 0.15f);
    scene["lights"] = nlohmann::json::array(
        {{{"position", vec(r4(0.6f * side), r4(2.0f * side), r4(-1.0f * side))},
          {"intensity", written(1.0f)}}});
    nlohmann::json materials = nlohmann::json::object();
    const float palette[8][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.3f},   {0.2f, 0.4f, 0.9f},
                                 {0.9f, 0.8f, 0.2f}, {0.8f, 0.3f, 0.8f},   {0.2f, 0.8f, 0.8f},
                                 {0.9f, 0.5f, 0.1f}, {0.85f, 0.85f, 0.85f}};
    for (int i = 0; i < 8; ++i)
        materials["m" + std::to_string(i)] = {
            {"diffuse", vec(palette[i][0], palette[i][1], palette[i][2])},
            {"specular", written(0.4f)},
            {"shininess", 40}};
    materials["ground"] = {{"diffuse", written(0.6f)}};
    scene["materials"] = materials;
    nlohmann::json objects = nlohmann::json::array();
    objects.push_back(
        {{"type", "plane"}, {"normal", vec(0, 1, 0)}, {"offset", 0}, {"material", "ground"}});
    float half = 0.5f * side;
    for (int i = 0; i < count; ++i) {
        float radius = r4(rng.uniform(0.15f, 0.4f));
        objects.push_back(
            {{"type", "sphere"},
             {"center", vec(r4(rng.uniform(-half, half)), r4(rng.uniform(radius, 0.5f * side)),
                            r4(rng.uniform(-half, half)))},
             {"radius", written(radius)},
             {"material", "m" + std::to_string(rng.next() % 8)}});
    }
    scene["objects"] = objects;
    std::string text = scene.dump(1) + "\n";
    writeFileAtomic(out, text);
    std::printf("generate: %d spheres -> %s\n", count, out.c_str());
    return kExitOk;
}

// Bitmap textures of the shipped scenes, drawn here so that every texture is the project's own.
Image bricks(int w, int h) {
    Image img(w, h);
    Rng rng(11);
    const int rows = 8, cols = 4;
    std::vector<float> tint(size_t(rows * (cols + 1)));
    for (float& t : tint) t = rng.uniform(0.8f, 1.15f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float v = float(y) / float(h) * rows;
            int row = int(v);
            float u = float(x) / float(w) * cols + (row % 2 ? 0.5f : 0.0f);
            int col = int(u);
            float fu = u - float(col), fv = v - float(row);
            bool mortar = fu < 0.04f || fu > 0.96f || fv < 0.07f || fv > 0.93f;
            float n = 0.85f + 0.15f * gradientNoise(Vec3(float(x) * 0.15f, float(y) * 0.15f, 0.5f));
            Rgb c = mortar ? Rgb(0.78f, 0.76f, 0.72f) * n
                           : Rgb(0.62f, 0.22f, 0.14f) *
                                 tint[size_t(row * (cols + 1) + col % (cols + 1))] * n;
            img.at(x, y) = glm::clamp(c, Rgb(0.0f), Rgb(1.0f));
        }
    return img;
}

Image planet(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Sample noise on the sphere so the texture wraps without a seam.
            float phi = 2.0f * kPi * (float(x) + 0.5f) / float(w);
            float theta = kPi * (float(y) + 0.5f) / float(h);
            Vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                   std::sin(theta) * std::sin(phi));
            float land = gradientNoise(p * 2.5f) + 0.5f * gradientNoise(p * 5.0f) +
                         0.25f * gradientNoise(p * 10.0f);
            float lat = std::abs(std::cos(theta));
            Rgb c;
            if (lat > 0.88f)
                c = Rgb(0.95f, 0.97f, 1.0f);
            else if (land > 0.08f)
                c = glm::mix(Rgb(0.2f, 0.55f, 0.2f), Rgb(0.6f, 0.5f, 0.3f),
                             std::clamp(land * 2.0f, 0.0f, 1.0f));
            else
                c = glm::mix(Rgb(0.05f, 0.2f, 0.55f), Rgb(0.1f, 0.35f, 0.7f),
                             std::clamp(land + 0.6f, 0.0f, 1.0f));
            img.at(x, y) = c;
        }
    return img;
}

Image tiles(int w, int h) {
    Image img(w, h);
    const int n = 8;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int tx = x * n / w, ty = y * n / h;
            float fx = float(x * n % w) / float(w), fy = float(y * n % h) / float(h);
            bool grout = fx < 0.05f || fy < 0.05f;
            Rgb base = ((tx + ty) % 2) ? Rgb(0.85f, 0.82f, 0.7f) : Rgb(0.25f, 0.35f, 0.5f);
            float n2 = 0.9f + 0.1f * gradientNoise(Vec3(float(x) * 0.3f, float(y) * 0.3f, 2.0f));
            img.at(x, y) = grout ? Rgb(0.35f) : base * n2;
        }
    return img;
}

}  // namespace

// A rolling terrain of about `triangles` triangles as a binary PLY (the large-mesh scene of the
// bench, docs/results.md): a height field of a few noise octaves over [-5, 5]^2, with its exact
// normals and vertex colours by height, written atomically.
int generateTerrain(long long triangles, const std::string& out) {
    const int n = std::max(2, int(std::ceil(std::sqrt(double(triangles) / 2.0))) + 1);
    auto height = [](float x, float z) {
        return 0.6f * gradientNoise(Vec3(x * 0.35f, 0.5f, z * 0.35f)) +
               0.25f * gradientNoise(Vec3(x * 0.9f, 1.5f, z * 0.9f)) +
               0.08f * gradientNoise(Vec3(x * 2.7f, 2.5f, z * 2.7f));
    };
    const long long faces = 2LL * (n - 1) * (n - 1);
    std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment paprsek generate terrain\n"
        "element vertex " +
        std::to_string(static_cast<long long>(n) * n) +
        "\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face " +
        std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
    // The whole file in memory (27 MB at a million triangles), then written atomically.
    std::string bytes = std::move(header);
    bytes.reserve(bytes.size() + size_t(n) * size_t(n) * 27 + size_t(faces) * 13);
    auto put = [&](const void* p, size_t size) { bytes.append(static_cast<const char*>(p), size); };
    const float step = 10.0f / float(n - 1), e = 0.5f * step;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = -5.0f + float(i) * step, z = -5.0f + float(j) * step;
            const float y = height(x, z);
            // The normal from central differences of the height field.
            const Vec3 nrm = glm::normalize(Vec3(height(x - e, z) - height(x + e, z), 2.0f * e,
                                                 height(x, z - e) - height(x, z + e)));
            const float t = std::clamp(0.5f + y, 0.0f, 1.0f);
            const Rgb c = t < 0.45f
                              ? glm::mix(Rgb(0.15f, 0.3f, 0.6f), Rgb(0.3f, 0.55f, 0.25f), t / 0.45f)
                              : glm::mix(Rgb(0.3f, 0.55f, 0.25f), Rgb(0.92f, 0.92f, 0.9f),
                                         (t - 0.45f) / 0.55f);
            const float v[6] = {x, y, z, nrm.x, nrm.y, nrm.z};
            const unsigned char rgb[3] = {toByte(c.r), toByte(c.g), toByte(c.b)};
            put(v, sizeof v);
            put(rgb, sizeof rgb);
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::int32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            // Counter-clockwise seen from above (+y), as the normals point.
            const std::int32_t tri[2][3] = {{a, c, b}, {b, c, d}};
            for (const auto& t : tri) {
                const unsigned char three = 3;
                put(&three, 1);
                put(t, sizeof t);
            }
        }
    writeFileAtomic(out, bytes);
    std::printf("generate: %s (%lld triangles, %dx%d vertices)\n", out.c_str(), faces, n, n);
    return kExitOk;
}

namespace {

int generateTextures(const std::string& dir) {
    auto save = [&](const std::string& name, const Image& img) {
        std::string path = (std::filesystem::path(dir) / name).string();
        writePng(path, toRgba8(img));
        std::printf("generate: %s\n", path.c_str());
    };
    save("bricks.png", bricks(256, 256));
    save("planet.png", planet(512, 256));
    save("tiles.png", tiles(256, 256));
    return kExitOk;
}

}  // namespace

Command addGenerateCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("generate", "Generate the project's scenes and textures");
    cmd->require_subcommand(1);
    struct Args {
        int count = 1000;
        long long triangles = 1000000;
        std::uint64_t seed = 1;
        std::string out;
        std::string dir = "assets/textures";
    };
    auto args = std::make_shared<Args>();
    CLI::App* spheres = cmd->add_subcommand("spheres", "A scene of N random spheres over a plane");
    spheres->add_option("--count", args->count, "Number of spheres")
        ->capture_default_str()
        ->check(cliRange(1, 10000000));
    spheres->add_option("--seed", args->seed, "Random seed")->capture_default_str();
    spheres->add_option("-o,--output", args->out, "Scene file to write")->required();
    CLI::App* terrain = cmd->add_subcommand(
        "terrain",
        "A rolling terrain as a binary PLY with normals and vertex colours (a large mesh)");
    terrain->add_option("--triangles", args->triangles, "About this many triangles")
        ->capture_default_str()
        ->check(cliRange(2LL, 100000000LL));
    terrain->add_option("-o,--output", args->out, "PLY file to write")->required();
    CLI::App* textures =
        cmd->add_subcommand("textures", "The bitmap textures of the shipped scenes");
    textures->add_option("-o,--output", args->dir, "Folder to write into")->capture_default_str();
    return [args, spheres, terrain] {
        if (spheres->parsed()) return generateSpheres(args->count, args->seed, args->out);
        if (terrain->parsed()) return generateTerrain(args->triangles, args->out);
        return generateTextures(args->dir);
    };
}

}  // namespace paprsek
