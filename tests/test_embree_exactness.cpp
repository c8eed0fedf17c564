// EmbreeScene answers every query as Scene does, at every scale. The sweeps compare
// them hit for hit; the cases after them are the reported reproducers, each standing for a class
// of failures, and a long-double oracle checks that the hits both agree on are the true ones.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <limits>

#include "embree_sweep.hpp"
#include "test_main_helpers.hpp"

using namespace whitted;

namespace {

// The sanitizer build runs the same sweeps on fewer rays (its arithmetic is the release build's).
#if defined(__SANITIZE_ADDRESS__)
constexpr int rays_per_case = 40;
#else
constexpr int rays_per_case = 400;
#endif

void report(const std::string& what, const sweep::Counts& n) {
    if (n.total() == 0) return;
    std::cerr << (what + ": nearest ") << n.nearest << ", occluded(t_hit) false " << n.not_occluded << ", occluded "
              << n.occluded << ", transmittance " << n.transmitted << " of " << n.rays << " rays\n";
    UNSCOPED_INFO(what << ": nearest " << n.nearest << ", occluded(t_hit) false " << n.not_occluded << ", occluded "
                       << n.occluded << ", transmittance " << n.transmitted << " of " << n.rays << " rays");
}

/// 64 small spheres far from the object under test, so that Embree's BVH has inner nodes and
/// really culls boxes.
template <class T>
void add_crowd(sweep::MixedScene<T>& s, const Vec3<double>& where, double size) {
    sweep::Rng rng(99);
    for (int i = 0; i < 64; ++i)
        s.add(sweep::Ball<T>{Sphere<T>(Vec3<T>(where + rng.in_box(size)), T(size * 0.01)),
                             SimpleMaterial<T>(sweep::plain<T>(0.5)), "crowd"});
}

template <class T>
using Accelerated = EmbreeScene<T, sweep::Ball<T>, sweep::GlassBall<T>, sweep::PlacedCone<T>, sweep::Floor<T>, sweep::Horn<T>>;

template <class T>
sweep::Ball<T> ball(const Vec3<T>& c, T r) {
    return {Sphere<T>(c, r), SimpleMaterial<T>(sweep::plain<T>(0.5)), "ball"};
}

}  // namespace

TEMPLATE_TEST_CASE("EmbreeScene agrees with Scene hit for hit over scales, far origins and direction lengths",
                   "[embree][exact]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // The packet comparison runs wherever Embree takes this build's packets (4, 8, 16 lanes).
    static_assert(AnswersPackets<Accelerated<T>, Packet<T>> == embree_packet_width<Packet<T>>);
    const sweep::Counts n = sweep::run<T>(rays_per_case, report);
    INFO(n.rays << " rays, " << n.hits << " hits");
    CHECK(n.hits > n.rays / 10);  // the sweep really meets objects
    CHECK(n.nearest == 0);
    CHECK(n.not_occluded == 0);
    CHECK(n.occluded == 0);
    CHECK(n.transmitted == 0);
    CHECK(n.packet == 0);  // Embree's packet traversal: every lane as its scalar query
}

