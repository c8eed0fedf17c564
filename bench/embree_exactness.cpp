// Counts where EmbreeScene and Scene disagree over the sweeps of tests/embree_sweep.hpp, by the
// classes of disagreement, for whatever version of the library it is compiled against: build it
// against an older include tree to quote "before" (define WHITTED_SWEEP_NO_LONG_DIRECTIONS there:
// directions of 1.8e18 and more aborted inside Embree).
//
//   whitted-embree-exactness [rays per case]

#include <cstdio>
#include <cstdlib>
#include <string>

#include "../tests/embree_sweep.hpp"

namespace {

template <class T>
void sweep_type(const char* name, int rays) {
    std::uint64_t seed = 1;
    for (double distance : {0.0, 1e7}) {
        sweep::Counts near_lengths, long_lengths, short_lengths;
        for (double scale : {1e-4, 1.0, 1e3, 1e7}) {
            for (double offset : {0.0, 1e6}) {
                if (std::is_same_v<T, float> && offset > 0 && scale < 1) continue;
                sweep::Layout layout;
                layout.scale = scale;
                layout.centre = {offset, offset * 0.5, -offset * 0.25};
                auto scene = sweep::make_scene<T>(layout, seed++);
                const auto copy = scene;
                const whitted::EmbreeScene<T, sweep::Ball<T>, sweep::GlassBall<T>, sweep::PlacedCone<T>, sweep::Floor<T>,
                                           sweep::Horn<T>>
                    embree(std::move(scene));
                for (double length : {1e-30, 1e-18, 1e-6, 1.0, 1e6, 1e18, 1e30}) {
#if defined(WHITTED_SWEEP_NO_LONG_DIRECTIONS)
                    if (length >= 1e18) continue;
#endif
                    const sweep::RaySet set{distance > 0 ? distance + 3 * scale : 0.0, length, rays};
                    const sweep::Counts n = sweep::compare<T>(copy, embree, layout, set, seed++);
                    (length < 1e-17 ? short_lengths : length > 1e17 ? long_lengths : near_lengths) += n;
                }
            }
        }
        auto print = [&](const char* lengths, const sweep::Counts& n) {
            std::printf("%-6s origins %-8s |d| %-12s rays %7ld hits %7ld | nearest %5ld  occluded(t_hit) false %5ld  "
                        "occluded %5ld  transmittance %5ld  packet lanes %5ld\n",
                        name, distance > 0 ? "1e7 away" : "near", lengths, n.rays, n.hits, n.nearest, n.not_occluded, n.occluded,
                        n.transmitted, n.packet);
        };
        print("1e-6..1e6", near_lengths);
        print("<=1e-18", short_lengths);
        print(">=1e18", long_lengths);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const int rays = argc > 1 ? std::atoi(argv[1]) : 400;
    sweep_type<float>("float", rays);
    sweep_type<double>("double", rays);
}
