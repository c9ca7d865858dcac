#include "ksobi/learn/approach_objective.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/common/record.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

using behavior::StabilizeMode;
using eval::EvalResult;
using eval::EvalStatus;

std::vector<ApproachParamRange> AllApproachParams() {
  return {{"start_right_m", -0.04, 0.04, 0.005},
          {"start_forward_m", -0.07, 0.02, 0.005},
          {"plant_right_m", -0.03, 0.03, 0.004},
          {"plant_forward_m", -0.03, 0.03, 0.004},
          {"plant_ccw_deg", -10, 10, 1},
          {"plant_follow", 0, 1, 0.1},
          {"torso_right_m", -0.03, 0.03, 0.004},
          {"torso_forward_m", -0.03, 0.03, 0.004},
          {"plant.shift_s", 0.15, 0.8, 0.04},
          {"plant.swing_s", 0.15, 0.8, 0.04},
          {"plant.transfer_s", 0.15, 1.0, 0.05},
          {"plant.transfer_fraction", 0, 1, 0.08},
          {"plant.lift_m", 0.005, 0.05, 0.004},
          {"plant.shift_fraction", 0.4, 1.0, 0.05},
          {"stabilize_s", 0.2, 2.0, 0.1},
          {"to_kick_pose_s", 0.1, 1.0, 0.05},
          {"release_s", 0.05, 1.0, 0.05},
          {"com_forward_m", -0.03, 0.03, 0.003},
          {"com_left_m", -0.03, 0.03, 0.003},
          {"key_ankle_pitch_deg", -6, 6, 0.5},
          {"key_ankle_roll_deg", -6, 6, 0.5},
          {"key_hip_roll_deg", -6, 6, 0.5},
          {"stabilize.arm_weight", 0, 1, 0.1},
          {"stabilize.ankle_threshold_m", 0, 0.03, 0.003},
          {"stabilize.capture_gain", 0, 2, 0.1},
          {"stabilize.capture_gain_lateral", 0, 2, 0.1},
          {"stabilize.measured_gain", 0, 1, 0.05},
          {"stabilize.velocity_filter", 0.05, 1, 0.05},
          {"stabilize.velocity_deadband", 0, 0.2, 0.01},
          {"stabilize.max_rate_deg", 0.1, 3, 0.1},
          {"plant.swing_out_m", -0.02, 0.06, 0.005},
          {"box.left_m", 0, 0.08, 0.005},
          {"box.right_m", 0, 0.08, 0.005},
          {"box.front_m", 0, 0.08, 0.005},
          {"box.back_m", 0, 0.08, 0.005},
          {"box.ccw_deg", 1, 20, 1},
          {"box.cw_deg", 1, 20, 1},
          {"go_to.decel_mps2", 0.1, 2, 0.1},
          {"go_to.turn_gain", 0.5, 4, 0.2},
          {"nav_ball_dist_m", 0.2, 0.8, 0.05},
          {"near_ball_mps", 0.2, 0.7, 0.05},
          {"turn_slow_deg", 5, 90, 5}};
}

std::vector<ApproachParamRange> DefaultApproachSpace(StabilizeMode mode) {
  std::vector<std::string> keys = {"start_right_m",           "start_forward_m", "plant_right_m",
                                   "plant_forward_m",         "plant_ccw_deg",   "plant_follow",
                                   "plant.shift_s",           "plant.swing_s",   "plant.transfer_s",
                                   "plant.transfer_fraction", "plant.lift_m",    "stabilize_s",
                                   "to_kick_pose_s"};
  if (mode == StabilizeMode::kKeyframe) {
    keys.insert(keys.end(), {"key_ankle_pitch_deg", "key_ankle_roll_deg", "key_hip_roll_deg"});
  } else {
    keys.insert(keys.end(), {"com_forward_m", "com_left_m", "stabilize.arm_weight",
                             "stabilize.ankle_threshold_m", "release_s"});
    if (mode == StabilizeMode::kMomentum)
      keys.insert(keys.end(), {"stabilize.capture_gain", "stabilize.capture_gain_lateral",
                               "stabilize.measured_gain", "stabilize.velocity_filter"});
  }
  return ApproachSpace(keys, mode);
}

std::vector<ApproachParamRange> ApproachSpace(const std::vector<std::string>& keys,
                                              StabilizeMode mode) {
  if (keys.empty()) return DefaultApproachSpace(mode);
  return PickRanges(AllApproachParams(), keys, "approach");
}

std::string ApproachObjectiveConfig::Validate() const {
  if (experiment != "box" && experiment != "anywhere")
    return "the experiment must be box or anywhere";
  if (trials < 1) return "--trials must be 1 or more";
  behavior::ApproachRunConfig r = run;
  r.trials = trials;
  if (const std::string e = r.Validate(); !e.empty()) return e;
  if (!(reference_distance_m >= 0)) return "reference_distance_m must be 0 or more";
  return "";
}

