// Affine transforms named by their frames. A Transform maps object space to world space
// (worldFromObject) and keeps its inverse, so rays go into object space and normals come back.
#pragma once

#include "core/math.h"

namespace paprsek {

class Transform {
  public:
    Transform() = default;
    Transform(const Mat3& linear, const Vec3& offset);

    static Transform translate(const Vec3& t) { return Transform(Mat3(1.0f), t); }
    static Transform scale(const Vec3& s);
    // Rotation by Euler angles in degrees, applied X, then Y, then Z.
    static Transform rotateXyz(const Vec3& degrees);

    // (a * b) maps through b first, then a.
    friend Transform operator*(const Transform& a, const Transform& b);

    bool isIdentity() const { return identity_; }
    const Mat3& linear() const { return linear_; }
    const Vec3& offset() const { return offset_; }
    // A bound on the error, per axis, of pointToWorld(p) for a p that is itself within `error`
    // of the exact point per axis (pbrt's bound for a transformed point: the three products and
    // two sums of each row and the offset's sum, then the input's error through |linear|), plus
    // the rounding that the way back (pointToObject of a point near it) adds, carried to world
    // space: a ray that leaves a transformed shape is tested in object space again.
    float pointError(const Vec3& p, float error) const;

    Vec3 pointToWorld(const Vec3& p) const { return linear_ * p + offset_; }
    Vec3 vectorToWorld(const Vec3& v) const { return linear_ * v; }
    Vec3 pointToObject(const Vec3& p) const { return inverse_ * (p - offset_); }
    Vec3 vectorToObject(const Vec3& v) const { return inverse_ * v; }
    // Normals transform by the inverse transpose; the result is unit length.
    Vec3 normalToWorld(const Vec3& n) const { return glm::normalize(glm::transpose(inverse_) * n); }
    // True for translation plus uniform positive scale (spheres stay spheres, boxes stay boxes).
    bool isTranslateUniformScale(float* scale) const;
    // True for a rotation times a uniform positive scale, plus a translation, to within float
    // rounding (a rotation from Euler angles is orthonormal only to about 1e-7): it maps every
    // sphere to a sphere, of radius times the scale.
    bool isSimilarity(float* scale) const;
    Aabb boundsToWorld(const Aabb& b) const;

  private:
    Mat3 linear_{1.0f};
    Vec3 offset_{0.0f};
    Mat3 inverse_{1.0f};
    bool identity_ = true;
    // pointError's constants: the largest row sum of |linear| and of |inverse|, and |offset|_inf.
    float rowNorm_ = 1.0f, inverseRowNorm_ = 1.0f, offsetNorm_ = 0.0f;
};

}  // namespace paprsek
