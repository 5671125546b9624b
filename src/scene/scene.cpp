#include "scene/scene.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <unordered_map>

#include "core/clock.h"
#include "core/memory.h"
#include "geometry/mesh.h"
#include "scene/scene_loader.h"

namespace paprsek {

Camera Camera::fromDesc(const CameraDesc& d, int width, int height) {
    Camera c;
    c.position = d.position;
    c.forward = glm::normalize(d.lookAt - d.position);
    c.right = glm::normalize(glm::cross(c.forward, d.up));
    c.up = glm::cross(c.right, c.forward);
    c.tanHalfFovY = std::tan(0.5f * d.fovY * kPi / 180.0f);
    c.width = width;
    c.height = height;
    return c;
}

namespace {

class Builder {
  public:
    explicit Builder(const SceneDesc& desc) : desc_(desc) {}

    Scene build() {
        Scene s;
        s.file = desc_.file;
        s.origin = desc_.origin;
        s.cameraDesc = desc_.camera;
        s.background = desc_.background;
        s.ambient = desc_.ambient;
        s.maxDepth = desc_.maxDepth;
        for (const LightDesc& l : desc_.lights)
            s.lights.push_back({l.position, l.color * l.intensity});
        for (const TextureDesc& t : desc_.textures) s.textures.push_back(loadTexture(t));
        s.materials.push_back(Material{});
        for (const MaterialDesc& m : desc_.materials) {
            Material mat;
            mat.diffuse = m.diffuse;
            mat.ambient = m.ambient;
            mat.specular = m.specular;
            mat.shininess = m.shininess;
            mat.emission = m.emission;
            mat.reflectivity = m.reflectivity;
            mat.transparency = m.transparency;
            mat.ior = m.ior;
            for (size_t i = 0; i < desc_.textures.size(); ++i)
                if (desc_.textures[i].name == m.texture) mat.texture = int(i);
            s.materials.push_back(mat);
        }
        // Each name's first material, found by hashing (a million objects name one each).
        for (size_t i = 0; i < desc_.materials.size(); ++i)
            materialIndices_.emplace(desc_.materials[i].name, std::uint32_t(i + 1));
        s.objects.reserve(desc_.objects.size());
        adviseHugePages(s.objects);
        const Prefault prefault(s.objects.data(), s.objects.capacity() * sizeof(SceneObject));
        for (size_t i = 0; i < desc_.objects.size(); ++i) {
            SceneObject o;
            o.prim = makePrimitive(desc_.objects[i], Transform(), 0);
            o.id = objectIdFromIndex(std::uint32_t(i));
            s.objects.push_back(std::move(o));
        }
        return s;
    }

  private:
    std::unordered_map<std::string_view, std::uint32_t> materialIndices_;

    Texture loadTexture(const TextureDesc& t) {
        if (t.kind != TextureKind::Image) return Texture::procedural(t);
        if (t.image) return Texture::bitmap(*t.image, t.clamp);
        try {
            return Texture::bitmap(readImageFloat(t.path), t.clamp);
        } catch (const Error& e) {
            std::string why = e.what();
            if (why.rfind("image: ", 0) == 0) why = why.substr(7);
            throw SceneError(t.loc, "cannot read texture " + why);
        }
    }

    std::uint32_t materialIndex(const std::string& name, std::uint32_t inherited) const {
        if (name.empty()) return inherited;
        // (Never missing: the loader checked the names.)
        const auto found = materialIndices_.find(name);
        return found != materialIndices_.end() ? found->second : 0;
    }

    Primitive makePrimitive(const ObjectDesc& d, const Transform& parent, std::uint32_t material) {
        Primitive p;
        p.material = materialIndex(d.material, material);
        // Without a transform of its own an object is where its parent puts it: the product
        // with the identity is the parent itself, bit for bit, without its four matrices. A
        // sphere or box turns about its centre unless the file names a pivot.
        auto world = [&](const Vec3& pivot) {
            return d.transform ? parent * d.transform->toTransform(pivot) : parent;
        };
        // A sphere, plane or box of the file's object space, placed by its kind (placeShape).
        auto place = [&](const auto& objectSpace, const Vec3& pivot) {
            std::decay_t<decltype(objectSpace)> placed;
            placeShape(objectSpace, world(pivot), placed, p.worldFromObject);
            p.shape = std::move(placed);
        };
        switch (d.type) {
            case ShapeKind::Sphere:
                place(Sphere{d.center, d.radius}, d.center);
                break;
            case ShapeKind::Plane: {
                Plane pl;
                pl.normal = d.normal;
                pl.offset = d.offset;
                pl.uvScale = d.uvScale;
                place(pl, Vec3(0.0f));
                break;
            }
            case ShapeKind::Box:
                place(Box{d.lo, d.hi}, 0.5f * (d.lo + d.hi));
                break;
            case ShapeKind::Mesh:
                p.shape = Mesh{makeMesh(*d.mesh, world(Vec3(0.0f)))};
                break;
            case ShapeKind::Csg: {
                const Transform w = world(Vec3(0.0f));
                auto child = [&](size_t i) {
                    return std::make_shared<const Primitive>(
                        makePrimitive(d.children[i], w, p.material));
                };
                Csg node{d.op, child(0), child(1)};
                for (size_t i = 2; i < d.children.size(); ++i) {
                    Primitive folded;
                    folded.shape = node;
                    folded.material = p.material;
                    folded.bounds = shapeBounds(folded.shape, Transform());
                    node =
                        Csg{d.op, std::make_shared<const Primitive>(std::move(folded)), child(i)};
                }
                p.shape = node;
                break;
            }
        }
        p.bounds = shapeBounds(p.shape, p.worldFromObject);
        return p;
    }

