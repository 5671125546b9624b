#include "frame/adaptive_grid.h"

#include <cstdio>
#include <sstream>

#include "core/error.h"

namespace paprsek {

GridFill parseGridFill(const std::string& name) {
    if (name == "exact") return GridFill::Exact;
    if (name == "cpu") return GridFill::Cpu;
    if (name == "gl") return GridFill::Gl;
    throw Error("unknown fill \"" + name + "\" (exact, cpu, gl)");
}

const char* gridFillName(GridFill fill) {
    switch (fill) {
        case GridFill::Exact:
            return "exact";
        case GridFill::Cpu:
            return "cpu";
        case GridFill::Gl:
            return "gl";
    }
    return "?";
}

const char* squareFillName(SquareFill fill) {
    switch (fill) {
        case SquareFill::Exact:
            return "exact";
        case SquareFill::Interpolated:
            return "interpolated";
        case SquareFill::Traced:
            return "traced";
    }
    return "?";
}

const char* gridPhaseName(GridPhase phase) {
    switch (phase) {
        case GridPhase::Corners:
            return "corners";
        case GridPhase::Tests:
            return "tests";
        case GridPhase::Traced:
            return "traced";
        case GridPhase::Fill:
            return "fill";
    }
    return "?";
}

namespace {
bool powerOfTwo(int v) {
    return v > 0 && (v & (v - 1)) == 0;
}
}  // namespace

int parseGridSquare(const std::string& spec, int width, int height) {
    int a = 0, b = 0;
    char x = 0, extra = 0;
    int n = std::sscanf(spec.c_str(), "%d%c%d%c", &a, &x, &b, &extra);
    int size = 0;
    if (n == 1 && a > 0) {
        size = a;
    } else if (n == 3 && (x == 'x' || x == 'X') && a > 0 && b > 0) {
        if (width % a != 0 || height % b != 0 || width / a != height / b) {
            std::ostringstream msg;
            msg << "--subsample " << spec << " does not cut " << width << "x" << height
                << " into square cells (" << double(width) / a << " x " << double(height) / b
                << " px); give the cell size in pixels instead, e.g. --subsample 8";
            throw Error(msg.str());
        }
        size = width / a;
    } else {
        throw Error(
            "--subsample must be COLUMNSxROWS (e.g. 80x60) or a cell size in "
            "pixels (e.g. 8), got \"" +
            spec + "\"");
    }
    if (!powerOfTwo(size) || size > 1024) {
        std::ostringstream msg;
        msg << "--subsample " << spec << " gives " << size
            << " px squares; the square size must be a power of two from 1 to 1024";
        throw Error(msg.str());
    }
    return size;
}

void checkMinSquare(int minSquare, int square) {
    if (!powerOfTwo(minSquare) || minSquare > square) {
        std::ostringstream msg;
        msg << "--min-square " << minSquare << " must be a power of two no larger than "
            << "the grid's " << square << " px squares";
        throw Error(msg.str());
    }
}

GridTerms termsOf(const ShadeSplit& s) {
    return GridTerms{s.mod.r,
                     s.mod.g,
                     s.mod.b,
                     s.add.r,
                     s.add.g,
                     s.add.b,
                     s.reflMod.r,
                     s.reflMod.g,
                     s.reflMod.b,
                     s.uv.x * s.q,
                     s.uv.y * s.q,
                     s.q,
                     s.reflUv.x * s.reflQ,
                     s.reflUv.y * s.reflQ,
                     s.reflQ};
}

SquareRamp::SquareRamp(const GridSquare& sq, const GridSample* const c[4], int width, int height)
    : xs(sq.x),
      ys(sq.y),
      xe(std::min(sq.x + sq.size, width)),
      ye(std::min(sq.y + sq.size, height)),
      x0_(sq.x),
      y0_(sq.y) {
    const int x1 = std::min(sq.x + sq.size, width - 1), y1 = std::min(sq.y + sq.size, height - 1);
    const float ix = x1 > x0_ ? 1.0f / float(x1 - x0_) : 0.0f;
    const float iy = y1 > y0_ ? 1.0f / float(y1 - y0_) : 0.0f;
    const GridTerms a = termsOf(c[0]->split), b = termsOf(c[1]->split), cc = termsOf(c[2]->split),
                    d = termsOf(c[3]->split);
    for (int k = 0; k < kGridTerms; ++k) {
        upper_.base[k] = a[k];
        upper_.dx[k] = (b[k] - a[k]) * ix;
        upper_.dy[k] = (d[k] - b[k]) * iy;
        lower_.base[k] = a[k];
        lower_.dx[k] = (d[k] - cc[k]) * ix;
        lower_.dy[k] = (cc[k] - a[k]) * iy;
    }
}

GridTerms SquareRamp::eval(const Linear& l, float px, float py) const {
    const float u = px - float(x0_), v = py - float(y0_);
    GridTerms t;
    for (int k = 0; k < kGridTerms; ++k) t[k] = l.base[k] + u * l.dx[k] + v * l.dy[k];
    return t;
}

GridTerms SquareRamp::atWindow(float wx, float wy, bool up) const {
    return eval(up ? upper_ : lower_, wx - 0.5f, wy - 0.5f);
}

namespace {
// acos to within 7e-5 radians (Abramowitz and Stegun 4.4.45): a square root and a cubic, where
// libm's acos costs several times as much and the bounds below need no more.
float roughAcos(float x) {
    x = std::clamp(x, -1.0f, 1.0f);
    const float a = std::abs(x);
    const float r =
        std::sqrt(1.0f - a) * (1.5707288f + a * (-0.2121144f + a * (0.0742610f - 0.0187293f * a)));
    return x < 0.0f ? kPi - r : r;
}

// Four unit directions, coordinate by coordinate (loops over the four the compiler runs as one
// SIMD register each).
struct Four {
    float x[4], y[4], z[4];
    void normalize() {
        for (int k = 0; k < 4; ++k) {
            const float len = std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]);
            x[k] /= len, y[k] /= len, z[k] /= len;
        }
    }
};

