#pragma once
/// The embedded RoboCup 3D world on MuJoCo. WorldModel is immutable and shared (one
/// mjModel); MujocoWorld holds one run's state (mjData, commands, rules, perceptions), so
/// N worlds can step in N threads from one model.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/common/rng.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/scene.h"
#include "ksobi/sim/self_collision.h"
#include "ksobi/sim/simulator.h"

struct mjModel_;
struct mjData_;

namespace ksobi::sim {

/// MuJoCo's version (mj_versionString).
std::string MujocoVersion();

/// qfrc += J' [force; torque] for `force` and `torque` (world frame) acting at world point
/// `point` of `body`, J the body's Jacobian there (after the positions of `d` are computed):
/// what MuJoCo adds for xfrc_applied (mj_applyFT), walking only the body's chain of dofs.
/// mj_applyFT builds two dense 3 x nv Jacobians per body, so the drag on every body of 22
/// robots (nv 622) cost O(bodies x nv) a sub-step, most of a crowded world's time.
void AddWrench(const mjModel_* m, const mjData_* d, int body, const double force[3],
               const double torque[3], const double point[3], double* qfrc);

/// Index tables of one robot inside the generated model.
struct RobotIndex {
  int root_qpos = 0, root_dof = 0;  ///< free joint of the torso
  int torso_body = 0;
  int first_body = 0, num_bodies = 0;  ///< contiguous body ids
  int first_dof = 0, num_dofs = 0;     ///< contiguous dofs (root included)
  robot::JointArray<int> qpos{}, dof{}, actuator{};
  std::array<int, 4> foot_body{-1, -1, -1, -1};  ///< by FootSensor (toes: type 4 only)
  robot::JointArray<double> lo{}, hi{};          ///< hard stops, rad
  robot::JointArray<double> max_speed{};         ///< rad/s
};

class WorldModel {
 public:
  /// Builds the robots, generates the MJCF and compiles it. Throws InputError if the scene
  /// is invalid or MuJoCo refuses the model.
  static std::shared_ptr<const WorldModel> Create(const SceneConfig& scene);
  ~WorldModel();
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  const mjModel_* mj() const { return m_; }
  const SceneConfig& scene() const { return scene_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const robot::NaoDescription& description(int robot) const { return robots_[robot]; }
  const RobotIndex& index(int robot) const { return index_[robot]; }
  const std::string& mjcf() const { return mjcf_; }
  /// MuJoCo sub-steps per 0.02 s agent cycle.
  int substeps() const { return substeps_; }
  int ball_body() const { return ball_body_; }
  int ball_qpos() const { return ball_qpos_; }
  int ball_dof() const { return ball_dof_; }
  int ball_geom() const { return ball_geom_; }
  int ground_geom() const { return ground_geom_; }
  /// The robot a geom belongs to, -1 for the ball and static geoms.
  int geom_robot(int geom) const { return geom_robot_[geom]; }

 private:
  WorldModel() = default;
  SceneConfig scene_;
  std::vector<robot::NaoDescription> robots_;
  std::vector<RobotIndex> index_;
  std::vector<int> geom_robot_;
  std::string mjcf_;
  mjModel_* m_ = nullptr;
  int substeps_ = 4;
  int ball_body_ = 0, ball_qpos_ = 0, ball_dof_ = 0, ball_geom_ = 0, ground_geom_ = 0;
};

class MujocoWorld final : public Simulator {
 public:
  /// `seed` drives every random choice of this world (beam noise, coin toss).
  explicit MujocoWorld(std::shared_ptr<const WorldModel> model, uint64_t seed = 0);
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  // Simulator
  int num_robots() const override { return model_->num_robots(); }
  int num_joints(int robot) const override { return model_->description(robot).num_joints(); }
  const robot::NaoDescription& description(int robot) const override {
    return model_->description(robot);
  }
  void SetJointVelocity(int robot, int joint, double rad_per_s) override;
  void Step() override;
  const Perception& perception(int robot) const override { return perceptions_[robot]; }
  const Fault& fault() const override { return fault_; }
  double time() const override { return static_cast<double>(cycle_) * kCycle; }
  void PlaceRobot(int robot, double x, double y, double heading_deg, bool noise = false) override;
  void PlaceBall(const Vec3& pos, const Vec3& vel = Vec3::Zero()) override;
  bool PushRobot(int robot, const Vec3& dv) override;
  void SetPlayMode(PlayMode mode) override {
    referee_.SetPlayMode(mode);
    RefreshGameState();
  }
  void KickOff(Team team) override;
  void SetRefereeConfig(const RefereeConfig& config) override { referee_.set_config(config); }
  const Referee& referee() const override { return referee_; }
  const std::vector<RefereeEvent>& events() const override { return events_; }
  const std::vector<Reposition>& repositions() const override { return repositions_; }

