#include "scene/texture.h"

#include <array>

#include "core/rng.h"

namespace paprsek {

namespace {

const std::array<std::uint8_t, 512>& permutation() {
    static const std::array<std::uint8_t, 512> table = [] {
        std::array<std::uint8_t, 512> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = std::uint8_t(i);
        Rng rng(0x7061707273656bull);
        for (int i = 255; i > 0; --i)
            std::swap(t[size_t(i)], t[size_t(rng.next() % std::uint64_t(i + 1))]);
        for (int i = 0; i < 256; ++i) t[size_t(256 + i)] = t[size_t(i)];
        return t;
    }();
    return table;
}

float fade(float t) {
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

float grad(int hash, float x, float y, float z) {
    int h = hash & 15;
    float u = h < 8 ? x : y;
    float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

}  // namespace

// The lattice cell of a noise coordinate, mod 256; 0 for NaN or infinity (an int conversion of
// a float beyond int's range is undefined, and a far-off object point can reach it). Within
// int64's range the integer's low byte is that residue (two's complement); fmod, a loop in
// libm, serves only the rest.
int lattice(float f) {
    if (std::abs(f) < 9.2e18f) return int(std::int64_t(f) & 255);  // f is a floor: an integer
    float m = std::fmod(f, 256.0f);                                // exact
    if (m < 0.0f) m += 256.0f;
    return m >= 0.0f && m < 256.0f ? int(m) & 255 : 0;
}

// 0 or 1: the parity of floor(v), for any float (0 for NaN or infinity). Every float from 2^24
// up is even.
int parity(float v) {
    const float a = std::abs(std::floor(v));
    return a < 16777216.0f ? int(a) & 1 : 0;
}

// A texel coordinate wrapped (or clamped) into [0, size): fmod's result, which is exact, computed
// in double (x's 24 bits and a quotient below 2^40 leave the product and difference exact, and
// the quotient's rounding cannot cross an integer), then as before.
float wrapCoord(float x, int size, bool clamp) {
    if (!std::isfinite(x)) return 0.0f;  // uv * size overflowed
    if (clamp) return std::clamp(x, 0.0f, float(size - 1));
    if (x >= 0.0f && x < float(size)) return x;  // inside the image: fmod would return x
    float m;
    if (std::abs(x) < 1e12f) {
        const double n = double(size);
        const double r = double(x) - std::trunc(double(x) / n) * n;
        m = std::copysign(float(r), x);  // fmod's sign is x's, a zero's too
    } else {
        m = std::fmod(x, float(size));
    }
    return m < 0.0f ? m + float(size) : m;
}

float gradientNoise(const Vec3& p) {
    const auto& perm = permutation();
    Vec3 f = glm::floor(p);
    int X = lattice(f.x), Y = lattice(f.y), Z = lattice(f.z);
    Vec3 d = p - f;
    float u = fade(d.x), v = fade(d.y), w = fade(d.z);
    int A = perm[size_t(X)] + Y, AA = perm[size_t(A)] + Z, AB = perm[size_t(A + 1)] + Z;
    int B = perm[size_t(X + 1)] + Y, BA = perm[size_t(B)] + Z, BB = perm[size_t(B + 1)] + Z;
    auto lerp = [](float t, float a, float b) { return a + t * (b - a); };
    return lerp(w,
                lerp(v,
                     lerp(u, grad(perm[size_t(AA)], d.x, d.y, d.z),
                          grad(perm[size_t(BA)], d.x - 1, d.y, d.z)),
                     lerp(u, grad(perm[size_t(AB)], d.x, d.y - 1, d.z),
                          grad(perm[size_t(BB)], d.x - 1, d.y - 1, d.z))),
                lerp(v,
                     lerp(u, grad(perm[size_t(AA + 1)], d.x, d.y, d.z - 1),
                          grad(perm[size_t(BA + 1)], d.x - 1, d.y, d.z - 1)),
                     lerp(u, grad(perm[size_t(AB + 1)], d.x, d.y - 1, d.z - 1),
                          grad(perm[size_t(BB + 1)], d.x - 1, d.y - 1, d.z - 1))));
}

float turbulence(const Vec3& p, int octaves) {
    float sum = 0.0f, amp = 1.0f;
    Vec3 q = p;
    for (int i = 0; i < octaves; ++i) {
        sum += amp * std::abs(gradientNoise(q));
        amp *= 0.5f;
        q *= 2.0f;
    }
    return sum;
}

Texture Texture::bitmap(Image image, bool clamp) {
    Texture t;
    t.kind_ = TextureKind::Image;
    t.image_ = std::move(image);
    t.clamp_ = clamp;
    // The byte of a channel value, where it is exactly one (value * 255 rounded, checked back).
    auto byteOf = [](float v, std::uint32_t& b) {
        if (!(v >= 0.0f && v <= 1.0f)) return false;
        b = std::uint32_t(v * 255.0f + 0.5f);
        return float(b) / 255.0f == v;
    };
    std::vector<std::uint32_t> packed;
    packed.reserve(t.image_.pixels().size());
    for (const Rgb& c : t.image_.pixels()) {
        std::uint32_t r, g, b;
        if (!byteOf(c.r, r) || !byteOf(c.g, g) || !byteOf(c.b, b)) return t;
        packed.push_back(r | g << 8 | b << 16);
    }
    t.packed_ = std::move(packed);
    return t;
}

Texture Texture::procedural(const TextureDesc& desc) {
    Texture t;
    t.kind_ = desc.kind;
    t.a_ = desc.colorA;
    t.b_ = desc.colorB;
    t.scale_ = desc.scale;
    return t;
}

Rgb Texture::bilinear(const Vec2& uv) const {
    int w = image_.width(), h = image_.height();
    float x = wrapCoord(uv.x * float(w) - 0.5f, w, clamp_);
    float y = wrapCoord(uv.y * float(h) - 0.5f, h, clamp_);
    int x0 = std::min(int(x), w - 1), y0 = std::min(int(y), h - 1);
    float fx = x - float(x0), fy = y - float(y0);
    // x0 and y0 lie in [0, size - 1]: the next texel wraps to 0 only past the last one (a
    // compare, where % cost two integer divisions a lookup).
    int x1 = x0 + 1 < w ? x0 + 1 : (clamp_ ? w - 1 : 0);
    int y1 = y0 + 1 < h ? y0 + 1 : (clamp_ ? h - 1 : 0);
    Rgb top = glm::mix(image_.at(x0, y0), image_.at(x1, y0), fx);
    Rgb bottom = glm::mix(image_.at(x0, y1), image_.at(x1, y1), fx);
    return glm::mix(top, bottom, fy);
}

Rgb Texture::eval(const Vec2& uv, const Vec3& p) const {
    switch (kind_) {
        case TextureKind::Image:
            if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return image_.at(0, 0);
            return bilinear(uv);
        case TextureKind::Checker: {
            return ((parity(uv.x * scale_) + parity(uv.y * scale_)) & 1) ? b_ : a_;
        }
        case TextureKind::Marble: {
            Vec3 q = p * scale_;
            float v = 0.5f + 0.5f * std::sin(4.0f * q.x + 6.0f * turbulence(q, 5));
            return glm::mix(a_, b_, v * v);
        }
        default: {  // wood: rings around the object's y axis, disturbed by noise
            Vec3 q = p * scale_;
            float r = 6.0f * std::sqrt(q.x * q.x + q.z * q.z) + 1.5f * gradientNoise(q * 2.0f);
            float ring = r - std::floor(r);
            return glm::mix(a_, b_, ring * ring * (3.0f - 2.0f * ring));
        }
    }
}

}  // namespace paprsek
