#pragma once
/// The game rules the embedded world enforces (SoccerRuleAspect / GameStateAspect subset):
/// play modes, game time and halves, goals and ball out (section 7.5), the kick-off
/// rules (7.4: first touch -> PlayOn, drop ball after 15 s, and with more than two agents
/// the kick-off taker's double touch and the kick-off team's scoring restriction), goal
/// pause and the next kick-off, set pieces after out, and the rules that move players
/// (PlacePlayers). Pure logic: it sees the ball, the players and who touched the ball, and
/// asks the world to move the ball and players; it knows nothing of MuJoCo.

#include <optional>
#include <vector>

#include "ksobi/common/geometry.h"
#include "ksobi/sim/play_mode.h"

namespace ksobi::sim {

struct RefereeConfig {
  double half_time = 300.0;         ///< s of game time per half (RuleHalfTime)
  double goal_pause_time = 3.0;     ///< s (RuleGoalPauseTime)
  double kick_in_pause_time = 1.0;  ///< s (RuleKickInPauseTime)
  double drop_ball_time = 15.0;     ///< s without a touch in a set piece -> drop ball
  /// The >2-agents rules of 7.4 and the set-piece taker rule of 7.5 (still need > 2 agents).
  bool enforce_kickoff_rules = true;
  /// The restrictions apply from this many agents on (the server: 3). 2 lets a two-agent
  /// training setup (toucher + kicker) play under the game's rules.
  int kickoff_rules_min_agents = 3;
  /// How the kick-off team's scoring restriction ends. false (the server): an opponent
  /// touches the ball, or a kick-off-team robot touches it outside the centre circle.
  /// true (the 2014 rule of the thesis, section 5.5): also any robot other than the
  /// kick-off taker touches it (a second player's touch legalizes the goal).
  bool second_touch_allows_goal = false;
  /// The rules that move players (7.3, 7.4, 7.5's set pieces, 7.6): PlacePlayers.
  bool player_rules = true;
  /// The self-collision rule (7.6, FoulOnSelfCollisions; sim/self_collision.h): the embedded
  /// world freezes a robot's arm or leg whose boxes overlap. Off by default until every
  /// shipped skill's figures are measured with it; games and `ksobi serve` turn it on.
  bool self_collision_fouls = false;
  double clear_distance_m = 2.5;      ///< FreeKickMoveDist; also 2.5 m from the halfway line
  double free_kick_distance_m = 2.0;  ///< FreeKickDistance: opponents this near a set piece
  double not_standing_max_s = 30.0;   ///< NotStandingMaxTime
  double goalie_not_standing_max_s = 60.0;
  double ground_max_s = 15.0;  ///< GroundMaxTime
  double goalie_ground_max_s = 30.0;
  int max_players_in_own_area = 3;  ///< MaxPlayersInsideOwnArea
  int max_touch_group = 2;          ///< MaxTouchGroupSize (0: off)
  int safe_attempts = 100;          ///< MaxNumSafeRepositionAttempts
  double safe_distance_m = 0.5;     ///< a spot is safe this far from every other player
  /// Charging fouls (7.6, UseCharging; rcssserver3d 0.7.3's rule, docs/games.md): of two
  /// opponents in contact, one that runs into the other is taken off to the touch line.
  bool charging = true;
  double charging_min_speed = 0.4;            ///< ChargingMinSpeed, m/s (3-cycle mean)
  double charging_min_ball_speed_angle = 30;  ///< ChargingMinBallSpeedAngle, deg
  double charging_min_delta_dist = 0.05;      ///< ChargingMinDeltaDist, m
  double charging_min_delta_angle = 15;       ///< ChargingMinDeltaAng, deg
  double charging_immunity_s = 1;             ///< ChargingImmunityTime (after a ball touch)
  double charging_collision_min_s = 0.2;      ///< ChargingCollisionMinTime
  double charging_max_ball_rules_dist = 1;    ///< ChargingMaxBallRulesDist, m
  double charging_min_coll_ball_dist = 0.1;   ///< ChargingMinCollBallDist, m
  double charging_min_collision_speed = 0.2;  ///< ChargingMinCollisionSpeed, m/s
};

/// A player as the rules see it, each cycle.
struct PlayerState {
  int robot = 0;  ///< world robot index
  Team team = Team::kLeft;
  bool goalie = false;        ///< uniform number 1
  Vec2 pos = Vec2::Zero();    ///< m, torso centre on the field
  bool standing = true;       ///< upright (sim::Fallen false)
  bool on_ground = false;     ///< lying (torso centre below 0.2 m)
  int unum = 0;               ///< uniform number (where a charging foul sends it)
  std::vector<int> touching;  ///< the robots (world indices) it is in contact with
  /// the mean point of its contacts with touching[k] (field plane); empty: its position
  std::vector<Vec2> touch_points;
};

/// A player the rules move (the world keeps its pose and joints: repositioned, not beamed).
struct Reposition {
  int robot = 0;
  Vec2 to = Vec2::Zero();
  /// before_kickoff, kickoff, set_piece, not_standing, on_ground, own_area, touch_group,
  /// charging
  const char* why = "";
};

/// A robot touching the ball in this cycle.
struct Touch {
  int robot = 0;  ///< world robot index
  Team team = Team::kLeft;
};

/// What happened this cycle (for tasks and logs).
enum class RefereeEvent {
  kNone,
  kKickOff,
  kPlayOn,
  kGoalLeft,
  kGoalRight,
  kGoalDisallowed,
  kOut,
  kDoubleTouchFoul,
  kDropBall,
  kHalfTime,
  kGameOver,
  kSelfCollisionFoul,  ///< a robot's joints were frozen (the world's, not Update's)
};

struct RefereeOutput {
  std::vector<RefereeEvent> events;  ///< in order of occurrence
  std::optional<Vec3> place_ball;    ///< the world must put the ball here (at rest)
};

class Referee {
 public:
  explicit Referee(RefereeConfig config = {}) : config_(config) {}

