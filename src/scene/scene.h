// Scene: the render-ready, immutable scene built from a SceneDesc in one step (buildScene):
// materials and textures resolved to indices, textures and OBJ files loaded, transforms folded
// into world-space shapes where that is exact, a BVH over the bounded objects, planes beside it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/object_id.h"
#include "geometry/bvh.h"
#include "scene/camera.h"
#include "scene/scene_desc.h"
#include "scene/texture.h"

namespace paprsek {

struct Material {
    Rgb ambient{0.8f};
    Rgb diffuse{0.8f};
    Rgb specular{0.0f};
    Rgb emission{0.0f};  // unlit light of its own: colour += emission x texture
    float shininess = 32.0f;
    float reflectivity = 0.0f;
    float transparency = 0.0f;
    float ior = 1.5f;
    int texture = -1;  // index into Scene::textures, -1: none
};

// A material's light that no shadow takes: the scene's ambient light times its ambient colour,
// plus its own emission (0 for most: the sum is then the product's bits). Both are multiplied by
// the texture, so that an emissive texture (glTF's labels) shows where it is drawn.
inline Rgb unlitTerm(const Rgb& sceneAmbient, const Material& m) {
    return sceneAmbient * m.ambient + m.emission;
}

struct Light {
    Vec3 position{0.0f};
    Rgb color{1.0f};  // colour times intensity
};

// An object as the tracer sees it; its name and file location stay in the SceneDesc, at the same
// index.
struct SceneObject {
    Primitive prim;
    ObjectId id = kNoObject;
};

struct Scene {
    std::string file;
    glm::dvec3 origin{0.0};  // SceneDesc::origin: positions here are the file's less it
    CameraDesc cameraDesc;
    Rgb background{0.0f};
    Rgb ambient{0.1f};
    int maxDepth = 5;
    std::vector<Light> lights;
    std::vector<Texture> textures;
    std::vector<Material> materials;     // [0] is the default material
    std::vector<SceneObject> objects;    // objects[i].id == objectIdFromIndex(i)
    std::vector<std::uint32_t> bounded;  // object indices under the BVH
    std::vector<std::uint32_t> planes;   // unbounded object indices, tested beside it
    Bvh bvh;                             // over bounded: leaf index k means objects[bounded[k]]
    Aabb bounds;                         // of the bounded objects
    float scale = 1.0f;                  // size of the scene, for ray offsets
    double bvhMs = 0.0;                  // how long the BVH took to build (or refit), for reports
    double meshBvhMs = 0.0;              // the meshes' own BVHs, built with their objects

    Camera camera(int width, int height) const {
        return Camera::fromDesc(cameraDesc, width, height);
    }
    Camera camera() const { return camera(cameraDesc.width, cameraDesc.height); }
    // The plane an entry of `planes` names (every unbounded object is a world-space plane).
    const Plane& plane(std::uint32_t object) const {
        return *worldForm(objects[object].prim).plane;
    }
};

// Throws SceneError (with the file location) when a texture or OBJ file cannot be read.
Scene buildScene(const SceneDesc& desc);

// A camera that frames `bounds` (a scene without a camera of its own, and --camera auto): the
// whole box in view from the side c.frameFrom names (a scene file's front and a little above,
// a model's three-quarter view), at c's field of view and image size.
void frameCamera(CameraDesc& c, const Aabb& bounds);
// (Re)builds what depends on the objects' places: the bounded and plane lists, the BVH, the
// bounds and the scale. Call after moving objects.
void buildAcceleration(Scene& scene);
// The same after objects moved but none appeared, vanished or became empty: the BVH is refitted
// (O(n), the tree kept) rather than rebuilt; otherwise rebuilt. docs/performance.md measures the
// two for the viewer's animation.
void refitAcceleration(Scene& scene);
// Refuses a scene that would render nothing meaningful (SceneError at the place to fix): no
// objects, no lights, or the camera inside a solid object (sphere, box or CSG; open meshes have no
// inside).
void checkRenderable(const SceneDesc& desc, const Scene& scene);
// buildScene, then checkRenderable: what the commands render. The second form empties
// desc.objects once they are built (before the BVH), for a smaller peak in memory.
Scene buildRenderableScene(const SceneDesc& desc);
Scene buildRenderableScene(SceneDesc&& desc);
// Loads, builds and checks a scene file.
std::shared_ptr<const Scene> loadScene(const std::string& path);

}  // namespace paprsek
