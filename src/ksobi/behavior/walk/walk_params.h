#pragma once
/// The walk engine's parameter set: constant during a walk, shared between robots of a type.
/// One JSON object per set (data/walk/normal.json, sprint.json, approach.json), every key with
/// its unit in its name; a set may hold per-robot-type overrides under "types". See
/// docs/walk.md and data/walk/README.md for what every key does.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ksobi::behavior {

struct WalkParams {
  std::string name = "normal";  ///< the set's name (normal, sprint, approach, ...)

  // timing and posture
  double phase_s = 0.30;                ///< s, one step (one support phase)
  double swing_start_fraction = 0.10;   ///< of the phase: the swing foot leaves the ground
  double swing_end_fraction = 0.90;     ///< of the phase: the swing foot is down again
  double step_height_m = 0.025;         ///< m, the swing foot's highest lift
  double torso_drop_m = 0.045;          ///< m, the soles this much nearer the torso than with
                                        ///< straight legs (the knee bend)
  double foot_separation_m = 0.11;      ///< m, between the sole centres when standing
  double torso_forward_m = 0.0;         ///< m, the torso centre ahead of the feet's middle
  double torso_forward_per_step = 0.0;  ///< m per m of forward step, added to torso_forward_m
  double torso_lean_deg = 0.0;          ///< deg, the torso pitched forward (negative: back)
  double swing_toe_up_deg = 0.0;        ///< deg, the swing foot's toes lifted at mid-swing

  // the lateral centre-of-mass shift (linear inverted pendulum)
  double com_height_m = 0.26;  ///< m, the pendulum's height: k = sqrt(g / com_height_m)
  double sway_m = 0.02;        ///< m, the torso's largest sideways shift toward the stance foot

  // step sizes (per phase: the torso's travel in one step) and their smoothing
  double max_step_forward_m = 0.05;          ///< m per phase, forward
  double max_step_backward_m = 0.035;        ///< m per phase, backward
  double max_step_sideways_m = 0.035;        ///< m per phase, either side
  double max_step_turn_deg = 15.0;           ///< deg per phase, either way
  double step_smoothing = 0.5;               ///< of the gap to the requested step closed per phase
  double max_step_change_forward_m = 0.02;   ///< m, largest change of the forward step per phase
  double max_step_change_sideways_m = 0.02;  ///< m, per phase
  double max_step_change_turn_deg = 8.0;     ///< deg, per phase
  double start_phases = 1.0;  ///< phases in which the sway and the lift grow from 0 at a start
  double stop_speed_fraction = 0.05;  ///< of the largest steps: below this a zero request stops

  // feedback from the gyro and accelerometer (never ground truth)
  double imu_acc_weight = 0.05;  ///< per cycle, the accelerometer's weight in the tilt filter
  /// m/s^2: an accelerometer reading whose magnitude is further than this from g is not a
  /// tilt (a foot strike's spike: rcssserver3d's ACC reads up to 26 m/s^2 and below 0 up) and
  /// is left out of the filter for that cycle
  double imu_acc_tolerance_mps2 = 2.5;
  double tilt_pitch_gain = 0.2;  ///< of the measured forward tilt error undone by the feet
  double tilt_roll_gain = 0.2;   ///< of the measured sideways tilt error undone by the feet
  double gyro_pitch_gain = 0.0;  ///< deg of stance ankle pitch per deg/s of forward tilt rate
  double gyro_roll_gain = 0.0;   ///< deg of stance ankle roll per deg/s of sideways tilt rate
  double gyro_yaw_gain = 0.0;    ///< rad/s of turn per rad of heading error (the gyro's z
                                 ///< integrated against the requested turn)
  double max_yaw_correction_radps = 0.3;  ///< rad/s, the largest turn that feedback adds
  double tilt_slow_deg = 8.0;             ///< deg of tilt error from which the steps shrink
  double tilt_stop_deg = 20.0;            ///< deg of tilt error at which the steps are 0

