// Model files in scenes: a model given as the scene (modelSceneDesc), and the mesh objects of a
// scene file that name one (importModelObjects), their parts, materials and textures merged
// into the scene.
#include "scene/model_import.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/clock.h"
#include "scene/model_files.h"

namespace paprsek {

namespace {

// A model file read, its time added to the scene's.
ImportedModel timedImport(const std::string& path, const SourceLoc& at, SceneDesc& desc,
                          const ModelOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    ImportedModel m = importModel(path, at, options);
    desc.importMs += msSince(start);
    return m;
}

// All parts as one mesh (for an object that names its material, and for CSG children).
MeshDesc mergedParts(ImportedModel& model) {
    MeshDesc out = std::move(model.parts.front().mesh);
    for (std::size_t i = 1; i < model.parts.size(); ++i) {
        MeshDesc& p = model.parts[i].mesh;
        const std::uint32_t base = std::uint32_t(out.vertices.size());
        const bool normals = !out.normals.empty() && !p.normals.empty();
        const bool uvs = !out.uvs.empty() && !p.uvs.empty();
        out.vertices.insert(out.vertices.end(), p.vertices.begin(), p.vertices.end());
        if (normals)
            out.normals.insert(out.normals.end(), p.normals.begin(), p.normals.end());
        else
            out.normals.clear();
        if (uvs)
            out.uvs.insert(out.uvs.end(), p.uvs.begin(), p.uvs.end());
        else
            out.uvs.clear();
        if (!out.colors.empty() && !p.colors.empty())
            out.colors.insert(out.colors.end(), p.colors.begin(), p.colors.end());
        else
            out.colors.clear();
        for (std::uint32_t k : p.indices) out.indices.push_back(base + k);
    }
    return out;
}

std::string skippedNote(const std::string& path, const ImportedModel& m) {
    if (m.points + m.lines == 0) return "";
    return "model " + path + ": " + pointsAndLines(m) + " skipped (paprsek renders faces only)";
}

// The model's notes and warnings, handed to the scene.
void report(const std::string& path, ImportedModel& m, SceneDesc& desc) {
    if (const std::string note = skippedNote(path, m); !note.empty()) desc.notes.push_back(note);
    for (std::string& w : m.warnings) desc.warnings.push_back(std::move(w));
    m.warnings.clear();
}

// Adds the model's materials and textures to the scene under unique names.
void addMaterials(SceneDesc& desc, ImportedModel& model) {
    auto unique = [](const auto& list, std::string name) {
        auto taken = [&](const std::string& n) {
            return std::any_of(list.begin(), list.end(),
                               [&](const auto& x) { return x.name == n; });
        };
        if (!taken(name)) return name;
        for (int k = 2;; ++k)
            if (!taken(name + " " + std::to_string(k))) return name + " " + std::to_string(k);
    };
    for (TextureDesc& t : model.textures) {
        const std::string was = t.name;
        t.name = unique(desc.textures, t.name);
        for (MaterialDesc& m : model.materials)
            if (m.texture == was) m.texture = t.name;
        desc.textures.push_back(t);
    }
    for (MaterialDesc& m : model.materials) {
        m.name = unique(desc.materials, m.name);
        desc.materials.push_back(m);
    }
}

void mergeInto(ObjectDesc& o, const std::string& path, SceneDesc& desc) {
    ImportedModel model = timedImport(path, o.mesh->fileLoc, desc, ModelOptions{o.mesh->zUp});
    report(path, model, desc);
    o.mesh = mergedParts(model);
}

void importChildren(ObjectDesc& o, SceneDesc& desc) {
    for (ObjectDesc& c : o.children) {
        if (const std::string* file = c.modelFile()) mergeInto(c, *file, desc);
        importChildren(c, desc);
    }
}

// A top-level mesh object without a material: one object per part of the file, each with the
// file's material (paprsek's default where the file has none).
void expandObject(const ObjectDesc& o, ImportedModel model, SceneDesc& desc,
                  std::vector<ObjectDesc>& out) {
    const std::string path = o.mesh->file;
    report(path, model, desc);
    addMaterials(desc, model);
    for (std::size_t i = 0; i < model.parts.size(); ++i) {
        ObjectDesc part = o;
        part.mesh = std::move(model.parts[i].mesh);
        if (o.mesh->shift != glm::dvec3(0.0))  // the scene's origin (SceneDesc::origin)
            for (Vec3& v : part.mesh.make().vertices)
                v = narrowToFloat(glm::dvec3(v) - o.mesh->shift);
        const std::size_t m = model.parts[i].material;
        if (model.fileMaterial[m]) part.material = model.materials[m].name;
        if (model.parts.size() > 1)
            part.name = (o.name.empty() ? std::filesystem::path(path).stem().string() : o.name) +
                        "/" + std::to_string(i + 1);
        out.push_back(std::move(part));
    }
}

// Whether any of `b` can lie in the camera's view: its bounding sphere against the cone around
// the view that holds the image's corners at the widest aspect ratio paprsek renders for a
// model (16:9), so that a camera that frames some of the model is never replaced.
bool seesBounds(const CameraDesc& c, const Aabb& b) {
    const Vec3 toCentre = b.center() - c.position;
    const float distance = glm::length(toCentre);
    const float radius = 0.5f * glm::length(b.extent());
    if (!(distance > radius)) return true;  // the eye is inside the box's sphere
    const Vec3 forward = glm::normalize(c.lookAt - c.position);
    const float off = std::acos(std::clamp(glm::dot(forward, toCentre) / distance, -1.0f, 1.0f));
    const float aspect = std::max(float(c.width) / float(c.height), 16.0f / 9.0f);
    const float corner =
        std::atan(std::tan(0.5f * c.fovY * kPi / 180.0f) * std::sqrt(1.0f + aspect * aspect));
    return off - std::asin(radius / distance) < corner;
}

}  // namespace

void importModelObjects(SceneDesc& desc) {
    bool any = false;
    for (const ObjectDesc& o : desc.objects)
        if (o.mesh || !o.children.empty()) any = true;  // a mesh or a CSG node
    if (!any) return;  // a million spheres: nothing to look at twice
    std::vector<ObjectDesc> objects;
    objects.reserve(desc.objects.size());
    for (ObjectDesc& o : desc.objects) {
        importChildren(o, desc);
        if (!o.modelFile()) {
            objects.push_back(std::move(o));
            continue;
        }
        const std::string path = o.mesh->file;
        if (!o.material.empty()) {
            mergeInto(o, path, desc);
            objects.push_back(std::move(o));
            continue;
        }
        expandObject(o, timedImport(path, o.mesh->fileLoc, desc, ModelOptions{o.mesh->zUp}), desc,
                     objects);
    }
    desc.objects = std::move(objects);
}

SceneDesc modelSceneDesc(const std::string& path, const ModelOptions& options) {
    SceneDesc desc;
    desc.file = path;
    desc.loc = SourceLoc(path, 0, 0);
    desc.lightsLoc = desc.objectsLoc = desc.loc;
    desc.background = Rgb(0.1f, 0.12f, 0.18f);
    desc.ambient = Rgb(0.15f);
    desc.maxDepth = 5;
    ObjectDesc o;
    o.type = ShapeKind::Mesh;
    o.loc = desc.loc;
    o.name = std::filesystem::path(path).stem().string();
    MeshDesc& m = o.mesh.make();
    m.file = path;
    m.fileLoc = desc.loc;
    // One read of the file gives the parts, the cameras and the lights.
    ImportedModel model = timedImport(path, desc.loc, desc, options);
    // The file's first camera, unless it sees none of the model (an animated camera read at
    // its first key, looking away): then the model is framed, and a warning says so.
    if (!model.cameras.empty()) {
        if (seesBounds(model.cameras.front(), model.bounds))
            desc.camera = model.cameras.front();
        else
            desc.warnings.push_back("model " + path +
                                    ": the file's camera sees none of the model; framed from "
                                    "its bounds instead (--camera gives another)");
    }
    desc.camera.frameFrom = model.viewFrom;
    desc.lights = model.lights;
    if (desc.lights.empty()) {
        const Vec3 c = model.bounds.center();
        const float r = std::max(0.5f * glm::length(model.bounds.extent()), 1e-3f);
        // Placed about the view (the file's camera, or the side it is framed from), so that
        // the side the camera sees is the lit one: the key above, left and in front of the
        // model as the camera sees it, the fill from its right.
        Vec3 back = desc.camera.given ? desc.camera.position - desc.camera.lookAt : model.viewFrom;
        back = glm::length(back) > 0.0f ? glm::normalize(back) : Vec3(0.0f, 0.0f, 1.0f);
        const Vec3 worldUp =
            std::abs(back.y) > 0.999f ? Vec3(0.0f, 0.0f, -1.0f) : Vec3(0.0f, 1.0f, 0.0f);
        const Vec3 right = glm::normalize(glm::cross(-back, worldUp));
        const Vec3 up = glm::cross(right, -back);
        LightDesc key, fill;
        key.position = c + r * (-1.5f * right + 2.5f * up + 4.0f * back);
        fill.position = c + r * (2.5f * right + 0.5f * up + 3.0f * back);
        key.intensity = 0.8f;  // together at most 1.1 of the diffuse colour: nothing clips
        fill.intensity = 0.3f;
        key.loc = fill.loc = desc.loc;
        desc.lights = {key, fill};
    }
    expandObject(o, std::move(model), desc, desc.objects);
    return desc;
}

}  // namespace paprsek
