#pragma once
/// The IK plant (thesis section 6.1): one step that sets the plant foot at a given pose while
/// the other foot stays on the ground, its leg angles from the leg IK every cycle. The step
/// is planned in the ground frame G of the standing foot's sole (x right, y forward, z up, as
/// the robot's frames): the torso shifts over the standing foot, the plant foot lifts, moves
/// to its target and lands, and the torso moves to its end pose (the pose the kick starts
/// from, relative to the plant foot). The whole trajectory is solved when the step begins,
/// so a plant the IK cannot reach is refused before the robot moves. See docs/approach.md.
#include <string>
#include <vector>

#include "ksobi/kinematics/forward_kinematics.h"
#include "ksobi/kinematics/leg_ik.h"
#include "ksobi/robot/nao.h"

namespace ksobi::behavior {

/// The step's timing and shape.
struct PlantStepConfig {
  double shift_s = 0.40;     ///< s moving the torso over the standing foot
  double swing_s = 0.40;     ///< s the plant foot is in the air
  double transfer_s = 0.60;  ///< s moving the torso to its end pose
  double lift_m = 0.025;     ///< m, the plant foot's highest lift
  /// m, the plant foot's swing bowed outward (away from the standing foot) by up to this at
  /// mid-swing: round the ball rather than past it
  double swing_out_m = 0.0;
  /// of the way from over the standing foot to its end pose the torso goes in the transfer
  /// (the rest is left to what follows: the approach blends into the kick's pose)
  double transfer_fraction = 0.6;
  /// of the way the CoM goes from its start to the standing sole's centre in the shift (1: over
  /// it), and where over the standing sole (m, G frame: right, forward)
  double shift_fraction = 0.8;
  double shift_x_m = 0, shift_y_m = 0;
  double ik_tolerance_m = 0.01;  ///< m: a foot the IK misses by more is out of reach
  double ik_tolerance_deg = 5;   ///< deg: likewise for its orientation
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("shift_s", s.shift_s);
    v("swing_s", s.swing_s);
    v("transfer_s", s.transfer_s);
    v("lift_m", s.lift_m);
    v("swing_out_m", s.swing_out_m);
    v("transfer_fraction", s.transfer_fraction);
    v("shift_fraction", s.shift_fraction);
    v("shift_x_m", s.shift_x_m);
    v("shift_y_m", s.shift_y_m);
    v("ik_tolerance_m", s.ik_tolerance_m);
    v("ik_tolerance_deg", s.ik_tolerance_deg);
  }
  std::string Validate() const;
  double seconds() const { return shift_s + swing_s + transfer_s; }
};

/// Why a plant cannot be made (empty `why`: it can).
struct PlantCheck {
  bool ok = true;
  std::string why;  ///< e.g. "right leg out of reach at 0.42 s (position off by 0.031 m)"
  double worst_position_error_m = 0;
  double worst_orientation_error_deg = 0;
};

/// One plant step. Begin plans it; Cycle gives each cycle's joint targets.
class PlantStep {
 public:
  PlantStep(const robot::NaoDescription& robot, kinematics::Side plant, PlantStepConfig config);
  /// Plans the step from the pose `q_deg` (the robot's angles now: the standing foot's sole
  /// defines G) to the plant foot's sole at `plant_target` and the torso at `torso_end` (both
  /// in G); `arms_end` (deg, JointArray) gives the arm and head angles to blend to. Returns
  /// why it is out of reach, if it is (then Cycle holds q_deg).
  PlantCheck Begin(const robot::JointArray<double>& q_deg, const kinematics::Pose& plant_target,
                   const kinematics::Pose& torso_end, const robot::JointArray<double>& arms_end);
  /// This cycle's targets (deg); false once the step is over (the last targets stay).
  bool Cycle(robot::JointArray<double>* targets);
  int cycles() const { return static_cast<int>(plan_.size()); }
  /// The standing foot's sole and the torso at the step's start, in G.
  const kinematics::Pose& torso_start() const { return torso_start_; }
  const kinematics::Pose& plant_start() const { return plant_start_; }
  /// The torso pose of cycle i of the plan (G).
  const kinematics::Pose& torso_at(int i) const { return torso_[i]; }

 private:
  const robot::NaoDescription* robot_;
  kinematics::KinematicModel km_;
  kinematics::LegIk ik_;
  kinematics::Side plant_;
  PlantStepConfig config_;
  kinematics::Pose torso_start_, plant_start_;
  std::vector<robot::JointArray<double>> plan_;
  std::vector<kinematics::Pose> torso_;
  int next_ = 0;
};

/// The pose a rotation about z by `yaw` (rad) and a position make; `Flat` keeps of a pose only
/// its ground position (z = 0) and its turn about z (the sole flat on the ground).
kinematics::Pose YawPose(double x, double y, double yaw_rad);
kinematics::Pose Flat(const kinematics::Pose& p);
/// rad, the turn about z of a rotation (its x axis's direction in the xy plane).
double YawOf(const kinematics::Mat3& r);

}  // namespace ksobi::behavior
