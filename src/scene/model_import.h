// Model files through one import library (assimp, docs/architecture.md "Model files"): a mesh
// object's "file" of any format paprsek reads, and a model file given as the whole scene. A file
// becomes one mesh part per material it uses (its node transforms baked in), each with the
// file's material mapped to paprsek's Phong material (docs/scene-format.md, "Model files").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace paprsek {

// Whether a path names a model file by its extension (case-insensitive): what `render FILE`
// reads as a model rather than as a JSON scene.
bool isModelFile(const std::string& path);
// The extensions paprsek reads models from, for help and errors: the common ones by name, then
// how many other formats assimp reads.
const std::string& modelExtensions();
// Every extension paprsek reads models from: each one an assimp reader claims, lower case,
// without the dot ("3mf", "blend", "mesh.xml").
const std::vector<std::string>& allModelExtensions();

// How a model file is read. Z-up files (CAD exports, many STL and PLY files) stand up when
// turned by -90 degrees about x: (x, y, z) becomes (x, z, -y).
struct ModelOptions {
    bool zUp = false;
    bool textures = true;  // false (--no-textures): no texture is looked for or read
};

// Where a texture that a model file names is, as other tools find it: the name as written, a
// backslash read as a separator; then its bare file name beside the model and in the model
// folder's immediate subfolders; then the written path's tail under the folders up to three
// levels above the model's; then the bare name ignoring case. Empty when it is nowhere.
std::string findModelTexture(const std::filesystem::path& modelDir, const std::string& written);

struct ModelPart {
    MeshDesc mesh;         // inline triangles
    std::size_t material;  // into ImportedModel::materials
};

struct ImportedModel {
    std::vector<ModelPart> parts;         // one per material used, in the file's order
    std::vector<MaterialDesc> materials;  // named "<file stem>/<material>"; texture names set
    std::vector<TextureDesc> textures;    // the materials' textures
    std::vector<bool> fileMaterial;       // per material: from the file (not the default one)
    std::vector<CameraDesc> cameras;      // the file's cameras, in world space
    std::vector<LightDesc> lights;        // the file's lights as point lights
    std::vector<std::string> warnings;    // textures that could not be had (drawn untextured)
    std::size_t points = 0, lines = 0;    // primitives skipped (paprsek renders faces)
    std::size_t triangles = 0;
    Aabb bounds;
    Vec3 viewFrom{0.0f, 0.0f, 1.0f};  // the side to frame it from without a camera (unit)
};

// Reads a model file. Every failure is one line, SceneError(at, "cannot read <what> file PATH:
// <reason>"), where <what> is "OBJ" for .obj and "model" otherwise; a file that is no model at all
// names the type its bytes show (a PNG image, UTF-16 text, ...).
ImportedModel importModel(const std::string& path, const SourceLoc& at,
                          const ModelOptions& options = {});

// Replaces every mesh object of `desc` that names a file with the file's parts (called by the
// scene loader): a top-level object without a material becomes one object per part, each with
// the file's material; one that names a material, and every CSG child, becomes one mesh of all
// the parts. An object's "up": "z" reads its file Z-up. The notes (skipped points and lines) go
// to desc.notes.
void importModelObjects(SceneDesc& desc);

// A scene of one model file: its parts, its first camera (or none: framed from the bounds), its
// lights (or two lights placed from the bounds: a key light above, left and in front, and a
// dimmer fill light from the right).
SceneDesc modelSceneDesc(const std::string& path, const ModelOptions& options = {});

}  // namespace paprsek
