#pragma once
// Shared test helpers: seeded random geometry and a higher-precision reference type.

#include <cmath>
#include <random>

#include <whitted/material/simple_material.hpp>
#include <whitted/math/vec3.hpp>
#include <whitted/scene/object.hpp>
#include <whitted/shape/plane.hpp>
#include <whitted/shape/sphere.hpp>

#include "test_scalars.hpp"

namespace whitted::test {

/// The object types most tests build scenes from.
template <class T>
using Ball = Object<Sphere<T>, SimpleMaterial<T>>;
template <class T>
using Ground = Object<Plane<T>, SimpleMaterial<T>>;

/// Reference arithmetic for float and double results.
using Reference = long double;

class Rng {
public:
    explicit Rng(unsigned seed) : engine_(seed) {}
    double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
    template <class T>
    Vec3<T> in_box(double half) {
        return {T(uniform(-half, half)), T(uniform(-half, half)), T(uniform(-half, half))};
    }
    template <class T>
    Vec3<T> unit_vector() {
        for (;;) {
            const Vec3<double> v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double l2 = dot(v, v);
            if (l2 > 1e-4 && l2 <= 1.0) return Vec3<T>(v / std::sqrt(l2));
        }
    }

private:
    std::mt19937_64 engine_;
};

template <class T>
Vec3<Reference> widen(const Vec3<T>& v) {
    return {Reference(v.x), Reference(v.y), Reference(v.z)};
}

}  // namespace whitted::test