// The half angle of the cone around four unit directions with its axis along their sum.
struct Cone {
    Vec3 axis;
    float angle;
};
Cone coneOf(const Four& d) {
    const Vec3 sum(d.x[0] + d.x[1] + d.x[2] + d.x[3], d.y[0] + d.y[1] + d.y[2] + d.y[3],
                   d.z[0] + d.z[1] + d.z[2] + d.z[3]);
    const float len = glm::length(sum);
    if (!(len > 1e-6f)) return Cone{Vec3(d.x[0], d.y[0], d.z[0]), kPi};
    const Vec3 axis = sum / len;
    float cosine = 1.0f;
    for (int k = 0; k < 4; ++k)
        cosine = std::min(cosine, axis.x * d.x[k] + axis.y * d.y[k] + axis.z * d.z[k]);
    return Cone{axis, roughAcos(cosine)};
}
}  // namespace

MirrorRange mirrorCosineRange(const Vec3 normals[4], const Vec3 points[4], const Vec3& eye,
                              const Vec3& light) {
    Four n, v, l, h;
    for (int k = 0; k < 4; ++k) {
        v.x[k] = eye.x - points[k].x, v.y[k] = eye.y - points[k].y, v.z[k] = eye.z - points[k].z;
        l.x[k] = light.x - points[k].x, l.y[k] = light.y - points[k].y;
        l.z[k] = light.z - points[k].z;
    }
    v.normalize();
    l.normalize();
    float lv = 1.0f;  // the smallest cosine between l and v at a corner
    for (int k = 0; k < 4; ++k) {
        // The side seen.
        const Vec3& m = normals[k];
        const float side = m.x * v.x[k] + m.y * v.y[k] + m.z * v.z[k] < 0.0f ? -1.0f : 1.0f;
        n.x[k] = side * m.x, n.y[k] = side * m.y, n.z[k] = side * m.z;
        h.x[k] = l.x[k] + v.x[k], h.y[k] = l.y[k] + v.y[k], h.z[k] = l.z[k] + v.z[k];
        lv = std::min(lv, l.x[k] * v.x[k] + l.y[k] * v.y[k] + l.z[k] * v.z[k]);
    }
    h.normalize();
    const Cone cn = coneOf(n), cv = coneOf(v), cl = coneOf(l), ch = coneOf(h);
    // Between the corners a curved surface's normals may leave their cone a little; 1e-4 covers
    // roughAcos.
    const float spread = 1.1f * cn.angle + ch.angle + 1e-4f;
    const float between = roughAcos(glm::dot(cn.axis, ch.axis));
    const float nearest = std::max(0.0f, between - spread);
    const float farthest = std::min(0.5f * kPi, between + spread);
    const float omega = std::min(kPi, roughAcos(lv) + cl.angle + cv.angle);
    const float s = std::sin(nearest);
    return MirrorRange{std::cos(2.0f * farthest), 1.0f - s * s * (1.0f + std::cos(omega))};
}

Rgb gridColor(const Scene& scene, const GridTerms& t, int texture, int reflTexture) {
    Rgb tex(1.0f), reflTex(1.0f);
    if (texture >= 0 && t[11] > 0.0f)
        tex = scene.textures[size_t(texture)].eval(Vec2(t[9], t[10]) / t[11], Vec3(0.0f));
    if (reflTexture >= 0 && t[14] > 0.0f)
        reflTex = scene.textures[size_t(reflTexture)].eval(Vec2(t[12], t[13]) / t[14], Vec3(0.0f));
    return tex * Rgb(t[0], t[1], t[2]) + reflTex * Rgb(t[6], t[7], t[8]) + Rgb(t[3], t[4], t[5]);
}

void appendQuad(const SquareRamp& r, std::vector<GridVertex>& out) {
    const float x0 = float(r.xs), y0 = float(r.ys), x1 = float(r.xe), y1 = float(r.ye);
    auto vertex = [&](float x, float y, bool upper) {
        out.push_back(GridVertex{x, y, r.atWindow(x, y, upper)});
    };
    // Upper right: top left, top right, bottom right. Lower left: top left, bottom right,
    // bottom left.
    vertex(x0, y0, true);
    vertex(x1, y0, true);
    vertex(x1, y1, true);
    vertex(x0, y0, false);
    vertex(x1, y1, false);
    vertex(x0, y1, false);
}

}  // namespace paprsek