    std::shared_ptr<const MeshData> makeMesh(const MeshDesc& d, const Transform& world) {
        auto m = std::make_shared<MeshData>();
        // A model file's parts are inline data by now (the loader read it: model_import.h).
        m->positions = d.vertices;
        m->normals = d.normals;
        m->uvs = d.uvs;
        m->colors = d.colors;
        m->indices = d.indices;
        for (Vec3& v : m->positions) v = world.pointToWorld(v);
        for (Vec3& n : m->normals) n = world.normalToWorld(n);
        orientToNormals(*m);
        const auto start = std::chrono::steady_clock::now();
        m->finalize();
        meshBvhMs_ += msSince(start);
        return m;
    }

    const SceneDesc& desc_;

  public:
    double meshBvhMs_ = 0.0;
};

}  // namespace

namespace {

// The bounded and plane lists, the bounds and the scale; returns the bounded objects' boxes, for
// the BVH.
std::vector<Aabb> placeObjects(Scene& s) {
    s.bounded.clear();
    s.planes.clear();
    s.bounds = Aabb{};
    std::vector<Aabb> boxes;
    boxes.reserve(s.objects.size());
    adviseHugePages(boxes);
    s.bounded.reserve(s.objects.size());
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const Primitive& p = s.objects[i].prim;
        if (p.bounded()) {
            // An empty solid (e.g. a CSG intersection of disjoint parts) is never tested.
            if (!p.bounds.empty()) {
                s.bounded.push_back(std::uint32_t(i));
                boxes.push_back(p.bounds);
                s.bounds.extend(p.bounds);
            }
        } else {
            s.planes.push_back(std::uint32_t(i));
        }
    }
    s.scale = s.bounds.empty() ? std::max(1.0f, glm::length(s.cameraDesc.position))
                               : std::max(maxAbs(s.bounds.lo), maxAbs(s.bounds.hi));
    s.scale = std::max(s.scale, 1e-6f);
    return boxes;
}

// The BVH over the boxes, timed.
void buildBvh(Scene& s, const std::vector<Aabb>& boxes) {
    const auto start = std::chrono::steady_clock::now();
    s.bvh = Bvh(boxes);
    s.bvhMs = msSince(start);
}

}  // namespace

void buildAcceleration(Scene& s) {
    buildBvh(s, placeObjects(s));
}

void refitAcceleration(Scene& s) {
    const std::vector<std::uint32_t> before = s.bounded;
    const std::vector<Aabb> boxes = placeObjects(s);
    const auto start = std::chrono::steady_clock::now();
    if (s.bounded != before || !s.bvh.refit(boxes)) {
        buildBvh(s, boxes);
        return;
    }
    s.bvhMs = msSince(start);
}

void frameCamera(CameraDesc& c, const Aabb& bounds) {
    // The box's eight corners fitted in the view (with a 5% margin), not its bounding sphere:
    // a long or flat model fills the frame as far as its silhouette allows.
    const Vec3 centre = bounds.center();
    const Vec3 from = glm::normalize(c.frameFrom);
    // Straight down (a model framed from above): the image's up is the model's back.
    const Vec3 up = std::abs(from.y) > 0.999f ? Vec3(0.0f, 0.0f, -1.0f) : Vec3(0.0f, 1.0f, 0.0f);
    const Vec3 forward = -from;
    const Vec3 right = glm::normalize(glm::cross(forward, up));
    const Vec3 trueUp = glm::cross(right, forward);
    const float tanY = std::tan(0.5f * c.fovY * kPi / 180.0f) / 1.05f;
    const float tanX = tanY * float(c.width) / float(c.height);
    const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
    float distance = 0.0f;
    for (int k = 0; k < 8; ++k) {
        const Vec3 corner((k & 1) ? bounds.hi.x : bounds.lo.x, (k & 2) ? bounds.hi.y : bounds.lo.y,
                          (k & 4) ? bounds.hi.z : bounds.lo.z);
        const Vec3 q = corner - centre;
        const float depth = glm::dot(q, forward);  // past the centre, seen from the camera
        distance = std::max({distance, std::abs(glm::dot(q, right)) / tanX - depth,
                             std::abs(glm::dot(q, trueUp)) / tanY - depth});
    }
    // Never inside the box's sphere (a near corner would sit on the eye).
    distance = std::max(distance, 1.05f * radius);
    c.lookAt = centre;
    c.position = centre + from * distance;
    c.up = up;
    c.given = false;
}

