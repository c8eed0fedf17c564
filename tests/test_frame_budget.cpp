// The viewer's frame-budget controller against a synthetic cost model.

#include <catch2/catch.hpp>

#include "common/frame_budget.hpp"

using whitted::cli::FrameBudget;
using whitted::cli::quality_ladder;

namespace {

/// Frame time of a level: proportional to pixels and growing with octaves and depth.
double cost_ms(std::size_t level, double heaviness) {
    const auto& q = quality_ladder[level];
    return heaviness * q.scale * q.scale * (1.0 + 0.15 * q.noise_octaves) * (0.8 + 0.04 * q.max_depth);
}

/// The best level whose cost fits the budget.
std::size_t best_fitting(double budget, double heaviness) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < quality_ladder.size(); ++i)
        if (cost_ms(i, heaviness) <= budget) best = i;
    return best;
}

}  // namespace

TEST_CASE("the ladder gets dearer at every step and ends at full quality", "[viewer][budget]") {
    for (std::size_t i = 1; i < quality_ladder.size(); ++i) CHECK(cost_ms(i, 1.0) > cost_ms(i - 1, 1.0));
    const auto& top = quality_ladder.back();
    const whitted::Settings realtime = whitted::preset("realtime");
    CHECK(top.scale == 1.0);
    CHECK(top.noise_octaves == realtime.material.noise_octaves);
    CHECK(top.max_depth == realtime.max_depth);
    CHECK(top.min_contribution == realtime.min_contribution);
}

TEST_CASE("while the view moves the budget holds the best level that fits", "[viewer][budget]") {
    for (double heaviness : {8.0, 20.0, 40.0, 90.0}) {
        const double budget = 16.0;
        FrameBudget b(budget);
        int over = 0;
        for (int frame = 0; frame < 200; ++frame) {
            const double ms = cost_ms(b.plan().level, heaviness);
            if (frame >= 50 && ms > budget) ++over;
            b.frame_done(ms, true, ms);
        }
        INFO("heaviness " << heaviness);
        // Settled: at most the occasional probe of the level above.
        CHECK(over <= 10);
        const std::size_t best = best_fitting(budget, heaviness);
        CHECK(b.level() + 1 >= best);
        CHECK(b.level() <= best);
    }
}

TEST_CASE("a scene that grows heavier lowers the level, and lighter raises it", "[viewer][budget]") {
    FrameBudget b(16.0);
    auto run = [&](double heaviness) {
        for (int frame = 0; frame < 100; ++frame) {
            const double ms = cost_ms(b.plan().level, heaviness);
            b.frame_done(ms, true, ms);
        }
        return b.level();
    };
    const std::size_t light = run(10.0);
    const std::size_t heavy = run(60.0);
    const std::size_t light_again = run(10.0);
    CHECK(heavy < light);
    // Back up, to within the one step the 15 % safety margin may hold back.
    CHECK(light_again > heavy);
    CHECK(light_again + 1 >= light);
}

TEST_CASE("a still view refines to full quality and accumulates the whole pattern once", "[viewer][budget]") {
    FrameBudget b(16.0, 250.0, 16);
    for (int frame = 0; frame < 50; ++frame) b.frame_done(cost_ms(b.plan().level, 60.0), true, 16.0);
    const std::size_t moving_level = b.level();
    REQUIRE(moving_level < quality_ladder.size() - 1);
    // Still, but not yet long enough.
    b.frame_done(10.0, false, 100.0);
    CHECK_FALSE(b.plan().accumulating);
    // Long enough: the top level, samples 0, 1, ..., 15, then done.
    b.frame_done(10.0, false, 200.0);
    REQUIRE(b.plan().accumulating);
    CHECK(b.plan().level == quality_ladder.size() - 1);
    for (unsigned s = 0; s < 16; ++s) {
        CHECK(b.plan().sample == s);
        CHECK_FALSE(b.plan().done);
        b.frame_done(60.0, false, 60.0);
    }
    CHECK(b.plan().done);  // after the 16th sample was rendered
    b.frame_done(60.0, false, 60.0);
    CHECK(b.plan().done);  // stays complete: nothing more is rendered
    CHECK(b.plan().sample == 15);
    // Moving again: back to the level that held the budget, accumulation dropped.
    b.frame_done(60.0, true, 60.0);
    CHECK_FALSE(b.plan().accumulating);
    CHECK(b.plan().level <= moving_level + 1);
}

TEST_CASE("a frame budget rejects nonsense", "[viewer][budget]") {
    CHECK_THROWS_WITH(FrameBudget(0.0), Catch::Contains("positive"));
    CHECK_THROWS_WITH(FrameBudget(16.0, 250.0, 0), Catch::Contains("at least one sample"));
}
