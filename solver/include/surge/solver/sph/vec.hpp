// A tiny fixed-size vector for the particle loops: D components of T, no allocation,
// plain loops the compiler unrolls. The physics is written once over D = 2 (x-z plane)
// and D = 3 with it.
#pragma once

#include <cmath>
#include <cstddef>

namespace surge::solver {

template <int D, class T>
struct VecN {
    T v[D];
    T& operator[](int k) { return v[k]; }
    const T& operator[](int k) const { return v[k]; }
    static VecN zero() {
        VecN r;
        for (int k = 0; k < D; ++k) r.v[k] = T(0);
        return r;
    }
    template <class U>
    VecN<D, U> cast() const {
        VecN<D, U> r;
        for (int k = 0; k < D; ++k) r.v[k] = static_cast<U>(v[k]);
        return r;
    }
};

template <int D, class T>
inline VecN<D, T> operator+(const VecN<D, T>& a, const VecN<D, T>& b) {
    VecN<D, T> r;
    for (int k = 0; k < D; ++k) r.v[k] = a.v[k] + b.v[k];
    return r;
}
template <int D, class T>
inline VecN<D, T> operator-(const VecN<D, T>& a, const VecN<D, T>& b) {
    VecN<D, T> r;
    for (int k = 0; k < D; ++k) r.v[k] = a.v[k] - b.v[k];
    return r;
}
template <int D, class T>
inline VecN<D, T> operator*(T s, const VecN<D, T>& a) {
    VecN<D, T> r;
    for (int k = 0; k < D; ++k) r.v[k] = s * a.v[k];
    return r;
}
template <int D, class T>
inline VecN<D, T>& operator+=(VecN<D, T>& a, const VecN<D, T>& b) {
    for (int k = 0; k < D; ++k) a.v[k] += b.v[k];
    return a;
}
template <int D, class T>
inline T dot(const VecN<D, T>& a, const VecN<D, T>& b) {
    T s = a.v[0] * b.v[0];
    for (int k = 1; k < D; ++k) s += a.v[k] * b.v[k];
    return s;
}
template <int D, class T>
inline T norm2(const VecN<D, T>& a) { return dot(a, a); }

// Case coordinates (always x, y, z) <-> solver coordinates (x, z in 2-D).
template <int D>
inline int axis_of(int k) { return D == 2 ? (k == 0 ? 0 : 2) : k; }

}  // namespace surge::solver