  /// Back to the initial state: robots at their init slots in the construction pose, ball
  /// at the centre, BeforeKickOff, time 0, commands 0, fault cleared, generator re-seeded.
  void Reset() override;
  /// Trainer extra: sets the robot's joint angles (degrees) and zeroes its joint velocities
  /// and commands (the real server cannot do this; kick optimizers use it to start poses).
  bool SetJointAngles(int robot, const robot::JointArray<double>& deg) override;
  /// Latency on/off (default from the physics config).
  void set_latency(bool on) { latency_ = on; }
  bool latency() const { return latency_; }
  int64_t cycle() const { return cycle_; }
  Rng& rng() { return rng_; }
  const WorldModel& model() const { return *model_; }
  const std::shared_ptr<const WorldModel>& shared_model() const { return model_; }
  /// For tests and benchmarks of the backend itself.
  mjData_* raw_data() { return d_; }
  /// The model this world steps: model().mj(), or its own copy whose robot geoms follow the
  /// joint drift (PhysicsConfig::joint_drift).
  const mjModel_* raw_model() const { return mj(); }

  // additions for the server (ksobi serve)
  /// The rules, writable (trainer time / score commands, carrying the game over to a new
  /// world).
  Referee& mutable_referee() { return referee_; }
  /// MuJoCo id of the robot's body `name` ("head", "lfoot", ...; see robot/nao.h), -1 if
  /// the robot has none. A lookup by name: cache it.
  int BodyId(int robot, std::string_view name) const;
  /// World pose of a body (an id of BodyId) as of the last physics sub-step: centre (m) and
  /// orientation of its frame (the robot frame's axes in the construction pose).
  void BodyPose(int body, Vec3* pos, Quat* rot) const;
  /// Takes over the state of another world (of another model): the ball, time, rules,
  /// generator, and for each robot r with from_robot[r] >= 0 the pose, velocities, motor
  /// commands (latency queue included) and perception of `from`'s robot from_robot[r],
  /// which must have the same number of joints. Robots with -1 keep their state. Used to
  /// grow or shrink a world by robots without disturbing the others.
  void CopyStateFrom(const MujocoWorld& from, std::span<const int> from_robot);
  /// Takes the physical state of `snapshot` (a world with the same robots): the ball, and
  /// each robot's pose, velocities, motor commands and perception. Keeps this world's time,
  /// rules and generator and clears its fault: ksobi serve's way back from a world fault
  /// to the last good state without resetting the match.
  void RestorePhysicsFrom(const MujocoWorld& snapshot);

 private:
  void SubStep();
  // SubStep's parts, in its order: the ball's contacts (ball_on_ground_, touching_); the
  // motors, as constraint rows (motor_constraint) or as ctrl per robot; the drag on each
  // robot's bodies; the ball's ODE contact forces on the robots; the ball's drag; after the
  // step, the motor rows' impulse taken from the cycle's budget
  void ScanBallContacts();
  void SetMotorConstraintRows();
  void DriveJointMotors(int robot);
  void ApplyBodyDrag(int robot);
  void ApplyBallContactForces();
  void ApplyBallDrag();
  void SpendMotorImpulse();
  /// ODE's joint drift (PhysicsConfig::joint_drift), once per cycle at its end: each body's
  /// drift from moving straight along the velocity the step's start configuration allows,
  /// relaxed by joint_erp, relative to the torso; the robot's geoms are displaced by it.
  void UpdateJointDrift();
  /// The ball's contacts with the robots for this cycle, ODE's way (ball_robot_ode): tested at
  /// the cycle's start, the ball's velocity changed at once, the reactions kept for SubStep.
  void OdeBallContacts();
  /// Forgets robot r's drift (after a placement or a set pose).
  void ClearJointDrift(int robot);
  // translates a robot on the field (the referee's repositioning; not a beam)
  void MoveRobotBy(int robot, const Vec2& delta);
  /// Records robot r's configuration as its drift cycle's start (kinematics must be current).
  void SnapshotJointDrift(int robot);
  /// Displaces the robots' geoms by their bodies' drift (body frames of the current kinematics).
  void ApplyJointDrift();
  const mjModel_* mj() const { return own_ ? own_ : model_->mj(); }
  /// `stepped`: a cycle has passed since the last perceptions (the IMU's cycle means)
  void UpdatePerceptions(bool stepped = false);
  void RefreshGameState();
  bool DetectFault();
  /// Each robot's camera (SceneConfig::vision): Perception::vision and has_vision for this
  /// cycle, every kVisionEveryCycles-th; without it has_vision stays false.
  void See();
  /// Vision's own generator re-seeded from the world's seed, the calibration errors drawn.
  void ResetVision();

