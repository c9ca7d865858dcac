#include "ksobi/learn/kick_objective.h"

#include "ksobi/common/format.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::learn {

using eval::EvalResult;
using eval::EvalStatus;
using eval::Worker;

namespace {

class KickWorker final : public Worker {
 public:
  KickWorker(const KickObjective* objective, std::unique_ptr<sim::Simulator> world)
      : objective_(objective), world_(std::move(world)), task_(objective->config().task) {}

  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    EvalResult out;
    skill::Skill s;
    task::StartPose start;
    std::string error;
    if (!objective_->Decode(x, &s, &start, &error)) {
      out.status = EvalStatus::kFailed;
      out.fitness = objective_->config().fitness.failure_value;
      out.penalty = -1e9;
      out.detail = error;
      return out;
    }
    const KickObjectiveConfig& c = objective_->config();
    double sum = 0, survived = 0;
    int failures = 0;
    for (int i = 0; i < c.trials; ++i) {
      const task::KickResult r = task_.RunTrial(*world_, s, start, task::TrialSeed(seed, i), false);
      if (r.failure == task::Failure::kWorldFault) {
        out.status = EvalStatus::kRetry;
        out.detail = "world fault: " + r.detail;
        return out;
      }
      const double f = task::Fitness(c.fitness, r);
      sum += f;
      if (r.failure != task::Failure::kNone) {
        ++failures;
        survived += r.duration;
        if (out.detail.empty())
          out.detail = std::string(task::FailureName(r.failure)) + ": " + r.detail;
      }
    }
    out.fitness = sum / c.trials;
    if (failures == c.trials) {
      out.status = EvalStatus::kFailed;
      out.penalty = survived / c.trials;
    }
    return out;
  }

 private:
  const KickObjective* objective_;
  std::unique_ptr<sim::Simulator> world_;
  task::KickTask task_;
};

}  // namespace

KickObjective::KickObjective(std::shared_ptr<const reduce::Parametrization> params,
                             KickObjectiveConfig config)
    : params_(std::move(params)), config_(std::move(config)) {
  task::AdaptTaskToFitness(config_.fitness, &config_.task);
}

eval::WorkerFactory KickObjective::Factory(task::WorldFactory make_world) const {
  return [this, make_world = std::move(make_world)] {
    return std::make_unique<KickWorker>(this, make_world());
  };
}

void KickObjective::SaveBest(const std::string& dir, const std::vector<double>& x,
                             const eval::BestCandidate& b) const {
  skill::Skill best;
  task::StartPose start;
  std::string error;
  if (!Decode(x, &best, &start, &error)) return;
  skill::SetStartPose(&best, start.dx, start.dy, start.yaw);
  eval::WriteBestMetadata(b, config_.fitness.name, config_.trials, &best);
  if (config_.task.slot_executor) best.metadata[skill::kMetaExecutor] = "slot";
  skill::SaveSkills(dir + "/best.json", {best});
}

bool KickObjective::LoadBest(const std::string& dir, eval::BestCandidate* b) const {
  return eval::ReadBestMetadata(dir + "/best.json", b);
}

bool KickObjective::Decode(const std::vector<double>& x, skill::Skill* s, task::StartPose* start,
                           std::string* error) const {
  double st[3];
  if (!params_->Decode(x, s, st, error)) return false;
  start->dx = st[0];
  start->dy = st[1];
  start->yaw = st[2];
  return true;
}

}  // namespace ksobi::learn
