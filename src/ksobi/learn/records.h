#pragma once
/// The recorded fields of the lower layers' configurations (common/record.h): what a run
/// writes to config.json and reads back on --resume. A field added to one of these structs
/// that changes a result is added here too (tests/records_test checks a round trip).

#include "ksobi/common/record.h"
#include "ksobi/eval/optimization_run.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/task/fitness.h"
#include "ksobi/task/kick_task.h"
#include "ksobi/task/kickoff_task.h"

namespace ksobi {

template <>
struct RecordFields<task::NoiseConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("start_xy", s.start_xy);
    v("start_yaw", s.start_yaw);
    v("ball_xy", s.ball_xy);
  }
};

template <>
struct RecordFields<task::KickTaskConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("settle", s.settle);
    v("time_limit", s.time_limit);
    v("ball_x", s.ball_x);
    v("target_x", s.target_x);
    v("target_y", s.target_y);
    v("fall_tilt_deg", s.fall_tilt_deg);
    v("fall_height", s.fall_height);
    v("backward_x", s.backward_x);
    v("still_distance", s.still_distance);
    v("still_time", s.still_time);
    v("air_height", s.air_height);
    v("after_skill", s.after_skill);
    v("stop_on_failure", s.stop_on_failure);
    v("require_touch", s.require_touch);
    v("single_touch", s.single_touch);
    v("slot_executor", s.slot_executor);
    v("noise", s.noise);
  }
};

template <>
struct RecordFields<task::FitnessConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("name", s.name);
    v("accuracy_width", s.accuracy_width);
    v("goal_x", s.goal_x);
    v("goal_half_width", s.goal_half_width);
    v("goal_height", s.goal_height);
    v("air_base", s.air_base);
    v("air_weight", s.air_weight);
    v("touch_base", s.touch_base);
    v("touch_weight", s.touch_weight);
    v("failure_value", s.failure_value);
  }
};

template <>
struct RecordFields<task::KickoffTaskConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("settle", s.settle);
    v("time_limit", s.time_limit);
    v("fall_tilt_deg", s.fall_tilt_deg);
    v("fall_height", s.fall_height);
    v("backward_x", s.backward_x);
    v("still_distance", s.still_distance);
    v("still_time", s.still_time);
    v("air_height", s.air_height);
    v("after_skills", s.after_skills);
    v("goal_margin", s.goal_margin);
    v("stop_on_failure", s.stop_on_failure);
    v("halfway_margin", s.halfway_margin);
    v("server_rule", s.server_rule);
    v("toucher_min_move", s.toucher_min_move);
    v("keeper_step", s.keeper_step);
    v("keeper_period", s.keeper_period);
    v("noise", s.noise);
  }
};

template <>
struct RecordFields<task::KickoffFitnessConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("base", s.base);
    v("air_weight", s.air_weight);
    v("failure_value", s.failure_value);
    v("goal_bonus", s.goal_bonus);
    v("goal_time_weight", s.goal_time_weight);
  }
};

template <>
struct RecordFields<reduce::ReductionConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("freeze_head", s.freeze_head);
    v("fuse", s.fuse);
    v("fuse_threshold_deg", s.fuse_threshold_deg);
    v("drop_before_plant", s.drop_before_plant);
    v("plant_keyframe", s.plant_keyframe);
    v("last_keyframe", s.last_keyframe);
    v("optimize_holds", s.optimize_holds);
    v("optimize_start", s.optimize_start);
    v("start_xy_range", s.start_xy_range);
    v("start_yaw_range", s.start_yaw_range);
    v("hold_min", s.hold_min);
    v("hold_max", s.hold_max);
  }
};

template <>
struct RecordFields<eval::OptimizeConfig> {
  template <class V, class S>
  static void Visit(V& v, S& s) {
    v("population", s.population);
    v("generations", s.generations);
    v("sigma0", s.sigma0);
    v("seed", s.seed);
    v("restarts", s.restarts);
  }
};

}  // namespace ksobi
