#include "ksobi/learn/kickoff_objective.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/format.h"
#include "ksobi/optimize/cmaes.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {
namespace fs = std::filesystem;

namespace {

constexpr double kDelayScale = 0.1;  // the delay in units of 0.1 s

class KickoffWorker final : public eval::Worker {
 public:
  KickoffWorker(const KickoffObjective* o, std::unique_ptr<sim::Simulator> world)
      : objective_(o), world_(std::move(world)), task_(o->config().task) {}

  eval::EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    eval::EvalResult out;
    const KickoffObjectiveConfig& c = objective_->config();
    KickoffCandidate cand;
    std::string error;
    if (world_->num_robots() != 2) error = "the world must hold exactly the two players";
    if (!error.empty() || !objective_->Decode(x, &cand, &error)) {
      out.status = eval::EvalStatus::kFailed;
      out.fitness = c.fitness.failure_value;
      out.penalty = -1e9;
      out.detail = error;
      return out;
    }
    const task::KickoffPlayers players = cand.players();
    double sum = 0, survived = 0;
    int failures = 0;
    for (int i = 0; i < c.trials; ++i) {
      const task::KickoffResult r =
          task_.RunTrial(*world_, players, nullptr, task::TrialSeed(seed, i));
      if (r.failure == task::KickoffFailure::kWorldFault) {
        out.status = eval::EvalStatus::kRetry;
        out.detail = "world fault: " + r.detail;
        return out;
      }
      sum += task::KickoffFitness(c.fitness, r);
      if (r.failure != task::KickoffFailure::kNone) {
        ++failures;
        survived += r.duration;
        if (out.detail.empty())
          out.detail = std::string(task::KickoffFailureName(r.failure)) + ": " + r.detail;
      }
    }
    out.fitness = sum / c.trials;
    if (failures == c.trials) {
      out.status = eval::EvalStatus::kFailed;
      out.penalty = survived / c.trials;
    }
    return out;
  }

 private:
  const KickoffObjective* objective_;
  std::unique_ptr<sim::Simulator> world_;
  task::KickoffTask task_;
};

}  // namespace

std::string KickoffObjectiveConfig::Validate() const {
  if (const std::string e = task.Validate(); !e.empty()) return e;
  if (trials < 1) return "trials must be >= 1";
  if (!(toucher_step > 0) || !std::isfinite(toucher_step))
    return "toucher_step must be a finite number > 0";
  if (!(delay_min >= -60 && delay_min <= delay0 && delay0 <= delay_max && delay_max <= 60)) {
    return "the kicker delay must satisfy -60 <= delay_min <= delay0 <= delay_max <= 60 s";
  }
  return "";
}

task::KickoffPlayers KickoffCandidate::players() const {
  task::KickoffPlayers p;
  p.toucher = &toucher;
  p.toucher_start = toucher_start;
  p.kicker = &kicker;
  p.kicker_start = kicker_start;
  p.kicker_delay = kicker_delay;
  p.toucher_delay = SkillKickoffDelay(toucher);  // not optimized: the toucher's metadata
  return p;
}

KickoffObjective::KickoffObjective(std::shared_ptr<const reduce::Parametrization> toucher,
                                   std::shared_ptr<const reduce::Parametrization> kicker,
                                   KickoffObjectiveConfig config)
    : toucher_(std::move(toucher)), kicker_(std::move(kicker)), config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty())
    throw InputError("kickoff config", 0, e);
}

int KickoffObjective::toucher_size() const {
  return config_.optimize_toucher ? toucher_->size() : 0;
}

int KickoffObjective::size() const { return toucher_size() + kicker_->size() + 1; }

std::vector<double> KickoffObjective::Joined(const std::vector<double>& toucher,
                                             const std::vector<double>& kicker,
                                             double delay) const {
  std::vector<double> x(toucher.begin(), toucher.begin() + toucher_size());
  x.insert(x.end(), kicker.begin(), kicker.end());
  x.push_back(delay);
  return x;
}

std::vector<double> KickoffObjective::Initial() const {
  return Joined(toucher_->initial(), kicker_->initial(), config_.delay0);
}
std::vector<double> KickoffObjective::Lower() const {
  return Joined(toucher_->lower(), kicker_->lower(), config_.delay_min);
}
std::vector<double> KickoffObjective::Upper() const {
  return Joined(toucher_->upper(), kicker_->upper(), config_.delay_max);
}
std::vector<double> KickoffObjective::Units() const {
  std::vector<double> t = toucher_->units();
  for (double& u : t) u *= config_.toucher_step;
  return Joined(t, kicker_->units(), kDelayScale);
}

bool KickoffObjective::Decode(const std::vector<double>& x, KickoffCandidate* out,
                              std::string* error) const {
  if (static_cast<int>(x.size()) != size()) {
    if (error)
      *error =
          "expected " + std::to_string(size()) + " parameters, got " + std::to_string(x.size());
    return false;
  }
  const int nt = toucher_size();
  const std::vector<double> xt = config_.optimize_toucher
                                     ? std::vector<double>(x.begin(), x.begin() + nt)
                                     : toucher_->initial();
  const std::vector<double> xk(x.begin() + nt, x.end() - 1);
  double st[3], sk[3];
  KickoffCandidate c;
  if (!toucher_->Decode(xt, &c.toucher, st, error)) return false;
  if (!kicker_->Decode(xk, &c.kicker, sk, error)) return false;
  const double d = x.back();
  if (!std::isfinite(d)) {
    if (error) *error = "the kicker delay is not a number";
    return false;
  }
  c.toucher_start = {st[0], st[1], st[2]};
  c.kicker_start = {sk[0], sk[1], sk[2]};
  c.kicker_delay = std::clamp(d, config_.delay_min, config_.delay_max);
  *out = std::move(c);
  return true;
}

eval::WorkerFactory KickoffObjective::Factory(task::WorldFactory make_world) const {
  return [this, make_world = std::move(make_world)] {
    return std::make_unique<KickoffWorker>(this, make_world());
  };
}

void SaveCandidate(const KickoffCandidate& c, const std::string& toucher_path,
                   const std::string& kicker_path, const std::function<void(skill::Skill*)>& tag) {
  skill::Skill t = c.toucher, k = c.kicker;
  skill::SetStartPose(&t, c.toucher_start.dx, c.toucher_start.dy, c.toucher_start.yaw);
  skill::SetStartPose(&k, c.kicker_start.dx, c.kicker_start.dy, c.kicker_start.yaw);
  k.metadata[kMetaKickoffDelay] = ShortestDouble(c.kicker_delay);
  for (skill::Skill* s : {&t, &k}) tag(s);
  skill::SaveSkills(toucher_path, {t});
  skill::SaveSkills(kicker_path, {k});
}

void KickoffObjective::SaveBest(const std::string& dir, const std::vector<double>& x,
                                const eval::BestCandidate& b) const {
  KickoffCandidate c;
  std::string error;
  if (!Decode(x, &c, &error)) return;
  SaveCandidate(c, dir + "/best_toucher.json", dir + "/best_kicker.json",
                [&](skill::Skill* s) { eval::WriteBestMetadata(b, "kickoff", config_.trials, s); });
}

bool KickoffObjective::LoadBest(const std::string& dir, eval::BestCandidate* b) const {
  return eval::ReadBestMetadata(dir + "/best_kicker.json", b);
}

}  // namespace ksobi::learn