  std::shared_ptr<const WorldModel> model_;
  mjModel_* own_ = nullptr;  ///< this world's copy of the model, with joint_drift (geoms move)
  mjData_* d_ = nullptr;
  uint64_t seed_;
  Rng rng_;
  Referee referee_;
  Fault fault_;
  bool latency_ = true;
  int64_t cycle_ = 0;
  std::vector<robot::JointArray<double>> commanded_;  ///< the agents' latest commands, rad/s
  std::vector<robot::JointArray<double>> delayed_;    ///< queued for the next cycle (latency)
  std::vector<robot::JointArray<double>> motor_vel_;  ///< what the motors are driving now
  struct DofMotor {
    int robot = -1, joint = -1;  ///< -1: no robot joint (the ball, the free torsos)
  };
  std::vector<DofMotor> dof_motor_;  ///< per dof, for motor_constraint
  std::vector<int> motor_rows_;      ///< this sub-step's motor constraint rows (motor_constraint)
  std::vector<robot::JointArray<double>>
      motor_budget_;  ///< impulse left this cycle (motor_cycle_impulse)
  std::vector<Perception> perceptions_;
  std::vector<Vec3> prev_torso_vel_;
  // the torso at the previous perception (imu_cycle_mean); have_prev_ false after a placement
  std::vector<Vec3> prev_torso_pos_;
  std::vector<Quat> prev_torso_rot_;
  std::vector<uint8_t> have_prev_;
  std::vector<uint8_t> touching_;
  std::vector<Touch> touches_;
  // the self-collision rule (sim/self_collision.h): per robot its boxes' colliders, their
  // geoms, and its frozen joints
  std::vector<SelfColliders> self_colliders_;
  std::vector<std::vector<int>> self_collider_geoms_;
  std::vector<SelfCollisionState> self_collision_;
  void CheckSelfCollisions();
  std::vector<RefereeEvent> events_;             // the last Step's referee events
  std::vector<Reposition> repositions_;          // and the players its rules moved
  std::vector<PlayerState> players_;             // the rules' view of the robots, this cycle
  std::vector<std::vector<int>> pair_contacts_;  // contacts behind each touch point
  std::vector<std::array<double, 4>> frp_weight_;
  bool ball_on_ground_ = false;
  struct JointDrift {
    std::vector<double> error;       ///< per robot body, world frame, m (3 each)
    std::vector<double> start_pos;   ///< body centres of mass at the cycle's start (3 each)
    std::vector<double> start_cdof;  ///< the robot's motion dofs at the cycle's start (6 each)
    Vec3 start_com = Vec3::Zero();   ///< its tree's centre of mass then (cdof's origin)
    bool have_start = false;
  };
  std::vector<JointDrift> drift_;
  struct BallContact {
    int robot = 0, body = 0;
    Vec3 pos = Vec3::Zero();    ///< world, m
    Vec3 force = Vec3::Zero();  ///< on the robot part, world, N, over the cycle
  };
  std::vector<BallContact> ball_contacts_;  ///< this cycle's (ball_robot_ode)
  std::array<int, 8> warnings_{};
  // vision (SceneConfig::vision): its own generator, so that turning it on changes no other draw
  Rng vision_rng_;
  std::vector<Vec3> calibration_;              ///< per robot, m
  std::vector<int> head_body_;                 ///< per robot
  std::vector<std::array<int, 5>> part_body_;  ///< per robot, by kSeenParts (-1: none)
};

}  // namespace ksobi::sim