  /// Replaces the configuration (kept by Reset); takes effect from the next Update.
  void set_config(const RefereeConfig& config) { config_ = config; }

  /// Back to the start of a game: BeforeKickOff, time 0, half 1, score 0:0, no touches.
  void Reset();

  /// Advances game time by dt (s) where it runs and applies the rules for one cycle.
  /// `ball` is the ball centre after this cycle's physics (world frame), `prev_ball`
  /// before it; `touches` are the robots in contact with the ball this cycle; `num_agents`
  /// is the number of robots in the world.
  RefereeOutput Update(double dt, const Vec3& prev_ball, const Vec3& ball,
                       const std::vector<Touch>& touches, int num_agents);

  /// The rules that move players, after this cycle's Update (config().player_rules):
  /// BeforeKickOff and the goal pause push every player out of the opponent half (to
  /// clear_distance_m from the halfway line); a kick-off clears the defenders from the
  /// kicking team's half and the centre circle and sends the kicking team's players in the
  /// opponent half back unless inside the circle; a set piece moves defenders within
  /// free_kick_distance_m of the ball to clear_distance_m from it toward their own goal; while
  /// the game is not paused a player not standing for not_standing_max_s (lying for
  /// ground_max_s; the goalie's own limits) is moved to its own half's touch line, and beyond
  /// max_players_in_own_area of a team in its own penalty area the farthest from the ball
  /// (the goalie stays) are moved out in front of it; a group of players touching each other
  /// (through contacts, transitively) larger than max_touch_group keeps the members nearest
  /// the ball and moves the others 1 m from the group toward their own goal; of two opponents
  /// in contact, one charging the other (RefereeConfig::charging: running into it at 0.4 m/s
  /// and more, not for the ball, not within 1 s of its own ball touch) goes off to
  /// (-/+0.6 (7 - unum), +/-10.5), its team's side, the touch line away from the ball. A
  /// player that moved more than 0.3 m in one cycle (a beam, a move by the rules) is not
  /// judged for charging for 1 s. Every spot is made safe: moved along y
  /// until safe_distance_m from every other player, at most safe_attempts tries.
  std::vector<Reposition> PlacePlayers(double dt, const std::vector<PlayerState>& players,
                                       const Vec3& ball);
  /// s a robot has not stood / lain (for the automatic referee; 0 for an unknown robot).
  double not_standing_time(int robot) const;
  double ground_time(int robot) const;

