#pragma once
/// The get-up (issue 19) as an objective and as an evaluation. A trial: the world reset, the
/// robot toppled onto a side with a seeded variation of the fall, the get-up controller
/// (behavior::RunGetupEpisode) given `seconds` to bring it to a stand that lasts
/// stand_hold_s. GetupObjective decodes a parameter vector into the get-up skill of one side
/// (reduce::Parametrization of a seed, hold times included; with `symmetric` the right arm and
/// leg follow their mirrored left twins) and scores K trials by the mean GetupFitness.
/// EvaluateGetups is `ksobi getup evaluate`: the same trials, counted. Immutable and shared;
/// each worker owns its world.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/fall/getup_episode.h"
#include "ksobi/eval/backend.h"
#include "ksobi/eval/run_problem.h"
#include "ksobi/learn/world_config.h"
#include "ksobi/reduce/parametrization.h"

namespace ksobi::learn {

/// What changes a get-up trial's result besides the skills and the seed.
struct GetupTrialConfig {
  double seconds = 5;             ///< s from the get-up's start to the stand (issue 19: 5 s)
  double stand_hold_s = 1;        ///< s the stand must last
  double stand_tilt_deg = 30;     ///< deg: the torso up when it tilts less
  double stand_height_m = 0.30;   ///< m: and its centre is higher
  double stand_feet_share = 0.5;  ///< and the feet carry this share of the weight at least
  double pose_noise_deg = 5;      ///< deg: the fall pose's joints moved by up to this
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("seconds", s.seconds);
    v("stand_hold_s", s.stand_hold_s);
    v("stand_tilt_deg", s.stand_tilt_deg);
    v("stand_height_m", s.stand_height_m);
    v("stand_feet_share", s.stand_feet_share);
    v("pose_noise_deg", s.pose_noise_deg);
  }
  /// "" or what is wrong.
  std::string Validate() const;
  /// The episode of trial seed `trial_seed` from `from` (its fall variation seeded by it).
  behavior::GetupEpisodeConfig Episode(behavior::FallState from, uint64_t trial_seed) const;
};

/// One trial: `world` reset, robot 0 toppled onto `from`, the controller. `trace` (may be
/// empty) sees every cycle of the get-up.
behavior::GetupResult RunGetupTrial(sim::Simulator& world, const behavior::GetupSkills& skills,
                                    behavior::FallState from, const GetupTrialConfig& config,
                                    uint64_t trial_seed,
                                    std::function<void(const behavior::GetupTraceRow&)> trace = {});

/// The score of one get-up (larger is better): a success 10 + the seconds it left of
/// config.seconds (10 .. 15); a failure how near it came, 9.9 at most: 4.5 x min(1,
/// best_upright_z / stand_height_m) + 2 x (1 - min_tilt_deg / 90) + 2.4 x min(1,
/// longest_stand_s / stand_hold_s) + (max_face_down + 1) / 2 (a roll from the back onto the
/// front is on the way to a front get-up), at least 0.
double GetupFitness(const behavior::GetupResult& r, const GetupTrialConfig& config);

/// The sides of a comma-separated list of front, back, left, right and side (side: left, then
/// right); throws InputError naming `option` for another name or an empty list.
std::vector<behavior::FallState> ParseTrialSides(const std::string& list,
                                                 const std::string& option = "--from");
/// The side trial `trial` topples the robot onto: the list's sides in turn ("side": left on
/// even trials, right on odd ones).
behavior::FallState TrialSide(const std::string& list, int trial);

struct GetupObjectiveConfig {
  /// front | back | side: the side toppled onto (side: left and right in turn), the skill
  /// optimized (side: the left side's, mirrored for the right)
  std::string from = "back";
  /// the sides the trials topple the robot onto in turn (ParseTrialSides), "" for `from`: a
  /// front get-up optimized over "front,back,side" must also stand the robot that the back's
  /// and the side's skills tipped onto its front
  std::string trial_sides;
  GetupTrialConfig trial;
  int trials = 3;         ///< trials per candidate (mean fitness)
  bool symmetric = true;  ///< the right arm and leg mirror the left (half the parameters)
  double hold_max = 1.0;  ///< s, upper bound of the hold-time parameters
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("from", s.from);
    v("trial_sides", s.trial_sides);
    v("trial", s.trial);
    v("trials", s.trials);
    v("symmetric", s.symmetric);
    v("hold_max", s.hold_max);
  }
  /// "" or what is wrong, naming the option.
  std::string Validate() const;
  behavior::FallState side() const;
};

