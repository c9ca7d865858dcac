#pragma once
/// One get-up: a robot toppled onto a side (FallOver), lying still, then a controller on the
/// perceptors only (FallDetector) runs the get-up skill for the side it lies on (front:
/// getup_front; back and the sides: getup_back, as UT treats side falls), and again if it is
/// still down when the skill ends, until it stands or the time is up. Ground truth only
/// measures: success when the torso is up (tilt below stand_tilt_deg) and its centre above
/// stand_height_m within `seconds` of the first get-up's start. `ksobi getup evaluate` and the
/// tests run it.

#include <cstdint>
#include <string>

#include "ksobi/behavior/fall/fall.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

/// The two get-up skills (data/skills/getup_front.json, getup_back.json).
struct GetupSkills {
  skill::Skill front, back;
};
/// Loads them from `dir` (data/skills).
GetupSkills LoadGetupSkills(const std::string& dir);

struct GetupEpisodeConfig {
  FallState from = FallState::kBack;  ///< the side to topple the robot onto
  double seconds = 5;                 ///< s from the get-up's start to stand
  double fall_timeout = 3;            ///< s at most to fall and lie still
  double stand_tilt_deg = 30;         ///< deg: standing when the torso tilts less
  double stand_height_m = 0.30;       ///< m: and its centre is higher
  double x = -6, y = 3, heading_deg = 0;
  bool beam_noise = true;
};

struct GetupResult {
  FallState lying = FallState::kStanding;  ///< where the detector saw it lie before the get-up
  bool success = false;                    ///< stood within config.seconds
  double time_to_stand_s = -1;             ///< s from the get-up's start, -1 if it did not
  bool standing_at_end = false;            ///< ground truth at the end of config.seconds
  int attempts = 0;                        ///< get-up skills started
  bool fault = false;
  std::string fault_what;
};

GetupResult RunGetupEpisode(sim::Simulator& world, int robot, const GetupSkills& skills,
                            const GetupEpisodeConfig& config);

}  // namespace ksobi::behavior
