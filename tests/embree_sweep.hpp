#pragma once
// Sweeps that hold EmbreeScene to Scene, hit for hit, at the extremes: random scenes
// of spheres, rotated finite cones, a plane and an unbounded cone, at scales 1e-4…1e7, rays from
// near and from 1e7 away, direction lengths 1e-30…1e30. Shared by tests/test_embree_exactness.cpp
// (which requires zero mismatches) and bench/embree_exactness.cpp (which counts them, for any
// version of the library, so a change can quote before and after).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <whitted/embree/embree_scene.hpp>
#include <whitted/whitted.hpp>

namespace sweep {

using namespace whitted;

template <class T>
using Ball = Object<Sphere<T>, SimpleMaterial<T>>;
template <class T>
using GlassBall = Object<Sphere<T>, GlassMaterial<T>>;
template <class T>
using PlacedCone = Object<Transformed<FiniteCone<T>>, SimpleMaterial<T>>;
template <class T>
using Floor = Object<Plane<T>, SimpleMaterial<T>>;
template <class T>
using Horn = Object<Transformed<Cone<T>>, SimpleMaterial<T>>;
template <class T>
using MixedScene = Scene<T, Ball<T>, GlassBall<T>, PlacedCone<T>, Floor<T>, Horn<T>>;

/// A deterministic generator (the same layout on every platform).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    double uniform(double lo = 0, double hi = 1) {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return lo + (hi - lo) * double(z >> 11) * 0x1p-53;
    }
    Vec3<double> unit() {
        for (;;) {
            const Vec3<double> v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double l2 = dot(v, v);
            if (l2 > 1e-4 && l2 <= 1) return v / std::sqrt(l2);
        }
    }
    Vec3<double> in_box(double half) { return {uniform(-half, half), uniform(-half, half), uniform(-half, half)}; }

private:
    std::uint64_t state_;
};

/// What a sweep scene looks like: `spheres` balls (every 8th one glass), `cones` rotated finite
/// cones, a floor and an unbounded cone, in a cube of half-side `scale` around `centre`.
struct Layout {
    double scale = 1;
    Vec3<double> centre{0, 0, 0};
    int spheres = 2000;
    int cones = 60;
    bool unbounded = true;
};

template <class T>
LightingProperties<T> plain(double grey) {
    LightingProperties<T> p;
    p.diffuse = Rgb<T>(T(grey));
    return p;
}

template <class T>
MixedScene<T> make_scene(const Layout& layout, std::uint64_t seed) {
    Rng rng(seed);
    MixedScene<T> s;
    const double k = layout.scale;
    auto at = [&](const Vec3<double>& v) { return Vec3<T>(layout.centre + v * k); };
    LightingProperties<T> glass = plain<T>(0.1);
    glass.transparency = Rgb<T>(T(0.5), T(0.7), T(0.9));
    for (int i = 0; i < layout.spheres; ++i) {
        const Vec3<T> c = at(rng.in_box(1));
        const T r = T(k * rng.uniform(0.005, 0.05));
        if (i % 8 == 7) s.add(GlassBall<T>{Sphere<T>(c, r), GlassMaterial<T>(glass), "glass"});
        else s.add(Ball<T>{Sphere<T>(c, r), SimpleMaterial<T>(plain<T>(0.5)), "ball"});
    }
    for (int i = 0; i < layout.cones; ++i) {
        const Vec3<double> axis = rng.unit();
        const Transform<T> place = Transform<T>::translation(at(rng.in_box(1))) *
                                   Transform<T>::rotation(Vec3<T>(axis), T(rng.uniform(0, std::numbers::pi))) *
                                   Transform<T>::scale(T(k * rng.uniform(0.02, 0.1)));
        s.add(PlacedCone<T>{Transformed<FiniteCone<T>>(finite_cone<T>(), place), SimpleMaterial<T>(plain<T>(0.4)), "cone"});
    }
    if (layout.unbounded) {
        s.add(Floor<T>{Plane<T>({0, 0, 1}, at({0, 0, -1.2})), SimpleMaterial<T>(plain<T>(0.3)), "floor"});
        const Transform<T> horn = Transform<T>::translation(at({0.3, -0.2, 1.3})) *
                                  Transform<T>::rotation({T(1), T(0), T(0)}, T(2.5)) * Transform<T>::scale(T(0.5));
        s.add(Horn<T>{Transformed<Cone<T>>(Cone<T>{}, horn), SimpleMaterial<T>(plain<T>(0.6)), "horn"});
    }
    s.add(PointLight<T>{at({0, 0, 3}), Rgb<T>(T(1))});
    return s;
}

