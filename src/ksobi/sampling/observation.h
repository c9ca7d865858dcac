#pragma once
/// Observation sources for keyframe sampling (thesis section 2 and 5.1): a live teacher
/// robot whose true joint angles the observer reads each cycle (the thesis's modified
/// server), a recorded trajectory file, and self-observation of a driven robot (the
/// thesis's Mindstorm). All deliver one Observation per agent cycle (sim::kCycle).

#include <functional>
#include <string>
#include <vector>

#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/skill.h"

namespace ksobi::sampling {

/// One observation: the time and every joint's angle (deg), plus foot data when the
/// source has it.
struct Observation {
  double time = 0;  ///< s since the start of the observed skill
  int num_joints = 22;
  robot::JointArray<double> angles{};  ///< deg
  bool has_feet = false;
  double foot_force[2] = {
      0, 0};  ///< N, vertical contact force on the left/right foot (sim::kLeftFoot/kRightFoot)
  double foot_height[2] = {0, 0};  ///< m, height of the left/right foot centre above the ground
  /// ground truth of a live teacher (a recording has none): the torso relative to the ball,
  /// world frame, as a kick's start pose (m, m; heading in deg, 0 = facing +x)
  bool has_pose = false;
  double torso_dx = 0, torso_dy = 0, heading_deg = 0;
};

/// Anything that can be watched, one cycle at a time.
class ObservationSource {
 public:
  virtual ~ObservationSource();
  /// Writes the next observation; false when the observed skill is done (out untouched).
  virtual bool Next(Observation* out) = 0;
  /// Short description, written to the sampled skill's "source" metadata.
  virtual std::string name() const = 0;
};

/// Foot data of one robot from what a world reports, with no backend extension: the
/// vertical force (N, world z) is the FRP force rotated out of the foot frame; the foot
/// centre height (m above the ground plane z = 0) comes from forward kinematics of the
/// perceived joint angles over the robot description, placed at the ground-truth torso
/// pose (torso_pos / torso_rot). Indexed by sim::kLeftFoot / kRightFoot.
void FootData(const robot::NaoDescription& nao, const sim::Perception& p, double force[2],
              double height[2]);

/// Fills `out` from a perception: time relative to `t0` (s), perceived angles, foot data
/// (has_feet = true).
void ObservationFromPerception(const robot::NaoDescription& nao, const sim::Perception& p,
                               double t0, Observation* out);

/// (a) A live teacher: a robot of a world running its own skill on its own executor (of
/// `executor` kind). The constructor sets up the run exactly as skill::RunSkill does
/// (skill::BeginAtCentreSpot: joint angles from the first keyframe's absolute targets, torso
/// at (dx, dy, yaw) from the ball at the centre spot, ball placed, stand `settle` s holding
/// that pose, PlayOn, start the skill on a fresh executor). Each Next() observes the
/// teacher's true joint angles and ground-truth foot data (FootData) at the start of the
/// cycle, then runs one executor cycle and steps the world, so its observations equal the
/// rows of RunSkill's recording. Done when the executor is done (or the world faults).
class LiveTeacher final : public ObservationSource {
 public:
  /// Throws InputError if the skill does not validate for the robot. The skill is copied;
  /// the world and description must outlive the teacher.
  LiveTeacher(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
              const skill::Skill& skill, double dx, double dy, double yaw_deg, double settle,
              skill::ExecutorKind executor);
  /// The same with `slot` choosing the slot executor.
  LiveTeacher(sim::Simulator& world, int robot, const robot::NaoDescription& nao,
              const skill::Skill& skill, double dx, double dy, double yaw_deg,
              double settle = skill::kDefaultSettle, bool slot = false);
  LiveTeacher(const LiveTeacher&) = delete;
  LiveTeacher& operator=(const LiveTeacher&) = delete;

  bool Next(Observation* out) override;
  std::string name() const override { return "live teacher " + skill_.name; }
  /// True if the run stopped because the world faulted.
  bool faulted() const { return faulted_; }

 private:
  sim::Simulator* world_;
  int robot_;
  const robot::NaoDescription* nao_;
  skill::Skill skill_;
  skill::SkillEpisode episode_;  // runs skill_ (declared after it)
  double t0_ = 0;
  bool faulted_ = false;
};

/// (b) A recorded trajectory: CSV with a header row, a `time` column (s) and one column per
/// joint named by SimSpark perceptor (hj1) or effector (he1) names; other columns are
/// ignored (e.g. the _target / _command columns of `ksobi skill run --record`). Optional
/// foot columns lf_force, rf_force (N), lf_height, rf_height (m) come all four together.
/// Times are reported relative to the first row. Blank lines are skipped. Every problem is
/// an InputError("source:line: what"): empty file, no time column, missing joint columns
/// (named), two columns for one joint, rows with the wrong number of fields, unparseable or
/// non-finite numbers, non-increasing time, gaps (a step above 1.5 x the median step).
class RecordingSource final : public ObservationSource {
 public:
  /// Reads and checks the whole file; `num_joints` (22 or 24) joints are required.
  explicit RecordingSource(const std::string& path, int num_joints = robot::kNumBaseJoints);
  /// Parses CSV text; `source` names it in errors.
  static RecordingSource Parse(const std::string& text, const std::string& source,
                               int num_joints = robot::kNumBaseJoints);

  bool Next(Observation* out) override;
  std::string name() const override { return "recording " + source_; }
  const std::vector<Observation>& observations() const { return rows_; }
  /// Back to the first row.
  void Rewind() { next_ = 0; }

 private:
  RecordingSource() = default;
  void ParseText(const std::string& text, int num_joints);

  std::string source_;
  std::vector<Observation> rows_;
  size_t next_ = 0;
};

/// Drives a robot: given this cycle's perception, writes joint velocity commands (rad/s);
/// returns false when the driven motion is over.
using Controller = std::function<bool(const sim::Perception&, robot::JointArray<double>* command)>;

/// (c) Self-observation: the robot's own joint perceptors while a controller drives it.
/// Each Next() reads the perception, asks the controller (stops if it returns false),
/// records the perceived angles (time relative to construction; foot data as FootData),
/// sends the commands and steps the world. Also stops if the world faults.
class SelfObservation final : public ObservationSource {
 public:
  /// The world must outlive the source.
  SelfObservation(sim::Simulator& world, int robot, Controller controller);
  bool Next(Observation* out) override;
  std::string name() const override { return "self-observation"; }

 private:
  sim::Simulator* world_;
  int robot_;
  Controller controller_;
  double t0_;
  bool over_ = false;
};

}  // namespace ksobi::sampling
