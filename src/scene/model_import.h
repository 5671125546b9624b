// Model files through one import library (assimp, docs/architecture.md "Model files"): a mesh
// object's "file" of any format paprsek reads, and a model file given as the whole scene. A file
// becomes one mesh part per material it uses (its node transforms baked in), each with the
// file's material mapped to paprsek's Phong material (docs/scene-format.md, "Model files").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace paprsek {

// Whether a path names a model file by its extension (case-insensitive): what `render FILE`
// reads as a model rather than as a JSON scene.
bool isModelFile(const std::string& path);
// The extensions paprsek reads models from, for help and errors ("obj, gltf, glb, ...").
const std::string& modelExtensions();

// How a model file is read. Z-up files (CAD exports, many STL and PLY files) stand up when
// turned by -90 degrees about x: (x, y, z) becomes (x, z, -y).
struct ModelOptions {
    bool zUp = false;
};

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
    std::size_t points = 0, lines = 0;    // primitives skipped (paprsek renders faces)
    std::size_t triangles = 0;
    Aabb bounds;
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