TEMPLATE_TEST_CASE("float boxes hold spheres a few ulps wide and spheres at 1e6 and 1e7", "[embree][exact]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    sweep::MixedScene<T> s;
    add_crowd(s, {-50, -50, -50}, 10);
    s.add(ball<T>({T(1e6), 0, 0}, T(0.33)));
    s.add(ball<T>({T(1e7), T(1e7), T(1e7)}, T(1e-6)));
    sweep::Rng rng(7);
    // Spheres of radius 2–9 ulps of their centre, near 1 and near 1e6.
    for (double c : {1.0, 1e6}) {
        for (int ulps = 2; ulps <= 9; ++ulps) {
            const T centre = T(c + 3 * ulps);
            const T r = T(ulps) * (std::nextafter(centre, T(2 * c + 100)) - centre);
            s.add(ball<T>({centre, T(-c), T(c)}, r));
        }
    }
    const auto copy = s;
    const Accelerated<T> embree(std::move(s));

    // The reproducers.
    const Ray<T> cap{{T(1e6 + 2), 0, 0}, {-1, 0, 0}};
    CHECK(copy.occluded(cap, T(1.68)));
    CHECK(embree.occluded(cap, T(1.68)));
    const Ray<T> tiny{{T(1e7 + 100), T(1e7 + 50), T(1e7 - 30)}, {-100, -50, 30}};
    const SceneHit<T> want = copy.intersect(tiny);
    REQUIRE(want.hit());
    CHECK(embree.intersect(tiny).t == want.t);

    // Rays into the caps of the thin spheres from nearby, and towards the tiny one.
    long rays = 0, mismatches = 0;
    auto check = [&](const Ray<T>& ray) {
        const SceneHit<T> a = copy.intersect(ray), b = embree.intersect(ray);
        ++rays;
        mismatches += a.hit() != b.hit() || a.t != b.t || a.object_index != b.object_index;
        if (a.hit()) mismatches += !embree.occluded(ray, a.t) + !copy.occluded(ray, a.t);
    };
    for (const auto& object : copy.template objects<sweep::Ball<T>>()) {
        if (object.name == "crowd") continue;
        const Vec3<T> c = object.shape.center();
        const double r = double(object.shape.radius());
        for (int i = 0; i < 500; ++i) {
            const Vec3<double> aim = Vec3<double>(c) + rng.unit() * (r * rng.uniform(0, 1.5));
            const Vec3<double> from = Vec3<double>(c) + rng.unit() * (r * rng.uniform(2, 1e4) + 1);
            check(Ray<T>{Vec3<T>(from), Vec3<T>(aim - from)});
        }
    }
    INFO(rays << " rays");
    CHECK(mismatches == 0);
}

TEST_CASE("double rays from 1e7 away find the nearest object, not one behind it", "[embree][exact]") {
    using T = double;
    sweep::MixedScene<T> s;
    add_crowd(s, {-40, -40, 0}, 10);
    s.add(ball<T>({25.03894462287569, 13.342000956627807, 10.312947140267603}, 0.55940519257645183));
    s.add(ball<T>({13.542623528250004, 5.9611572583423111, 10.439231204235078}, 0.25738648346137855));
    const auto copy = s;
    const Accelerated<T> embree(std::move(s));
    const Ray<T> ray{{9999975.3253306393, 6999994.6636527115, 23.714945389593211},
                     {-953129956.29006124, -667192470.19281602, -1263.833015591493}};
    const SceneHit<T> a = copy.intersect(ray), b = embree.intersect(ray);
    REQUIRE(a.hit());
    CHECK(a.object_index == 64);  // A, the first after the crowd
    CHECK(a.t == Approx(0.0104916964).epsilon(1e-7));
    CHECK(b.object_index == a.object_index);
    CHECK(b.t == a.t);
    CHECK(embree.occluded(ray, a.t));
}

TEMPLATE_TEST_CASE("every finite non-zero direction is valid in both scenes, and no ray aborts", "[embree][exact]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    sweep::MixedScene<T> s;
    add_crowd(s, {-40, -40, 0}, 10);
    s.add(ball<T>({0, 0, 0}, 1));
    const auto copy = s;
    const Accelerated<T> embree(std::move(s));
    // From the shortest direction whose hit distance 4/|d| is still finite to the longest.
    const T big = std::numeric_limits<T>::max() / T(4), small = T(16) / std::numeric_limits<T>::max();
    for (T length : {small, T(1e-30), T(1e-19), T(1e-18), T(1), T(1.8e18), T(1e19), T(1e30), big}) {
        INFO("|d| = " << length);
        const Ray<T> ray{{5, 0, 0}, {-length, 0, 0}};
        const SceneHit<T> a = copy.intersect(ray), b = embree.intersect(ray);
        REQUIRE(a.hit());  // the unit sphere, 4 units away: t = 4/|d|
        CHECK(double(a.t) == Approx(4.0 / double(length)).epsilon(1e-6));
        CHECK(b.t == a.t);
        CHECK(copy.occluded(ray, a.t));
        CHECK(embree.occluded(ray, a.t));
        CHECK_FALSE(embree.occluded(ray, a.t * T(0.999)));
    }
    // Zero, NaN and infinite directions and origins are invalid in both: no hit.
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = infinity<T>();
    for (const Ray<T>& bad : {Ray<T>{{5, 0, 0}, {0, 0, 0}}, Ray<T>{{5, 0, 0}, {nan, 0, 0}}, Ray<T>{{nan, 0, 0}, {-1, 0, 0}},
                              Ray<T>{{5, 0, 0}, {-inf, 0, 0}}, Ray<T>{{inf, 0, 0}, {-1, 0, 0}}}) {
        CHECK_FALSE(copy.intersect(bad).hit());
        CHECK_FALSE(embree.intersect(bad).hit());
        CHECK_FALSE(copy.occluded(bad, inf));
        CHECK_FALSE(embree.occluded(bad, inf));
    }
}