namespace {

// Everything of the scene but its BVH, whose boxes go to `boxes`: the objects built and placed,
// the camera framed where the file has none.
Scene buildWithoutBvh(const SceneDesc& desc, std::vector<Aabb>& boxes) {
    Builder builder(desc);
    Scene s = builder.build();
    s.meshBvhMs = builder.meshBvhMs_;
    boxes = placeObjects(s);
    if (!desc.camera.given && !s.bounds.empty()) frameCamera(s.cameraDesc, s.bounds);
    return s;
}

}  // namespace

Scene buildScene(const SceneDesc& desc) {
    std::vector<Aabb> boxes;
    Scene s = buildWithoutBvh(desc, boxes);
    buildBvh(s, boxes);
    return s;
}

namespace {

std::string pointText(const Vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", double(p.x), double(p.y), double(p.z));
    return buf;
}

}  // namespace

void checkRenderable(const SceneDesc& desc, const Scene& scene) {
    if (desc.objects.empty()) throw SceneError(desc.objectsLoc, "the scene has no objects");
    if (desc.lights.empty())
        throw SceneError(desc.lightsLoc,
                         "the scene has no lights (ambient light alone shows no shape); add one "
                         "to \"lights\"");
    const Vec3 eye = desc.camera.position;
    const SourceLoc& where = desc.camera.loc.line > 0 ? desc.camera.loc : desc.loc;
    // Geometry, camera and lights within a billion units of the origin: the tracer's products of
    // three coordinates (a triangle's distance, a box's slabs) then stay finite in float, where a
    // vertex at 1e37 (a fuzzed glTF) made pixels NaN. At that distance float resolves 64 units
    // anyway.
    constexpr float kReach = 1e9f;
    auto tooFar = [](const std::string& what, float reach) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "%s reaches %.3g units from the origin, beyond the 1e9 within which "
                      "paprsek's float geometry stays finite; scale the scene down",
                      what.c_str(), double(reach));
        return std::string(text);
    };
    for (size_t i = 0; i < scene.objects.size() && i < desc.objects.size(); ++i) {
        const Primitive& p = scene.objects[i].prim;
        if (!p.bounded() || p.bounds.empty()) continue;
        const float reach = std::max(maxAbs(p.bounds.lo), maxAbs(p.bounds.hi));
        if (!(reach <= kReach)) {
            const ObjectDesc& o = desc.objects[i];
            throw SceneError(o.loc, tooFar("the " + std::string(shapeKindName(o.type)) +
                                               (o.name.empty() ? "" : " \"" + o.name + "\""),
                                           reach));
        }
    }
    if (maxAbs(eye) > kReach) throw SceneError(where, tooFar("the camera", maxAbs(eye)));
    for (const LightDesc& l : desc.lights)
        if (maxAbs(l.position) > kReach)
            throw SceneError(l.loc.line > 0 ? l.loc : desc.lightsLoc,
                             tooFar("a light", maxAbs(l.position)));
    // Inside a solid: the eye lies strictly within one of the spans of a line through it.
    const Ray line{eye, glm::normalize(desc.camera.lookAt - eye)};
    const float margin = 1e-5f * scene.scale;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Primitive& p = scene.objects[i].prim;
        if (!p.bounded() || worldForm(p).mesh || p.bounds.empty()) continue;
        if (glm::any(glm::lessThan(eye, p.bounds.lo)) ||
            glm::any(glm::greaterThan(eye, p.bounds.hi)))
            continue;
        SpanList list;
        list.from = -2 * margin;  // the spans near the eye, however many lie behind it
        TestCounter counter;
        spans(p, line, list, counter);
        for (int k = 0; k < list.count; ++k)
            if (list.items[k].enter.t < -margin && list.items[k].exit.t > margin) {
                const ObjectDesc& o = desc.objects[i];
                throw SceneError(where, "the camera at " + pointText(eye) + " is inside the " +
                                            shapeKindName(o.type) +
                                            (o.name.empty() ? "" : " \"" + o.name + "\"") + " at " +
                                            o.loc.str() + "; move it outside");
            }
    }
}

Scene buildRenderableScene(const SceneDesc& desc) {
    Scene s = buildScene(desc);
    checkRenderable(desc, s);
    return s;
}

Scene buildRenderableScene(SceneDesc&& desc) {
    // As above, with the description's objects let go before the BVH is built: at a million
    // objects they are 200 MB that the build would otherwise hold on to.
    std::vector<Aabb> boxes;
    Scene s = buildWithoutBvh(desc, boxes);
    checkRenderable(desc, s);
    std::vector<ObjectDesc>().swap(desc.objects);  // `= {}` would keep the storage
    buildBvh(s, boxes);
    return s;
}

std::shared_ptr<const Scene> loadScene(const std::string& path) {
    return std::make_shared<const Scene>(buildRenderableScene(loadSceneDesc(path)));
}

}  // namespace paprsek
