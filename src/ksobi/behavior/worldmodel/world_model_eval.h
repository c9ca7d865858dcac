#pragma once
/// How well the WorldModel knows the world (`ksobi worldmodel evaluate`): a robot walks
/// about the field (the go-to controller toward random targets, steered by its own
/// estimate once localized, its head panning) with a ball that is rolled past it now and then
/// and other robots standing about; each cycle its estimate is compared with the world's
/// ground truth. The world must give vision (SceneConfig::vision, or a network world) and
/// have the robots given (robot 0 walks).

#include <cstdint>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/behavior/worldmodel/world_model.h"

#include "ksobi/sim/scene.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct WorldModelEvalConfig {
  int trials = 4;
  uint64_t seed = 1;
  double seconds = 20;       ///< s of walking per trial (after a 1 s settle)
  double head_pan_deg = 60;  ///< the head's yaw swings +/- this (0: looks straight ahead)
  double head_pan_s = 4;     ///< s per swing
  double ball_every_s = 4;   ///< s between the ball's rolls past the robot
  double ball_seen_s = 1;    ///< s: the ball's error counts while seen this recently
  WorldModelConfig model;
  std::string Validate() const;
};

/// Mean and 95th percentile of a series; NaN for none.
struct ErrorStats {
  double mean = 0, p95 = 0;
  int n = 0;
};

struct WorldModelEvaluation {
  int trials = 0, falls = 0, faults = 0;
  uint64_t seed = 0;
  int cycles = 0;                 ///< cycles measured (all trials)
  double localized_fraction = 0;  ///< of the cycles, those with a localized estimate
  ErrorStats self_error_m;        ///< torso place, over the localized cycles
  ErrorStats heading_error_deg;   ///< torso heading, the same cycles
  ErrorStats ball_error_m;        ///< ball place, cycles with the ball seen within ball_seen_s
  double ball_seen_fraction = 0;  ///< of the localized cycles, those with such a ball
  ErrorStats player_error_m;      ///< the others' places, seen within 1 s (per player-cycle)
  double mean_fix_landmarks = 0;  ///< landmarks per vision fix
};

/// Runs the trials on a world of `make_world` (trial after trial), robot 0 walking with
/// `params`; `robots` are the world's robots (team and number, as the scene's), the others
/// standing at random places. InputError for a bad config or a world without the robots.
WorldModelEvaluation EvaluateWorldModel(const sim::WorldFactory& make_world,
                                        const WalkParams& params,
                                        const std::vector<sim::RobotSpec>& robots,
                                        const WorldModelEvalConfig& config);
/// The scene of an evaluation: 1 + `others` robots of `type`, robot 0 left number 1, the
/// others alternately right and left, with vision on.
sim::SceneConfig WorldModelEvalScene(int others, int type = 0);

/// Keys trials, seed, cycles, falls, faults, localized_fraction, self_error_m {mean, p95},
/// heading_error_deg {mean, p95}, ball_error_m {mean, p95}, ball_seen_fraction,
/// player_error_m {mean, p95}, mean_fix_landmarks (NaN as null).
nlohmann::json WorldModelEvaluationToJson(const WorldModelEvaluation& e);

}  // namespace ksobi::behavior
