#pragma once
/// SimSpark's play modes (index = the server's play_modes list) and teams.

#include <optional>
#include <string_view>

namespace ksobi::sim {

enum class PlayMode : int {
  kBeforeKickOff = 0,
  kKickOffLeft,
  kKickOffRight,
  kPlayOn,
  kKickInLeft,
  kKickInRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kOffsideLeft,
  kOffsideRight,
  kGameOver,
  kGoalLeft,
  kGoalRight,
  kFreeKickLeft,
  kFreeKickRight,
  kDirectFreeKickLeft,
  kDirectFreeKickRight,
  kPassLeft,
  kPassRight,
};
inline constexpr int kNumPlayModes = 21;

enum class Team : int { kNone = 0, kLeft = 1, kRight = 2 };

/// The server's name of a play mode ("BeforeKickOff", "KickOff_Left", "corner_kick_left", ...).
std::string_view PlayModeName(PlayMode mode);
std::optional<PlayMode> PlayModeFromName(std::string_view name);
/// The game is stopped: neither play on nor a kick-off (a goal, the ball out, a foul, the
/// game's end, before the kick-off): a kick judged from here on is judged where play stopped.
inline bool IsStopOfPlay(PlayMode m) {
  return m != PlayMode::kPlayOn && m != PlayMode::kKickOffLeft && m != PlayMode::kKickOffRight;
}
/// The game is paused (the automatic referee rests): before a kick-off, a goal's pause, its end.
inline bool IsPaused(PlayMode m) {
  return m == PlayMode::kBeforeKickOff || m == PlayMode::kGameOver || m == PlayMode::kGoalLeft ||
         m == PlayMode::kGoalRight;
}
/// A beam is honoured: before a kick-off and in a goal's pause.
inline bool BeamAllowed(PlayMode m) {
  return m == PlayMode::kBeforeKickOff || m == PlayMode::kGoalLeft || m == PlayMode::kGoalRight;
}
inline bool IsKickOff(PlayMode m) {
  return m == PlayMode::kKickOffLeft || m == PlayMode::kKickOffRight;
}
/// The team taking a set piece (kick-in, corner, goal kick, free kicks, ...), kNone if `m` is
/// not one (a kick-off is not).
Team SetPieceTeam(PlayMode m);
/// The team a kick-off or a set piece is awarded to, kNone otherwise.
Team AwardedTeam(PlayMode m);
/// "left", "right" or "none".
inline const char* SideName(Team t) {
  return t == Team::kLeft ? "left" : t == Team::kRight ? "right" : "none";
}
inline Team Opponent(Team t) {
  return t == Team::kLeft ? Team::kRight : (t == Team::kRight ? Team::kLeft : Team::kNone);
}

}  // namespace ksobi::sim
