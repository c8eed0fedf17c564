#pragma once
// The viewer's adaptive quality: hold a target frame time while the view changes, refine to
// full quality and accumulate anti-aliasing samples while it stands still.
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

namespace whitted::cli {

struct QualityLevel {
    double scale;        ///< internal resolution as a fraction of the window
    int noise_octaves;
    int max_depth;
    double min_contribution;
};

/// Cheapest first; the last is the viewer's full (realtime preset) quality.
inline constexpr std::array<QualityLevel, 8> quality_ladder{{
    {0.35, 1, 2, 0.05},
    {0.5, 1, 2, 0.05},
    {0.5, 2, 3, 0.03},
    {0.6, 2, 5, 0.01},
    {0.7, 4, 5, 0.01},
    {0.85, 4, 5, 0.01},
    {1.0, 2, 5, 0.01},
    {1.0, 4, 5, 0.01},
}};

class FrameBudget {
public:
    /// What to render next: the level, and when refining, which sample of the pattern.
    struct Plan {
        std::size_t level;
        bool accumulating;       ///< the view stands still: add a sample to the average
        unsigned sample;         ///< this frame's sample number when accumulating
        bool done;               ///< every sample of the pattern is averaged: nothing left to render
    };

    /// `budget_ms` the target frame time; `still_after_ms` how long the view must stand still
    /// before refining; `pattern` samples per pixel of the refined image.
    /// The viewer's refinement pattern: 64 samples per pixel.
    static constexpr unsigned pattern_samples = 64;

    explicit FrameBudget(double budget_ms, double still_after_ms = 250.0, unsigned pattern = pattern_samples)
        : budget_ms_(budget_ms), still_after_ms_(still_after_ms), pattern_(pattern) {
        if (!(budget_ms > 0.0)) throw std::invalid_argument("frame budget: the target frame time must be positive");
        if (pattern == 0) throw std::invalid_argument("frame budget: the sample pattern needs at least one sample");
        level_ = quality_ladder.size() - 1;
        for (std::size_t i = 0; i < quality_ladder.size(); ++i) measured_ms_[i] = 0.0;
    }

    double budget_ms() const { return budget_ms_; }
    std::size_t level() const { return level_; }
    const Plan& plan() const { return plan_; }

    /// Settings of the plan's level, starting from the user's.
    Settings settings(Settings base) const {
        const QualityLevel& q = quality_ladder[plan_.level];
        base.material.noise_octaves = std::min(base.material.noise_octaves, q.noise_octaves);
        base.max_depth = std::min(base.max_depth, q.max_depth);
        base.min_contribution = std::max(base.min_contribution, q.min_contribution);
        base.samples_per_pixel = 1;
        return base;
    }
    double scale() const { return quality_ladder[plan_.level].scale; }

    /// Reports the frame just rendered (its time, at the plan's level) and whether the view
    /// changed since, and plans the next frame.
    const Plan& frame_done(double frame_ms, bool view_changed, double elapsed_ms) {
        rendered(frame_ms);
        return plan_frame(view_changed, elapsed_ms);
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

    /// Plans the next frame: whether the view changed since the last one, and the time since.
    const Plan& plan_frame(bool view_changed, double elapsed_ms) {
        if (view_changed) {
            still_ms_ = 0.0;
            if (plan_.accumulating) plan_ = {level_, false, 0, false};  // motion resumes where it was
        } else {
            still_ms_ += elapsed_ms;
        }

        if (!view_changed && still_ms_ >= still_after_ms_) {
            // Refine: full quality, one pattern sample per frame, until the pattern is complete.
            if (!plan_.accumulating) {
                plan_ = {quality_ladder.size() - 1, true, 0, false};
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
        } else if (level_ + 1 < quality_ladder.size()) {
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
    static double cost_ratio(std::size_t i) {
        const QualityLevel& a = quality_ladder[i];
        const QualityLevel& b = quality_ladder[i + 1];
        const double pixels = (b.scale * b.scale) / (a.scale * a.scale);
        const double octaves = (1.0 + 0.15 * b.noise_octaves) / (1.0 + 0.15 * a.noise_octaves);
        return pixels * octaves;
    }

    double budget_ms_;
    double still_after_ms_;
    unsigned pattern_;
    std::size_t level_;
    static constexpr unsigned long stale_after_frames = 30;
    std::array<double, quality_ladder.size()> measured_ms_{};
    std::array<unsigned long, quality_ladder.size()> measured_at_{};
    unsigned long frame_ = 0;
    double still_ms_ = 0.0;
    Plan plan_{quality_ladder.size() - 1, false, 0, false};
};

}  // namespace whitted::cli
