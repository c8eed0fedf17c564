#pragma once
// The viewer's adaptive quality: hold a target frame time while the view changes, refine at
// the user's settings and accumulate anti-aliasing samples while it stands still. The user's
// settings are the ceiling: the budget only ever lowers them, and only while the view moves.
//
// Quality moves along a ladder ordered by the measured speed/accuracy front (docs/tradeoff.md:
// for the lab scenes resolution and noise octaves buy the most time per unit of error lost,
// then depth); each level records its own measured frame time, so a step up is taken only when
// the level above is expected to fit. While still, the top level is rendered once per sample
// of a (0, 2)-sequence pattern and the frames are averaged, until the pattern is complete.
//
// The controller knows nothing of SDL or of the renderer: it is fed frame times and whether
// the view moved, and answers what to render next (tests/test_frame_budget.cpp drives it with
// a synthetic cost model).

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>

#include <whitted/render/settings.hpp>

namespace whitted::viewer {

struct QualityLevel {
    double scale;        ///< internal resolution as a fraction of the window
    int noise_octaves;
    int max_depth;
    double min_contribution;
};

/// Caps on the user's settings, cheapest first. The level above the last, `full_level`, is the
/// user's settings themselves.
inline constexpr std::array<QualityLevel, 7> reduced_levels{{
    {0.35, 1, 2, 0.05},
    {0.5, 1, 2, 0.05},
    {0.5, 2, 3, 0.03},
    {0.6, 2, 5, 0.01},
    {0.7, 4, 5, 0.01},
    {0.85, 4, 5, 0.01},
    {1.0, 2, 5, 0.01},
}};
inline constexpr std::size_t full_level = reduced_levels.size();
inline constexpr std::size_t level_count = reduced_levels.size() + 1;

class FrameBudget {
public:
    /// What to render next: the level, and when refining, which sample of the pattern.
    struct Plan {
        std::size_t level;
        bool accumulating;       ///< the view stands still: add a sample to the average
        unsigned sample;         ///< this frame's sample number when accumulating
        bool done;               ///< every sample of the pattern is averaged: nothing left to render
    };

    /// The viewer's refinement pattern: 64 samples per pixel.
    static constexpr unsigned pattern_samples = 64;

    /// `budget_ms` the target frame time; `user` the settings the user chose (the ceiling) and
    /// `scale` their internal resolution; `still_after_ms` how long the view must stand still
    /// before refining; `pattern` samples per pixel of the refined image.
    explicit FrameBudget(double budget_ms, const Settings& user, double scale = 1.0, double still_after_ms = 250.0,
                         unsigned pattern = pattern_samples)
        : budget_ms_(budget_ms), still_after_ms_(still_after_ms), pattern_(pattern), user_(user), user_scale_(scale) {
        if (!(budget_ms > 0.0)) throw std::invalid_argument("frame budget: the target frame time must be positive");
        if (pattern == 0) throw std::invalid_argument("frame budget: the sample pattern needs at least one sample");
        if (!(scale > 0.0 && scale <= 1.0)) throw std::invalid_argument("frame budget: the scale must lie in (0, 1]");
    }

    double budget_ms() const { return budget_ms_; }
    std::size_t level() const { return level_; }
    const Plan& plan() const { return plan_; }
    const Settings& user_settings() const { return user_; }

    /// Settings of the planned frame: the user's, capped by the plan's level while moving.
    Settings settings() const {
        Settings s = user_;
        s.samples_per_pixel = 1;
        if (plan_.level == full_level) return s;
        const QualityLevel& q = reduced_levels[plan_.level];
        s.material.noise_octaves = std::min(s.material.noise_octaves, q.noise_octaves);
        s.max_depth = std::min(s.max_depth, q.max_depth);
        s.min_contribution = std::max(s.min_contribution, q.min_contribution);
        return s;
    }
    /// Internal resolution of the planned frame, as a fraction of the window.
    double scale() const { return plan_.level == full_level ? user_scale_ : std::min(user_scale_, reduced_levels[plan_.level].scale); }

