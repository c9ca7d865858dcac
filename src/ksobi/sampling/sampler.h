#pragma once
/// Keyframe sampling (thesis section 2, observeSkill / sampleKeyframe; section 5.1 samples
/// every 3 server cycles, 16.67 Hz): watch a source until the observed skill is done and
/// turn every k-th observation into a keyframe held for k cycles.
///
/// Plant-foot detection (written to the skill's metadata for parameter reduction, which
/// drops the keyframes before the plant foot is set):
///  1. Swing: the kicking leg is the leg whose hip pitch (lle3 / rle3; positive = thigh
///     forward) reaches the highest forward angular velocity (backward differences between
///     consecutive observations); that peak is the swing. Its start is the first observation
///     of the run of velocities above half the peak that contains the peak, less one (the
///     last observation before the fast motion). kick_keyframe = the sample at or just
///     before the swing start. No swing (peak below kMinSwingSpeed) = nothing detected.
///  2. Plant, with foot data: the support foot is the other one; W = body_mass x 9.81 N.
///     It is unloaded when its force is below 0.1 W or its centre is above
///     foot_down_height, loaded when the force exceeds W / 2 with the centre below
///     foot_down_height. After the last step before the swing start (a run of at least
///     min_unloaded_cycles unloaded observations; a shorter run is the force sensor
///     flickering or a wobble), the plant is the first of min_loaded_cycles consecutive loaded
///     observations ("landing": the foot has landed and carries the weight); if the support
///     foot never steps before the swing, the first observation at which it carries more
///     than 0.8 W ("load").
///  3. Plant, without foot data (or if 2 finds nothing): the start of the kicking leg's
///     wind-up, the last minimum of its hip pitch before the swing ("wind-up"): walking
///     back from the swing start keeping the running minimum m until the angle rises more
///     than 1 deg above m (or the first observation), the plant is the latest observation in
///     that stretch within 0.25 deg of m.
///  plant_keyframe = the sample at or just before the plant.

#include <string>

#include "ksobi/sampling/observation.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/skill.h"

namespace ksobi::sampling {

/// Forward hip-pitch speed (deg/s) below which no swing is detected.
inline constexpr double kMinSwingSpeed = 50.0;

struct SamplerConfig {
  int every = 3;          ///< k: observations (cycles) between samples (16.67 Hz at 3)
  bool absolute = false;  ///< every keyframe absolute (the thesis's footnote) instead of relative
  double cycle = sim::kCycle;    ///< s between observations; keyframes hold every * cycle s
  bool detect_plant = true;      ///< detect the kick and the plant foot (metadata)
  std::string name = "sampled";  ///< the sampled skill's name
  double body_mass =
      4.6071;  ///< kg, the observed robot's mass (type 0 NAO), for the foot load thresholds
  double foot_down_height = 0.02;  ///< m, foot centre height below which a foot is down (the sole
                                   ///< is 0.01 below the centre)
  /// consecutive unloaded observations that make a step (fewer: the foot only wobbled)
  int min_unloaded_cycles = 5;
  /// consecutive loaded observations from which the plant foot carries the weight
  int min_loaded_cycles = 5;
};

struct SampleResult {
  skill::Skill skill;
  int plant_keyframe = -1;      ///< sample index, -1 if not detected
  int kick_keyframe = -1;       ///< sample index, -1 if not detected
  int kicking_leg = -1;         ///< 0 left, 1 right, -1 if not detected
  int observations = 0;         ///< observations read from the source
  double duration = 0;          ///< s observed: last observation time - first + cycle
  double plant_time = -1;       ///< s, observation time of the plant (-1 if not detected)
  double swing_time = -1;       ///< s, observation time of the swing start (-1 if not detected)
  double swing_peak_speed = 0;  ///< deg/s, the kicking hip's peak forward speed
  std::string plant_method;     ///< "landing", "load", "wind-up", or empty
  /// where the teacher's torso was relative to the ball at the plant keyframe's sample (a
  /// live teacher only): the start pose of the seed trimmed there (skill::TrimBefore)
  bool has_plant_pose = false;
  double plant_dx = 0, plant_dy = 0, plant_yaw = 0;
};

/// Samples `source` until it ends. The first keyframe sets every joint absolutely with
/// scale 1; each later one (unless config.absolute) increments every joint by the angle
/// now minus the angle at the previous sample, scale 1; each holds every * cycle s. So
/// skill::AccumulatedTargets gives the observed angles at the sample times. Metadata:
/// "source", "sampled_every", and when detected "plant_keyframe", "kick_keyframe",
/// "kicking_leg" ("left" / "right"). Throws InputError if the source gives no observations,
/// its observations are not config.cycle apart (median step off by more than 1 %), its
/// number of joints changes, or the config is invalid (every < 1, cycle <= 0).
SampleResult SampleSkill(ObservationSource& source, const SamplerConfig& config = {});

}  // namespace ksobi::sampling
