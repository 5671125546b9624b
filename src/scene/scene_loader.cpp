#include "scene/scene_loader.h"

#include "scene/model_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_set>

#include "core/image.h"
#include "core/memory.h"
#include "scene/json_value.h"

namespace paprsek {

int editDistance(const std::string& a, const std::string& b) {
    std::vector<int> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = int(j);
    for (size_t i = 1; i <= a.size(); ++i) {
        int diag = row[0];
        row[0] = int(i);
        for (size_t j = 1; j <= b.size(); ++j) {
            int up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

namespace {

using Kind = JsonValue::Kind;

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    int bestDist = std::max(2, int(word.size()) / 3) + 1;
    for (const std::string& c : candidates) {
        int d = editDistance(word, c);
        if (d < bestDist) {
            bestDist = d;
            best = c;
        }
    }
    return best.empty() ? "" : " (did you mean \"" + best + "\"?)";
}

std::string quoted(std::string_view key) {
    return "\"" + std::string(key) + "\"";
}

[[noreturn]] void fail(const JsonValue& v, const std::string& message) {
    throw SceneError(v.loc, message);
}

void expectKind(const JsonValue& v, Kind kind, const std::string& what) {
    if (v.kind != kind)
        fail(v, what + " must be " + JsonValue::kindName(kind) + ", not " +
                    JsonValue::kindName(v.kind));
}

float readNumber(const JsonValue& v, const std::string& what) {
    expectKind(v, Kind::Number, what);
    double d = v.number;
    if (std::abs(d) > 3.0e38) fail(v, what + " is out of range");
    return float(d);
}

int readInt(const JsonValue& v, const std::string& what, int lo, int hi) {
    expectKind(v, Kind::Number, what);
    if (!v.integer || v.number < lo || v.number > hi)
        fail(v, what + " must be a whole number from " + std::to_string(lo) + " to " +
                    std::to_string(hi));
    return int(v.number);
}

// A position in double, as the file gives it: the scene's origin is taken from it before it is
// rounded to float (SceneDesc::origin).
glm::dvec3 readDVec3(const JsonValue& v, const std::string& what) {
    if (v.kind != Kind::Array || v.items.size() != 3)
        fail(v, what + " must be an array of 3 numbers");
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a) {
        readNumber(v.items[size_t(a)], what);  // its kind and range
        p[a] = v.items[size_t(a)].number;
    }
    return p;
}

Vec3 readVec3(const JsonValue& v, const std::string& what) {
    return Vec3(readDVec3(v, what));
}

Rgb readColor(const JsonValue& v, const std::string& what) {
    if (v.kind == Kind::Number) return Rgb(readNumber(v, what));
    Rgb c = readVec3(v, what);
    if (c.r < 0 || c.g < 0 || c.b < 0) fail(v, what + " must not be negative");
    return c;
}

std::string readString(const JsonValue& v, const std::string& what) {
    expectKind(v, Kind::String, what);
    return v.string;
}

// Reads the members of one JSON object, remembering which keys were asked for; finish() then
// rejects every other key, suggesting the nearest known one.
class Fields {
  public:
    Fields(const JsonValue& v, const std::string& what) : v_(v), what_(what) {
        expectKind(v, Kind::Object, what);
    }
    // Keys are the readers' literals: they outlive the Fields.
    const JsonValue* get(std::string_view key) {
        if (knownCount_ < known_.size())
            known_[knownCount_++] = key;
        else
            moreKnown_.push_back(key);
        return v_.find(key);
    }
    const JsonValue& require(std::string_view key) {
        const JsonValue* f = get(key);
        if (!f) fail(v_, what_ + " needs \"" + std::string(key) + "\"");
        return *f;
    }
    void allow(std::initializer_list<const char*> keys) {
        for (const char* k : keys) get(k);
    }
    float number(std::string_view key, float fallback) {
        const JsonValue* f = get(key);
        return f ? readNumber(*f, quoted(key)) : fallback;
    }
    float positive(std::string_view key, float fallback) {
        const JsonValue* f = get(key);
        if (!f) return fallback;
        float x = readNumber(*f, quoted(key));
        if (!(x > 0.0f)) fail(*f, quoted(key) + " must be > 0, got " + shortNumber(f->number));
        return x;
    }
    float unit(std::string_view key, float fallback) {
        const JsonValue* f = get(key);
        if (!f) return fallback;
        float x = readNumber(*f, quoted(key));
        if (x < 0.0f || x > 1.0f) fail(*f, quoted(key) + " must be between 0 and 1");
        return x;
    }
    Vec3 vec3(std::string_view key, Vec3 fallback) {
        const JsonValue* f = get(key);
        return f ? readVec3(*f, quoted(key)) : fallback;
    }
    glm::dvec3 dvec3(std::string_view key, glm::dvec3 fallback) {
        const JsonValue* f = get(key);
        return f ? readDVec3(*f, quoted(key)) : fallback;
    }
    Rgb color(std::string_view key, Rgb fallback) {
        const JsonValue* f = get(key);
        return f ? readColor(*f, quoted(key)) : fallback;
    }
    std::string string(std::string_view key, const std::string& fallback) {
        const JsonValue* f = get(key);
        return f ? readString(*f, quoted(key)) : fallback;
    }
    void finish() const {
        const auto knownEnd = known_.begin() + std::ptrdiff_t(knownCount_);
        for (const JsonMember& m : v_.members) {
            if (std::find(known_.begin(), knownEnd, m.key) != knownEnd ||
                std::find(moreKnown_.begin(), moreKnown_.end(), m.key) != moreKnown_.end())
                continue;
            std::vector<std::string> names(known_.begin(), knownEnd);
            names.insert(names.end(), moreKnown_.begin(), moreKnown_.end());
            throw SceneError(
                m.keyLoc, "unknown key \"" + m.key + "\" in " + what_ + suggestion(m.key, names));
        }
    }
    const JsonValue& value() const { return v_; }

    static std::string shortNumber(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }

  private:
    const JsonValue& v_;
    std::string what_;
    // The keys asked for: a few, held without a heap allocation per object read.
    std::array<std::string_view, 24> known_;
    std::size_t knownCount_ = 0;
    std::vector<std::string_view> moreKnown_;
};

std::string resolvePath(const std::string& baseDir, const std::string& path) {
    std::filesystem::path p(path);
    if (p.is_absolute() || baseDir.empty()) return p.lexically_normal().string();
    return (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

CameraDesc readCamera(const JsonValue& v, const glm::dvec3& origin) {
    Fields f(v, "camera");
    CameraDesc c;
    c.loc = v.loc;
    c.given = true;
    c.position = narrowToFloat(f.dvec3("position", glm::dvec3(c.position)) - origin);
    c.lookAt = narrowToFloat(f.dvec3("look_at", glm::dvec3(c.lookAt)) - origin);
    c.up = f.vec3("up", c.up);
    if (const JsonValue* fov = f.get("fov")) {
        c.fovY = readNumber(*fov, "\"fov\"");
        if (!(c.fovY > 0.0f && c.fovY < 180.0f))
            fail(*fov, "\"fov\" must be between 0 and 180 degrees");
    }
    if (const JsonValue* r = f.get("resolution")) {
        if (r->kind != Kind::Array || r->items.size() != 2)
            fail(*r, "\"resolution\" must be [width, height]");
        c.width = readInt(r->items[0], "width", 1, 16384);
        c.height = readInt(r->items[1], "height", 1, 16384);
        if (std::string why = frameSizeProblem(c.width, c.height); !why.empty())
            fail(*r, "\"resolution\" " + why);
    }
    f.finish();
    if (glm::length(c.lookAt - c.position) == 0.0f)
        fail(v, "camera \"look_at\" must differ from its \"position\"");
    Vec3 fwd = glm::normalize(c.lookAt - c.position);
    if (glm::length(glm::cross(fwd, c.up)) < 1e-6f)
        fail(v, "camera \"up\" must not be parallel to the viewing direction");
    return c;
}

LightDesc readLight(const JsonValue& v, const glm::dvec3& origin) {
    Fields f(v, "light");
    LightDesc l;
    l.loc = v.loc;
    l.position = narrowToFloat(f.dvec3("position", glm::dvec3(l.position)) - origin);
    if (!f.value().find("position")) fail(v, "light needs \"position\"");
    l.color = f.color("color", l.color);
    if (const JsonValue* i = f.get("intensity")) {
        l.intensity = readNumber(*i, "\"intensity\"");
        if (l.intensity < 0.0f) fail(*i, "\"intensity\" must not be negative");
    }
    f.finish();
    return l;
}

TextureDesc readTexture(const std::string& name, const JsonValue& v, const std::string& baseDir) {
    Fields f(v, "texture \"" + name + "\"");
    TextureDesc t;
    t.name = name;
    t.loc = v.loc;
    const JsonValue& type = f.require("type");
    std::string kind = readString(type, "\"type\"");
    if (kind == "image") {
        t.kind = TextureKind::Image;
        const JsonValue& file = f.require("file");
        t.path = resolvePath(baseDir, readString(file, "\"file\""));
        t.loc = file.loc;
        std::string wrap = f.string("wrap", "repeat");
        if (wrap != "repeat" && wrap != "clamp")
            fail(*f.get("wrap"), "\"wrap\" must be \"repeat\" or \"clamp\"");
        t.clamp = wrap == "clamp";
    } else if (kind == "checker" || kind == "marble" || kind == "wood") {
        t.kind = kind == "checker" ? TextureKind::Checker
                                   : (kind == "marble" ? TextureKind::Marble : TextureKind::Wood);
        t.colorA = f.color("color_a", kind == "wood" ? Rgb(0.75f, 0.52f, 0.3f) : Rgb(0.9f));
        t.colorB = f.color("color_b", kind == "wood" ? Rgb(0.45f, 0.27f, 0.12f) : Rgb(0.1f));
        t.scale = f.positive("scale", kind == "checker" ? 8.0f : 1.0f);
    } else {
        fail(type, "unknown texture type \"" + kind + "\"" +
                       suggestion(kind, {"image", "checker", "marble", "wood"}));
    }
    f.finish();
    return t;
}

MaterialDesc readMaterial(const std::string& name, const JsonValue& v) {
    Fields f(v, "material \"" + name + "\"");
    MaterialDesc m;
    m.name = name;
    m.loc = v.loc;
    if (const JsonValue* tex = f.get("texture")) {
        m.texture = readString(*tex, "\"texture\"");
        m.textureLoc = tex->loc;
        m.diffuse = Rgb(1.0f);
    }
    m.diffuse = f.color("diffuse", m.diffuse);
    m.ambientGiven = f.value().find("ambient") != nullptr;
    m.ambient = f.color("ambient", m.diffuse);
    m.specular = f.color("specular", m.specular);
    m.emission = f.color("emission", m.emission);
    m.shininess = f.positive("shininess", m.shininess);
    m.reflectivity = f.unit("reflect", m.reflectivity);
    m.transparency = f.unit("transparency", m.transparency);
    if (const JsonValue* ior = f.get("ior")) {
        m.ior = readNumber(*ior, "\"ior\"");
        if (!(m.ior >= 1.0f && m.ior <= 10.0f)) fail(*ior, "\"ior\" must be between 1 and 10");
    }
    f.finish();
    return m;
}

// translate and pivot also in double, for a scene placed far from the origin (readObject).
TransformDesc readTransform(const JsonValue& v, glm::dvec3& translate, glm::dvec3& pivot) {
    Fields f(v, "transform");
    TransformDesc t;
    translate = f.dvec3("translate", glm::dvec3(t.translate));
    t.translate = Vec3(translate);
    t.rotate = f.vec3("rotate", t.rotate);
    if (const JsonValue* p = f.get("pivot")) {
        pivot = readDVec3(*p, "\"pivot\"");
        t.pivot = Vec3(pivot);
        t.pivotGiven = true;
    }
    if (const JsonValue* s = f.get("scale")) {
        t.scale =
            s->kind == Kind::Number ? Vec3(readNumber(*s, "\"scale\"")) : readVec3(*s, "\"scale\"");
        if (t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f)
            fail(*s, "\"scale\" must not be 0");
    }
    f.finish();
    return t;
}

std::vector<Vec3> readVec3List(const JsonValue& v, const std::string& what) {
    expectKind(v, Kind::Array, what);
    std::vector<Vec3> out;
    for (const JsonValue& item : v.items) out.push_back(readVec3(item, what + " item"));
    return out;
}

// Positions less `shift`, subtracted in double (with none, each as readVec3 reads it).
std::vector<Vec3> readPointList(const JsonValue& v, const std::string& what,
                                const glm::dvec3& shift) {
    expectKind(v, Kind::Array, what);
    std::vector<Vec3> out;
    for (const JsonValue& item : v.items)
        out.push_back(narrowToFloat(readDVec3(item, what + " item") - shift));
    return out;
}

void readInlineMesh(Fields& f, MeshDesc& o, const glm::dvec3& shift) {
    o.vertices = readPointList(f.require("vertices"), "\"vertices\"", shift);
    const JsonValue& tris = f.require("triangles");
    expectKind(tris, Kind::Array, "\"triangles\"");
    int n = int(o.vertices.size());
    for (const JsonValue& t : tris.items) {
        if (t.kind != Kind::Array || t.items.size() != 3)
            fail(t, "each triangle must be an array of 3 vertex indices");
        std::uint32_t ix[3];
        for (int k = 0; k < 3; ++k)
            ix[k] = std::uint32_t(readInt(t.items[size_t(k)], "vertex index", 0, n - 1));
        if (ix[0] == ix[1] || ix[1] == ix[2] || ix[0] == ix[2])
            fail(t, "degenerate triangle (a vertex index repeats)");
        const Vec3 e1 = o.vertices[ix[1]] - o.vertices[ix[0]];
        const Vec3 e2 = o.vertices[ix[2]] - o.vertices[ix[0]];
        if (glm::length(glm::cross(e1, e2)) == 0.0f)
            fail(t, "degenerate triangle (its vertices are collinear: zero area)");
        o.indices.insert(o.indices.end(), ix, ix + 3);
    }
    if (o.indices.empty()) fail(tris, "a mesh needs at least one triangle");
    if (const JsonValue* nv = f.get("normals")) {
        o.normals = readVec3List(*nv, "\"normals\"");
        if (o.normals.size() != o.vertices.size())
            fail(*nv, "\"normals\" must have one entry per vertex");
        for (size_t i = 0; i < o.normals.size(); ++i)
            if (glm::length(o.normals[i]) == 0.0f) fail(nv->items[i], "a normal must not be zero");
    }
    if (const JsonValue* uv = f.get("uvs")) {
        expectKind(*uv, Kind::Array, "\"uvs\"");
        for (const JsonValue& item : uv->items) {
            if (item.kind != Kind::Array || item.items.size() != 2)
                fail(item, "each uv must be an array of 2 numbers");
            o.uvs.emplace_back(readNumber(item.items[0], "uv"), readNumber(item.items[1], "uv"));
        }
        if (o.uvs.size() != o.vertices.size()) fail(*uv, "\"uvs\" must have one entry per vertex");
    }
    if (const JsonValue* c = f.get("colors")) {
        expectKind(*c, Kind::Array, "\"colors\"");
        for (const JsonValue& item : c->items)
            o.colors.push_back(readColor(item, "a vertex colour"));
        if (o.colors.size() != o.vertices.size())
            fail(*c, "\"colors\" must have one entry per vertex");
    }
}

// An object whose coordinates are taken less `shift` (in its parent's space; the scene's origin
// at the top level, SceneDesc::origin), subtracted in double before they are rounded to float. A
// transformed object with a shift gets a frame of its own at its pivot P: its translation becomes
// translate + P - shift, its pivot 0 and its own coordinates less P, so that neither far
// coordinates nor their differences pass through float. Without a shift nothing changes.
ObjectDesc readObject(const JsonValue& v, const std::string& baseDir, int depth,
                      const glm::dvec3& shift) {
    if (depth > 64) fail(v, "CSG nesting is deeper than 64");
    const bool rebase = shift != glm::dvec3(0.0);
    glm::dvec3 translate(0.0), pivot(0.0);
    Fields f(v, "object");
    ObjectDesc o;
    o.loc = v.loc;
    const JsonValue& typeV = f.require("type");
    std::string type = readString(typeV, "\"type\"");
    o.name = f.string("name", "");
    if (const JsonValue* m = f.get("material")) {
        o.material = readString(*m, "\"material\"");
        o.materialLoc = m->loc;
    }
    if (const JsonValue* t = f.get("transform")) o.transform = readTransform(*t, translate, pivot);
    // The shift of the object's own coordinates (`own`), known once its default pivot is.
    glm::dvec3 own = shift;
    auto placeFrame = [&](const glm::dvec3& defaultPivot) {
        if (!rebase || !o.transform) return;
        TransformDesc& t = o.transform.make();
        const glm::dvec3 p = t.pivotGiven ? pivot : defaultPivot;
        t.translate = narrowToFloat(translate + p - shift);
        t.pivot = Vec3(0.0f);
        t.pivotGiven = true;
        own = p;
    };
    // (Without a shift, own is 0 and this is the point as readVec3 reads it.)
    auto place = [&](const glm::dvec3& point) { return narrowToFloat(point - own); };
    if (type == "sphere") {
        o.type = ShapeKind::Sphere;
        const glm::dvec3 c = f.dvec3("center", glm::dvec3(o.center));
        placeFrame(c);
        o.center = place(c);
        o.radius = f.positive("radius", o.radius);
    } else if (type == "plane") {
        o.type = ShapeKind::Plane;
        const JsonValue* nv = f.get("normal");
        o.normal = nv ? readVec3(*nv, "\"normal\"") : o.normal;
        if (glm::length(o.normal) == 0.0f) fail(*nv, "\"normal\" must not be zero");
        o.normal = glm::normalize(o.normal);
        placeFrame(glm::dvec3(0.0));
        o.offset = f.number("offset", 0.0f);
        if (rebase) {
            const JsonValue* off = v.find("offset");
            o.offset =
                narrowToFloat((off ? off->number : 0.0) - glm::dot(glm::dvec3(o.normal), own));
        }
        if (const JsonValue* p = f.get("point")) {
            if (f.value().find("offset")) fail(*p, "give \"point\" or \"offset\", not both");
            o.offset = rebase ? narrowToFloat(glm::dot(glm::dvec3(o.normal),
                                                       readDVec3(*p, "\"point\"") - own))
                              : glm::dot(o.normal, readVec3(*p, "\"point\""));
        }
        o.uvScale = f.positive("uv_scale", 1.0f);
    } else if (type == "box") {
        o.type = ShapeKind::Box;
        const JsonValue* size = f.get("size");
        if (size) {
            Vec3 s = readVec3(*size, "\"size\"");
            if (!(s.x > 0 && s.y > 0 && s.z > 0)) fail(*size, "\"size\" must be > 0 in x, y and z");
            const glm::dvec3 cd = f.dvec3("center", glm::dvec3(0.0));
            placeFrame(cd);
            if (rebase) {
                const glm::dvec3 half = 0.5 * readDVec3(*size, "\"size\"");
                o.lo = narrowToFloat(cd - half - own);
                o.hi = narrowToFloat(cd + half - own);
            } else {
                Vec3 c = Vec3(cd);
                o.lo = c - 0.5f * s;
                o.hi = c + 0.5f * s;
            }
            if (const JsonValue* bad = f.get("min"))
                fail(*bad, "give \"size\" or \"min\"/\"max\", not both");
        } else {
            const glm::dvec3 lo = f.dvec3("min", glm::dvec3(o.lo));
            const JsonValue* hi = f.get("max");
            const glm::dvec3 hiD = hi ? readDVec3(*hi, "\"max\"") : glm::dvec3(o.hi);
            placeFrame(0.5 * (lo + hiD));
            o.lo = place(lo);
            o.hi = place(hiD);
            if (!(o.hi.x > o.lo.x && o.hi.y > o.lo.y && o.hi.z > o.lo.z))
                fail(hi ? *hi : v, "box \"max\" must exceed \"min\" in x, y and z");
            f.allow({"center"});
            if (const JsonValue* c = v.find("center")) fail(*c, "\"center\" goes with \"size\"");
        }
    } else if (type == "mesh") {
        o.type = ShapeKind::Mesh;
        placeFrame(glm::dvec3(0.0));
        if (const JsonValue* file = f.get("file")) {
            MeshDesc& mesh = o.mesh.make();
            mesh.shift = own;
            mesh.file = resolvePath(baseDir, readString(*file, "\"file\""));
            mesh.fileLoc = file->loc;
            if (const JsonValue* up = f.get("up")) {
                const std::string axis = readString(*up, "\"up\"");
                if (axis != "y" && axis != "z") fail(*up, "\"up\" must be \"y\" or \"z\"");
                mesh.zUp = axis == "z";
            }
            f.allow({"vertices", "triangles", "normals", "uvs", "colors"});
            if (v.find("vertices")) fail(*file, "give \"file\" or \"vertices\", not both");
        } else {
            readInlineMesh(f, o.mesh.make(), own);
        }
    } else if (type == "csg") {
        o.type = ShapeKind::Csg;
        placeFrame(glm::dvec3(0.0));
        const JsonValue& opV = f.require("op");
        std::string op = readString(opV, "\"op\"");
        if (op == "union")
            o.op = CsgOp::Union;
        else if (op == "intersection")
            o.op = CsgOp::Intersection;
        else if (op == "difference")
            o.op = CsgOp::Difference;
        else
            fail(opV, "unknown CSG op \"" + op + "\"" +
                          suggestion(op, {"union", "intersection", "difference"}));
        const JsonValue& kids = f.require("children");
        expectKind(kids, Kind::Array, "\"children\"");
        if (kids.items.size() < 2) fail(kids, "a CSG node needs at least 2 children");
        for (const JsonValue& k : kids.items) {
            ObjectDesc child = readObject(k, baseDir, depth + 1, own);
            if (!shapeKindBounded(child.type))
                fail(k, std::string("a ") + shapeKindName(child.type) +
                            " is unbounded and cannot be a CSG child");
            o.children.push_back(std::move(child));
        }
    } else {
        fail(typeV, "unknown object type \"" + type + "\"" +
                        suggestion(type, {"sphere", "plane", "box", "mesh", "csg"}));
    }
    f.finish();
    return o;
}

void checkMaterialNames(const ObjectDesc& o, const std::unordered_set<std::string_view>& known,
                        const std::vector<std::string>& names) {
    if (!o.material.empty() && !known.count(o.material))
        throw SceneError(o.materialLoc,
                         "unknown material \"" + o.material + "\"" + suggestion(o.material, names));
    for (const ObjectDesc& c : o.children) checkMaterialNames(c, known, names);
}

}  // namespace

namespace {

// The objects of a scene read while the fast path streams them: each element's JSON tree is read
// into its ObjectDesc and dropped. The first error is kept and thrown where the careful path would
// reach it, after the scene's other members (the rest of the file is still parsed, so a syntax
// error anywhere wins, as it does on the careful path).
struct StreamedObjects {
    bool used = false;
    glm::dvec3 origin{0.0};  // the scene's origin as the members before "objects" give it
    std::vector<ObjectDesc> objects;
    std::optional<SceneError> error;
};

// Where the scene's coordinates are taken from (SceneDesc::origin): 0 while the camera (else the
// first light) lies within 512 of the world's origin, so that a scene there is read exactly as
// written; otherwise that point rounded to a multiple of 64 in each axis, so that the scene's
// coordinates, in float, stay within about the scene's own size of 0.
glm::dvec3 sceneOrigin(const JsonValue& root) {
    const JsonValue* at = nullptr;
    if (const JsonValue* c = root.find("camera"); c && c->kind == Kind::Object)
        at = c->find("position");
    if (const JsonValue* l = root.find("lights");
        !at && l && l->kind == Kind::Array && !l->items.empty() && l->items[0].kind == Kind::Object)
        at = l->items[0].find("position");
    if (!at || at->kind != Kind::Array || at->items.size() != 3) return glm::dvec3(0.0);
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a) {
        const JsonValue& x = at->items[size_t(a)];
        if (x.kind != Kind::Number || !(std::abs(x.number) < 1e30)) return glm::dvec3(0.0);
        p[a] = x.number;
    }
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) < 512.0) return glm::dvec3(0.0);
    return 64.0 * glm::round(p / 64.0);
}

// Thrown by readScene when the fast path streamed the objects at another origin than the whole
// file gives (its camera comes after them): the file is read again, carefully.
struct OtherOrigin {};

SceneDesc readScene(const JsonValue& root, const std::string& file, const std::string& baseDir,
                    StreamedObjects* streamed) {
    Fields f(root, "the scene");
    SceneDesc s;
    s.file = file;
    s.loc = root.loc;
    s.lightsLoc = root.loc;
    s.origin = sceneOrigin(root);
    if (streamed && streamed->used && s.origin != streamed->origin) throw OtherOrigin{};
    if (const JsonValue* c = f.get("camera")) s.camera = readCamera(*c, s.origin);
    s.background = f.color("background", s.background);
    s.ambient = f.color("ambient", s.ambient);
    if (const JsonValue* d = f.get("max_depth")) s.maxDepth = readInt(*d, "\"max_depth\"", 0, 64);
    f.allow({"description"});
    if (const JsonValue* l = f.get("lights")) {
        expectKind(*l, Kind::Array, "\"lights\"");
        s.lightsLoc = l->loc;
        for (const JsonValue& item : l->items) s.lights.push_back(readLight(item, s.origin));
    }
    if (const JsonValue* t = f.get("textures")) {
        expectKind(*t, Kind::Object, "\"textures\"");
        for (const JsonMember& m : t->members)
            s.textures.push_back(readTexture(m.key, m.value, baseDir));
    }
    if (const JsonValue* m = f.get("materials")) {
        expectKind(*m, Kind::Object, "\"materials\"");
        for (const JsonMember& mm : m->members)
            s.materials.push_back(readMaterial(mm.key, mm.value));
    }
    const JsonValue& objects = f.require("objects");
    expectKind(objects, Kind::Array, "\"objects\"");
    s.objectsLoc = objects.loc;
    if (streamed && streamed->used) {
        if (streamed->error) throw *streamed->error;
        s.objects = std::move(streamed->objects);
    } else {
        s.objects.reserve(objects.items.size());
        for (const JsonValue& o : objects.items)
            s.objects.push_back(readObject(o, baseDir, 0, s.origin));
    }
    f.finish();

    std::vector<std::string> textureNames, materialNames;
    for (const TextureDesc& t : s.textures) textureNames.push_back(t.name);
    for (const MaterialDesc& m : s.materials) {
        materialNames.push_back(m.name);
        if (!m.texture.empty() &&
            std::find(textureNames.begin(), textureNames.end(), m.texture) == textureNames.end())
            throw SceneError(m.textureLoc, "unknown texture \"" + m.texture + "\"" +
                                               suggestion(m.texture, textureNames));
    }
    const std::unordered_set<std::string_view> known(materialNames.begin(), materialNames.end());
    for (const ObjectDesc& o : s.objects) checkMaterialNames(o, known, materialNames);
    importModelObjects(s);
    return s;
}

}  // namespace

SceneDesc parseSceneDesc(const std::string& text, const std::string& file,
                         const std::string& baseDir) {
    return parseSceneDesc(text, text.capacity(), file, baseDir);
}

SceneDesc parseSceneDesc(std::string_view text, std::size_t readable, const std::string& file,
                         const std::string& baseDir) {
    StreamedObjects streamed;
    std::optional<Prefault> prefault;  // gone (joined) before `streamed`
    JsonValue root;  // filled as the fast path reads; the members before "objects" at begin
    JsonArrayStream stream;
    stream.key = "objects";
    stream.begin = [&](std::size_t count) {
        streamed.used = true;
        // The origin from the camera or the lights read so far: where the camera comes after the
        // objects, readScene finds another and the file is read again.
        streamed.origin = sceneOrigin(root);
        streamed.objects.reserve(count);
        adviseHugePages(streamed.objects);
        // The descriptions' pages (224 bytes an object) faulted in on the other core while
        // this one parses.
        prefault.emplace(streamed.objects.data(), count * sizeof(ObjectDesc));
    };
    stream.element = [&](const JsonValue& v) {
        if (streamed.error) return;
        try {
            streamed.objects.push_back(readObject(v, baseDir, 0, streamed.origin));
        } catch (const SceneError& e) {
            streamed.error = e;
        }
    };
    if (parseJsonFast(text, readable, file, root, &stream)) {
        try {
            return readScene(root, file, baseDir, &streamed);
        } catch (const OtherOrigin&) {
            // A scene far from the origin whose objects came before its camera: read again with
            // the origin known (the careful parse keeps the whole tree).
        }
    }
    prefault.reset();
    streamed = StreamedObjects{};
    return readScene(parseJsonCarefully(text, file), file, baseDir, nullptr);
}

void dropTextures(SceneDesc& desc) {
    desc.textures.clear();
    for (MaterialDesc& m : desc.materials) m.texture.clear();
}

SceneDesc loadSceneDesc(const std::string& path, const ModelOptions& model) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error("scene: " + path + " is a folder, not a scene file");
    if (isModelFile(path)) return modelSceneDesc(path, model);
    // A file named as neither (notes.txt, a .tif): said so, rather than a JSON syntax error at
    // its first byte. A name without an extension (a pipe, /dev/stdin) is read as JSON.
    const std::string ext = std::filesystem::path(path).extension().string();
    std::string lowerExt = ext;
    for (char& c : lowerExt) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!ext.empty() && lowerExt != ".json")
        throw Error("scene: " + path + ": " + ext +
                    " is neither a scene file (.json) nor a model format paprsek reads (" +
                    modelExtensions() + ")");
    if (model.zUp)
        throw Error(
            "scene: --model-up z reads a model file given as the scene; in a scene file, give "
            "its mesh objects \"up\": \"z\"");
    std::FILE* in = std::fopen(path.c_str(), "rb");
    if (!in) throw Error("scene: cannot read " + path + ": " + std::strerror(errno));
    // Read at once into a buffer with room for the fast parser's padding after the end, neither
    // zeroed first nor grown on the way (a scene of a million objects is 174 MB).
    std::size_t size = std::filesystem::file_size(path, ec);
    if (ec) size = 0;
    constexpr std::size_t kPadding = 64;
    std::size_t capacity = size + kPadding, have = 0;
    std::unique_ptr<char[]> text(new char[capacity]);
    adviseHugePages(text.get(), capacity);
    auto grow = [&] {
        capacity = 2 * capacity + (1 << 16);
        std::unique_ptr<char[]> grown(new char[capacity]);
        std::memcpy(grown.get(), text.get(), have);
        text = std::move(grown);
    };
    for (;;) {  // to the end: a pipe has no size, a file may have grown since
        const std::size_t room = capacity - kPadding - have;
        if (room == 0) {
            const int c = std::fgetc(in);
            if (c == EOF) break;
            grow();
            text[have++] = char(c);
            continue;
        }
        const std::size_t got = std::fread(text.get() + have, 1, room, in);
        have += got;
        if (got < room) break;
    }
    const bool bad = std::ferror(in);
    std::fclose(in);
    if (bad) throw Error("scene: cannot read " + path);
    std::string dir = std::filesystem::path(path).parent_path().string();
    return parseSceneDesc(std::string_view(text.get(), have), capacity, path, dir);
}

}  // namespace paprsek
