// SceneDesc: the plain, parsed description of a scene, exactly as the file says it, with the file
// location of every part. The render-ready Scene is built from it in one step (scene.h); the
// viewer and tests can hold a SceneDesc without loading a texture or building a BVH.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rgb.h"
#include "geometry/shapes.h"

namespace paprsek {

class Image;

struct CameraDesc {
    Vec3 position{0.0f, 1.0f, -6.0f};
    Vec3 lookAt{0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fovY = 45.0f;  // vertical field of view, degrees
    int width = 640;
    int height = 480;
    bool given = false;  // the file has a camera; without one the scene is framed from its bounds
    // Without a camera: the side it frames the scene from (a scene file's front is -z, a model
    // file's +z, as glTF and most exporters face a model).
    Vec3 frameFrom{0.0f, 1.0f, -6.0f};
    SourceLoc loc;
};

struct LightDesc {
    Vec3 position{0.0f};
    Rgb color{1.0f};
    float intensity = 1.0f;
    SourceLoc loc;
};

enum class TextureKind { Image, Checker, Marble, Wood };

struct TextureDesc {
    std::string name;
    TextureKind kind = TextureKind::Checker;
    std::string path;    // image: resolved against the scene file's folder
    bool clamp = false;  // image: clamp instead of repeat
    // image: already decoded (a model file's embedded texture); then `path` is unused
    std::shared_ptr<const Image> image;
    Rgb colorA{1.0f}, colorB{0.0f};
    float scale = 1.0f;  // checker: squares per uv unit; marble, wood: pattern frequency
    SourceLoc loc;
};

struct MaterialDesc {
    std::string name;
    Rgb diffuse{0.8f};
    Rgb ambient{0.8f};
    bool ambientGiven = false;
    Rgb specular{0.0f};
    Rgb emission{0.0f};  // light of its own, times the texture; added as the ambient term is
    float shininess = 32.0f;
    float reflectivity = 0.0f;
    float transparency = 0.0f;
    float ior = 1.5f;
    std::string texture;  // empty: none
    SourceLoc loc;
    SourceLoc textureLoc;
};

struct TransformDesc {
    Vec3 translate{0.0f};
    Vec3 rotate{0.0f};  // Euler angles in degrees, applied X, Y, Z
    Vec3 scale{1.0f};
    bool pivotGiven = false;
    Vec3 pivot{0.0f};  // rotation and scale happen about it
    // worldFromObject = T * P * R * S * P^-1, where P moves to the pivot: the given one, else
    // defaultPivot (a sphere's or box's centre, the origin for the others).
    Transform toTransform(const Vec3& defaultPivot) const {
        Vec3 p = pivotGiven ? pivot : defaultPivot;
        return Transform::translate(translate + p) * Transform::rotateXyz(rotate) *
               Transform::scale(scale) * Transform::translate(-p);
    }
};

// A part that most objects lack, held behind a pointer so that it costs 8 bytes where it is
// absent (a scene of a million spheres has no meshes and few transforms); copies copy the part.
template <class T>
class Part {
  public:
    Part() = default;
    Part(const Part& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
    Part(Part&&) noexcept = default;
    Part& operator=(const Part& o) {
        if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
        return *this;
    }
    Part& operator=(Part&&) noexcept = default;
    Part& operator=(T value) {
        p_ = std::make_unique<T>(std::move(value));
        return *this;
    }
    explicit operator bool() const { return p_ != nullptr; }
    // The part, made empty (default values) the first time it is asked for.
    T& make() {
        if (!p_) p_ = std::make_unique<T>();
        return *p_;
    }
    // The part, or the defaults where it is absent.
    const T& operator*() const { return p_ ? *p_ : defaults(); }
    const T* operator->() const { return &**this; }

  private:
    static const T& defaults() {
        static const T d{};
        return d;
    }
    std::unique_ptr<T> p_;
};

// A mesh object's triangles: inline data, or a model file (read by the scene loader into parts of
// inline data, scene/model_import.h).
struct MeshDesc {
    std::string file;
    bool zUp = false;  // the file is Z-up ("up": "z")
    SourceLoc fileLoc;
    std::vector<Vec3> vertices;
    std::vector<Vec3> normals;
    std::vector<Vec2> uvs;
    std::vector<Rgb> colors;  // per vertex, in [0, 1]; multiply the material's colour
    std::vector<std::uint32_t> indices;
    // A model file's vertices are taken less this, once read (readObject's shift).
    glm::dvec3 shift{0.0};
};

struct ObjectDesc {
    ShapeKind type = ShapeKind::Sphere;
    CsgOp op = CsgOp::Union;  // csg: children combined left to right
    std::string name;
    std::string material;  // empty: the parent's (CSG) or the default material
    SourceLoc materialLoc;
    Part<TransformDesc> transform;  // absent: the identity
    // sphere
    Vec3 center{0.0f};
    float radius = 1.0f;
    // plane: dot(normal, p) = offset
    Vec3 normal{0.0f, 1.0f, 0.0f};
    float offset = 0.0f;
    float uvScale = 1.0f;
    // box
    Vec3 lo{-0.5f}, hi{0.5f};
    Part<MeshDesc> mesh;
    std::vector<ObjectDesc> children;  // csg
    SourceLoc loc;
    // The model file a mesh object names (nullptr: none, or not a mesh).
    const std::string* modelFile() const {
        return mesh && !mesh->file.empty() ? &mesh->file : nullptr;
    }
};

struct SceneDesc {
    std::string file;  // where it came from ("<built-in>" for the default scene)
    // Where the scene's (0, 0, 0) lies in the file's coordinates: every position in the scene
    // (and in Scene) is the file's less it, subtracted in double as the file is read, so that a
    // scene placed far from the origin keeps float's precision (docs/architecture.md, "Far from
    // the origin"). 0 for a scene whose camera is near the origin, and for model files.
    glm::dvec3 origin{0.0};
    CameraDesc camera;
    Rgb background{0.0f};
    Rgb ambient{0.1f};
    int maxDepth = 5;  // reflection/refraction depth
    std::vector<LightDesc> lights;
    std::vector<TextureDesc> textures;
    std::vector<MaterialDesc> materials;
    std::vector<ObjectDesc> objects;
    SourceLoc loc;         // the scene as a whole (its opening brace)
    SourceLoc lightsLoc;   // the "lights" array, or the scene's loc where there is none
    SourceLoc objectsLoc;  // the "objects" array
    // What the loader skipped and the user should hear of (a model file's points and lines).
    std::vector<std::string> notes;
    // What the loader worked around and the user should fix (a model's texture not found).
    std::vector<std::string> warnings;
    double importMs = 0.0;  // spent reading model files (scene/model_import.h)
};

}  // namespace paprsek
