#include "ksobi/sim/play_mode.h"

#include <array>

namespace ksobi::sim {
namespace {

// indexed by PlayMode (the server's play_modes list)
constexpr std::array<std::string_view, kNumPlayModes> kNames = {
    "BeforeKickOff",
    "KickOff_Left",
    "KickOff_Right",
    "PlayOn",
    "KickIn_Left",
    "KickIn_Right",
    "corner_kick_left",
    "corner_kick_right",
    "goal_kick_left",
    "goal_kick_right",
    "offside_left",
    "offside_right",
    "GameOver",
    "Goal_Left",
    "Goal_Right",
    "free_kick_left",
    "free_kick_right",
    "direct_free_kick_left",
    "direct_free_kick_right",
    "pass_left",
    "pass_right",
};

}  // namespace

std::string_view PlayModeName(PlayMode mode) {
  const int i = static_cast<int>(mode);
  if (i < 0 || i >= kNumPlayModes) return "unknown";
  return kNames[i];
}

std::optional<PlayMode> PlayModeFromName(std::string_view name) {
  for (int i = 0; i < kNumPlayModes; ++i) {
    if (kNames[i] == name) return static_cast<PlayMode>(i);
  }
  return std::nullopt;
}

Team SetPieceTeam(PlayMode m) {
  switch (m) {
    case PlayMode::kKickInLeft:
    case PlayMode::kCornerKickLeft:
    case PlayMode::kGoalKickLeft:
    case PlayMode::kOffsideLeft:
    case PlayMode::kFreeKickLeft:
    case PlayMode::kDirectFreeKickLeft:
    case PlayMode::kPassLeft:
      return Team::kLeft;
    case PlayMode::kKickInRight:
    case PlayMode::kCornerKickRight:
    case PlayMode::kGoalKickRight:
    case PlayMode::kOffsideRight:
    case PlayMode::kFreeKickRight:
    case PlayMode::kDirectFreeKickRight:
    case PlayMode::kPassRight:
      return Team::kRight;
    default:
      return Team::kNone;
  }
}

Team AwardedTeam(PlayMode m) {
  if (m == PlayMode::kKickOffLeft) return Team::kLeft;
  if (m == PlayMode::kKickOffRight) return Team::kRight;
  return SetPieceTeam(m);
}

}  // namespace ksobi::sim
