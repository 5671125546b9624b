// Textures (thesis section 2.5): bitmaps with bilinear filtering and repeat or clamp wrapping, and
// procedural checker (over uv), marble and wood (over the object-space point, from gradient noise).
#pragma once

#include "core/image.h"
#include "scene/scene_desc.h"

namespace paprsek {

// Exposed for the tests, which check them against fmod: the noise lattice cell mod 256, the
// parity of floor(v), and a texel coordinate wrapped into [0, size) (or clamped).
int lattice(float f);
int parity(float v);
float wrapCoord(float x, int size, bool clamp);

class Texture {
  public:
    static Texture bitmap(Image image, bool clamp);
    static Texture procedural(const TextureDesc& desc);

    Rgb eval(const Vec2& uv, const Vec3& objectPoint) const;
    TextureKind kind() const { return kind_; }
    const Image& image() const { return image_; }
    bool clamp() const { return clamp_; }
    // Where every channel of the image is a byte over 255 (as 8-bit files load), the same texels
    // packed four bytes each (red lowest, fourth byte 0), a quarter of the floats' memory: the
    // lane kernel gathers one word a texel and divides each byte by 255, the same floats bit for
    // bit. Empty otherwise.
    const std::vector<std::uint32_t>& packed() const { return packed_; }
    // The two colours and the scale of the procedural kinds (a checker square is 1/scale wide).
    Rgb colorA() const { return a_; }
    Rgb colorB() const { return b_; }
    float scale() const { return scale_; }

  private:
    Rgb bilinear(const Vec2& uv) const;

    TextureKind kind_ = TextureKind::Checker;
    Image image_;
    std::vector<std::uint32_t> packed_;
    bool clamp_ = false;
    Rgb a_{1.0f}, b_{0.0f};
    float scale_ = 1.0f;
};

// Gradient noise in [-1, 1] (a fixed permutation, the same on every machine) and its turbulence.
float gradientNoise(const Vec3& p);
float turbulence(const Vec3& p, int octaves);

}  // namespace paprsek
