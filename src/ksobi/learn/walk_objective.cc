#include "ksobi/learn/walk_objective.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/json.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

using eval::EvalResult;
using eval::EvalStatus;

std::vector<WalkParamRange> DefaultWalkSpace() {
  return {{"phase_s", 0.08, 0.40, 0.01},
          {"swing_start_fraction", 0.0, 0.3, 0.02},
          {"swing_end_fraction", 0.6, 1.0, 0.02},
          {"step_height_m", 0.005, 0.06, 0.003},
          {"torso_drop_m", 0.02, 0.10, 0.005},
          {"foot_separation_m", 0.09, 0.16, 0.005},
          {"torso_forward_m", -0.03, 0.03, 0.003},
          {"torso_forward_per_step", -0.3, 0.5, 0.02},
          {"torso_lean_deg", -5, 15, 1},
          {"swing_toe_up_deg", -5, 10, 1},
          {"com_height_m", 0.15, 0.6, 0.02},
          {"sway_m", 0.0, 0.05, 0.003},
          {"max_step_forward_m", 0.02, 0.14, 0.005},
          {"max_step_backward_m", 0.01, 0.08, 0.005},
          {"max_step_sideways_m", 0.01, 0.08, 0.005},
          {"max_step_turn_deg", 5, 35, 2},
          {"step_smoothing", 0.1, 1.0, 0.05},
          {"max_step_change_forward_m", 0.005, 0.06, 0.003},
          {"max_step_change_sideways_m", 0.005, 0.06, 0.003},
          {"max_step_change_turn_deg", 2, 20, 1},
          {"start_phases", 0, 4, 0.25},
          {"tilt_pitch_gain", 0, 1, 0.05},
          {"tilt_roll_gain", 0, 1, 0.05},
          {"gyro_pitch_gain", 0, 0.2, 0.01},
          {"gyro_roll_gain", 0, 0.2, 0.01},
          {"gyro_yaw_gain", 0, 5, 0.1},
          {"max_yaw_correction_radps", 0.1, 1.5, 0.05},
          {"arm_swing_deg_per_m", -300, 300, 20}};
}

std::vector<WalkParamRange> WalkSpace(const std::vector<std::string>& keys) {
  return PickRanges(DefaultWalkSpace(), keys, "walk");
}

std::string WalkObjectiveConfig::Validate() const {
  if (trials < 1) return "--trials must be 1 or more";
  if (const std::string e = course_config.Validate(); !e.empty()) return "course: " + e;
  return "";
}

namespace {

class WalkWorker final : public eval::Worker {
 public:
  WalkWorker(const WalkObjective* objective, std::vector<std::unique_ptr<sim::Simulator>> worlds)
      : objective_(objective), worlds_(std::move(worlds)) {}

  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    EvalResult out;
    behavior::WalkParams p;
    if (!objective_->Decode(x, &p, &out.detail)) {
      out.status = EvalStatus::kFailed;
      out.fitness = -objective_->config().course_config.fall_penalty;
      out.penalty = -1e9;
      return out;
    }
    const WalkObjectiveConfig& c = objective_->config();
    double sum = 0;
    int falls = 0, runs = 0;
    // the same trials (their noise) in every world
    for (const auto& world : worlds_) {
      for (int i = 0; i < c.trials; ++i) {
        const behavior::CourseResult r = behavior::RunWalkCourse(
            *world, 0, p, objective_->course(), c.course_config, task::TrialSeed(seed, i));
        if (r.fault) {
          out.status = EvalStatus::kRetry;
          out.detail = "world fault: " + r.fault_what;
          return out;
        }
        sum += r.fitness;
        falls += r.fell;
        ++runs;
      }
    }
    out.fitness = sum / runs;
    if (falls) out.detail = std::to_string(falls) + " of " + std::to_string(runs) + " fell";
    return out;
  }

 private:
  const WalkObjective* objective_;
  std::vector<std::unique_ptr<sim::Simulator>> worlds_;
};

}  // namespace

WalkObjective::WalkObjective(nlohmann::json seed_json, int type, const std::string& source,
                             WalkObjectiveConfig config)
    : seed_json_(std::move(seed_json)),
      type_(type),
      seed_(behavior::WalkParamsFromJson(seed_json_, type, source)),
      course_(behavior::CourseByName(config.course)),
      space_(WalkSpace(config.keys)),
      config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty()) throw InputError(e);
}

std::vector<double> WalkObjective::Initial() const { return InitialOf(seed_, space_); }
std::vector<double> WalkObjective::Lower() const { return Lowers(space_); }
std::vector<double> WalkObjective::Upper() const { return Uppers(space_); }
std::vector<double> WalkObjective::Units() const { return learn::Units(space_); }

bool WalkObjective::Decode(const std::vector<double>& x, behavior::WalkParams* out,
                           std::string* error) const {
  behavior::WalkParams p = seed_;
  if (!SetRanges(x, space_, "walk", &p, error)) return false;
  if (const std::string e = p.Validate(); !e.empty()) {
    *error = e;
    return false;
  }
  *out = std::move(p);
  return true;
}

void WalkObjective::SaveSet(const behavior::WalkParams& p, const nlohmann::json& about,
                            const std::string& path) const {
  nlohmann::json j = behavior::WalkParamsToJson(p);
  if (const auto t = seed_json_.find("types"); t != seed_json_.end() && t->is_object()) {
    nlohmann::json others = *t;
    others.erase(std::to_string(type_));  // this type's set is the resolved one above
    if (!others.empty()) j["types"] = others;
  }
  if (!about.is_null()) j["about"] = about;
  WriteFileAtomic(path, j.dump(1) + "\n");
}

void WalkObjective::SaveBest(const std::string& dir, const std::vector<double>& x,
                             const eval::BestCandidate& b) const {
  behavior::WalkParams p;
  std::string error;
  if (!Decode(x, &p, &error)) return;
  const nlohmann::json record = {{"optimized_fitness", b.fitness},
                                 {"optimized_trial_seed", b.trial_seed},
                                 {"optimized_trials", config_.trials},
                                 {"optimized_generation", b.generation},
                                 {"optimized_run_seed", b.run_seed},
                                 {"course", config_.course},
                                 {"robot_type", type_}};
  SaveSet(p, record, dir + "/best.json");
  WriteBestRecord(dir, record);
}

bool WalkObjective::LoadBest(const std::string& dir, eval::BestCandidate* b) const {
  return ReadBestRecord(dir, b);
}

eval::WorkerFactory WalkObjective::Factory(sim::WorldFactory make_world) const {
  return Factory(std::vector<sim::WorldFactory>{std::move(make_world)});
}

eval::WorkerFactory WalkObjective::Factory(std::vector<sim::WorldFactory> make_worlds) const {
  KSOBI_CHECK(!make_worlds.empty());
  return [this, make_worlds = std::move(make_worlds)] {
    std::vector<std::unique_ptr<sim::Simulator>> worlds;
    for (const sim::WorldFactory& make : make_worlds) worlds.push_back(make());
    return std::make_unique<WalkWorker>(this, std::move(worlds));
  };
}

}  // namespace ksobi::learn
