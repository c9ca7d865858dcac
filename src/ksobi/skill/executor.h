#pragma once
/// Executors turn a skill into joint velocity commands, one 0.02 s agent cycle at a time.
/// Fill in the measured angles, call Cycle, send the commands (rad/s) to the robot. Both
/// executors sit behind skill::Executor; MakeExecutor builds the one of an ExecutorKind
/// (skill::ChooseExecutor in formats/skill_io.h picks the kind of a skill file).

#include <memory>
#include <string_view>
#include <vector>

#include "ksobi/robot/nao.h"
#include "ksobi/skill/skill.h"

namespace ksobi::skill {

/// What an executor did in one cycle.
struct CycleRecord {
  int cycle = 0;                         ///< cycles since Start
  int keyframe = -1;                     ///< active keyframe (slot), -1 after the end
  robot::JointArray<double> target{};    ///< deg
  robot::JointArray<double> measured{};  ///< deg
  robot::JointArray<double> command{};   ///< rad/s
};

/// The UT Austin Villa per-joint controller: command = scale * (p * error + d * (error -
/// previous error)) rad/s, with the error in degrees (so a 10 degree error commands 1.5 rad/s).
struct PdGains {
  double p = 0.15;  ///< rad/s per degree
  double d = 0.01;  ///< rad/s per degree of error change per cycle
};

/// The two ways of running a skill.
enum class ExecutorKind {
  kKeyframe,  ///< UT Austin Villa keyframes (KeyframeExecutor)
  kSlot,      ///< FC Portugal slots (SlotExecutor)
};
/// "keyframe" or "slot".
std::string_view ExecutorName(ExecutorKind kind);
/// kSlot if `slot`, else kKeyframe (for the configurations that hold a slot flag).
inline ExecutorKind ExecutorKindOf(bool slot) {
  return slot ? ExecutorKind::kSlot : ExecutorKind::kKeyframe;
}

/// What every executor does: start a skill from the measured angles, then, once per agent
/// cycle, turn the measured angles (deg) into joint velocity commands (rad/s).
class Executor {
 public:
  virtual ~Executor();
  virtual ExecutorKind kind() const = 0;
  /// Begins `skill` (kept by reference; must outlive the run).
  virtual void Start(const Skill& skill, const robot::JointArray<double>& measured) = 0;
  /// One agent cycle: advances the skill and writes a command for every joint.
  virtual void Cycle(const robot::JointArray<double>& measured,
                     robot::JointArray<double>* command) = 0;
  /// True before Start and once the skill is over.
  virtual bool done() const = 0;
  /// The active keyframe (slot), -1 when none is.
  virtual int keyframe() const = 0;
  /// deg, the current joint targets.
  virtual const robot::JointArray<double>& targets() const = 0;
  /// Sets the targets held until a skill sets others (clamped to the joint ranges).
  virtual void SetTargets(const robot::JointArray<double>& deg) = 0;
  /// Records every cycle (off by default).
  virtual void set_recording(bool on) = 0;
  virtual const std::vector<CycleRecord>& record() const = 0;
  /// Offsets (deg) the controller adds to the targets from now on (the sum clamped to the
  /// joint ranges), without changing the targets a skill's relative keyframes add to: a
  /// behaviour's correction on top of a running skill (the approach's stabilizer). Zero by
  /// default; a cycle's record holds the target with its offset.
  void SetOffsets(const robot::JointArray<double>& deg) { offsets_ = deg; }
  const robot::JointArray<double>& offsets() const { return offsets_; }

 protected:
  robot::JointArray<double> offsets_{};
};

/// A new executor of `kind` for `robot` (kept by reference). `gains` apply to the keyframe
/// executor only (the slot executor's dead-beat controller has none).
std::unique_ptr<Executor> MakeExecutor(ExecutorKind kind, const robot::NaoDescription& robot,
                                       PdGains gains = {});

/// Runs keyframe skills as UT's executor does: when a keyframe starts, its targets are set
/// (absolute, or added to the current targets) and clamped to the joint ranges, its scales
/// set; a keyframe ends on the first cycle at which its hold time has elapsed (whole
/// cycles, 1e-4 s tolerance) and the next starts in that same cycle. Targets and scales
/// persist after a keyframe and after the skill, until something sets them again.
class KeyframeExecutor final : public Executor {
 public:
  explicit KeyframeExecutor(const robot::NaoDescription& robot, PdGains gains = {});

