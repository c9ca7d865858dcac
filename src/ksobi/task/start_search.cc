#include "ksobi/task/start_search.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"

namespace ksobi::task {

std::string StartSearchConfig::Validate() const {
  if (!std::isfinite(dx_from) || !std::isfinite(dx_to) || dx_to < dx_from)
    return "dx_from/dx_to: need dx_from <= dx_to";
  if (!std::isfinite(dx_step) || dx_step <= 0) return "dx_step: must be > 0";
  if (dy.empty()) return "dy: at least one offset";
  for (double v : dy) {
    if (!std::isfinite(v)) return "dy: offsets must be finite";
  }
  if (trials < 1) return "trials: must be >= 1";
  return "";
}

StartSearchResult SearchStartPose(const WorldFactory& make_world, const KickTask& task,
                                  const FitnessConfig& fitness, const skill::Skill& s,
                                  const StartPose& around, const StartSearchConfig& config,
                                  uint64_t seed, int threads) {
  if (const std::string e = config.Validate(); !e.empty()) throw InputError("start search", 0, e);
  StartSearchResult r;
  const int n =
      static_cast<int>(std::floor((config.dx_to - config.dx_from) / config.dx_step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    for (double ddy : config.dy) {
      StartSearchPoint p;
      p.pose = around;
      p.pose.dx += config.dx_from + i * config.dx_step;
      p.pose.dy += ddy;
      const Evaluation e =
          EvaluateSkill(make_world, task, fitness, s, p.pose, config.trials, seed, threads);
      p.fitness = e.fitness;
      p.failures = e.failures;
      if (r.grid.empty() || p.fitness > r.best_fitness) {
        r.best = p.pose;
        r.best_fitness = p.fitness;
      }
      r.grid.push_back(p);
    }
  }
  return r;
}

std::string StartSearchResult::ToJson() const {
  nlohmann::json g = nlohmann::json::array();
  for (const auto& p : grid) {
    g.push_back({{"dx", p.pose.dx},
                 {"dy", p.pose.dy},
                 {"yaw", p.pose.yaw},
                 {"fitness", p.fitness},
                 {"failures", p.failures}});
  }
  return nlohmann::json{{"best", {{"dx", best.dx}, {"dy", best.dy}, {"yaw", best.yaw}}},
                        {"best_fitness", best_fitness},
                        {"grid", g}}
             .dump(1) +
         "\n";
}

}  // namespace ksobi::task
