#pragma once
/// A world seen through its robots' world models: a sim::Simulator over another one whose
/// perception(r), for a modelled robot r, is the world's with the ground-truth fields (torso
/// pose, ball position and velocity) replaced by what r's WorldModel estimates from its
/// perceptors. Every behaviour that reads a perception (the walk, the approach, the team,
/// the fall counts) thereby runs on the estimates unchanged: on the embedded world as an
/// experiment against its ground truth, on a league server because there is none.
///
///   sim::SimsparkWorld net(c);                    // one agent, no trainer
///   behavior::ModelledWorld world(net, {{0, {.team = "KSOBI", .unum = 7}}});
///   TeamPlay team(world, side, robots, assets);   // decides from the estimates
///
/// Each Step steps the world and updates every model with its robot's perception. A
/// PlaceRobot (a beam) is forwarded and sets the model's pose there (sigma 0.1 m: the
/// server's beam noise). The torso's height is the beam's (the model's, from the fixes,
/// scatters by centimetres): a fall is told by the tilt alone. touching_ball, the perceptors
/// and the game state pass through. Robots not modelled pass through whole.

#include <memory>
#include <vector>

#include "ksobi/behavior/worldmodel/world_model.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct ModelledRobot {
  int robot = 0;  ///< the world's robot index
  WorldModelConfig config;
};

/// The head's yaw (deg) of a pan over the landmarks at time t: +/- amplitude_deg, a swing
/// every period_s.
double HeadPanDeg(double t, double amplitude_deg, double period_s);
/// Turns a robot's head yaw (he1) toward `yaw_deg` this cycle: half the way, at most 4 rad/s.
void TurnHead(sim::Simulator& world, int robot, double yaw_deg);

class ModelledWorld final : public sim::Simulator {
 public:
  /// `world` outlives this; every robot index must be in range and listed once
  /// (InputError otherwise).
  ModelledWorld(sim::Simulator& world, const std::vector<ModelledRobot>& robots);
  ~ModelledWorld() override;

  int num_robots() const override { return world_.num_robots(); }
  int num_joints(int robot) const override { return world_.num_joints(robot); }
  const robot::NaoDescription& description(int robot) const override {
    return world_.description(robot);
  }
  /// Resets the world and forgets what the models knew.
  void Reset() override;
  void SetJointVelocity(int robot, int joint, double rad_per_s) override {
    world_.SetJointVelocity(robot, joint, rad_per_s);
  }
  /// world.Step(), then Update().
  void Step() override;
  /// Every model takes its robot's perception of the world's last step (for a caller that
  /// steps the world itself, as a game with two teams over one world does).
  void Update();
  const sim::Perception& perception(int robot) const override;
  const sim::Fault& fault() const override { return world_.fault(); }
  double time() const override { return world_.time(); }
  void PlaceRobot(int robot, double x, double y, double heading_deg, bool noise = false) override;
  void PlaceBall(const Vec3& pos, const Vec3& vel = Vec3::Zero()) override {
    world_.PlaceBall(pos, vel);
  }
  bool PushRobot(int robot, const Vec3& dv) override { return world_.PushRobot(robot, dv); }
  bool SetJointAngles(int robot, const robot::JointArray<double>& deg) override {
    return world_.SetJointAngles(robot, deg);
  }
  void SetPlayMode(sim::PlayMode mode) override { world_.SetPlayMode(mode); }
  void KickOff(sim::Team team) override { world_.KickOff(team); }
  const sim::Referee& referee() const override { return world_.referee(); }
  void SetRefereeConfig(const sim::RefereeConfig& config) override {
    world_.SetRefereeConfig(config);
  }
  const std::vector<sim::RefereeEvent>& events() const override { return world_.events(); }
  const std::vector<sim::Reposition>& repositions() const override { return world_.repositions(); }

  /// The model of a modelled robot (KSOBI_CHECK otherwise).
  const WorldModel& model(int robot) const;
  bool modelled(int robot) const;

 private:
  struct Entry;
  Entry* Find(int robot) const;
  void Refresh(Entry& e);

  sim::Simulator& world_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace ksobi::behavior