TEMPLATE_TEST_CASE("hits both scenes agree on are the true nearest hits (long-double oracle)", "[embree][exact]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using L = long double;
    // Spheres only: the oracle solves each sphere's quadratic in long double on the very same
    // (rounded) inputs, and decides only rays it can decide with a margin.
    for (double scale : {1e-4, 1.0, 1e4}) {
        sweep::MixedScene<T> s;
        sweep::Rng rng(std::uint64_t(scale * 1e4) + 5);
        for (int i = 0; i < 300; ++i) s.add(ball<T>(Vec3<T>(rng.in_box(scale)), T(scale * rng.uniform(0.02, 0.1))));
        const auto copy = s;
        const Accelerated<T> embree(std::move(s));
        const auto& balls = copy.template objects<sweep::Ball<T>>();
        long decided = 0, wrong = 0;
        for (int i = 0; i < 3000; ++i) {
            const Vec3<T> o(rng.in_box(1.5 * scale));
            const Vec3<T> d(rng.unit());
            L best = std::numeric_limits<L>::infinity(), second = best;
            std::size_t best_index = 0;
            bool ambiguous = false;
            for (std::size_t k = 0; k < balls.size(); ++k) {
                const Vec3<T> c = balls[k].shape.center();
                const L r = L(balls[k].shape.radius());
                const L fx = L(o.x) - L(c.x), fy = L(o.y) - L(c.y), fz = L(o.z) - L(c.z);
                const L a = L(d.x) * L(d.x) + L(d.y) * L(d.y) + L(d.z) * L(d.z);
                const L h = fx * L(d.x) + fy * L(d.y) + fz * L(d.z);
                const L disc = h * h - a * (fx * fx + fy * fy + fz * fz - r * r);
                if (std::fabs(disc) < 1e-3L * a * r * r) ambiguous = true;  // grazes a sphere
                if (disc < 0) continue;
                const L t0 = (-h - std::sqrt(disc)) / a, t1 = (-h + std::sqrt(disc)) / a;
                const L t = t0 > 0 ? t0 : t1;
                if (!(t > 0)) continue;
                if (std::fabs(t) < 1e-3L * r) ambiguous = true;  // starts on a surface
                if (t < best) { second = best; best = t; best_index = k; }
                else if (t < second) second = t;
            }
            if (ambiguous || (second - best) < 1e-3L * L(scale)) continue;
            ++decided;
            const SceneHit<T> a = copy.intersect({o, d}), b = embree.intersect({o, d});
            const bool oracle_hit = best < std::numeric_limits<L>::infinity();
            wrong += a.hit() != oracle_hit || b.hit() != oracle_hit ||
                     (oracle_hit && (a.object_index != best_index || b.object_index != best_index ||
                                     std::fabs(L(a.t) - best) > 1e-3L * L(scale)));
        }
        INFO("scale " << scale << ": " << decided << " rays decided");
        CHECK(decided > 2000);
        CHECK(wrong == 0);
    }
}
