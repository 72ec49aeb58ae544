#pragma once
/// @file
/// @brief The legs between pre-approach points planned by T-RRT over the robot's estimated
/// social map (Sec. 3.3), then shortcut without increasing the mechanical work.

#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/planning/shortcut.hpp>
#include <proxemics/planning/trrt.hpp>

#include <cstdint>

namespace proxemics::experiment {

/// @brief A leg planner (see Robot): T-RRT inside the room over the estimated field, seeded per
/// leg, followed by shortcutting. When T-RRT does not solve a leg within its budget, the leg is
/// the straight segment and `reached` is false, so the failure shows in the outcome.
class TrrtLegs {
 public:
  /// @param room the sampling box [0, width] × [0, height]
  /// @param p the planner parameters (validated)
  TrrtLegs(const Room& room, const PlannerParameters& p)
      : settings_(p.settings()), shortcut_attempts_(p.shortcut_attempts) {
    room.validate();
    p.validate();
    box_.lower = Eigen::Vector2d(0.0, 0.0);
    box_.upper = Eigen::Vector2d(room.width, room.height);
  }

  LegResult operator()(const social::SocialField<double>& estimated, const Point& from,
                       const Point& to, std::uint64_t seed) const {
    planning::TrrtSettings s = settings_;
    s.seed = seed;
    const planning::Trrt<const social::SocialField<double>&> planner(estimated, box_, s);
    auto result = planner.solve(from, to);
    if (!result.solved()) return LegResult{{from, to}, false};
    Polyline path(result.path.begin(), result.path.end());
    if (shortcut_attempts_ > 0) {
      planning::ShortcutSettings sc;
      sc.attempts = shortcut_attempts_;
      sc.seed = seed ^ 0x5bd1e995ull;
      path = planning::shortcut(estimated, std::move(path), sc);
    }
    return LegResult{std::move(path), true};
  }

 private:
  planning::TrrtSettings settings_;
  planning::Box<2> box_;
  std::size_t shortcut_attempts_;
};

}  // namespace proxemics::experiment