  // arms and head, held
  double arm_shoulder_pitch_deg = -90.0;  ///< deg, both shoulders (-90: arms hanging)
  double arm_shoulder_roll_deg = 8.0;     ///< deg, outward (mirrored for the right arm)
  double arm_elbow_yaw_deg = 0.0;         ///< deg, mirrored for the right arm
  double arm_elbow_roll_deg = 0.0;        ///< deg, inward bend (mirrored for the right arm)
  double arm_swing_deg_per_m = 0.0;  ///< deg of shoulder pitch per m of the opposite foot's lead

  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("name", s.name);
    v("phase_s", s.phase_s);
    v("swing_start_fraction", s.swing_start_fraction);
    v("swing_end_fraction", s.swing_end_fraction);
    v("step_height_m", s.step_height_m);
    v("torso_drop_m", s.torso_drop_m);
    v("foot_separation_m", s.foot_separation_m);
    v("torso_forward_m", s.torso_forward_m);
    v("torso_forward_per_step", s.torso_forward_per_step);
    v("torso_lean_deg", s.torso_lean_deg);
    v("swing_toe_up_deg", s.swing_toe_up_deg);
    v("com_height_m", s.com_height_m);
    v("sway_m", s.sway_m);
    v("max_step_forward_m", s.max_step_forward_m);
    v("max_step_backward_m", s.max_step_backward_m);
    v("max_step_sideways_m", s.max_step_sideways_m);
    v("max_step_turn_deg", s.max_step_turn_deg);
    v("step_smoothing", s.step_smoothing);
    v("max_step_change_forward_m", s.max_step_change_forward_m);
    v("max_step_change_sideways_m", s.max_step_change_sideways_m);
    v("max_step_change_turn_deg", s.max_step_change_turn_deg);
    v("start_phases", s.start_phases);
    v("stop_speed_fraction", s.stop_speed_fraction);
    v("imu_acc_weight", s.imu_acc_weight);
    v("imu_acc_tolerance_mps2", s.imu_acc_tolerance_mps2);
    v("tilt_pitch_gain", s.tilt_pitch_gain);
    v("tilt_roll_gain", s.tilt_roll_gain);
    v("gyro_pitch_gain", s.gyro_pitch_gain);
    v("gyro_roll_gain", s.gyro_roll_gain);
    v("gyro_yaw_gain", s.gyro_yaw_gain);
    v("max_yaw_correction_radps", s.max_yaw_correction_radps);
    v("tilt_slow_deg", s.tilt_slow_deg);
    v("tilt_stop_deg", s.tilt_stop_deg);
    v("arm_shoulder_pitch_deg", s.arm_shoulder_pitch_deg);
    v("arm_shoulder_roll_deg", s.arm_shoulder_roll_deg);
    v("arm_elbow_yaw_deg", s.arm_elbow_yaw_deg);
    v("arm_elbow_roll_deg", s.arm_elbow_roll_deg);
    v("arm_swing_deg_per_m", s.arm_swing_deg_per_m);
  }

  /// "" if the set is usable, else "field 'F': ..." naming the first bad field.
  std::string Validate() const;
  /// The largest speeds the limits allow: m/s forward, backward, sideways; rad/s turning.
  double max_forward_mps() const { return max_step_forward_m / phase_s; }
  double max_backward_mps() const { return max_step_backward_m / phase_s; }
  double max_sideways_mps() const { return max_step_sideways_m / phase_s; }
  double max_turn_radps() const;
};

/// The keys of a parameter set (WalkParams::Fields), in order.
std::vector<std::string> WalkParamKeys();

/// The numeric parameter `key` of `p` (a WalkParamKeys() entry but "name"); false for
/// another key. What an optimizer's vector is decoded through.
bool GetWalkParam(const WalkParams& p, const std::string& key, double* value);
bool SetWalkParam(WalkParams* p, const std::string& key, double value);

/// The set in `j` for robot `type` (0-4): the built-in defaults, then the object's keys, then
/// those of j["types"]["<type>"] if present. Every key must be a WalkParams key ("types" and
/// "about", an object of free-form provenance,
/// apart); an unknown key, a wrong type or a value Validate refuses throws InputError naming
/// `source` and the field ("types.3.phase_s").
WalkParams WalkParamsFromJson(const nlohmann::json& j, int type, const std::string& source);
/// The same from a file.
WalkParams LoadWalkParams(const std::string& path, int type);
/// A set as JSON (no "types": the resolved set of one robot type).
nlohmann::json WalkParamsToJson(const WalkParams& p);

/// The parameter sets shipped in data/walk/.
inline constexpr const char* kWalkSets[] = {"normal", "sprint", "approach"};

}  // namespace ksobi::behavior
