#include <catch2/catch.hpp>

#include <cmath>

#include <whitted/math/quadratic.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;
using test::Reference;

namespace {
template <class T>
Reference relative_error(T got, Reference want) {
    return std::fabs(Reference(got) - want) / std::fabs(want);
}
}  // namespace

TEMPLATE_TEST_CASE("quadratic roots of well separated equations are accurate to a few ulps", "[quadratic]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(3);
    const Reference tolerance = 4 * Reference(std::numeric_limits<T>::epsilon());
    for (int i = 0; i < 2000; ++i) {
        // Roots r0 < r1 of widely varying magnitude; a·(t − r0)(t − r1) with h = −a(r0 + r1)/2.
        const T r0 = T(std::ldexp(rng.uniform(0.5, 1.0), int(rng.uniform(-20, 20)))) * (rng.uniform() < 0.5 ? T(-1) : T(1));
        const T r1 = T(std::ldexp(rng.uniform(0.5, 1.0), int(rng.uniform(-20, 20))));
        const T a = T(rng.uniform(0.5, 2.0));
        const T h = -a * (r0 + r1) / T(2);
        const T c = a * r0 * r1;
        // Reference roots of the rounded coefficients, in long double.
        const Reference A = Reference(a), H = Reference(h), C = Reference(c);
        const Reference disc = H * H - A * C;
        REQUIRE(disc > 0);
        const Reference q = -(H + std::copysign(std::sqrt(disc), H));
        const Reference x0 = std::min(q / A, C / q), x1 = std::max(q / A, C / q);
        const QuadraticRoots<T> roots = solve_quadratic(a, h, c);
        REQUIRE(roots.real);
        CHECK(relative_error(roots.near, x0) <= tolerance);
        CHECK(relative_error(roots.far, x1) <= tolerance);
    }
}

TEMPLATE_TEST_CASE("the small root survives where the textbook formula cancels", "[quadratic]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // t² − 2e4·t + 1 = 0: roots 1e4 ± sqrt(1e8 − 1), the small one ≈ 5e-5.
    const QuadraticRoots<T> roots = solve_quadratic(T(1), T(-1e4), T(1));
    // The product of the roots is 1, so the small one is 1 / (1e4 + sqrt(1e8 − 1)), free of cancellation.
    const Reference exact_small = 1 / (Reference(1e4) + std::sqrt(Reference(1e8) - 1));
    CHECK(relative_error(roots.near, exact_small) <= 4 * Reference(std::numeric_limits<T>::epsilon()));
    // The textbook formula in T loses it completely in float.
    const T textbook = (T(2e4) - std::sqrt(T(4e8) - T(4))) / T(2);
    if constexpr (std::is_same_v<T, float>) CHECK(relative_error(textbook, exact_small) > Reference(0.1));
}

TEMPLATE_TEST_CASE("a vanishing quadratic coefficient gives the linear root", "[quadratic]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const QuadraticRoots<T> roots = solve_quadratic(T(0), T(2), T(-8));  // 4t − 8 = 0
    REQUIRE(roots.real);
    CHECK(roots.near == T(2));
    CHECK(roots.far == T(2));
    CHECK_FALSE(solve_quadratic(T(0), T(0), T(1)).real);
}

TEMPLATE_TEST_CASE("negative discriminants and NaN coefficients have no real root", "[quadratic]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    CHECK_FALSE(solve_quadratic(T(1), T(0), T(1)).real);
    CHECK_FALSE(solve_quadratic(T(1), std::numeric_limits<T>::quiet_NaN(), T(1)).real);
}

TEMPLATE_TEST_CASE("a double root is found once the discriminant is exactly zero", "[quadratic]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const QuadraticRoots<T> roots = solve_quadratic(T(1), T(-3), T(9));  // (t − 3)²
    REQUIRE(roots.real);
    CHECK(roots.near == T(3));
    CHECK(roots.far == T(3));
}
