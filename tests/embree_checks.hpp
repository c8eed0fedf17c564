#pragma once
// What EmbreeScene must answer as Scene does, asked of random rays: the checks that every
// Embree test (analytic shapes, meshes) holds a scene to.

#include <array>

#include <catch2/catch.hpp>

#include <whitted/embree/embree_scene.hpp>
#include <whitted/whitted.hpp>

#include "test_main_helpers.hpp"

namespace whitted::test {

/// Random rays from about `centre`: Scene's and EmbreeScene's nearest hits the same bit for bit,
/// and from each hit a shadow ray towards a random point, blocked and tinted alike.
template <class SceneT, class EmbreeT>
void check_hits_agree(const SceneT& scene, const EmbreeT& embree, const Vec3<typename SceneT::Scalar>& centre, double spread,
                      unsigned seed) {
    using T = typename SceneT::Scalar;
    test::Rng rng(seed);
    for (int i = 0; i < 3000; ++i) {
        const Ray<T> ray{centre + rng.in_box<T>(spread), rng.unit_vector<T>()};
        const SceneHit<T> a = scene.intersect(ray), b = embree.intersect(ray);
        REQUIRE(a.hit() == b.hit());
        if (a.hit()) {
            CHECK(a.t == b.t);
            CHECK(a.type_index == b.type_index);
            CHECK(a.object_index == b.object_index);
            CHECK(a.surface == b.surface);
            // A shadow ray from the hit towards a random point.
            const Vec3<T> p = ray.at(a.t) + rng.unit_vector<T>() * T(1e-3);
            const Ray<T> shadow{p, rng.in_box<T>(spread) + centre - p};
            CHECK(scene.occluded(shadow, T(1)) == embree.occluded(shadow, T(1)));
            const Rgb<T> ta = scene.transmittance(shadow, T(1), MaterialOptions{});
            const Rgb<T> tb = embree.transmittance(shadow, T(1), MaterialOptions{});
            CHECK(ta == tb);
        }
    }
}

/// Packets of random rays — some lanes inactive, some with a zero direction (invalid rays) —
/// asked of `embree` through its packet queries: every active lane's answer must be the answer
/// to its own ray, bit for bit (nearest hit, occlusion and transmittance up to t = 1); an
/// inactive lane meets nothing, is not blocked and lets no light through.
template <class EmbreeT>
void check_packet_queries_per_lane(const EmbreeT& embree, const Vec3<typename EmbreeT::Scalar>& centre, double spread,
                                   unsigned seed, int min_tinted) {
    using T = typename EmbreeT::Scalar;
    using P = Packet<T>;
    constexpr int W = Lanes<P>::size;
    test::Rng rng(seed);
    int hits = 0, blocked = 0, tinted = 0;
    for (int n = 0; n < 400; ++n) {
        std::array<Ray<T>, W> rays;
        MaskOf<P> active(false);
        const Vec3<T> origin = centre + rng.in_box<T>(spread);
        for (int i = 0; i < W; ++i) {
            // Packets from one origin (as shadow and camera rays are) and scattered ones.
            const Vec3<T> o = n % 2 == 0 ? origin : centre + rng.in_box<T>(spread);
            const Vec3<T> d = rng.uniform() < 0.05 ? Vec3<T>{} : rng.unit_vector<T>() * T(rng.uniform(0.5, 2 * spread));
            rays[std::size_t(i)] = Ray<T>{o, d};
            active[i] = rng.uniform() < 0.9;
        }
        const Ray<P> packet = gather_ray<P>([&](int i) { return rays[std::size_t(i)]; });
        const LaneHits<P> nearest = embree.template intersect_lanes<P>(packet, active);
        const MaskOf<P> occluded = embree.template occluded_lanes<P>(packet, active);
        const Rgb<P> through = embree.template transmittance_lanes<P>(packet, active, MaterialOptions{});
        for (int i = 0; i < W; ++i) {
            INFO("packet " << n << ", lane " << i);
            if (!active[i]) {
                CHECK(!(nearest.t[i] < infinity<T>()));
                CHECK(!occluded[i]);
                CHECK(lane(through, i) == Rgb<T>{T(0)});
                continue;
            }
            const Ray<T>& ray = rays[std::size_t(i)];
            const SceneHit<T> expected = embree.intersect(ray);
            const SceneHit<T> got = nearest.template scene_hit<T>(i);
            REQUIRE(got.hit() == expected.hit());
            if (expected.hit()) {
                ++hits;
                CHECK(got.t == expected.t);
                CHECK(got.type_index == expected.type_index);
                CHECK(got.object_index == expected.object_index);
                CHECK(got.surface == expected.surface);
            }
            const bool expected_blocked = embree.occluded(ray, T(1));
            CHECK(occluded[i] == expected_blocked);
            blocked += expected_blocked;
            const Rgb<T> expected_through = embree.transmittance(ray, T(1), MaterialOptions{});
            CHECK(lane(through, i) == expected_through);
            tinted += expected_through.r > T(0) && expected_through.r < T(1);
        }
    }
    // The rays met something, were blocked and passed glass often enough to test each query.
    CHECK(hits > 400);
    CHECK(blocked > 200);
    CHECK(tinted >= min_tinted);
}

}  // namespace whitted::test
