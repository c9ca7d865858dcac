#pragma once
/// A scripted collision for the charging rule (7.6): on a world of two robots of opposite
/// teams (the embedded world, or a league server through its trainer), robot 0 walks at the
/// walk's full speed straight into robot 1, which stands in the walk's stance at (-6, 3)
/// facing it; the ball lies far away at (5, 5) (no ball rules). The server's rule takes the walker
/// off to the touch line; the trial says whether and when, so that the embedded referee can be held
/// against the real one
/// (`ksobi rules charging [--sim simspark://...]`).

#include <nlohmann/json.hpp>

#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/common/geometry.h"
#include "ksobi/sim/simulator.h"

namespace ksobi::behavior {

struct ChargeTrialConfig {
  double gap_m = 3;        ///< m between the two torsos at the start
  double stand_s = 1.2;    ///< s both stand before the walk (a moved player is immune 1 s)
  double seconds = 8;      ///< s of walking at most
  double forward_mps = 1;  ///< asked of the walk (clamped to its top speed)
};

struct ChargeTrialResult {
  bool charged = false;   ///< the walker was taken off (6 m and more sideways)
  double time_s = 0;      ///< s from the walk's start to that (or to the end)
  double contact_s = -1;  ///< s to the first cycle the torsos were within 0.45 m (-1 never)
  double speed_mps = 0;   ///< the walker's mean speed over its last 0.5 s before contact
  Vec2 walker_end = Vec2::Zero();
  bool walker_fell = false;
  bool fault = false;
  std::string fault_what;
};
nlohmann::json ChargeTrialResultToJson(const ChargeTrialResult& r);

/// Runs it on `world` (2 robots, robot 0 of the left team, robot 1 of the right; reset).
ChargeTrialResult RunChargeTrial(sim::Simulator& world, const WalkParams& walker,
                                 const WalkParams& stander, const ChargeTrialConfig& config = {});

}  // namespace ksobi::behavior