  /// Trainer/agent operations.
  void SetPlayMode(PlayMode mode);
  /// KickOff_Left / KickOff_Right for `team`; kNone picks by coin toss with `coin` in [0,1).
  void KickOff(Team team, double coin = 0.0);
  void SetGameTime(double t) { game_time_ = t; }
  void SetScore(int left, int right) {
    score_left_ = left;
    score_right_ = right;
  }

  PlayMode play_mode() const { return mode_; }
  double game_time() const { return game_time_; }
  /// Time spent in the current play mode, s.
  double mode_time() const { return mode_time_; }
  int half() const { return half_; }
  int score_left() const { return score_left_; }
  int score_right() const { return score_right_; }
  /// Last robot to touch the ball (-1: nobody yet) and its team.
  int last_touch_robot() const { return last_touch_robot_; }
  Team last_touch_team() const { return last_touch_team_; }
  /// The robot that took the current kick-off/set piece (-1: none).
  int set_piece_taker() const { return taker_; }
  /// True while the kick-off team may not yet score (7.4).
  bool kickoff_team_cannot_score() const { return kickoff_no_score_; }
  const RefereeConfig& config() const { return config_; }

 private:
  // enters `mode` with a fresh mode time and no set-piece state
  void EnterMode(PlayMode mode);
  // goes to a set piece with the ball put at `spot` (held there during the pause)
  void StartSetPiece(PlayMode mode, const Vec3& spot, RefereeOutput* out);
  void CheckTime(RefereeOutput* out);
  // touches in kick-off, set pieces and PlayOn; may change the mode
  void HandleTouches(const Vec3& ball, const std::vector<Touch>& touches, bool restrict,
                     RefereeOutput* out);
  // goals and ball out, in PlayOn
  void CheckBall(const Vec3& prev_ball, const Vec3& ball, RefereeOutput* out);
  void Goal(int side, const Vec3& ball, RefereeOutput* out);
  void BallOut(const Vec3& prev_ball, const Vec3& ball, RefereeOutput* out);
  bool WasTouching(int robot) const;

  RefereeConfig config_;
  PlayMode mode_ = PlayMode::kBeforeKickOff;
  double game_time_ = 0;
  double mode_time_ = 0;
  int half_ = 1;
  int score_left_ = 0, score_right_ = 0;
  int last_touch_robot_ = -1;
  Team last_touch_team_ = Team::kNone;
  int taker_ = -1;
  Team taker_team_ = Team::kNone;
  Team kickoff_team_ = Team::kNone;  ///< team restricted from scoring (7.4)
  bool kickoff_no_score_ = false;
  bool taker_may_not_touch_ = false;
  Team first_half_kickoff_ = Team::kNone;
  Vec3 out_position_ = Vec3::Zero();  ///< set-piece spot
  bool hold_ball_ = false;            ///< hold the ball at out_position_ during the pause
  std::vector<int> prev_touching_;    ///< robots touching the ball in the previous cycle
  std::vector<double> not_standing_s_, ground_s_;  ///< per robot index
  // charging, per robot index: the last 4 positions (newest first), s since its last ball
  // touch, since it was moved, since a collision of it was last found not charging
  struct ChargeState {
    std::vector<Vec2> trail;
    double since_touch = 1e9, since_moved = 1e9, charging = 1e9;
  };
  std::vector<ChargeState> charge_;
  // a world robot's index in a cycle's players (-1: none)
  class PlayerIndex {
   public:
    explicit PlayerIndex(const std::vector<PlayerState>& players);
    int of(int robot) const;

   private:
    std::vector<int> by_robot_;
  };
  // the charging fouls of this cycle: indices into `players`
  std::vector<size_t> Charging(double dt, const std::vector<PlayerState>& players,
                               const PlayerIndex& index, const Vec3& ball);
};

}  // namespace ksobi::sim
