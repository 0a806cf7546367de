// Plain 3-vector usable on host and device (aggregate, no constructors).
#pragma once
#include "hd.h"
#include "math.h"

namespace fsph {
template <class T> struct Vec3 {
  T x, y, z;
};
using Vec3d = Vec3<double>;
using Vec3f = Vec3<float>;

template <class T> FIBERSPH_INL Vec3<T> operator+(Vec3<T> a, Vec3<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> FIBERSPH_INL Vec3<T> operator-(Vec3<T> a, Vec3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> FIBERSPH_INL Vec3<T> operator*(T s, Vec3<T> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> FIBERSPH_INL Vec3<T>& operator+=(Vec3<T>& a, Vec3<T> b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
template <class T> FIBERSPH_INL T dot(Vec3<T> a, Vec3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> FIBERSPH_INL T norm2(Vec3<T> a) { return dot(a, a); }
template <class U, class T> FIBERSPH_INL Vec3<U> vcast(Vec3<T> a) { return {U(a.x), U(a.y), U(a.z)}; }
template <class T> FIBERSPH_INL bool vfinite(Vec3<T> a) { return ffinite(a.x) && ffinite(a.y) && ffinite(a.z); }
}  // namespace fsph
