#pragma once
/// FC Portugal slot behaviours (behaviors/slot/**/NAME.xml):
///
///   <behavior description="..." auto_head="0|1">
///     <slot delta="SECONDS"> <move id="FCP_INDEX" angle="DEG"/> ... </slot> ...
///   </behavior>
///
/// Each slot is one absolute keyframe held for `delta` seconds. Joint ids are FCP's indices
/// (not SimSpark names) and angles use FCP's symmetry-fixed sign convention, which negates
/// rlj2, rlj6, raj2, laj3 and laj4; the reader and writer convert to and from ksobi's
/// convention. FCP interpolates linearly over a slot where ksobi jumps to the target, so a
/// skill moves the same poses but not along the same path in both engines.

#include <string>

#include "ksobi/skill/skill.h"

namespace ksobi::skill {

/// FCP joint index (0..23) of a ksobi JointId. Aborts on a joint outside 0..23.
int FcpIndex(int joint);
/// ksobi JointId of an FCP joint index 0..23. Aborts on an index outside 0..23.
int JointFromFcpIndex(int index);
/// The sign of FCP's symmetry-fixed convention: fcp_angle = FcpSign(joint) * ksobi_angle
/// (-1 for rle2, rle6, rae2, lae3, lae4; +1 otherwise). `joint` is a ksobi JointId.
double FcpSign(int joint);

/// Metadata keys the slot format carries as <behavior> attributes.
inline constexpr const char* kMetaDescription = "description";
inline constexpr const char* kMetaAutoHead = "auto_head";
/// Prefix of the <behavior> attributes that hold the rest of the metadata.
inline constexpr const char* kFcpMetaPrefix = "ksobi_";

/// Parses a <behavior> document. `source` names the text in errors; `name` becomes
/// Skill::name. Each slot becomes one keyframe (hold = delta) with an absolute target per
/// move, in ksobi's sign convention; an empty slot is a pause. description and auto_head
/// (when present) and the ksobi_KEY attributes WriteFcpXml writes go into the metadata.
/// Throws InputError("source:line: what") on malformed XML, unknown elements or
/// attributes, bad or missing delta / id / angle (NaN, infinities and non-numbers
/// included), a joint index set twice in a slot, or a behavior without slots.
/// A finite angle outside the joint's range (robot::MakeNao(4)) becomes the range's end,
/// where the server's hinge stop holds the joint (as the slot executor clamps goals), and
/// is reported through `range` in the file's convention; refused if range.strict.
Skill ParseFcpXml(const std::string& text, const std::string& source, const std::string& name,
                  const RangePolicy& range = {});

/// Reads and parses a file; the skill is named after the file's stem (FCP's rule).
Skill ReadFcpXml(const std::string& path, const RangePolicy& range = {});

/// Writes a skill as slot XML. Relative targets become absolute ones, accumulated from the
/// previous target of the joint (0 for a joint never set before); only the joints a
/// keyframe sets are written. Scales cannot be expressed and are dropped, and so is the
/// name (FCP takes it from the file name). auto_head defaults to "1" when the metadata
/// lacks it (FCP requires the attribute). Other metadata keys are written as
/// ksobi_KEY attributes, characters other than [A-Za-z0-9_-] escaped as ".HH" (hex), so
/// reading the file back restores them. Numbers are written in their shortest form that
/// reads back as the same double. Throws InputError if the skill has no keyframes, a hold
/// that is not a finite number > 0, a non-finite angle, or auto_head other than "0"/"1".
std::string WriteFcpXml(const Skill& s);

}  // namespace ksobi::skill
