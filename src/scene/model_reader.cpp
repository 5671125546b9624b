// Model files read through assimp into paprsek's meshes, materials and textures (Reader): the
// checks before a file is handed to assimp, the import, and what is refused or noted.
#include <assimp/BaseImporter.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <malloc.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>

#include "core/image.h"
#include "scene/glb_check.h"
#include "scene/model_files.h"
#include "scene/off_check.h"
#include "scene/ply_check.h"

namespace paprsek {

namespace {

// A mesh's primitive types as its faces have them, its empty faces (a PLY list of no indices)
// dropped. The importer owns the scene and lets it be changed between its steps; ReadFile hands
// it out as const. Faces are swapped, not copied, so that each index array keeps one owner.
void recountPrimitiveTypes(const aiMesh& read) {
    aiMesh& mesh = const_cast<aiMesh&>(read);
    unsigned types = 0, kept = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const unsigned n = mesh.mFaces[f].mNumIndices;
        if (n == 0) continue;
        std::swap(mesh.mFaces[kept++], mesh.mFaces[f]);
        types |= unsigned(n == 1   ? aiPrimitiveType_POINT
                          : n == 2 ? aiPrimitiveType_LINE
                          : n == 3 ? aiPrimitiveType_TRIANGLE
                                   : aiPrimitiveType_POLYGON);
    }
    mesh.mNumFaces = kept;
    // A mesh left with no face is one type, so that no step splits or triangulates it.
    mesh.mPrimitiveTypes = types ? types : unsigned(aiPrimitiveType_TRIANGLE);
}

Vec3 vec(const aiVector3D& v) {
    return Vec3(v.x, v.y, v.z);
}
Rgb rgb(const aiColor3D& c) {
    return Rgb(c.r, c.g, c.b);
}

Mat4 matrix(const aiMatrix4x4& m) {
    Mat4 out;  // glm: [column][row]; assimp: row-major
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[c][r] = m[unsigned(r)][unsigned(c)];
    return out;
}

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The sides a model is framed from when it has no camera (x right, y up, z the model's front, as
// glTF and most exporters face a model): a three-quarter view from the front, right and above
// first; the others are for a model that view would see edge-on.
constexpr std::size_t kViewCount = 5;
const std::array<Vec3, kViewCount> kViews = {
    glm::normalize(Vec3(0.55f, 0.45f, 1.0f)), glm::normalize(Vec3(1.0f, 0.45f, 0.55f)),
    glm::normalize(Vec3(0.3f, 1.0f, 0.45f)), glm::normalize(Vec3(0.25f, 0.3f, 1.0f)),
    glm::normalize(Vec3(1.0f, 0.3f, 0.25f))};

// While it lives, what is written to std::cout and std::cerr goes nowhere (paprsek itself writes
// through stdio, not the streams).
class QuietStreams {
  public:
    QuietStreams() : out_(std::cout.rdbuf(nullptr)), err_(std::cerr.rdbuf(nullptr)) {}
    ~QuietStreams() {
        std::cout.rdbuf(out_);
        std::cerr.rdbuf(err_);
        std::cout.clear();
        std::cerr.clear();
    }
    QuietStreams(const QuietStreams&) = delete;
    QuietStreams& operator=(const QuietStreams&) = delete;

  private:
    std::streambuf* out_;
    std::streambuf* err_;
};

class Reader {
  public:
    Reader(const std::string& path, const SourceLoc& at, const ModelOptions& options)
        : path_(path), at_(at), textures_(options.textures) {
        what_ = extensionOf(path) == "obj" ? "OBJ" : "model";
        if (options.zUp) {  // (x, y, z) -> (x, z, -y)
            root_[1] = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
            root_[2] = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
        }
    }

    [[noreturn]] void fail(const std::string& why) const {
        throw SceneError(at_, "cannot read " + what_ + " file " + path_ + ": " + why);
    }

    // A file named .EXT or that opens with `magic` (the readers go by name and by content) is
    // checked whole by `problem` before the reader sees it: PLY (scene/ply_check.h), binary
    // glTF (scene/glb_check.h) and OFF (scene/off_check.h). `format` has its article ("an OFF").
    // Returns whether the file was checked (it is of that format by its name or its bytes).
    bool checkWhole(std::string_view magic, const char* ext,
                    std::string (*problem)(std::string_view), const char* format) const {
        std::ifstream in(path_, std::ios::binary);
        std::string head(magic.size(), '\0');
        in.read(head.data(), std::streamsize(head.size()));
        const bool opens = in.gcount() == std::streamsize(head.size()) && head == magic;
        if (!opens && extensionOf(path_) != ext) return false;
        in.clear();
        in.seekg(0);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        const std::string why = problem(bytes);
        if (!why.empty()) fail(std::string("not ") + format + " file paprsek reads: " + why);
        return true;
    }

    // Where two or more of assimp's readers claim the file's extension (.gltf and .glb: its
    // glTF 1 and glTF 2 readers), it asks each whether the content is theirs, and when none says
    // so it tries the file on every other reader by content. A .gltf that was no glTF then
    // reached its Quick3D reader, which asked for a 2 TB allocation (found by fuzzing). paprsek
    // asks the claiming readers itself and refuses the file when none recognises it.
    // A reader that knows the format by its content alone (an XGL or Ogre file named .xml, which
    // four readers claim) is asked for its signature too.
    void checkClaimed(Assimp::Importer& importer) const {
        const std::string ext = extensionOf(path_);
        const std::string name = lower(std::filesystem::path(path_).filename().string());
        auto claimed = [&](const std::string& e) { return namedWithExtension(name, e); };
        int claims = 0;
        bool recognised = false;
        std::vector<Assimp::BaseImporter*> claimers;
        for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
            Assimp::BaseImporter* reader = importer.GetImporter(i);
            std::set<std::string> extensions;
            reader->GetExtensionList(extensions);
            if (std::none_of(extensions.begin(), extensions.end(), claimed)) continue;
            ++claims;
            claimers.push_back(reader);
            recognised = recognised || reader->CanRead(path_, importer.GetIOHandler(), false);
        }
        for (Assimp::BaseImporter* reader : claimers)
            recognised = recognised || reader->CanRead(path_, importer.GetIOHandler(), true);
        if (claims >= 2 && !recognised)
            fail("not a ." + ext + " file: none of the readers for ." + ext +
                 " recognises its content");
    }

    ImportedModel read() {
        try {
            return readWhole();
        } catch (const SceneError&) {
            if (utf16_) fail("UTF-16 text (save it as UTF-8 or ASCII)");
            throw;
        }
    }

  private:
    ImportedModel readWhole() {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path_, ec)) fail("no such file");
        const std::uintmax_t bytes = std::filesystem::file_size(path_, ec);
        if (!ec && bytes > kMaxFileBytes) fail("larger than 4 GiB");
        const std::string type = detectedType(path_);
        if (type == "an empty file") fail(type);
        // UTF-16 text goes to the reader (assimp converts it for some formats, ASE among them);
        // where it fails, the encoding is what the user hears of.
        utf16_ = type.rfind("UTF-16", 0) == 0;
        // Formats that are zip archives (3MF, zipped Collada and IFC, Quake 3 packs) or may be
        // gzipped (Blender) are theirs to read.
        const std::string ext = extensionOf(path_);
        const bool zipFormat = ext == "3mf" || ext == "zae" || ext == "ifczip" || ext == "pk3";
        const bool archiveOk = (type == "a zip archive" && zipFormat) ||
                               (type == "gzip-compressed data" && ext == "blend");
        // An image, a program: not read.
        if (!type.empty() && type != "JSON text" && !archiveOk && !utf16_)
            fail(type + ", not a model format paprsek reads (" + modelExtensions() + ")");
        const bool ply = checkWhole("ply", "ply", plyProblem, "a PLY");
        checkWhole("glTF", "glb", glbProblem, "a binary glTF");
        checkWhole("OFF", "off", offProblem, "an OFF");
        // One importer a thread, kept while its reads succeed: making one registers every reader
        // and step (~15 ms). One whose read failed is let go: assimp's readers keep state across
        // reads, and its PLY reader, after refusing a file, frees memory it no longer owns in a
        // later read (found by fuzzing: a bad free in the next good file's read). After a PLY
        // file it is let go whatever the read came to: a fresh-seed run of fuzz_ply (stop 38)
        // found a chunk freed twice inside that reader that its input alone does not repeat,
        // so the state an earlier read left is in it.
        static thread_local std::unique_ptr<Assimp::Importer> kept;
        if (!kept) kept = std::make_unique<Assimp::Importer>();
        Assimp::Importer& importer = *kept;
        checkClaimed(importer);
        // The scene is let go after its parts are copied out, and the heap trimmed: paprsek keeps
        // freed memory (main.cpp's mallopt), and assimp's readers leave megabytes of transient
        // buffers behind, which a viewer that reloads a model would otherwise keep resident.
        struct Free {
            Assimp::Importer& importer;
            bool read = false;
            ~Free() {
                importer.FreeScene();
                if (!read) kept.reset();
                malloc_trim(0);
            }
        } freeAfter{importer};
        // Points and lines are kept apart (SortByPType) to be counted, never triangulated away;
        // no normals are made up (a mesh without them is shaded flat, as the file asks).
        // Nor are vertices joined: for an indexed format it finds nothing and costs 1.1 s a
        // million triangles, for OBJ and STL it saves memory at 1.2 s (docs/performance.md).
        // The steps run in two calls: a reader may mark a mesh's primitive types wrongly (assimp's
        // PLY reader marks polygons in a file with none; its triangulation then stops the process
        // on an assertion), so between them each mesh's types are recounted from its faces.
        const aiScene* scene = nullptr;
        {
            // Some of assimp's readers write to std::cerr themselves (its OpenGEX parser:
            // "nullptr returned by creating DDLNode."): the reasons reach the user once, as
            // paprsek's one line.
            const QuietStreams quiet;
            scene = importer.ReadFile(path_, aiProcess_ValidateDataStructure);
            if (scene) {
                for (unsigned m = 0; m < scene->mNumMeshes; ++m)
                    recountPrimitiveTypes(*scene->mMeshes[m]);
                scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType |
                                                     aiProcess_FlipUVs);
            }
        }
        if (!scene) {
            std::string why = firstLine(importer.GetErrorString());
            if (why.find("No suitable reader") != std::string::npos)
                fail("not a model format paprsek reads (" + modelExtensions() + ")");
            fail(why.empty() ? "parse error" : why);
        }
        freeAfter.read = !ply;
        if (!scene->mRootNode) fail("no scene nodes");
        readMaterials(*scene);
        used_.assign(model_.materials.size(), -1);
        walk(*scene, *scene->mRootNode, root_, 0);
        if (model_.parts.empty() || model_.triangles == 0) {
            if (model_.points + model_.lines > 0)
                fail("no faces (" + pointsAndLines(model_) + ", which paprsek does not render)");
            fail(droppedDegenerate_ ? "every triangle is degenerate (zero area)" : "no triangles");
        }
        readCameras(*scene);
        readLights(*scene);
        // A part whose every triangle was a sliver is no object; materials no part uses are
        // left out, and the parts renumbered.
        std::vector<ModelPart> parts;
        for (ModelPart& p : model_.parts) {
            if (p.mesh.indices.empty())
                used_[p.material] = -1;
            else
                parts.push_back(std::move(p));
        }
        model_.parts = std::move(parts);
        std::vector<std::size_t> keep;
        std::vector<std::size_t> renumber(model_.materials.size(), 0);
        for (std::size_t i = 0; i < model_.materials.size(); ++i)
            if (used_[i] >= 0) {
                renumber[i] = keep.size();
                keep.push_back(i);
            }
        ImportedModel out;
        for (std::size_t i : keep) {
            out.materials.push_back(model_.materials[i]);
            out.fileMaterial.push_back(model_.fileMaterial[i]);
        }
        for (ModelPart& p : model_.parts) p.material = renumber[p.material];
        for (const MaterialDesc& m : out.materials)
            for (const TextureDesc& t : model_.textures)
                if (t.name == m.texture &&
                    std::none_of(out.textures.begin(), out.textures.end(),
                                 [&](const TextureDesc& k) { return k.name == t.name; }))
                    out.textures.push_back(t);
        out.parts = std::move(model_.parts);
        out.cameras = std::move(model_.cameras);
        out.lights = std::move(model_.lights);
        out.warnings = std::move(model_.warnings);
        // The first view, unless it sees the model nearly edge-on (a flat model in a plane
        // that holds the view's direction): then the view that sees most of it.
        const std::size_t best =
            std::size_t(std::max_element(seen_.begin(), seen_.end()) - seen_.begin());
        out.viewFrom = seen_[0] >= 0.6 * seen_[best] ? kViews[0] : kViews[best];
        out.points = model_.points;
        out.lines = model_.lines;
        out.triangles = model_.triangles;
        out.bounds = model_.bounds;
        return out;
    }

  private:
    std::string stem() const { return std::filesystem::path(path_).stem().string(); }

    void readMaterials(const aiScene& scene) {
        for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
            const aiMaterial& a = *scene.mMaterials[i];
            MaterialDesc m;
            aiString name;
            const std::string own = a.Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? name.C_Str() : "";
            // assimp's stand-in for "no material": paprsek's default material instead.
            // So is the nameless material of a format that has none (PLY, STL, OFF).
            const std::string e = extensionOf(path_);
            const bool fromFile = own != AI_DEFAULT_MATERIAL_NAME &&
                                  !(own.empty() && (e == "ply" || e == "stl" || e == "off"));
            m.name = stem() + "/" + (own.empty() ? "material " + std::to_string(i) : own);
            m.loc = at_;
            aiColor3D c;
            if (a.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
                a.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
                m.diffuse = rgb(c);
            m.ambient = m.diffuse;
            float shininess = 0.0f, opacity = 1.0f, ior = 0.0f, metallic = -1.0f, roughness = -1.0f,
                  strength = 1.0f;
            if (a.Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS) m.specular = rgb(c);
            if (a.Get(AI_MATKEY_SHININESS_STRENGTH, strength) == AI_SUCCESS &&
                std::isfinite(strength))
                m.specular *= std::max(strength, 0.0f);
            if (a.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f)
                m.shininess = std::min(shininess, 10000.0f);
            if (a.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && std::isfinite(opacity))
                m.transparency = std::clamp(1.0f - opacity, 0.0f, 1.0f);
            if (a.Get(AI_MATKEY_REFRACTI, ior) == AI_SUCCESS && ior >= 1.0f && ior <= 10.0f)
                m.ior = ior;
            // glTF's metal/rough: a metal reflects (its base colour as specular), a rough
            // surface's highlight widens (Blinn-Phong exponent 2 / r^4 - 2).
            if (a.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS &&
                a.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS &&
                std::isfinite(metallic) && std::isfinite(roughness)) {
                metallic = std::clamp(metallic, 0.0f, 1.0f);
                roughness = std::clamp(roughness, 0.03f, 1.0f);
                m.specular = Rgb(0.04f) * (1.0f - metallic) + m.diffuse * metallic;
                m.diffuse *= 1.0f - metallic;
                m.ambient = m.diffuse;
                m.shininess = std::clamp(2.0f / std::pow(roughness, 4.0f) - 2.0f, 1.0f, 10000.0f);
                m.reflectivity = metallic * (1.0f - roughness);
            }
            // Emission (glTF's emissiveFactor, OBJ's Ke, Collada's <emission>), times glTF's
            // KHR_materials_emissive_strength where the file gives it.
            float emissiveStrength = 1.0f;
            if (a.Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS && finite(rgb(c))) {
                if (a.Get(AI_MATKEY_EMISSIVE_INTENSITY, emissiveStrength) != AI_SUCCESS ||
                    !std::isfinite(emissiveStrength) || emissiveStrength < 0.0f)
                    emissiveStrength = 1.0f;
                m.emission = glm::clamp(rgb(c) * emissiveStrength, Rgb(0.0f), Rgb(10.0f));
            }
            m.diffuse = glm::clamp(m.diffuse, Rgb(0.0f), Rgb(1.0f));
            m.ambient = glm::clamp(m.ambient, Rgb(0.0f), Rgb(1.0f));
            m.specular = glm::clamp(m.specular, Rgb(0.0f), Rgb(1.0f));
            uvMaps_.emplace_back();
            readTexture(scene, a, m);
            model_.materials.push_back(m);
            model_.fileMaterial.push_back(fromFile);
        }
        if (model_.materials.empty()) {
            uvMaps_.emplace_back();
            MaterialDesc m;
            m.name = stem() + "/default";
            model_.materials.push_back(m);
            model_.fileMaterial.push_back(false);
        }
    }

    // A material has one texture in paprsek, which multiplies its diffuse, ambient and emitted
    // colours: the base colour's; or, where there is none, the emissive map of a material that
    // emits (glTF's emissiveTexture: the labels of ClearCoatTest.gltf, on a black base). A
    // material with both keeps the base colour's map, and its emission is left out (the map
    // that masks it cannot be had).
    void readTexture(const aiScene& scene, const aiMaterial& a, MaterialDesc& m) {
        aiString file;
        if (!textures_) return;
        aiTextureType type = aiTextureType_BASE_COLOR;
        bool base = a.GetTexture(type, 0, &file) == AI_SUCCESS;
        if (!base) base = a.GetTexture(type = aiTextureType_DIFFUSE, 0, &file) == AI_SUCCESS;
        aiString emissive;
        const bool emits = m.emission != Rgb(0.0f) &&
                           a.GetTexture(aiTextureType_EMISSIVE, 0, &emissive) == AI_SUCCESS;
        if (base && emits) m.emission = Rgb(0.0f);
        if (!base && emits) {
            file = emissive;
            type = aiTextureType_EMISSIVE;
        }
        if (!base && !emits) return;
        readUvMap(a, type);
        TextureDesc t;
        t.kind = TextureKind::Image;
        t.loc = at_;
        t.name = m.name + "/texture";
        const std::string name = file.C_Str();
        // A texture that cannot be had is no reason to refuse the model its author saw: the
        // material is drawn untextured, and one warning says which texture and why.
        auto untextured = [&](const std::string& why) {
            model_.warnings.push_back("model " + path_ + ": material \"" + m.name + "\" drawn " +
                                      "untextured: its texture \"" + name + "\" " + why);
        };
        if (const aiTexture* embedded = scene.GetEmbeddedTexture(file.C_Str())) {
            try {
                if (embedded->mHeight == 0) {
                    t.image = std::make_shared<const Image>(decodeImageFloat(
                        reinterpret_cast<const std::uint8_t*>(embedded->pcData), embedded->mWidth,
                        path_ + " (embedded texture " + name + ")"));
                } else {
                    Image img(int(embedded->mWidth), int(embedded->mHeight));
                    for (std::size_t i = 0; i < img.pixels().size(); ++i) {
                        const aiTexel& x = embedded->pcData[i];
                        img.pixels()[i] = Rgb(x.r, x.g, x.b) / 255.0f;
                    }
                    t.image = std::make_shared<const Image>(std::move(img));
                }
            } catch (const Error& e) {
                untextured(std::string("(embedded) cannot be decoded: ") + e.what());
                return;
            }
        } else if (name.empty() || name[0] == '*') {
            untextured("names an embedded texture the file does not hold");
            return;
        } else {
            t.path = findModelTexture(std::filesystem::path(path_).parent_path(), name);
            if (t.path.empty()) {
                untextured("is not found beside the model");
                return;
            }
            // Its header read now, so that a format paprsek cannot decode (DDS, TIFF) is a
            // warning here rather than an error when the scene is built.
            if (lower(std::filesystem::path(t.path).extension().string()) != ".exr") {
                try {
                    checkImageHeader(t.path);
                } catch (const Error& e) {
                    std::string why = e.what();
                    if (why.rfind("image: ", 0) == 0) why = why.substr(7);
                    untextured("cannot be read: " + why);
                    return;
                }
            }
        }
        // A texture multiplies the diffuse colour in paprsek as in the formats paprsek reads.
        m.texture = t.name;
        m.textureLoc = at_;
        model_.textures.push_back(std::move(t));
    }

    // The texture's coordinate set, and glTF's KHR_texture_transform of it (offset, rotation
    // and scale, in glTF's own uv space, which is paprsek's), for the material being read.
    void readUvMap(const aiMaterial& a, aiTextureType type) {
        UvMap& map = uvMaps_.back();
        unsigned channel = 0;
        if (a.Get(AI_MATKEY_UVWSRC(type, 0), channel) == AI_SUCCESS &&
            channel < AI_MAX_NUMBER_OF_TEXTURECOORDS)
            map.channel = channel;
        const std::string e = extensionOf(path_);
        aiUVTransform t;
        if ((e != "gltf" && e != "glb") ||
            a.Get(_AI_MATKEY_UVTRANSFORM_BASE, type, 0, t) != AI_SUCCESS)
            return;
        // assimp's glTF reader turns the extension's values into its own convention (about the
        // texture's centre, v from the bottom), which they are turned back from. Its versions
        // differ: 5.2 (Debian 12's, the one tested) keeps the rotation's sign and writes
        // t.y = -(sy/2 (sin r + cos r - 1) + 1 - sy - offset.y); later ones negate the rotation
        // and drop the outer minus.
        const bool v52 = aiGetVersionMajor() == 5 && aiGetVersionMinor() <= 2;
        const float r = v52 ? t.mRotation : -t.mRotation, c = std::cos(r), s = std::sin(r);
        const float sx = t.mScaling.x, sy = t.mScaling.y;
        const float ox = t.mTranslation.x - 0.5f * sx * (1.0f - c + s);
        const float turned = 0.5f * sy * (s + c - 1.0f) + 1.0f - sy;
        const float oy = v52 ? t.mTranslation.y + turned : turned - t.mTranslation.y;
        if (!std::isfinite(r) || !std::isfinite(sx) || !std::isfinite(sy) || !std::isfinite(ox) ||
            !std::isfinite(oy))
            return;
        // uv' = T(offset) R(rotation) S(scale) uv: u' = c sx u + s sy v + offset.x, v' = -s sx u +
        // c sy v + offset.y in paprsek's uv space (v down). Checked against the Khronos test
        // model glTF2/textureTransform: every arrow points at its green mark.
        map.transformed = r != 0.0f || sx != 1.0f || sy != 1.0f || ox != 0.0f || oy != 0.0f;
        map.m = glm::mat3x2(c * sx, -s * sx, s * sy, c * sy, ox, oy);
    }

    void walk(const aiScene& scene, const aiNode& node, const Mat4& parent, int depth) {
        if (depth > 256) fail("the node hierarchy is deeper than 256");
        const Mat4 world = parent * matrix(node.mTransformation);
        const Mat3 normalMatrix = glm::transpose(glm::inverse(Mat3(world)));
        for (unsigned k = 0; k < node.mNumMeshes; ++k) {
            if (node.mMeshes[k] >= scene.mNumMeshes) fail("a node names a missing mesh");
            addMesh(*scene.mMeshes[node.mMeshes[k]], world, normalMatrix);
        }
        for (unsigned c = 0; c < node.mNumChildren; ++c)
            walk(scene, *node.mChildren[c], world, depth + 1);
    }

    void addMesh(const aiMesh& mesh, const Mat4& world, const Mat3& normalMatrix) {
        if (!(mesh.mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON))) {
            for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                if (mesh.mFaces[f].mNumIndices == 1) ++model_.points;
                if (mesh.mFaces[f].mNumIndices == 2) ++model_.lines;
            }
            return;
        }
        std::size_t material = mesh.mMaterialIndex < model_.materials.size()
                                   ? mesh.mMaterialIndex
                                   : model_.materials.size() - 1;
        if (used_[material] < 0) {
            used_[material] = int(model_.parts.size());
            model_.parts.push_back(ModelPart{MeshDesc{}, material});
        }
        MeshDesc& out = model_.parts[std::size_t(used_[material])].mesh;
        const std::uint32_t base = std::uint32_t(out.vertices.size());
        if (out.vertices.size() + mesh.mNumVertices > std::size_t(UINT32_MAX))
            fail("more than 4 billion vertices");
        // Normals and coordinates are kept only where every mesh of the part has them.
        const bool normals = mesh.HasNormals() && (base == 0 || !out.normals.empty());
        const UvMap& map = uvMaps_[material];
        const bool uvs = mesh.HasTextureCoords(map.channel) && (base == 0 || !out.uvs.empty());
        const bool colors = mesh.HasVertexColors(0) && (base == 0 || !out.colors.empty());
        if (!normals) out.normals.clear();
        if (!uvs) out.uvs.clear();
        if (!colors) out.colors.clear();
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const Vec3 p = Vec3(world * glm::vec4(vec(mesh.mVertices[v]), 1.0f));
            if (!finite(p)) {
                // Which one: its number in the file's mesh (from 1), and the numbers it holds.
                const aiVector3D& raw = mesh.mVertices[v];
                char at[160];
                std::snprintf(at, sizeof at, "vertex %u of mesh \"%.40s\" is (%g, %g, %g)", v + 1,
                              mesh.mName.C_Str(), double(raw.x), double(raw.y), double(raw.z));
                fail(std::string("a vertex is not finite: ") + at);
            }
            out.vertices.push_back(p);
            model_.bounds.extend(p);
            if (normals) out.normals.push_back(normalMatrix * vec(mesh.mNormals[v]));
            if (uvs) {
                const aiVector3D& t = mesh.mTextureCoords[map.channel][v];
                out.uvs.push_back(map.transformed ? map.m * glm::vec3(t.x, t.y, 1.0f)
                                                  : Vec2(t.x, t.y));
            }
            if (colors) {
                const aiColor4D& c = mesh.mColors[0][v];
                const Rgb rgb(c.r, c.g, c.b);
                out.colors.push_back(finite(rgb) ? glm::clamp(rgb, Rgb(0.0f), Rgb(1.0f))
                                                 : Rgb(1.0f));
            }
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices == 1) ++model_.points;
            if (face.mNumIndices == 2) ++model_.lines;
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k)
                if (face.mIndices[k] >= mesh.mNumVertices) fail("vertex index out of range");
            const Vec3& a = out.vertices[base + face.mIndices[0]];
            const Vec3 n = glm::cross(out.vertices[base + face.mIndices[1]] - a,
                                      out.vertices[base + face.mIndices[2]] - a);
            // Slivers of zero area can never be hit: dropped.
            if (!(glm::length(n) > 0.0f)) {
                droppedDegenerate_ = true;
                continue;
            }
            for (std::size_t k = 0; k < kViewCount; ++k)
                seen_[k] += std::abs(glm::dot(n, kViews[k]));
            if (++model_.triangles > kMaxTriangles) fail("more than 67 million triangles");
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }

    // The node a camera or a light hangs from: its world transform.
    bool nodeTransform(const aiScene& scene, const aiString& name, Mat4& out) const {
        std::function<bool(const aiNode&, const Mat4&)> find = [&](const aiNode& n,
                                                                   const Mat4& parent) {
            const Mat4 world = parent * matrix(n.mTransformation);
            if (n.mName == name) {
                out = world;
                return true;
            }
            for (unsigned c = 0; c < n.mNumChildren; ++c)
                if (find(*n.mChildren[c], world)) return true;
            return false;
        };
        return find(*scene.mRootNode, root_);
    }

    void readCameras(const aiScene& scene) {
        for (unsigned i = 0; i < scene.mNumCameras; ++i) {
            const aiCamera& c = *scene.mCameras[i];
            Mat4 world(1.0f);
            nodeTransform(scene, c.mName, world);
            // A glTF camera sits at its node's origin looking down its -z, +y up (assimp's
            // glTF reader also copies the node's translation into mPosition, so that is not
            // used); elsewhere assimp's position, look and up vectors are in the node's space.
            // paprsek's camera takes the vertical angle. assimp documents mHorizontalFOV as
            // half the horizontal angle, but its readers store other things: the glTF reader
            // glTF's vertical angle times the aspect ratio; the Collada reader the whole
            // horizontal angle (from xfov, or from yfov and the aspect ratio: duck.dae's yfov
            // 37.85 comes back as 54.4 degrees at aspect 1.5), and so do the FBX, 3DS, ASE and
            // OpenGEX readers, whose formats store the whole angle.
            const std::string e = extensionOf(path_);
            const bool gltf = e == "gltf" || e == "glb";
            const Vec3 local = gltf ? Vec3(0.0f) : vec(c.mPosition);
            const Vec3 look = gltf ? Vec3(0.0f, 0.0f, -1.0f) : vec(c.mLookAt);
            const Vec3 up = gltf ? Vec3(0.0f, 1.0f, 0.0f) : vec(c.mUp);
            CameraDesc d;
            d.position = Vec3(world * glm::vec4(local, 1.0f));
            const Vec3 forward = Mat3(world) * look;
            // The look-at point (what the viewer orbits about) as far along the view as the
            // model's centre, not a unit in front of the eye.
            // (A camera of no direction is left out below.)
            const Vec3 toCentre = model_.bounds.center() - d.position;
            const Vec3 dir = glm::length(forward) > 0.0f ? glm::normalize(forward) : forward;
            const float along = glm::dot(toCentre, dir);
            const float reach = along > 0.0f ? along : glm::length(toCentre);
            d.lookAt = d.position + (reach > 0.0f ? dir * reach : forward);
            d.up = Mat3(world) * up;
            const float aspect = c.mAspect > 0.0f ? c.mAspect : 4.0f / 3.0f;
            const float fovY = gltf ? c.mHorizontalFOV / (c.mAspect > 0.0f ? c.mAspect : 1.0f)
                                    : 2.0f * std::atan(std::tan(0.5f * c.mHorizontalFOV) / aspect);
            d.fovY = fovY * 180.0f / kPi;
            d.given = true;
            d.loc = at_;
            if (!finite(d.position) || !finite(forward) || !(glm::length(forward) > 0.0f) ||
                !(glm::length(glm::cross(forward, d.up)) > 0.0f) || !(d.fovY >= 1.0f) ||
                !(d.fovY < 179.0f))
                continue;  // a camera paprsek cannot use: framed instead (below a degree:
                           // assimp's defaults, converted from degrees once more, for a Collada
                           // camera that has no name)
            model_.cameras.push_back(d);
        }
    }

    void readLights(const aiScene& scene) {
        const float radius = std::max(0.5f * glm::length(model_.bounds.extent()), 1e-3f);
        for (unsigned i = 0; i < scene.mNumLights; ++i) {
            const aiLight& l = *scene.mLights[i];
            Mat4 world(1.0f);
            nodeTransform(scene, l.mName, world);
            LightDesc d;
            d.loc = at_;
            d.color = rgb(l.mColorDiffuse);
            const float peak = std::max({d.color.r, d.color.g, d.color.b});
            if (!(peak > 0.0f) || !std::isfinite(peak)) continue;
            if (l.mType == aiLightSource_DIRECTIONAL) {
                // A point far along the direction, back from the model.
                Vec3 dir = Mat3(world) * vec(l.mDirection);
                if (!(glm::length(dir) > 0.0f)) continue;
                d.position = model_.bounds.center() - glm::normalize(dir) * (100.0f * radius);
            } else if (l.mType == aiLightSource_POINT || l.mType == aiLightSource_SPOT) {
                d.position = Vec3(world * glm::vec4(vec(l.mPosition), 1.0f));
            } else {
                continue;  // ambient and area lights: paprsek's ambient term stands for them
            }
            if (finite(d.position)) model_.lights.push_back(d);
        }
        // Photometric intensities (glTF's candela) are far above paprsek's 0..1 scale: all the
        // lights are scaled by one factor that brings the brightest channel of any to 1.
        float peak = 0.0f;
        for (const LightDesc& l : model_.lights)
            peak = std::max({peak, l.color.r, l.color.g, l.color.b});
        if (peak > 1.0f)
            for (LightDesc& l : model_.lights) l.color /= peak;
    }

    std::string path_;
    SourceLoc at_;
    std::string what_;
    bool textures_ = true;
    bool utf16_ = false;  // the file is UTF-16 text
    Mat4 root_{1.0f};     // above the file's root node: the up axis
    ImportedModel model_;
    std::vector<int> used_;  // per material: its part, or -1
    struct UvMap {
        unsigned channel = 0;      // the mesh's texture coordinate set
        bool transformed = false;  // by m (KHR_texture_transform)
        glm::mat3x2 m{1.0f};
    };
    std::vector<UvMap> uvMaps_;              // per material
    std::array<double, kViewCount> seen_{};  // per view: twice the area it sees
    bool droppedDegenerate_ = false;
};

}  // namespace

ImportedModel importModel(const std::string& path, const SourceLoc& at,
                          const ModelOptions& options) {
    return Reader(path, at, options).read();
}

}  // namespace paprsek
