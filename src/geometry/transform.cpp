#include "geometry/transform.h"

namespace paprsek {

Transform::Transform(const Mat3& linear, const Vec3& offset)
    : linear_(linear), offset_(offset), inverse_(glm::inverse(linear)) {
    identity_ = linear_ == Mat3(1.0f) && offset_ == Vec3(0.0f);
    // glm is column-major: linear_[c][r] is row r, column c.
    rowNorm_ = inverseRowNorm_ = 0.0f;
    for (int r = 0; r < 3; ++r) {
        float row = 0.0f, inverseRow = 0.0f;
        for (int c = 0; c < 3; ++c) {
            row += std::abs(linear_[c][r]);
            inverseRow += std::abs(inverse_[c][r]);
        }
        rowNorm_ = std::max(rowNorm_, row);
        inverseRowNorm_ = std::max(inverseRowNorm_, inverseRow);
    }
    offsetNorm_ = maxAbs(offset_);
}

Transform Transform::scale(const Vec3& s) {
    Mat3 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return Transform(m, Vec3(0.0f));
}

Transform Transform::rotateXyz(const Vec3& degrees) {
    Vec3 r = degrees * (kPi / 180.0f);
    auto rot = [](float a, int axis) {
        float c = std::cos(a), s = std::sin(a);
        Mat3 m(1.0f);
        int i = (axis + 1) % 3, j = (axis + 2) % 3;
        m[i][i] = c;
        m[j][i] = -s;
        m[i][j] = s;
        m[j][j] = c;
        return m;
    };
    return Transform(rot(r.z, 2) * rot(r.y, 1) * rot(r.x, 0), Vec3(0.0f));
}

Transform operator*(const Transform& a, const Transform& b) {
    return Transform(a.linear_ * b.linear_, a.linear_ * b.offset_ + a.offset_);
}

bool Transform::isTranslateUniformScale(float* scale) const {
    float s = linear_[0][0];
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (linear_[c][r] != (c == r ? s : 0.0f)) return false;
    if (!(s > 0.0f)) return false;
    if (scale) *scale = s;
    return true;
}

bool Transform::isSimilarity(float* scale) const {
    const float s2 = glm::dot(linear_[0], linear_[0]);
    if (!(s2 > 0.0f) || !std::isfinite(s2)) return false;
    constexpr float kTolerance = 1e-5f;  // relative, on squared lengths and dot products
    for (int c = 0; c < 3; ++c)
        for (int r = c; r < 3; ++r) {
            const float d = glm::dot(linear_[c], linear_[r]);
            if (std::abs(d - (c == r ? s2 : 0.0f)) > kTolerance * s2) return false;
        }
    if (!(glm::determinant(linear_) > 0.0f)) return false;  // a mirror turns textures over
    if (scale) *scale = std::sqrt(s2);
    return true;
}

Aabb Transform::boundsToWorld(const Aabb& b) const {
    Aabb out;
    for (int i = 0; i < 8; ++i) {
        Vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        out.extend(pointToWorld(c));
    }
    return out;
}

float Transform::pointError(const Vec3& p, float error) const {
    // |linear p + offset| per row is at most rowNorm |p|_inf + |offset|_inf: the three products
    // and two sums and the offset's sum are within gamma(3) of it; the input's error comes through
    // |linear|; pointToObject of a point near the result, inverse (q - offset), is within
    // gamma(4) |inverse| (|q| + |offset|) in object space, |linear| times that here.
    const float reach = rowNorm_ * maxAbs(p) + offsetNorm_;
    return gammaBound(3) * reach + (1.0f + gammaBound(3)) * rowNorm_ * error +
           gammaBound(4) * rowNorm_ * inverseRowNorm_ * (reach + offsetNorm_);
}

}  // namespace paprsek