    /// Reports the frame just rendered (its time, at the plan's level), and plans the next one.
    const Plan& frame_done(double frame_ms, bool view_changed, double elapsed_ms) {
        rendered(frame_ms);
        return plan_frame(view_changed, elapsed_ms);
    }

    /// A level as it applies to the user's settings (the full level is those settings).
    QualityLevel quality(std::size_t i) const {
        const QualityLevel user{user_scale_, user_.material.noise_octaves, user_.max_depth, user_.min_contribution};
        if (i == full_level) return user;
        const QualityLevel& q = reduced_levels[i];
        return {std::min(q.scale, user.scale), std::min(q.noise_octaves, user.noise_octaves), std::min(q.max_depth, user.max_depth),
                std::max(q.min_contribution, user.min_contribution)};
    }


    /// The user chose other settings: they are the new ceiling, at once. Measured frame times
    /// no longer hold, and a refinement under way starts again.
    void set_user_settings(const Settings& user) {
        user_ = user;
        measured_ms_.fill(0.0);
        if (plan_.accumulating) plan_ = {full_level, true, 0, false};
    }

    /// The render time of the frame just planned.
    void rendered(double frame_ms) {
        ++frame_;
        if (!plan_.accumulating) {
            double& m = measured_ms_[plan_.level];
            const bool stale = m == 0.0 || frame_ - measured_at_[plan_.level] > stale_after_frames;
            m = stale ? frame_ms : 0.5 * m + 0.5 * frame_ms;
            measured_at_[plan_.level] = frame_;
        }
    }

    /// Plans the next frame: whether the view (camera, window, animation) changed since the last
    /// one, and the time since. (A changed setting is `set_user_settings`, not a moving view.)
    const Plan& plan_frame(bool view_changed, double elapsed_ms) {
        if (view_changed) {
            still_ms_ = 0.0;
            if (plan_.accumulating) plan_ = {level_, false, 0, false};  // motion resumes where it was
        } else {
            still_ms_ += elapsed_ms;
        }

        if (!view_changed && still_ms_ >= still_after_ms_) {
            // Refine: the user's settings, one pattern sample per frame, until the pattern is complete.
            if (!plan_.accumulating) {
                plan_ = {full_level, true, 0, false};
            } else if (!plan_.done) {
                if (plan_.sample + 1 >= pattern_) plan_.done = true;  // every sample is in the average
                else plan_.sample += 1;
            }
            return plan_;
        }

        // Moving: hold the budget. Down one level as soon as a frame is over it; up one when the
        // level above (as last measured, or estimated from this one) fits with a margin.
        const double now_ms = measured_ms_[level_];
        if (now_ms > budget_ms_ && level_ > 0) {
            --level_;
        } else if (level_ < full_level) {
            // A measurement of the level above goes stale as the scene changes (balls move, the
            // camera turns): after a while the estimate from this level is trusted instead.
            const bool fresh = measured_ms_[level_ + 1] > 0.0 && frame_ - measured_at_[level_ + 1] < stale_after_frames;
            const double above = fresh ? measured_ms_[level_ + 1] : now_ms * cost_ratio(level_);
            if (above < 0.85 * budget_ms_) ++level_;
        }
        plan_ = {level_, false, 0, false};
        return plan_;
    }

private:
    /// Expected cost of level i + 1 relative to level i: pixels times (roughly) octaves.
    double cost_ratio(std::size_t i) const {
        const QualityLevel a = quality(i), b = quality(i + 1);
        const double pixels = (b.scale * b.scale) / (a.scale * a.scale);
        const double octaves = (1.0 + 0.15 * b.noise_octaves) / (1.0 + 0.15 * a.noise_octaves);
        return pixels * octaves;
    }

    double budget_ms_;
    double still_after_ms_;
    unsigned pattern_;
    Settings user_;
    double user_scale_;
    std::size_t level_ = full_level;
    static constexpr unsigned long stale_after_frames = 30;
    std::array<double, level_count> measured_ms_{};
    std::array<unsigned long, level_count> measured_at_{};
    unsigned long frame_ = 0;
    double still_ms_ = 0.0;
    Plan plan_{full_level, false, 0, false};
};

}  // namespace whitted::viewer
