#pragma once
/// One walk: a robot placed standing in the walk's pose, settled, then driven by a WalkEngine
/// through a skill::Executor (SetTargets + Cycle: the same command path as skills) for a
/// given time, and measured. The engine sees only the robot's perceptors; the world's ground
/// truth only measures the result. `ksobi walk run` and the tests run it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/behavior/walk/walk_engine.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/executor.h"

namespace ksobi::behavior {

/// Where and how a walking robot starts: placed standing in the walk's pose, held there while
/// it settles. Shared by single walks (RunWalkEpisode) and courses (RunWalkCourse).
struct WalkStart {
  double settle = 2.0;     ///< s standing in the walk's pose before the walk starts
  double x = -6, y = 3;    ///< m, where the torso is placed (world)
  double heading_deg = 0;  ///< deg, facing (0: world +x)
  bool beam_noise = true;  ///< the world's seeded placement noise (as SimSpark's beam)
  /// false: the robot is taken over where it is, in the pose it has (a game's player after a
  /// kick or a get-up): no placement, no beam, the play mode left as it is; x, y, heading
  /// unused
  bool place = true;
  /// the executor whose controller turns the walk's targets into velocities: the slot
  /// executor's dead-beat controller by default (it follows the walk's trajectories a cycle
  /// behind; the keyframe executor's P controller lags several)
  skill::ExecutorKind executor = skill::ExecutorKind::kSlot;
};

/// The robot after one cycle of the walk: the torso (ground truth), and for traces what the
/// engine and the perceptors said.
struct WalkSample {
  double time = 0;                               ///< s since the walk started
  Vec3 torso = Vec3::Zero();                     ///< m, world
  double heading_deg = 0;                        ///< deg
  bool fallen = false;                           ///< sim::Fallen
  int phase = 0;                                 ///< the engine's phase count (WalkStatus::phase)
  bool left_support = true;                      ///< the engine's stance foot is the left
  double step_forward_m = 0;                     ///< the engine's forward step of this phase
  double pitch_deg = 0, roll_deg = 0;            ///< the engine's filtered torso tilt (IMU), deg
  double true_pitch_deg = 0, true_roll_deg = 0;  ///< the torso's tilt (ground truth), deg
  Vec3 gyro_dps = Vec3::Zero(), acc_mps2 = Vec3::Zero();  ///< the perceptors (GYR, ACC)
  /// N, the vertical contact force on the left and right sole (FRP lf, rf; 0 without contact)
  double foot_force_n[2] = {0, 0};
  robot::JointArray<double> joint_deg{};   ///< measured (HJ), deg
  robot::JointArray<double> target_deg{};  ///< the engine's targets this cycle, deg
};
/// A recorded walk as CSV, one row per sample: time_s, x_m, y_m, z_m, heading_deg, fallen,
/// phase, left_support, step_forward_m, pitch_deg, roll_deg, true_pitch_deg, true_roll_deg,
/// gyro_x..z, acc_x..z, left_force_n, right_force_n, then the 12 leg joints measured
/// (llj1..rlj6) and their targets (T_llj1..).
std::string WalkTraceCsv(const std::vector<WalkSample>& trajectory);

/// A robot of a world walking: placed and settled at construction (the engine runs standing
/// meanwhile, so its filters know the robot), then one Cycle per agent cycle, each turning a
/// request into joint targets (the engine, from the perceptors only) and the targets into
/// joint velocities (the executor), then stepping the world. The one loop every walk runs.
class WalkDriver {
 public:
  WalkDriver(sim::Simulator& world, int robot, const WalkParams& params, const WalkStart& start);
  /// One agent cycle toward `request`; nothing once the world has faulted.
  void Cycle(const WalkRequest& request);
  /// The same without the world's step: this robot's joint velocities for the cycle, for a
  /// world where several robots act before one Step (a crowd, a game).
  void Command(const WalkRequest& request);
  const WalkEngine& engine() const { return engine_; }
  /// The joint targets of the last cycle (deg).
  const robot::JointArray<double>& targets() const { return targets_; }
  /// The state after the last cycle as a sample (time `t`).
  WalkSample Sample(double t) const;
  const sim::Perception& perception() const { return world_->perception(robot_); }
  sim::Simulator& world() { return *world_; }

 private:
  sim::Simulator* world_;
  int robot_;
  WalkEngine engine_;
  std::unique_ptr<skill::Executor> exec_;
  robot::JointArray<double> targets_{}, command_{};
};

struct WalkEpisodeConfig {
  WalkRequest request;  ///< the velocity asked for during the whole walk
  double seconds = 10;  ///< s of walking (after the settle)
  WalkStart start;
  bool record = false;  ///< keep the torso's trajectory, one sample per cycle

  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("forward_mps", s.request.forward_mps);
    v("sideways_mps", s.request.sideways_mps);
    v("turn_radps", s.request.turn_radps);
    v("seconds", s.seconds);
    v("settle_s", s.start.settle);
    v("x_m", s.start.x);
    v("y_m", s.start.y);
    v("heading_deg", s.start.heading_deg);
    v("beam_noise", s.start.beam_noise);
  }
};

struct WalkResult {
  /// m, the torso's travel along the requested direction of travel (forward, sideways), in
  /// the frame of its heading at the start; with no translation requested, the travel's length
  double distance_m = 0;
  double speed_mps = 0;  ///< distance_m / seconds walked
  /// m, the travel across the requested direction (positive to its left); with no
  /// translation requested, 0 (the travel is all drift: see distance_m)
  double lateral_drift_m = 0;
  /// deg, the heading's change minus the requested turn rate times the time
  double heading_drift_deg = 0;
  bool fell = false;                     ///< the torso fell (sim::Fallen) at some cycle
  double time_fallen_s = 0;              ///< s of the walk it spent fallen
  double fell_at_s = -1;                 ///< s into the walk of the first fallen cycle, -1 if none
  double forward_m = 0, sideways_m = 0;  ///< m, the travel in the start heading's frame
  double turn_deg = 0;                   ///< deg, the heading's change (unwrapped)
  double seconds = 0;                    ///< s walked
  int cycles = 0;                        ///< walk cycles run
  int ik_not_ok = 0;                     ///< cycles whose leg IK was clamped or unreachable
  int ik_unreachable = 0;                ///< of them, cycles with a foot out of reach
  bool fault = false;                    ///< the world faulted (the walk stopped there)
  std::string fault_what;
  std::vector<WalkSample> trajectory;  ///< with config.record
};

/// Robot `robot` of `world` walks with `params` as `config` says (a WalkDriver: placed and
/// settled as config.start says, then config.seconds s of walking); play mode PlayOn. A fall or a
/// world fault is an outcome, not an exception.
WalkResult RunWalkEpisode(sim::Simulator& world, int robot, const WalkParams& params,
                          const WalkEpisodeConfig& config);

/// The result as JSON (distance_m, speed_mps, lateral_drift_m, heading_drift_deg, fell,
/// time_fallen_s, ...; no trajectory).
nlohmann::json WalkResultToJson(const WalkResult& r);

}  // namespace ksobi::behavior
