#pragma once
/// The thesis's fitness functions (sections 5.2, 5.4, 5.5), selected by name.

#include <string>
#include <vector>

#include "ksobi/task/kick_task.h"

namespace ksobi::task {

struct FitnessConfig {
  std::string name = "initial";   ///< initial | accuracy | air | touch
  double accuracy_width = 180.0;  ///< deg^2: accuracy = x * exp(-offset^2 / width)
  double goal_x = 15.0;           ///< m, the goal line the air kick must cross
  double goal_half_width = 1.05;  ///< m, between the posts
  double goal_height = 0.8;       ///< m, below the crossbar
  double air_base = 100.0;        ///< air = base + x + weight * air distance
  double air_weight = 2.0;
  double touch_base = 10.0;   ///< touch = base - weight * distance the ball moved (m)
  double touch_weight = 1.0;  ///< 1: the thesis's; larger asks for a smaller touch
  double failure_value = -1.0;
  std::string Validate() const;
};

/// Names of the known fitness functions.
std::vector<std::string> FitnessNames();
/// The fitness of one trial.
double Fitness(const FitnessConfig& config, const KickResult& r);
/// The task configuration a fitness needs (touch: require a single touch).
void AdaptTaskToFitness(const FitnessConfig& fitness, KickTaskConfig* task);

}  // namespace ksobi::task
