#pragma once
/// Keyframe sampling as a step (the thesis's KS): a teacher skill run live in the embedded
/// world, or a recorded trajectory, observed every k cycles into a seed skill, clamped to
/// the joint ranges, with the teacher's start pose; optionally without the keyframes before
/// the plant foot, starting at the teacher's plant pose. `ksobi observe` and the demo's first
/// step.

#include <string>
#include <vector>

#include "ksobi/sampling/sampler.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {

struct ObserveConfig {
  std::string teacher;                    ///< a teacher skill's file (a live teacher), or
  std::string recording;                  ///< a recorded trajectory's CSV
  std::string skill_name;                 ///< the teacher's name in its file
  std::vector<std::string> skill_params;  ///< a .skl teacher's parameter files
  task::StartPose recording_start;        ///< a recording's start pose
  sampling::SamplerConfig sampler;        ///< every, absolute (its name: seed_name)
  std::string seed_name;                  ///< "": the teacher's name + "_seed" ("recording_seed")
  int robot_type = 0;
  double settle = skill::kDefaultSettle;  ///< s the live teacher stands first
  uint64_t world_seed = 1;                ///< the live teacher's world
  /// Remove the keyframes before the plant and start at the teacher's plant pose: "never",
  /// "if found" (the demo), or "required" (an InputError without a plant pose).
  std::string trim = "never";
};

struct Observed {
  skill::Skill teacher;  ///< the live teacher (empty for a recording)
  skill::ExecutorKind executor = skill::ExecutorKind::kKeyframe;  ///< the teacher's
  task::StartPose teacher_start;
  sampling::SampleResult sampled;  ///< the sampler's result (before the trim)
  skill::Skill full;               ///< every sampled keyframe, clamped, at the teacher's start
  skill::Skill seed;               ///< full, trimmed if asked and possible
  task::StartPose seed_start;
  int clamped = 0;       ///< targets clamped to the joint ranges
  bool trimmed = false;  ///< seed starts at the plant keyframe
};

/// Observes; InputError for a bad teacher or recording, or a required trim without a plant.
Observed Observe(const ObserveConfig& config);

}  // namespace ksobi::learn