namespace {

class ApproachWorker final : public eval::Worker {
 public:
  ApproachWorker(const ApproachObjective* o, const skill::Skill& kick,
                 const behavior::WalkParams& walk, std::unique_ptr<sim::Simulator> world)
      : objective_(o), walk_(walk), world_(std::move(world)) {
    const bool anywhere = o->config().experiment == "anywhere";
    kicks_ =
        behavior::MakeApproachKicks(kick, world_->description(0), walk_,
                                    anywhere && o->config().run.both_feet, &mirror_, world_.get());
  }

  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    EvalResult out;
    behavior::ApproachParams p;
    if (!objective_->Decode(x, &p, &out.detail)) {
      out.status = EvalStatus::kFailed;
      out.fitness = 0;
      out.penalty = -1e9;
      return out;
    }
    const ApproachObjectiveConfig& c = objective_->config();
    const bool anywhere = c.experiment == "anywhere";
    double sum = 0;
    int ok = 0;
    for (int i = 0; i < c.trials; ++i) {
      const behavior::ApproachTrial t =
          behavior::RunApproachTrial(*world_, kicks_, p, walk_, c.run, anywhere,
                                     c.reference_distance_m, task::TrialSeed(seed, i));
      if (t.result.fault) {
        out.status = EvalStatus::kRetry;
        out.detail = "world fault: " + t.result.detail;
        return out;
      }
      sum += behavior::ApproachFitness(t.result, c.reference_distance_m, anywhere);
      ok += t.result.success;
    }
    out.fitness = sum / c.trials;
    out.detail = std::to_string(ok) + " of " + std::to_string(c.trials) + " kicked";
    return out;
  }

 private:
  const ApproachObjective* objective_;
  behavior::WalkParams walk_;
  std::unique_ptr<sim::Simulator> world_;
  skill::Skill mirror_;
  behavior::ApproachKicks kicks_;
};

}  // namespace

ApproachObjective::ApproachObjective(behavior::ApproachParams seed, skill::Skill kick,
                                     behavior::WalkParams walk, ApproachObjectiveConfig config)
    : seed_(std::move(seed)),
      kick_(std::move(kick)),
      walk_(std::move(walk)),
      space_(ApproachSpace(config.keys, seed_.mode)),
      config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty()) throw InputError(e);
  if (const std::string e = seed_.Validate(); !e.empty()) throw InputError("the seed set: " + e);
}

std::vector<double> ApproachObjective::Initial() const { return InitialOf(seed_, space_); }
std::vector<double> ApproachObjective::Lower() const { return Lowers(space_); }
std::vector<double> ApproachObjective::Upper() const { return Uppers(space_); }
std::vector<double> ApproachObjective::Units() const { return learn::Units(space_); }

bool ApproachObjective::Decode(const std::vector<double>& x, behavior::ApproachParams* out,
                               std::string* error) const {
  behavior::ApproachParams p = seed_;
  if (!SetRanges(x, space_, "approach", &p, error)) return false;
  if (const std::string e = p.Validate(); !e.empty()) {
    *error = e;
    return false;
  }
  *out = std::move(p);
  return true;
}

void ApproachObjective::SaveSet(const behavior::ApproachParams& p, const nlohmann::json& about,
                                const std::string& path) {
  nlohmann::json j = behavior::ApproachParamsToJson(p);
  if (!about.is_null()) j["about"] = about;
  WriteFileAtomic(path, j.dump(1) + "\n");
}

void ApproachObjective::SaveBest(const std::string& dir, const std::vector<double>& x,
                                 const eval::BestCandidate& b) const {
  behavior::ApproachParams p;
  std::string error;
  if (!Decode(x, &p, &error)) return;
  const nlohmann::json record = {{"optimized_fitness", b.fitness},
                                 {"optimized_trial_seed", b.trial_seed},
                                 {"optimized_trials", config_.trials},
                                 {"optimized_generation", b.generation},
                                 {"optimized_run_seed", b.run_seed},
                                 {"experiment", config_.experiment},
                                 {"kick", kick_.name}};
  SaveSet(p, record, dir + "/best.json");
  WriteBestRecord(dir, record);
}

bool ApproachObjective::LoadBest(const std::string& dir, eval::BestCandidate* b) const {
  return ReadBestRecord(dir, b);
}

eval::WorkerFactory ApproachObjective::Factory(sim::WorldFactory make_world) const {
  return [this, make_world = std::move(make_world)] {
    return std::make_unique<ApproachWorker>(this, kick_, walk_, make_world());
  };
}

}  // namespace ksobi::learn