  ExecutorKind kind() const override { return ExecutorKind::kKeyframe; }
  /// Begins `skill` (kept by reference; must outlive the run). Targets never set before
  /// start at the measured angles; scales start at 1.
  void Start(const Skill& skill, const robot::JointArray<double>& measured) override;
  /// One agent cycle: advances the keyframes and writes a command for every joint.
  void Cycle(const robot::JointArray<double>& measured,
             robot::JointArray<double>* command) override;

  /// True once the last keyframe's hold time has elapsed.
  bool done() const override {
    return skill_ == nullptr || keyframe_ >= static_cast<int>(skill_->keyframes.size());
  }
  int keyframe() const override { return done() ? -1 : keyframe_; }
  int cycle() const { return cycle_; }
  const robot::JointArray<double>& targets() const override { return target_; }
  const robot::JointArray<double>& scales() const { return scale_; }
  /// Sets the persistent targets directly (e.g. to hold a pose without a skill).
  void SetTargets(const robot::JointArray<double>& deg) override;
  void set_recording(bool on) override { recording_ = on; }
  const std::vector<CycleRecord>& record() const override { return record_; }

 private:
  void Apply(const Keyframe& k);

  const robot::NaoDescription* robot_;
  PdGains gains_;
  const Skill* skill_ = nullptr;
  int keyframe_ = 0;
  int keyframe_start_ = 0;
  int cycle_ = 0;
  bool started_keyframe_ = false;
  bool have_targets_ = false;
  robot::JointArray<double> target_{}, scale_{}, prev_error_{};
  bool recording_ = false;
  std::vector<CycleRecord> record_;
};

/// Runs FC Portugal-style slot behaviours: in each slot every listed joint's target moves
/// linearly from its start (the previous slot's goal, or the measured angle) to the slot's
/// goal, aiming one cycle ahead: target = start + (goal - start) * min(1, (elapsed + 0.02) /
/// delta); the slot ends when its delta has elapsed. The dead-beat controller sends, per
/// cycle, the degrees still to go (target - measured - the movement the previous command
/// will still make, since percepts lag one cycle), capped at 7.03 deg/cycle, as rad/s.
/// Joints a slot does not list keep their previous target. Relative targets are added to the
/// joint's previous goal; scales are ignored (slots have none).
class SlotExecutor final : public Executor {
 public:
  explicit SlotExecutor(const robot::NaoDescription& robot);
  ExecutorKind kind() const override { return ExecutorKind::kSlot; }
  /// Begins `skill` from the measured angles (targets set before are dropped).
  void Start(const Skill& skill, const robot::JointArray<double>& measured) override;
  void Cycle(const robot::JointArray<double>& measured,
             robot::JointArray<double>* command) override;
  bool done() const override {
    return skill_ == nullptr || slot_ >= static_cast<int>(skill_->keyframes.size());
  }
  int keyframe() const override { return done() ? -1 : slot_; }
  const robot::JointArray<double>& targets() const override { return target_; }
  /// The targets the controller drives to until a skill starts.
  void SetTargets(const robot::JointArray<double>& deg) override;
  void set_recording(bool on) override { recording_ = on; }
  const std::vector<CycleRecord>& record() const override { return record_; }

 private:
  void BeginSlot(const robot::JointArray<double>& measured);

  const robot::NaoDescription* robot_;
  const Skill* skill_ = nullptr;
  int slot_ = 0;
  int slot_cycle_ = 0;
  int cycle_ = 0;
  bool slot_begun_ = false;
  robot::JointArray<double> start_{}, goal_{}, target_{}, last_command_{};
  robot::JointArray<bool> listed_{};
  bool recording_ = false;
  std::vector<CycleRecord> record_;
};

}  // namespace ksobi::skill
