#pragma once
/// Per-cycle traces of an episode on any world, their replay on another world, and the
/// comparison of two traces: how the embedded physics is calibrated against rcssserver3d
/// (docs/calibration.md).
///
///   sim::TracingWorld rec(real_world);       // a Simulator that records what passes through
///   task.RunTrial(rec, ...);                 // any episode, unchanged
///   const sim::Trace t = rec.trace();
///   sim::WriteTrace(t, "data/traces/kick_short.csv");
///
///   sim::MujocoWorld embedded(model, 1);
///   const sim::Trace r = sim::ReplayTrace(t, embedded);   // the same calls, open loop
///   const sim::TraceComparison c = sim::CompareTraces(t, r);
///
/// A trace holds, in order, every call an episode made on the world: Reset, the trainer
/// operations (placements, play modes, kick-offs, joint angles set and whether the world
/// could), and per Step the joint velocities in force (rad/s) and the perception after it.
/// The replay issues the same calls with the same commands, whatever the replaying world
/// perceives (open loop), so two traces differ only by the worlds' dynamics.

#include <iosfwd>
#include <string>
#include <vector>

#include "ksobi/sim/simulator.h"

namespace ksobi::sim {

/// One call on the world, other than SetJointVelocity (folded into the next Step).
struct TraceEvent {
  enum class Kind { kReset, kPlaceRobot, kPlaceBall, kSetJointAngles, kSetPlayMode, kKickOff };
  Kind kind = Kind::kReset;
  int cycle = 0;  ///< the number of Steps before it
  int robot = 0;
  double x = 0, y = 0, heading_deg = 0;         ///< PlaceRobot
  bool noise = false;                           ///< PlaceRobot
  Vec3 pos = Vec3::Zero(), vel = Vec3::Zero();  ///< PlaceBall
  robot::JointArray<double> deg{};              ///< SetJointAngles
  bool applied = true;                       ///< SetJointAngles: whether the recorded world could
  PlayMode mode = PlayMode::kBeforeKickOff;  ///< SetPlayMode
  Team team = Team::kNone;                   ///< KickOff
};

/// One Step of robot 0: what was commanded and what came back.
struct TraceCycle {
  robot::JointArray<double> command{};  ///< rad/s in force for the step (NaN-free)
  Perception perception;                ///< after the step
};

struct Trace {
  std::string world;  ///< e.g. "embedded", "simspark://127.0.0.1:3100,3200 (rcssserver3d)"
  std::string note;   ///< free text: what was run, with which command
  int robot_type = 0;
  int num_joints = 22;
  std::vector<TraceEvent> events;
  std::vector<TraceCycle> cycles;
};

/// A Simulator that forwards every call to `inner` and records robot 0's trace.
class TracingWorld final : public Simulator {
 public:
  explicit TracingWorld(Simulator& inner, std::string world_label = "");

  const Trace& trace() const { return trace_; }
  Trace TakeTrace();

  int num_robots() const override { return inner_.num_robots(); }
  int num_joints(int robot) const override { return inner_.num_joints(robot); }
  const robot::NaoDescription& description(int robot) const override {
    return inner_.description(robot);
  }
  void Reset() override;
  void SetJointVelocity(int robot, int joint, double rad_per_s) override;
  void Step() override;
  const Perception& perception(int robot) const override { return inner_.perception(robot); }
  const Fault& fault() const override { return inner_.fault(); }
  double time() const override { return inner_.time(); }
  void PlaceRobot(int robot, double x, double y, double heading_deg, bool noise = false) override;
  void PlaceBall(const Vec3& pos, const Vec3& vel = Vec3::Zero()) override;
  bool SetJointAngles(int robot, const robot::JointArray<double>& deg) override;
  /// Passed on, not recorded (a trace of a pushed robot does not replay the push).
  bool PushRobot(int robot, const Vec3& dv) override { return inner_.PushRobot(robot, dv); }
  void SetPlayMode(PlayMode mode) override;
  void KickOff(Team team) override;
  /// Forwarded, not recorded: a replay judges by the replay world's rules.
  void SetRefereeConfig(const RefereeConfig& config) override { inner_.SetRefereeConfig(config); }
  const Referee& referee() const override { return inner_.referee(); }

 private:
  void Add(TraceEvent e);
  Simulator& inner_;
  Trace trace_;
  robot::JointArray<double> command_{};
};

/// Options of a replay.
struct ReplayOptions {
  /// At the trace's first robot placement, set the replaying world's joints to the angles the
  /// recorded robot perceived in the cycle before (where the recorded world's robot stood:
  /// a real server cannot set joint angles, so its robot keeps whatever pose it had).
  bool match_initial_pose = true;
};

/// Issues the trace's calls on `w` in order (Reset, trainer operations, per cycle the
/// recorded commands for robot 0), recording what `w` perceives. SetJointAngles is issued
/// only where it was applied in the recorded world. Stops early at a world fault.
Trace ReplayTrace(const Trace& trace, Simulator& w, const ReplayOptions& options = {});

/// RMS and worst absolute error of one quantity over the compared cycles.
struct ErrorStat {
  double rms = 0, worst = 0;
  int worst_cycle = -1;
  int count = 0;
};

/// A replay against its reference, cycle by cycle, over the cycles both have from
/// `from_cycle` on (the first cycles right after a placement are the drop, compared too).
struct TraceComparison {
  int cycles = 0;
  ErrorStat joint_deg;                ///< over every joint and cycle
  ErrorStat torso_height;             ///< m
  ErrorStat torso_tilt_deg;           ///< angle between the torso up axes
  ErrorStat torso_xy;                 ///< m, horizontal distance
  ErrorStat foot_force_z;             ///< N, both feet (0 without contact)
  ErrorStat ball;                     ///< m, 3-D distance
  ErrorStat gyro;                     ///< deg/s, per axis
  ErrorStat acc;                      ///< m/s^2, per axis
  double foot_contact_agreement = 1;  ///< fraction of (cycle, foot) with the same on/off
  std::vector<double> joint_rms_deg;  ///< per joint
};
TraceComparison CompareTraces(const Trace& reference, const Trace& replay, int from_cycle = 0);

/// The trace as text: '#' header lines (world, note, type, joints, events) then one CSV row
/// per cycle. ReadTrace accepts what WriteTrace writes; anything else is an InputError
/// naming the file and line.
void WriteTrace(const Trace& trace, std::ostream& out);
void WriteTrace(const Trace& trace, const std::string& path);  ///< atomically
Trace ReadTrace(std::istream& in, const std::string& name);
Trace ReadTrace(const std::string& path);

}  // namespace ksobi::sim