/// Mismatches of one sweep, by kind.
struct Counts {
    long rays = 0, hits = 0;
    long nearest = 0;        ///< a different nearest hit (hit/miss, t, object or surface)
    long not_occluded = 0;   ///< occluded(ray, t of intersect) false in either scene
    long occluded = 0;       ///< occluded(ray, tmax) differs
    long transmitted = 0;    ///< transmittance differs
    long crashed = 0;        ///< a query threw
    long packet = 0;         ///< a lane of EmbreeScene's packet queries differs from its scalar query
    long total() const { return nearest + not_occluded + occluded + transmitted + crashed + packet; }
    Counts& operator+=(const Counts& o) {
        rays += o.rays; hits += o.hits; nearest += o.nearest; not_occluded += o.not_occluded;
        occluded += o.occluded; transmitted += o.transmitted; crashed += o.crashed; packet += o.packet;
        return *this;
    }
};

/// Where the rays of a sweep start and how long their directions are.
struct RaySet {
    double origin_distance = 0;  ///< 0: inside the scene's cube; else this far from its centre
    double direction_length = 1;
    int count = 2000;
};

/// EmbreeScene's packet queries (where this version of the library has them) against its scalar
/// ones, lane for lane and bit for bit: mismatching lanes.
template <class T, class EmbreeT>
long compare_packet(const EmbreeT& embree, const std::vector<Ray<T>>& rays, const std::vector<T>& tmaxes) {
    using P = Packet<T>;
    constexpr int W = Lanes<P>::size;
    if constexpr (!requires(const Ray<P>& r, const MaskOf<P>& m) { embree.template intersect_lanes<P>(r, m); }) {
        return 0;
    } else {
        long mismatches = 0;
        const MaterialOptions options;
        for (std::size_t first = 0; first + W <= rays.size(); first += W) {
            Ray<P> packet;
            MaskOf<P> active(true);
            for (int i = 0; i < W; ++i) {
                set_lane(packet.origin, i, rays[first + std::size_t(i)].origin);
                set_lane(packet.direction, i, rays[first + std::size_t(i)].direction);
                active[i] = i != W / 2 || first % 3 != 0;  // now and then an inactive lane
            }
            const auto hits = embree.template intersect_lanes<P>(packet, active);
            // The lane queries end at t = 1: scale each lane's direction so that its tmax is 1.
            Ray<P> shadow = packet;
            for (int i = 0; i < W; ++i) {
                const Ray<T>& r = rays[first + std::size_t(i)];
                set_lane(shadow.direction, i, r.direction * tmaxes[first + std::size_t(i)]);
            }
            const auto blocked = embree.template occluded_lanes<P>(shadow, active);
            const Rgb<P> through = embree.template transmittance_lanes<P>(shadow, active, options);
            for (int i = 0; i < W; ++i) {
                const Ray<T>& r = rays[first + std::size_t(i)];
                const Ray<T> s{r.origin, r.direction * tmaxes[first + std::size_t(i)]};
                if (!active[i]) {
                    mismatches += T(hits.t[i]) < infinity<T>() || blocked[i] || max_channel(lane(through, i)) > T(0);
                    continue;
                }
                const SceneHit<T> h = embree.intersect(r);
                const bool same = (T(hits.t[i]) < infinity<T>()) == h.hit() &&
                                  (!h.hit() || (T(hits.t[i]) == h.t && std::uint32_t(T(hits.type[i])) == h.type_index &&
                                                std::uint32_t(T(hits.index[i])) == h.object_index &&
                                                SurfaceId(T(hits.surface[i])) == h.surface));
                mismatches += !same;
                mismatches += bool(blocked[i]) != embree.occluded(s, T(1));
                mismatches += !(lane(through, i) == embree.transmittance(s, T(1), options));
            }
        }
        return mismatches;
    }
}

