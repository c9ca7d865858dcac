#include "ksobi/task/fitness.h"

#include <cmath>

#include "ksobi/common/check.h"

namespace ksobi::task {

std::vector<std::string> FitnessNames() { return {"initial", "accuracy", "air", "touch"}; }

std::string FitnessConfig::Validate() const {
  bool known = false;
  for (const auto& n : FitnessNames()) known |= n == name;
  if (!known) return "unknown fitness '" + name + "' (expected initial, accuracy, air or touch)";
  if (!(accuracy_width > 0)) return "accuracy_width must be > 0";
  if (!(goal_half_width > 0)) return "goal_half_width must be > 0";
  if (!(touch_weight > 0) || !std::isfinite(touch_weight))
    return "touch_weight must be a finite number > 0";
  return "";
}

void AdaptTaskToFitness(const FitnessConfig& f, KickTaskConfig* t) {
  if (f.name == "touch") {
    t->require_touch = true;
    t->single_touch = true;
  }
}

double Fitness(const FitnessConfig& c, const KickResult& r) {
  if (r.failure != Failure::kNone) return c.failure_value;
  const double x = r.distance();  // from the ball's spot (the centre spot by default)
  if (c.name == "initial") return x;
  if (c.name == "accuracy")
    return x * std::exp(-r.angle_offset_deg * r.angle_offset_deg / c.accuracy_width);
  if (c.name == "air") {
    if (!r.goal_path) return 0.0;
    return c.air_base + x + c.air_weight * r.air_distance;
  }
  if (c.name == "touch")
    return c.touch_base - c.touch_weight * (r.ball_final - r.ball_start).head<2>().norm();
  KSOBI_CHECK(false && "fitness not validated");
  return 0;
}

}  // namespace ksobi::task
