#include "ksobi/behavior/worldmodel/modelled_world.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"

namespace ksobi::behavior {

namespace {
constexpr double kBeamSigma = 0.1;  // m: a beam's place as the model takes it
}  // namespace

double HeadPanDeg(double t, double amplitude_deg, double period_s) {
  return amplitude_deg * std::sin(2 * kPi * t / period_s);
}

void TurnHead(sim::Simulator& world, int robot, double yaw_deg) {
  const double now = world.perception(robot).joint_deg[robot::kHe1];
  world.SetJointVelocity(robot, robot::kHe1,
                         std::clamp(DegToRad(yaw_deg - now) / sim::kCycle * 0.5, -4.0, 4.0));
}

struct ModelledWorld::Entry {
  int robot;
  WorldModel model;
  sim::Perception perception;
  double beam_height = 0;  // m: the torso's height until a fix gives one
  Entry(int r, const robot::NaoDescription& nao, const WorldModelConfig& c)
      : robot(r), model(nao, c), beam_height(nao.SoleDepth() + 0.015) {}
};

ModelledWorld::ModelledWorld(sim::Simulator& world, const std::vector<ModelledRobot>& robots)
    : world_(world) {
  for (const ModelledRobot& m : robots) {
    if (m.robot < 0 || m.robot >= world.num_robots())
      throw InputError("modelled world: robot " + std::to_string(m.robot) + " not in the world (" +
                       std::to_string(world.num_robots()) + " robots)");
    if (Find(m.robot))
      throw InputError("modelled world: robot " + std::to_string(m.robot) + " listed twice");
    entries_.push_back(std::make_unique<Entry>(m.robot, world.description(m.robot), m.config));
    Refresh(*entries_.back());
  }
}

ModelledWorld::~ModelledWorld() = default;

ModelledWorld::Entry* ModelledWorld::Find(int robot) const {
  for (const auto& e : entries_)
    if (e->robot == robot) return e.get();
  return nullptr;
}

bool ModelledWorld::modelled(int robot) const { return Find(robot) != nullptr; }

const WorldModel& ModelledWorld::model(int robot) const {
  const Entry* e = Find(robot);
  KSOBI_CHECK(e != nullptr);
  return e->model;
}

void ModelledWorld::Refresh(Entry& e) {
  sim::Perception& p = e.perception;
  p = world_.perception(e.robot);
  const SelfEstimate& s = e.model.self();
  // the height from the fixes scatters by centimetres, enough for a standing robot to count
  // as fallen now and then: the height is the beam's, and a fall is told by the tilt
  p.torso_pos = Vec3(s.torso_pos.x(), s.torso_pos.y(), e.beam_height);
  p.torso_rot = s.torso_rot;
  const BallEstimate& b = e.model.ball();
  if (b.known) {
    p.ball_pos = Vec3(b.pos.x(), b.pos.y(), std::max(b.z, sim::kBallRadius));
    p.ball_vel = Vec3(b.vel.x(), b.vel.y(), 0);
  } else {  // never seen: where every kick-off has it
    p.ball_pos = Vec3(0, 0, sim::kBallRadius);
    p.ball_vel = Vec3::Zero();
  }
}

void ModelledWorld::Reset() {
  world_.Reset();
  for (auto& e : entries_) {
    e->model.Reset();
    Refresh(*e);
  }
}

void ModelledWorld::Step() {
  world_.Step();
  Update();
}

void ModelledWorld::Update() {
  for (auto& e : entries_) {
    e->model.Update(world_.perception(e->robot));
    Refresh(*e);
  }
}

const sim::Perception& ModelledWorld::perception(int robot) const {
  if (const Entry* e = Find(robot)) return e->perception;
  return world_.perception(robot);
}

void ModelledWorld::PlaceRobot(int robot, double x, double y, double heading_deg, bool noise) {
  world_.PlaceRobot(robot, x, y, heading_deg, noise);
  if (Entry* e = Find(robot)) {
    e->model.SetPose(Pose2{x, y, DegToRad(heading_deg)}, kBeamSigma);
    Refresh(*e);
  }
}

}  // namespace ksobi::behavior
