#include "ksobi/learn/getup_objective.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/error.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

using behavior::FallState;
using behavior::GetupResult;
using behavior::GetupSkills;

namespace {

bool IsRightLimb(int joint) {
  return (joint >= robot::kRae1 && joint <= robot::kRae4) ||
         (joint >= robot::kRle1 && joint <= robot::kRle6) || joint == robot::kRle7;
}

const skill::Skill& SeedOf(const GetupSkills& skills, const GetupObjectiveConfig& c) {
  if (const std::string e = c.Validate(); !e.empty())
    throw InputError("ksobi getup optimize", 0, e);
  return skills.For(c.side());
}

reduce::ReductionConfig Reduction(const GetupObjectiveConfig& c) {
  reduce::ReductionConfig r;
  r.drop_before_plant = false;
  r.optimize_holds = true;
  r.optimize_start = false;
  r.hold_max = c.hold_max;
  return r;
}

class GetupWorker final : public eval::Worker {
 public:
  GetupWorker(const GetupObjective* objective, std::unique_ptr<sim::Simulator> world)
      : objective_(objective), world_(std::move(world)) {}

  eval::EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    eval::EvalResult out;
    GetupSkills skills;
    std::string error;
    if (!objective_->Decode(x, &skills, &error)) {
      out.status = eval::EvalStatus::kFailed;
      out.fitness = 0;
      out.penalty = -1e9;
      out.detail = error;
      return out;
    }
    const GetupObjectiveConfig& c = objective_->config();
    double sum = 0;
    for (int i = 0; i < c.trials; ++i) {
      const GetupResult r =
          RunGetupTrial(*world_, skills, objective_->sides()[i % objective_->sides().size()],
                        c.trial, task::TrialSeed(seed, i));
      if (r.fault) {
        out.status = eval::EvalStatus::kRetry;
        out.detail = "world fault: " + r.fault_what;
        return out;
      }
      sum += GetupFitness(r, c.trial);
    }
    out.fitness = sum / c.trials;
    return out;
  }

 private:
  const GetupObjective* objective_;
  std::unique_ptr<sim::Simulator> world_;
};

}  // namespace

std::string GetupTrialConfig::Validate() const {
  if (!(seconds > 0)) return "--seconds must be positive";
  if (!(stand_hold_s >= 0)) return "--stand-hold must be 0 or more";
  if (!(stand_tilt_deg > 0 && stand_tilt_deg < 90)) return "--stand-tilt must be in (0, 90) deg";
  if (!(stand_height_m > 0)) return "--stand-height must be positive";
  if (!(stand_feet_share >= 0 && stand_feet_share <= 1)) return "--feet-share must be in [0, 1]";
  if (!(pose_noise_deg >= 0)) return "--pose-noise must be 0 or more";
  return "";
}

behavior::GetupEpisodeConfig GetupTrialConfig::Episode(FallState from, uint64_t trial_seed) const {
  behavior::GetupEpisodeConfig e;
  e.from = from;
  e.seconds = seconds;
  e.stand_hold_s = stand_hold_s;
  e.stand_tilt_deg = stand_tilt_deg;
  e.stand_height_m = stand_height_m;
  e.stand_feet_share = stand_feet_share;
  e.pose_noise_deg = pose_noise_deg;
  e.noise_seed = trial_seed == 0 ? 1 : trial_seed;
  return e;
}

GetupResult RunGetupTrial(sim::Simulator& world, const GetupSkills& skills, FallState from,
                          const GetupTrialConfig& config, uint64_t trial_seed,
                          std::function<void(const behavior::GetupTraceRow&)> trace) {
  world.Reset();
  behavior::GetupEpisodeConfig e = config.Episode(from, trial_seed);
  e.trace = std::move(trace);
  return behavior::RunGetupEpisode(world, 0, skills, e);
}

double GetupFitness(const GetupResult& r, const GetupTrialConfig& config) {
  if (r.success) return 10 + std::max(0.0, config.seconds - r.time_to_stand_s);
  const double up = std::min(1.0, r.best_upright_z / config.stand_height_m);
  const double tilt = std::max(0.0, 1 - r.min_tilt_deg / 90);
  const double held =
      config.stand_hold_s > 0 ? std::min(1.0, r.longest_stand_s / config.stand_hold_s) : 0;
  const double turned = std::clamp((r.max_face_down + 1) / 2, 0.0, 1.0);
  const double f = 4.5 * up + 2 * tilt + 2.4 * held + turned;
  return std::isfinite(f) ? std::max(0.0, f) : 0.0;
}

