#pragma once
/// The approach's two experiments, as seeded trials on several worlds (sim::RunTrials):
/// - the fixed box (thesis 6.2.3): start points uniform in a square of side box_m centred at
///   the ideal start point; the robot plants at once, stabilizes and kicks
///   (`ksobi approach experiment`);
/// - from anywhere: the robot starts 0.5-5 m from a ball lying at a random spot, at a random
///   heading, walks, plants, stabilizes and kicks at the goal centre (`ksobi approach
///   evaluate`).
/// A trial succeeds when it kicks without a failure and the ball goes at least min_fraction
/// of the kick's fixed-spot distance (measured in the same run by the kick task). The same
/// seed gives the same result on any number of threads.
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/approach/approach.h"
#include "ksobi/results/proportion.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct ApproachRunConfig {
  int trials = 100;
  uint64_t seed = 1;
  int threads = 1;
  double min_fraction = 0.8;  ///< of the reference distance: a shorter kick is short_kick
  int reference_trials = 20;  ///< fixed-spot kicks measuring the reference distance
  // the box experiment
  double box_m = 0.1;  ///< m, side of the square of start points
  double yaw_deg = 0;  ///< deg, start headings uniform in +- this
  // from anywhere
  double min_distance_m = 0.5, max_distance_m = 5;  ///< m from the ball
  bool both_feet = true;  ///< the kick and its mirror, the foot chosen by cost
  std::string Validate() const;
};

struct ApproachTrial {
  uint64_t seed = 0;
  ApproachStart start;
  ApproachResult result;
};

struct ApproachEvaluation {
  std::string experiment;  ///< "box" or "anywhere"
  std::string mode;        ///< the stabilization
  double box_m = 0;
  int trials = 0, successes = 0;
  int goals = 0;  ///< kicks that scored (the game stopped there)
  results::Proportion success;
  std::map<std::string, int> failures;  ///< by reason
  double mean_distance_m = 0;           ///< over the trials that kicked (no failure but short_kick)
  double mean_time_to_kick_s = 0;       ///< over the successes (NaN without)
  double mean_time_floor_s = 0;         ///< ApproachResult::time_floor_s over the same
  double mean_angle_error_deg = 0;      ///< over the trials that kicked
  double fall_rate = 0;
  double reference_distance_m = 0;  ///< the kick's fixed-spot mean distance
  double min_distance_m = 0;        ///< min_fraction x reference
  int plant_refusals = 0;           ///< plant_unreachable trials
  uint64_t seed = 0;
  std::vector<ApproachTrial> per_trial;
};

/// The kick's mean distance on its fixed spot (task::KickTask, the default noise) over
/// `trials` seeded trials, failures counting 0.
double ReferenceDistance(const sim::WorldFactory& make_world, const skill::Skill& kick, int trials,
                         uint64_t seed, int threads);

/// Where trial `i` of an experiment starts (from its seed alone).
ApproachStart BoxStart(const ApproachRunConfig& c, uint64_t trial_seed);
ApproachStart AnywhereStart(const ApproachRunConfig& c, uint64_t trial_seed);

/// One trial of an experiment (`anywhere`: from anywhere, else the box) from its seed alone:
/// its start (BoxStart, or AnywhereStart), RunApproach with a success needing min_fraction x
/// `reference_m`. `kicks`: the kick (and its mirror from anywhere), measured on this world.
ApproachTrial RunApproachTrial(sim::Simulator& world, const ApproachKicks& kicks,
                               const ApproachParams& params, const WalkParams& walk,
                               const ApproachRunConfig& config, bool anywhere, double reference_m,
                               uint64_t trial_seed, const ApproachTrace& trace = nullptr);

/// One trial's score for the optimization (larger is better): a success 1 + 0.25 x
/// min(1.5, distance / reference) (longer kicks are better), less 0.02 per second to the kick
/// from anywhere; a kick too short 0.5 x its fraction of the reference; any other failure 0.
double ApproachFitness(const ApproachResult& r, double reference_m, bool anywhere);

/// The fixed-box experiment and the approach from anywhere. InputError for a bad config.
/// `trace`, if given, gets every cycle of every trial, in trial order, after the trials.
using ApproachTrialTrace = std::function<void(int trial, const ApproachTraceRow&)>;
ApproachEvaluation RunBoxExperiment(const sim::WorldFactory& make_world, const skill::Skill& kick,
                                    const ApproachParams& params, const WalkParams& walk,
                                    const ApproachRunConfig& config,
                                    const ApproachTrialTrace& trace = nullptr);
ApproachEvaluation RunAnywhere(const sim::WorldFactory& make_world, const skill::Skill& kick,
                               const ApproachParams& params, const WalkParams& walk,
                               const ApproachRunConfig& config,
                               const ApproachTrialTrace& trace = nullptr);

/// Totals and means over trials already run.
ApproachEvaluation Summarize(std::string experiment, const ApproachParams& params,
                             const ApproachRunConfig& config, double reference_distance_m,
                             std::vector<ApproachTrial> trials);

/// Keys success_rate, ci95 ([lo, hi]), trials, successes, failures (by reason),
/// goals, mean_distance_m, mean_time_to_kick_s, time_floor_s, mean_angle_error_deg, fall_rate,
/// reference_distance_m, min_distance_m, experiment, stabilize, box_m, seed; with
/// `per_trial` one object per trial (seed, start, success, failure, distance_m, ...).
nlohmann::json ApproachEvaluationToJson(const ApproachEvaluation& e, bool per_trial = false);

}  // namespace ksobi::behavior
