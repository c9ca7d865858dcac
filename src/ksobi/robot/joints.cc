#include "ksobi/robot/joints.h"

#include "ksobi/common/check.h"

namespace ksobi::robot {

namespace {
constexpr std::array<std::string_view, kMaxJoints> kEffectors = {
    "he1",  "he2",  "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4", "lle1", "lle2",
    "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4", "rle5", "rle6", "lle7", "rle7"};
constexpr std::array<std::string_view, kMaxJoints> kPerceptors = {
    "hj1",  "hj2",  "laj1", "laj2", "laj3", "laj4", "raj1", "raj2", "raj3", "raj4", "llj1", "llj2",
    "llj3", "llj4", "llj5", "llj6", "rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "llj7", "rlj7"};
}  // namespace

std::string_view EffectorName(int joint) {
  KSOBI_CHECK(joint >= 0 && joint < kMaxJoints);
  return kEffectors[joint];
}

std::string_view PerceptorName(int joint) {
  KSOBI_CHECK(joint >= 0 && joint < kMaxJoints);
  return kPerceptors[joint];
}

std::optional<int> JointFromName(std::string_view name) {
  for (int j = 0; j < kMaxJoints; ++j) {
    if (kEffectors[j] == name || kPerceptors[j] == name) return j;
  }
  return std::nullopt;
}

int MirrorJoint(int joint) {
  KSOBI_CHECK(joint >= 0 && joint < kMaxJoints);
  if (joint >= kLae1 && joint <= kLae4) return joint + 4;
  if (joint >= kRae1 && joint <= kRae4) return joint - 4;
  if (joint >= kLle1 && joint <= kLle6) return joint + 6;
  if (joint >= kRle1 && joint <= kRle6) return joint - 6;
  if (joint == kLle7) return kRle7;
  if (joint == kRle7) return kLle7;
  return joint;
}

double MirrorSign(int joint) {
  switch (joint) {
    case kLae2:
    case kLae3:
    case kLae4:
    case kRae2:
    case kRae3:
    case kRae4:
    case kLle2:
    case kLle6:
    case kRle2:
    case kRle6:
      return -1.0;
    default:
      return 1.0;
  }
}

}  // namespace ksobi::robot