std::string GetupObjectiveConfig::Validate() const {
  if (from != "front" && from != "back" && from != "side")
    return "--from must be front, back or side";
  if (!trial_sides.empty()) {
    try {
      ParseTrialSides(trial_sides, "--trial-sides");
    } catch (const InputError& e) {
      return e.what();
    }
  }
  if (trials < 1) return "--trials must be 1 or more";
  if (!(hold_max > sim::kCycle)) return "--hold-max must be more than one cycle (0.02 s)";
  return trial.Validate();
}

FallState GetupObjectiveConfig::side() const {
  if (from == "side") return FallState::kLeft;
  return from == "front" ? FallState::kFront : FallState::kBack;
}

std::vector<FallState> ParseTrialSides(const std::string& list, const std::string& option) {
  std::vector<FallState> out;
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    const std::string name = list.substr(start, end - start);
    if (name == "side") {
      out.push_back(FallState::kLeft);
      out.push_back(FallState::kRight);
    } else if (name == "front" || name == "back" || name == "left" || name == "right") {
      out.push_back(behavior::FallStateFromName(name));
    } else {
      throw InputError(
          option, 0,
          "'" + name + "' in '" + list + "' is not a side (front, back, left, right or side)");
    }
    start = end + 1;
  }
  return out;
}

FallState TrialSide(const std::string& list, int trial) {
  const std::vector<FallState> sides = ParseTrialSides(list);
  return sides[trial % sides.size()];
}

GetupObjective::GetupObjective(const GetupSkills& skills, const robot::NaoDescription& nao,
                               GetupObjectiveConfig config)
    : config_(std::move(config)),
      skills_(skills),
      params_(reduce::Parametrization::Build(SeedOf(skills, config_), nao, Reduction(config_))) {
  sides_ = ParseTrialSides(config_.trial_sides.empty() ? config_.from : config_.trial_sides,
                           config_.trial_sides.empty() ? "--from" : "--trial-sides");
  const std::vector<reduce::Parameter>& p = params_.parameters();
  const int n = static_cast<int>(p.size());
  follows_.assign(n, -1);
  sign_.assign(n, 1.0);
  std::vector<int> free_index(n, -1);
  // the left (and unpaired) parameters are free; a right one follows its mirror
  for (int i = 0; i < n; ++i) {
    int twin = -1;
    if (config_.symmetric && p[i].kind == reduce::Parameter::Kind::kAngle &&
        IsRightLimb(p[i].joint)) {
      const int mj = robot::MirrorJoint(p[i].joint);
      for (int k = 0; k < n; ++k) {
        if (p[k].kind == reduce::Parameter::Kind::kAngle && p[k].joint == mj &&
            p[k].first == p[i].first && p[k].last == p[i].last) {
          twin = k;
          break;
        }
      }
    }
    if (twin < 0) {
      free_index[i] = static_cast<int>(free_.size());
      free_.push_back(i);
    } else {
      follows_[i] = twin;
      sign_[i] = robot::MirrorSign(p[i].joint);
    }
  }
  for (int i = 0; i < n; ++i)
    follows_[i] = follows_[i] < 0 ? free_index[i] : free_index[follows_[i]];
}

eval::WorkerFactory GetupObjective::Factory(sim::WorldFactory make_world) const {
  return [this, make_world = std::move(make_world)] {
    return std::make_unique<GetupWorker>(this, make_world());
  };
}

bool GetupObjective::Decode(const std::vector<double>& x, GetupSkills* skills,
                            std::string* error) const {
  if (x.size() != free_.size()) {
    if (error) *error = "expected " + std::to_string(free_.size()) + " parameters";
    return false;
  }
  // free parameter -> every parametrization entry it drives (mirrored offsets)
  const std::vector<double> init = params_.initial();
  std::vector<double> full(init.size());
  for (size_t i = 0; i < full.size(); ++i) {
    const int f = follows_[i];
    const double xv = x[f], base = init[free_[f]];
    full[i] = init[i] + sign_[i] * (xv - base);
  }
  skill::Skill s;
  if (!params_.Decode(full, &s, nullptr, error)) return false;
  *skills = skills_;
  skills->Set(config_.side(), std::move(s));
  return true;
}

std::vector<std::string> GetupObjective::Names() const {
  std::vector<std::string> out;
  for (int i : free_) out.push_back(params_.parameters()[i].name);
  return out;
}