template <class T, class SceneT, class EmbreeT>
Counts compare(const SceneT& scene, const EmbreeT& embree, const Layout& layout, const RaySet& rays, std::uint64_t seed) {
    Rng rng(seed);
    Counts n;
    const MaterialOptions options;
    std::vector<Ray<T>> batch;
    std::vector<T> tmaxes;
    for (int i = 0; i < rays.count; ++i) {
        // Aim at a random point of the scene's cube (a random sphere's centre half the time),
        // so far rays still meet objects.
        const Vec3<double> target = layout.centre + rng.in_box(1) * layout.scale;
        const Vec3<double> origin = rays.origin_distance > 0 ? layout.centre + rng.unit() * rays.origin_distance
                                                             : layout.centre + rng.in_box(1.2) * layout.scale;
        Vec3<double> dir = target - origin;
        dir = dir * (rays.direction_length / length(dir));
        const Ray<T> ray{Vec3<T>(origin), Vec3<T>(dir)};
        ++n.rays;
        const SceneHit<T> a = scene.intersect(ray);
        const SceneHit<T> b = embree.intersect(ray);
        const bool same = a.hit() == b.hit() &&
                          (!a.hit() || (a.t == b.t && a.type_index == b.type_index && a.object_index == b.object_index &&
                                        a.surface == b.surface));
        n.nearest += !same;
        if (a.hit()) {
            ++n.hits;
            n.not_occluded += !scene.occluded(ray, a.t) || !embree.occluded(ray, a.t);
        }
        const T tmax = T(rng.uniform(0, 2) * layout.scale * (rays.origin_distance > 0 ? rays.origin_distance / layout.scale : 1) /
                         rays.direction_length);
        n.occluded += scene.occluded(ray, tmax) != embree.occluded(ray, tmax);
        n.transmitted += !(scene.transmittance(ray, tmax, options) == embree.transmittance(ray, tmax, options));
        batch.push_back(ray);
        tmaxes.push_back(tmax);
    }
    n.packet = compare_packet<T>(embree, batch, tmaxes);
    return n;
}

/// The whole sweep for one scalar type: scales, origins and direction lengths.
template <class T>
Counts run(int rays_per_case, void (*report)(const std::string&, const Counts&) = nullptr) {
    Counts all;
    std::uint64_t seed = 1;
    for (double scale : {1e-4, 1.0, 1e3, 1e7}) {
        for (double offset : {0.0, 1e6}) {
            Layout layout;
            layout.scale = scale;
            layout.centre = {offset, offset * 0.5, -offset * 0.25};
            // The scene must be representable: a float cube of side 1e-4 at 1e6 is one ulp.
            if (std::is_same_v<T, float> && offset > 0 && scale < 1) continue;
            auto scene = make_scene<T>(layout, seed++);
            const auto copy = scene;
            const EmbreeScene<T, Ball<T>, GlassBall<T>, PlacedCone<T>, Floor<T>, Horn<T>> embree(std::move(scene));
            for (double distance : {0.0, 1e7}) {
                for (double length : {1e-30, 1e-18, 1e-6, 1.0, 1e6, 1e18, 1e30}) {
                    const RaySet rays{distance > 0 ? distance + 3 * scale : 0.0, length, rays_per_case};
                    const Counts n = compare<T>(copy, embree, layout, rays, seed++);
                    if (report)
                        report("scale " + std::to_string(scale) + " offset " + std::to_string(offset) + " origins " +
                                   std::to_string(rays.origin_distance) + " |d| " + std::to_string(length),
                               n);
                    all += n;
                }
            }
        }
    }
    return all;
}

}  // namespace sweep
