// The viewer's frame-budget controller against a synthetic cost model.

#include <catch2/catch.hpp>

#include "viewer/frame_budget.hpp"

using whitted::Settings;
using whitted::viewer::FrameBudget;
using whitted::viewer::full_level;
using whitted::viewer::level_count;

namespace {

const Settings realtime = whitted::preset("realtime");

/// Frame time of a level: proportional to pixels and growing with octaves and depth.
double cost_ms(const FrameBudget& b, std::size_t level, double heaviness) {
    const auto q = b.quality(level);
    return heaviness * q.scale * q.scale * (1.0 + 0.15 * q.noise_octaves) * (0.8 + 0.04 * q.max_depth);
}

/// The best level whose cost fits the budget.
std::size_t best_fitting(const FrameBudget& b, double budget, double heaviness) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < level_count; ++i)
        if (cost_ms(b, i, heaviness) <= budget) best = i;
    return best;
}

}  // namespace

TEST_CASE("the ladder gets dearer at every step and ends at the user's settings", "[viewer][budget]") {
    const FrameBudget b(16.0, realtime);
    for (std::size_t i = 1; i < level_count; ++i) CHECK(cost_ms(b, i, 1.0) > cost_ms(b, i - 1, 1.0));
    const auto top = b.quality(full_level);
    CHECK(top.scale == 1.0);
    CHECK(top.noise_octaves == realtime.material.noise_octaves);
    CHECK(top.max_depth == realtime.max_depth);
    CHECK(top.min_contribution == realtime.min_contribution);
}

TEST_CASE("while the view moves the budget holds the best level that fits", "[viewer][budget]") {
    for (double heaviness : {8.0, 20.0, 40.0, 90.0}) {
        const double budget = 16.0;
        FrameBudget b(budget, realtime);
        int over = 0;
        for (int frame = 0; frame < 200; ++frame) {
            const double ms = cost_ms(b, b.plan().level, heaviness);
            if (frame >= 50 && ms > budget) ++over;
            b.frame_done(ms, true, ms);
        }
        INFO("heaviness " << heaviness);
        // Settled: at most the occasional probe of the level above.
        CHECK(over <= 10);
        const std::size_t best = best_fitting(b, budget, heaviness);
        CHECK(b.level() + 1 >= best);
        CHECK(b.level() <= best);
    }
}

TEST_CASE("a scene that grows heavier lowers the level, and lighter raises it", "[viewer][budget]") {
    FrameBudget b(16.0, realtime);
    auto run = [&](double heaviness) {
        for (int frame = 0; frame < 100; ++frame) {
            const double ms = cost_ms(b, b.plan().level, heaviness);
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

TEST_CASE("a still view refines at the user's settings and accumulates the whole pattern once", "[viewer][budget]") {
    FrameBudget b(16.0, realtime, 1.0, 250.0, 16);
    for (int frame = 0; frame < 50; ++frame) b.frame_done(cost_ms(b, b.plan().level, 60.0), true, 16.0);
    const std::size_t moving_level = b.level();
    REQUIRE(moving_level < full_level);
    // Still, but not yet long enough.
    b.frame_done(10.0, false, 100.0);
    CHECK_FALSE(b.plan().accumulating);
    // Long enough: the user's settings, samples 0, 1, ..., 15, then done.
    b.frame_done(10.0, false, 200.0);
    REQUIRE(b.plan().accumulating);
    CHECK(b.plan().level == full_level);
    CHECK(b.settings().max_depth == realtime.max_depth);
    CHECK(b.settings().material.noise_octaves == realtime.material.noise_octaves);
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

TEST_CASE("the user's settings are the ceiling: no level exceeds them, a still view uses them as they are",
          "[viewer][budget]") {
    Settings user = realtime;
    user.max_depth = 12;  // above every capped level
    user.material.noise_octaves = 1;  // below most
    user.min_contribution = 0.002;
    FrameBudget b(16.0, user, 0.5);
    for (int frame = 0; frame < 300; ++frame) {
        const double ms = cost_ms(b, b.plan().level, 40.0 + 30.0 * (frame % 7));
        b.frame_done(ms, true, ms);
        const Settings s = b.settings();
        CHECK(s.max_depth <= user.max_depth);
        CHECK(s.material.noise_octaves <= user.material.noise_octaves);
        CHECK(s.min_contribution >= user.min_contribution);
        CHECK(b.scale() <= 0.5);
    }
    b.frame_done(10.0, false, 1000.0);
    REQUIRE(b.plan().accumulating);
    const Settings refined = b.settings();
    CHECK(refined.max_depth == 12);
    CHECK(refined.material.noise_octaves == 1);
    CHECK(refined.min_contribution == 0.002);
    CHECK(b.scale() == 0.5);
}

TEST_CASE("a setting the user changes takes effect at once and restarts the refinement", "[viewer][budget]") {
    FrameBudget b(16.0, realtime, 1.0, 250.0, 16);
    b.frame_done(5.0, false, 1000.0);
    for (int frame = 0; frame < 5; ++frame) b.frame_done(5.0, false, 5.0);
    REQUIRE(b.plan().accumulating);
    REQUIRE(b.plan().sample > 0);
    Settings deeper = realtime;
    deeper.max_depth = realtime.max_depth + 2;  // two presses of ']'
    b.set_user_settings(deeper);
    CHECK(b.plan().accumulating);
    CHECK(b.plan().sample == 0);
    CHECK(b.settings().max_depth == realtime.max_depth + 2);
    // Also while moving: the next frame's settings follow the new ceiling.
    b.frame_done(5.0, true, 5.0);
    Settings shallow = realtime;
    shallow.max_depth = 1;
    b.set_user_settings(shallow);
    CHECK(b.settings().max_depth == 1);
}

TEST_CASE("a frame budget rejects nonsense", "[viewer][budget]") {
    CHECK_THROWS_WITH(FrameBudget(0.0, realtime), Catch::Contains("positive"));
    CHECK_THROWS_WITH(FrameBudget(16.0, realtime, 1.0, 250.0, 0), Catch::Contains("at least one sample"));
    CHECK_THROWS_WITH(FrameBudget(16.0, realtime, 0.0), Catch::Contains("scale"));
}