std::vector<double> GetupObjective::Pick(const std::vector<double>& full) const {
  std::vector<double> out;
  for (int i : free_) out.push_back(full[i]);
  return out;
}

std::vector<double> GetupObjective::Initial() const { return Pick(params_.initial()); }
std::vector<double> GetupObjective::Lower() const { return Pick(params_.lower()); }
std::vector<double> GetupObjective::Upper() const { return Pick(params_.upper()); }
std::vector<double> GetupObjective::Units() const { return Pick(params_.units()); }

void GetupObjective::SaveBest(const std::string& dir, const std::vector<double>& x,
                              const eval::BestCandidate& b) const {
  GetupSkills s;
  std::string error;
  if (!Decode(x, &s, &error)) return;
  skill::Skill best = s.For(config_.side());
  eval::WriteBestMetadata(b, "getup", config_.trials, &best);
  best.metadata["getup_from"] = config_.from;
  skill::SaveSkills(dir + "/best.json", {best});
}

bool GetupObjective::LoadBest(const std::string& dir, eval::BestCandidate* b) const {
  return eval::ReadBestMetadata(dir + "/best.json", b);
}

std::string GetupEvalConfig::Validate() const {
  if (from != "front" && from != "back" && from != "side" && from != "left" && from != "right")
    return "--from must be front, back, side, left or right";
  if (trials < 1) return "--trials must be 1 or more";
  if (robot_type < 0 || robot_type > 4) return "--type must be 0..4";
  return trial.Validate();
}

GetupEvaluation EvaluateGetups(
    const GetupEvalConfig& config,
    const std::function<void(int, const behavior::GetupTraceRow&)>& trace) {
  if (const std::string e = config.Validate(); !e.empty())
    throw InputError("ksobi getup evaluate", 0, e);
  const GetupSkills skills = behavior::LoadGetupSkills(config.skills, config.robot_type);
  const std::unique_ptr<sim::Simulator> world = config.world.Factory(config.robot_type)();
  GetupEvaluation out;
  out.trials = config.trials;
  double sum = 0, max = 0;
  for (int i = 0; i < config.trials; ++i) {
    const FallState from = TrialSide(config.from, i);
    const uint64_t seed = task::TrialSeed(config.seed, i);
    std::function<void(const behavior::GetupTraceRow&)> row;
    if (trace) row = [&trace, i](const behavior::GetupTraceRow& r) { trace(i, r); };
    const GetupResult r = RunGetupTrial(*world, skills, from, config.trial, seed, row);
    // a trial whose topple left the robot up measures no get-up: not a success
    out.successes += r.success && r.toppled;
    out.not_toppled += !r.toppled;
    out.faults += r.fault;
    out.lying_as_asked += r.lying == from;
    if (r.success && r.toppled) {
      sum += r.time_to_stand_s;
      max = std::max(max, r.time_to_stand_s);
    }
    out.asked.push_back(from);
    out.runs.push_back(r);
    out.trial_seeds.push_back(seed);
  }
  out.success_rate = static_cast<double>(out.successes) / out.trials;
  out.mean_time_s = out.successes > 0 ? sum / out.successes : NAN;
  out.max_time_s = out.successes > 0 ? max : NAN;
  return out;
}

nlohmann::json GetupEvaluation::ToJson() const {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json runs_j = nlohmann::json::array();
  for (size_t i = 0; i < runs.size(); ++i) {
    const GetupResult& r = runs[i];
    runs_j.push_back(
        {{"from", behavior::FallStateName(asked[i])},
         {"lying", behavior::FallStateName(r.lying)},
         {"seed", trial_seeds[i]},
         {"toppled", r.toppled},
         {"success", r.success && r.toppled},
         {"time_to_stand_s", r.success && r.toppled ? nlohmann::json(r.time_to_stand_s) : nullptr},
         {"standing_at_end", r.standing_at_end},
         {"attempts", r.attempts},
         {"min_tilt_deg", r.min_tilt_deg},
         {"best_upright_z", r.best_upright_z},
         {"max_face_down", r.max_face_down},
         {"fault", r.fault}});
  }
  return {{"success_rate", success_rate},
          {"mean_time_s", num(mean_time_s)},
          {"max_time_s", num(max_time_s)},
          {"trials", trials},
          {"successes", successes},
          {"faults", faults},
          {"not_toppled", not_toppled},
          {"lying_as_asked", lying_as_asked},
          {"runs", runs_j}};
}

}  // namespace ksobi::learn
