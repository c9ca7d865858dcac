#pragma once
/// One interface for a RoboCup 3D world: the embedded MuJoCo world and (later) the
/// network world over SimSpark's protocols sit behind it.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ksobi/robot/nao.h"
#include "ksobi/sim/perception.h"
#include "ksobi/sim/referee.h"

namespace ksobi::sim {

/// A world fault (physics blow-up, lost server): an outcome, not an exception.
struct Fault {
  bool active = false;
  std::string what;
};

class Simulator {
 public:
  virtual ~Simulator() = default;

  virtual int num_robots() const = 0;
  virtual int num_joints(int robot) const = 0;
  /// The robot's description (type, bodies, joint ranges).
  virtual const robot::NaoDescription& description(int robot) const = 0;
  /// Back to the initial state of the world (robots at their init slots, ball at the centre,
  /// BeforeKickOff, faults cleared).
  virtual void Reset() = 0;

  /// Sets the target angular velocity of one joint (rad/s; clamped by the motor model).
  /// Persists until replaced. With latency on, takes effect one cycle later (as SimSpark).
  virtual void SetJointVelocity(int robot, int joint, double rad_per_s) = 0;
  /// Advances one agent cycle (0.02 s): physics sub-steps, rules, perceptions.
  virtual void Step() = 0;
  virtual const Perception& perception(int robot) const = 0;
  virtual const Fault& fault() const = 0;
  virtual double time() const = 0;

  // trainer operations
  /// Puts the robot's torso at (x, y) facing `heading_deg` (0 = +x), upright, in the pose
  /// given by its current joint angles, velocities zeroed, as SimSpark's beam (no noise
  /// unless `noise` is set, then the world's seeded beam noise is added).
  virtual void PlaceRobot(int robot, double x, double y, double heading_deg,
                          bool noise = false) = 0;
  virtual void PlaceBall(const Vec3& pos, const Vec3& vel = Vec3::Zero()) = 0;
  /// A push: adds `dv` (m/s, world frame) to the velocity of the robot's torso at once (an
  /// impulse of mass x dv on it; the limbs keep theirs and follow through the joints). Not
  /// every backend can (rcssserver3d's trainer cannot): returns false where unsupported.
  virtual bool PushRobot(int robot, const Vec3& dv) {
    (void)robot;
    (void)dv;
    return false;
  }
  /// Sets joint angles (degrees) directly, velocities and commands zeroed. Not every backend
  /// can (the real server cannot): returns false where unsupported.
  virtual bool SetJointAngles(int robot, const robot::JointArray<double>& deg) = 0;
  virtual void SetPlayMode(PlayMode mode) = 0;
  virtual void KickOff(Team team) = 0;
  virtual const Referee& referee() const = 0;
  /// The rules the world's referee applies (the kick-off restrictions and from how many
  /// agents on, the goal rule). The embedded world enforces them; a network world judges its
  /// mirror of the server's game by them, while rcssserver3d keeps its own (with one or two
  /// agents it lifts the kick-off restrictions, simspark-domain.md 7.4).
  virtual void SetRefereeConfig(const RefereeConfig& config) = 0;
  /// What the referee decided in the last Step: its events in order, and the players its
  /// rules moved (a game's log and fouls). A world that does not see them (a network world:
  /// the server keeps its referee) gives none.
  virtual const std::vector<RefereeEvent>& events() const {
    static const std::vector<RefereeEvent> none;
    return none;
  }
  virtual const std::vector<Reposition>& repositions() const {
    static const std::vector<Reposition> none;
    return none;
  }
};

/// Makes one new world per call (each worker owns one); sim::MakeWorldFactory
/// (sim/worlds/worlds.h) builds them from a scene.
using WorldFactory = std::function<std::unique_ptr<Simulator>()>;

}  // namespace ksobi::sim
