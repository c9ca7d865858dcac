#pragma once
/// The genotype/phenotype layer between a keyframe skill and the optimizer (thesis section
/// 5.2): a seed skill becomes a bounded parameter vector, reduced by the thesis's heuristics
/// (frozen head, frozen keyframes before the plant keyframe, joints fused over keyframes
/// where they barely change), plus the start pose; a vector decodes back into a skill. The
/// optimizer sees only vectors and bounds.
///
/// Angle parameters live on the ABSOLUTE accumulated targets (skill::AccumulatedTargets from
/// the robot's standing pose). Decoding adds to every slot covered by a parameter the offset
/// (parameter - seed value) and writes each keyframe back in the seed's own modes: absolute
/// slots get the new absolute target, relative slots the difference to the previous
/// accumulated target. Frozen slots keep their seed ABSOLUTE target, so a frozen relative
/// slot after a moved parameter gets a changed increment; slots without a target keep the
/// (possibly moved) current target, as in the skill model. Decode(initial()) == seed exactly.

#include <string>
#include <vector>

#include "ksobi/robot/joints.h"
#include "ksobi/robot/nao.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/skill.h"

namespace ksobi::reduce {

/// Which parameter-reduction heuristics apply, and the bounds of the non-angle parameters.
struct ReductionConfig {
  bool freeze_head = true;          ///< head joints he1/he2 are not optimized
  bool fuse = true;                 ///< fuse runs of a joint across consecutive keyframes
  double fuse_threshold_deg = 0.5;  ///< deg: "no change" between keyframes if |delta| <= this
  bool drop_before_plant = true;    ///< keyframes before the plant keyframe are frozen
  int plant_keyframe = -1;          ///< index; -1: metadata "plant_keyframe" (absent: no drop)
  int last_keyframe = -1;  ///< keyframes after this index are frozen too; -1: none (to the end)
  bool optimize_holds = false;  ///< hold times are parameters too
  bool optimize_start = true;   ///< the 3 start-pose values (dx m, dy m, yaw deg) are parameters
  double start_xy_range = 0.1;  ///< m, half-width of the dx/dy bounds around the skill's start pose
  double start_yaw_range = 20;  ///< deg, half-width of the yaw bounds around the skill's start pose
  double hold_min = sim::kCycle;  ///< s, lower bound of hold-time parameters
  double hold_max = 1.0;          ///< s, upper bound of hold-time parameters

  /// "" if valid, else what is wrong (field name first).
  std::string Validate() const;
};

/// The `last_keyframe` that freezes the recovery: the skill's kick keyframe (metadata) +
/// `after`, or -1 (no limit) when it has none or that lies past its last keyframe.
int LastKeyframeAfterKick(const skill::Skill& s, int after);

/// The configuration as JSON text (every field), and back. Missing fields keep their
/// defaults; unknown fields, wrong types and an invalid result throw InputError naming
/// `source` and the field.
std::string ConfigToJson(const ReductionConfig& config);
ReductionConfig ConfigFromJson(const std::string& text, const std::string& source);

/// One optimized value.
struct Parameter {
  enum class Kind { kAngle, kHold, kStartX, kStartY, kStartYaw };

  std::string name;  ///< "lle3@12" (one keyframe), "lle3@12-20" (fused run), "hold@5", "start.dx"
  Kind kind = Kind::kAngle;
  int joint = -1;    ///< robot::JointId for angles, else -1
  int first = -1;    ///< first keyframe covered (angles, holds), else -1
  int last = -1;     ///< last keyframe covered, inclusive
  double value = 0;  ///< the seed's value: deg (absolute target of keyframe `first`), s, m or deg
  double lower = 0;  ///< bound, same unit as value; lower <= value <= upper
  double upper = 0;

