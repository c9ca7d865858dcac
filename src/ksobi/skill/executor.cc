#include "ksobi/skill/executor.h"

#include <algorithm>
#include <cmath>

#include "ksobi/common/check.h"
#include "ksobi/common/geometry.h"
#include "ksobi/sim/field.h"

namespace ksobi::skill {

namespace {
using sim::kCycle;
constexpr double kHoldTolerance = 1e-4;
// degrees per cycle -> rad/s
constexpr double kDegPerCycleToRadPerS = kPi / 180.0 / kCycle;
constexpr double kMaxDegPerCycle = 7.03;
}  // namespace

std::string_view ExecutorName(ExecutorKind kind) {
  return kind == ExecutorKind::kSlot ? "slot" : "keyframe";
}

Executor::~Executor() = default;

namespace {
// the targets the controller drives to: the skill's plus the behaviour's offsets, in range
robot::JointArray<double> WithOffsets(const robot::NaoDescription& nao,
                                      const robot::JointArray<double>& target,
                                      const robot::JointArray<double>& offsets) {
  robot::JointArray<double> d = target;
  for (int j = 0; j < nao.num_joints(); ++j) {
    if (offsets[j] != 0) d[j] = ClampToRange(nao.joints[j], target[j] + offsets[j]);
  }
  return d;
}
}  // namespace

std::unique_ptr<Executor> MakeExecutor(ExecutorKind kind, const robot::NaoDescription& robot,
                                       PdGains gains) {
  if (kind == ExecutorKind::kSlot) return std::make_unique<SlotExecutor>(robot);
  return std::make_unique<KeyframeExecutor>(robot, gains);
}

KeyframeExecutor::KeyframeExecutor(const robot::NaoDescription& robot, PdGains gains)
    : robot_(&robot), gains_(gains) {
  scale_.fill(1.0);
}

void KeyframeExecutor::Start(const Skill& skill, const robot::JointArray<double>& measured) {
  skill_ = &skill;
  keyframe_ = 0;
  keyframe_start_ = 0;
  cycle_ = 0;
  started_keyframe_ = false;
  if (!have_targets_) {
    target_ = measured;
    have_targets_ = true;
  }
  record_.clear();
}

void KeyframeExecutor::SetTargets(const robot::JointArray<double>& deg) {
  for (int j = 0; j < robot_->num_joints(); ++j) {
    target_[j] = ClampToRange(robot_->joints[j], deg[j]);
  }
  have_targets_ = true;
}

void KeyframeExecutor::Apply(const Keyframe& k) {
  for (int j = 0; j < robot_->num_joints(); ++j) {
    const JointTarget& t = k.joints[j];
    if (t.mode == TargetMode::kAbsolute) target_[j] = t.angle;
    if (t.mode == TargetMode::kRelative) target_[j] += t.angle;
    target_[j] = ClampToRange(robot_->joints[j], target_[j]);
    if (t.scale) scale_[j] = *t.scale;
  }
}

void KeyframeExecutor::Cycle(const robot::JointArray<double>& measured,
                             robot::JointArray<double>* command) {
  KSOBI_CHECK(command != nullptr);
  if (!have_targets_) {
    target_ = measured;
    have_targets_ = true;
  }
  // keyframe timing: start the current one, or move on when its hold time has elapsed
  if (skill_ && !done()) {
    if (!started_keyframe_) {
      Apply(skill_->keyframes[keyframe_]);
      keyframe_start_ = cycle_;
      started_keyframe_ = true;
    }
    while (!done() && (cycle_ - keyframe_start_) * kCycle >=
                          skill_->keyframes[keyframe_].hold - kHoldTolerance) {
      ++keyframe_;
      keyframe_start_ = cycle_;
      if (!done()) Apply(skill_->keyframes[keyframe_]);
    }
  }
  for (int j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= robot_->num_joints()) {
      (*command)[j] = 0;
      continue;
    }
    const double drive =
        offsets_[j] == 0 ? target_[j] : ClampToRange(robot_->joints[j], target_[j] + offsets_[j]);
    const double error = drive - measured[j];
    (*command)[j] = scale_[j] * (gains_.p * error + gains_.d * (error - prev_error_[j]));
    prev_error_[j] = error;
  }
  if (recording_)
    record_.push_back(
        {cycle_, keyframe(), WithOffsets(*robot_, target_, offsets_), measured, *command});
  ++cycle_;
}

SlotExecutor::SlotExecutor(const robot::NaoDescription& robot) : robot_(&robot) {}

void SlotExecutor::Start(const Skill& skill, const robot::JointArray<double>& measured) {
  skill_ = &skill;
  slot_ = 0;
  slot_cycle_ = 0;
  cycle_ = 0;
  slot_begun_ = false;
  goal_ = measured;
  target_ = measured;
  listed_.fill(false);
  record_.clear();
}

void SlotExecutor::SetTargets(const robot::JointArray<double>& deg) {
  for (int j = 0; j < robot_->num_joints(); ++j) {
    target_[j] = ClampToRange(robot_->joints[j], deg[j]);
  }
}

void SlotExecutor::BeginSlot(const robot::JointArray<double>& measured) {
  const Keyframe& k = skill_->keyframes[slot_];
  for (int j = 0; j < robot_->num_joints(); ++j) {
    const JointTarget& t = k.joints[j];
    // start from the previous slot's goal where that slot listed the joint
    start_[j] = listed_[j] ? goal_[j] : measured[j];
    const bool listed = t.mode != TargetMode::kNone;
    if (t.mode == TargetMode::kAbsolute) goal_[j] = t.angle;
    if (t.mode == TargetMode::kRelative) goal_[j] = (listed_[j] ? goal_[j] : measured[j]) + t.angle;
    if (listed) goal_[j] = ClampToRange(robot_->joints[j], goal_[j]);
    listed_[j] = listed;
  }
  slot_cycle_ = 0;
  slot_begun_ = true;
}

void SlotExecutor::Cycle(const robot::JointArray<double>& measured,
                         robot::JointArray<double>* command) {
  KSOBI_CHECK(command != nullptr);
  if (skill_ && !done()) {
    if (!slot_begun_) BeginSlot(measured);
    const double delta = skill_->keyframes[slot_].hold;
    const double f = std::min(1.0, (slot_cycle_ * kCycle + kCycle) / delta);
    for (int j = 0; j < robot_->num_joints(); ++j) {
      if (listed_[j]) target_[j] = start_[j] + (goal_[j] - start_[j]) * f;
    }
  }
  for (int j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= robot_->num_joints()) {
      (*command)[j] = 0;
      continue;
    }
    const double pending =
        last_command_[j] / kDegPerCycleToRadPerS;  // deg the last command still moves
    const double drive =
        offsets_[j] == 0 ? target_[j] : ClampToRange(robot_->joints[j], target_[j] + offsets_[j]);
    const double to_go =
        std::clamp(drive - measured[j] - pending, -kMaxDegPerCycle, kMaxDegPerCycle);
    (*command)[j] = to_go * kDegPerCycleToRadPerS;
    last_command_[j] = (*command)[j];
  }
  if (recording_)
    record_.push_back(
        {cycle_, keyframe(), WithOffsets(*robot_, target_, offsets_), measured, *command});
  ++cycle_;
  if (skill_ && !done()) {
    ++slot_cycle_;
    if (slot_cycle_ * kCycle >= skill_->keyframes[slot_].hold - 1e-9) {
      ++slot_;
      slot_begun_ = false;
    }
  }
}

}  // namespace ksobi::skill
