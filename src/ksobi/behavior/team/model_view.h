#pragma once
/// A team's FieldView from its players' world models instead of the ground truth (a team
/// file's ground_truth false; a league agent, which has nothing else), and the head motion
/// that keeps those models fed.
///
/// The view is what the team's players together have seen, as if they told each other (a
/// league team's say / hear): the ball where the player who saw it last puts it; each
/// controlled player where its own model puts it; a player this process does not control
/// (an agent's teammates) where a teammate saw it last, if lately; the opponents seen lately,
/// each by its number where it was seen last.

#include <string>
#include <vector>

#include "ksobi/behavior/team/team.h"
#include "ksobi/behavior/team/team_config.h"
#include "ksobi/behavior/worldmodel/modelled_world.h"

namespace ksobi::behavior {

struct ModelViewConfig {
  double teammate_age_s = 2;  ///< a teammate seen longer ago than this is not in the view
  double opponent_age_s = 4;  ///< the same for an opponent
};

/// The world models of a team's controlled players (robots[i] >= 0: the world robot of
/// team.players[i]), each knowing its number and its team as vision names it.
std::vector<ModelledRobot> TeamModels(const TeamConfig& team, const std::vector<int>& robots,
                                      const std::string& vision_team);

/// `robots[i]`: the world robot of team.players[i], -1 where not controlled (each controlled
/// one modelled in `world`).
FieldView ModelView(const ModelledWorld& world, const std::vector<int>& robots,
                    const TeamConfig& team, const ModelViewConfig& config = {});

struct HeadConfig {
  double pan_deg = 60;  ///< the head's yaw swings +/- this while the player keeps its spot
  double pan_s = 4;     ///< s per swing
};

/// The head's yaw of a modelled robot for this cycle: toward the ball (by its model) while
/// the player goes for it (approach, dribble), a swing over the landmarks while it walks to
/// its spot; left to the skill in the other modes (a set play, a get-up, the recovery).
void MoveHead(sim::Simulator& world, int robot, const WorldModel& model, TeamPlay::Mode mode,
              const HeadConfig& config);

}  // namespace ksobi::behavior