  bool operator==(const Parameter&) const = default;
};

/// What each heuristic removed, in the order they apply (thesis: 1958 -> 59 + 3).
/// total_angles = removed_missing + removed_head + removed_before_plant + removed_after_last +
/// removed_fused + angle_params.
struct ReductionSummary {
  int keyframes = 0;             ///< keyframes of the seed
  int joints = 0;                ///< joints of the robot (22, or 24 with toes)
  int total_angles = 0;          ///< keyframes x joints (the thesis's 1958 = 89 x 22)
  int removed_missing = 0;       ///< keyframe-joint slots with no target at all
  int removed_head = 0;          ///< slots of he1/he2 (when freezing the head)
  int removed_before_plant = 0;  ///< further slots in keyframes before the plant keyframe
  int removed_after_last = 0;    ///< further slots in keyframes after config.last_keyframe
  int removed_fused = 0;         ///< slots in fused runs minus the number of runs
  int angle_params = 0;
  int hold_params = 0;
  int start_params = 0;
  bool head_frozen = false;        ///< freeze_head applied
  int plant_keyframe = -1;         ///< the plant keyframe used for dropping, -1 if none
  int last_keyframe = -1;          ///< the last optimized keyframe, -1 if not limited
  double fuse_threshold_deg = -1;  ///< deg, the threshold used for fusing, -1 if not fusing

  int total_params() const;
  /// Multi-line human summary, one line per heuristic.
  std::string Report() const;
};

/// The optimizer's unit of a parameter of kind `k`: 1 deg for angles and yaw, 1 cm for the
/// start x and y, 10 ms for holds (CMA-ES steps are comparable across kinds in these).
double ParameterUnit(Parameter::Kind k);

/// A seed skill's parametrization: immutable after Build, shared by all evaluations.
class Parametrization {
 public:
  /// Builds the parametrization of `seed` for `robot`. Throws InputError if `config` does not
  /// validate, the seed does not validate for the robot (skill::Validate), or its metadata
  /// (start_pose, plant_keyframe) is malformed or the plant keyframe is out of range.
  static Parametrization Build(const skill::Skill& seed, const robot::NaoDescription& robot,
                               const ReductionConfig& config);

  /// Number of parameters (angles first in keyframe then joint order, then holds, then start).
  int size() const { return static_cast<int>(parameters_.size()); }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  /// The seed's values / the bounds, size().
  std::vector<double> initial() const;
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  /// The optimizer's unit of each parameter (ParameterUnit), size().
  std::vector<double> units() const;
  const ReductionSummary& summary() const { return summary_; }
  const ReductionConfig& config() const { return config_; }
  const skill::Skill& seed() const { return seed_; }
  /// The seed's start pose (dx m, dy m, yaw deg), from metadata or the default -0.2, 0, 0.
  const double* seed_start() const { return seed_start_; }

  /// Genotype -> skill and start pose (dx m, dy m, yaw deg; `start` may be null). Values
  /// outside the bounds are clamped and counted in `*clamped` (if non-null). A wrong size or
  /// a NaN/inf value returns false with `*error` (if non-null), e.g. "parameter 7 (lle3@12-20)
  /// is not a number", and leaves the outputs untouched. The skill's start_pose metadata is
  /// rewritten only if a decoded start value differs from the seed's.
  bool Decode(const std::vector<double>& x, skill::Skill* out, double start[3], std::string* error,
              int* clamped = nullptr) const;

  /// JSON text: the seed skill's name, robot type, config, parameters and summary.
  std::string ToJson() const;
  /// Rebuilds from `seed` with the stored config and checks that the stored parameters match
  /// it (names, kinds, joints, keyframes, values). Stored bounds are kept (they may have been
  /// narrowed by hand) if finite and around the value. Throws InputError naming `source` and
  /// the field on malformed input or a mismatch with the seed or robot.
  static Parametrization FromJson(const std::string& text, const std::string& source,
                                  const skill::Skill& seed, const robot::NaoDescription& robot);

 private:
  Parametrization() = default;

  ReductionConfig config_;
  skill::Skill seed_;
  int robot_type_ = 0;
  int num_joints_ = 0;
  std::vector<Parameter> parameters_;
  ReductionSummary summary_;
  std::vector<robot::JointArray<int>> owner_;  ///< [keyframe][joint]: parameter index, -1 if none
  std::vector<int> hold_owner_;                ///< [keyframe]: hold parameter index, -1 if none
  int start_index_ = -1;                       ///< index of start.dx (dy, yaw follow), -1 if frozen
  double seed_start_[3] = {-0.2, 0, 0};
};

}  // namespace ksobi::reduce