class GetupObjective final : public eval::RunProblem {
 public:
  /// `skills`: the seed pair; the one of config.from is the seed optimized, the other runs
  /// when a get-up rolls the robot over. Throws InputError for an invalid config or a seed
  /// that does not validate for `nao`.
  GetupObjective(const behavior::GetupSkills& skills, const robot::NaoDescription& nao,
                 GetupObjectiveConfig config);
  /// Workers, each with its own world from `make_world`. Evaluate(x, seed): kOk with the mean
  /// GetupFitness of trials TrialSeed(seed, 0..K-1); kFailed if x does not decode (a NaN);
  /// kRetry if a trial hit a world fault.
  eval::WorkerFactory Factory(sim::WorldFactory make_world) const;
  /// The skill pair a vector decodes to (the optimized side replaced); false with `error`.
  bool Decode(const std::vector<double>& x, behavior::GetupSkills* skills,
              std::string* error) const;
  const GetupObjectiveConfig& config() const { return config_; }
  /// the sides of the trials in turn (config.trial_sides, or config.from)
  const std::vector<behavior::FallState>& sides() const { return sides_; }
  const reduce::Parametrization& parametrization() const { return params_; }
  /// The optimized vector's size (the free parameters) and their names.
  int size() const { return static_cast<int>(free_.size()); }
  std::vector<std::string> Names() const;

  // RunProblem: the free parameters; the best candidate is RUN_DIR/best.json (the optimized
  // side's skill with the run's record in its metadata)
  std::vector<double> Initial() const override;
  std::vector<double> Lower() const override;
  std::vector<double> Upper() const override;
  std::vector<double> Units() const override;
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const eval::BestCandidate& b) const override;
  bool LoadBest(const std::string& dir, eval::BestCandidate* b) const override;

 private:
  std::vector<double> Pick(const std::vector<double>& full) const;

  GetupObjectiveConfig config_;
  behavior::GetupSkills skills_;
  std::vector<behavior::FallState> sides_;
  reduce::Parametrization params_;
  std::vector<int> free_;     ///< the parametrization's index of each free parameter
  std::vector<int> follows_;  ///< per parametrization index: the free one it follows
  std::vector<double> sign_;  ///< per parametrization index: +-1 (the mirror's sign)
};

/// `ksobi getup evaluate`: trials 0..N-1 (TrialSeed(seed, i)) in one world from `world`
/// (embedded, or a server), "side" alternating left (even) and right (odd).
struct GetupEvalConfig {
  std::string from = "back";  ///< front | back | side | left | right
  int trials = 10;
  int robot_type = 0;
  uint64_t seed = 1;
  std::string skills;  ///< directory of the get-up skills (behavior::LoadGetupSkills)
  GetupTrialConfig trial;
  WorldConfig world;
  std::string Validate() const;
};

struct GetupEvaluation {
  int trials = 0, successes = 0, faults = 0, lying_as_asked = 0;
  int not_toppled = 0;  ///< trials whose topple left the robot up (counted as failures)
  double success_rate = 0;
  double mean_time_s = 0;  ///< NaN if none stood
  double max_time_s = 0;   ///< NaN if none stood
  std::vector<behavior::FallState> asked;
  std::vector<behavior::GetupResult> runs;
  std::vector<uint64_t> trial_seeds;
  /// success_rate, mean_time_s (null if none), max_time_s, trials, successes, faults,
  /// not_toppled, lying_as_asked, runs [{from, lying, seed, success, time_to_stand_s, attempts,
  /// ...}].
  nlohmann::json ToJson() const;
};

/// Runs the evaluation; `trace(trial, row)` (may be empty) sees every cycle.
GetupEvaluation EvaluateGetups(
    const GetupEvalConfig& config,
    const std::function<void(int, const behavior::GetupTraceRow&)>& trace = {});

}  // namespace ksobi::learn
