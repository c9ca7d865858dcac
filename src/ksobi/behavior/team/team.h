#pragma once
/// A team playing in a world (issue 21): its players' behaviours cycle by cycle. Every player
/// is in one mode at a time: walking to its formation spot (the goalkeeper to its goal line),
/// going to the ball as the team's one ball player (the approach and kick of section 6, or a
/// dribble), running the shipped kick-off pair at its own kick-offs, getting up after a fall,
/// and recovering the walk's stance after a skill. The team decides who goes to the ball
/// (the field player nearest to it by the time a walk takes, kept against small changes). It
/// decides from a FieldView: the world's ground truth, or its players' world models
/// (ModelledWorld and ModelView, team/model_view.h) when the world it is given is modelled. Command
/// sets every player's joint velocities for one cycle; the caller steps the world (both teams share
/// the step) and calls Observe. See docs/games.md.

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ksobi/behavior/approach/approach.h"
#include "ksobi/behavior/fall/fall.h"
#include "ksobi/behavior/fall/getup_episode.h"
#include "ksobi/behavior/team/team_config.h"
#include "ksobi/behavior/walk/walk_episode.h"
#include "ksobi/behavior/walk/walk_params.h"
#include "ksobi/sim/simulator.h"
#include "ksobi/skill/episode.h"
#include "ksobi/skill/skill.h"

namespace ksobi::behavior {

/// One of a team's kicks with what its approach needs for each robot type it is used by.
struct TeamKick {
  std::string name;  ///< the skill file's stem (data/skills/NAME.json)
  skill::Skill skill;
  ApproachParams params;  ///< data/approach/NAME.json (built-in defaults without one)
  /// per robot type: the kick and its mirror with their geometries measured on a world of
  /// that type (empty for types the team does not field)
  std::array<skill::Skill, 5> mirror;
  std::array<ApproachKicks, 5> kicks;
};

/// What a team's players run, loaded once per team and shared by its games (immutable
/// after Load; the kicks point into it, so it does not move).
struct TeamAssets {
  TeamConfig config;
  std::array<WalkParams, 5> walk;    ///< per robot type fielded (data/walk/normal.json)
  std::array<GetupSkills, 5> getup;  ///< per robot type fielded
  std::unique_ptr<TeamKick> long_kick, short_kick;  ///< null without long kicks
  // the kick-off set play (config.kickoff_set_play)
  skill::Skill toucher, kicker;
  double toucher_x = 0, toucher_y = 0, toucher_yaw = 0;  ///< m, m, deg from the ball, own frame
  double kicker_x = 0, kicker_y = 0, kicker_yaw = 0;
  double kicker_delay_s = 0;  ///< s from the toucher's start to the kicker's (negative: before)
  int toucher_unum = 0, kicker_unum = 0;  ///< the players who run it (0: no set play)
};

/// What the team knows of the field this cycle, world frame: the ball, its own players (by
/// player index, the team config's order; empty where unknown) and the opponents. The
/// default is the world's ground truth; a world model (or a league agent's) gives its own.
struct FieldView {
  Vec2 ball = Vec2::Zero();
  std::vector<std::optional<Vec2>> own;
  std::vector<Vec2> opponents;
};

/// A one-robot world of a robot type (the kick geometries are measured on it).
using TypeWorld = std::function<std::unique_ptr<sim::Simulator>(int type)>;

/// Loads a team's assets from `data_dir` (walk/, skills/, approach/): the walk set and the
/// get-up skills of each type it fields, its kicks with their approach sets (geometries
/// measured on `type_world`'s worlds), the kick-off pair and its players (the two field
/// players of type 0 whose spots are nearest the centre spot). InputError naming the file for
/// anything missing or malformed.
std::unique_ptr<const TeamAssets> LoadTeamAssets(const TeamConfig& team,
                                                 const std::string& data_dir,
                                                 const TypeWorld& type_world);

/// What a team counts during a game.
struct TeamStats {
  /// a player's changes from standing to fallen (sim::Fallen of its perception), each counted
  /// once until it is upright again (tilt under 30 deg)
  int falls = 0;
  int kicks = 0;              ///< approaches that reached their kick
  int getups = 0;             ///< get-ups begun (a fall the detector saw)
  int set_plays = 0;          ///< kick-off set plays run
  int approaches = 0;         ///< approaches begun (restarts included)
  int approach_restarts = 0;  ///< approaches begun anew because the ball rolled on
  std::map<std::string, int> approach_failures;  ///< approaches that failed, by reason
  int dribble_pushes = 0;  ///< dribbles that got behind the ball and walked it on
};

class TeamPlay {
 public:
  enum class Mode { kFormation, kApproach, kDribble, kSetPlay, kGetup, kRecover };
  /// The team `side` of `world`, whose robots `robots[i]` are the players of
  /// assets.config.players[i] (the world's scene must give them those types and numbers); a
  /// robot -1 is a player this process does not control (a league agent controls one; the
  /// others are known through the FieldView only).
  TeamPlay(sim::Simulator& world, sim::Team side, std::vector<int> robots,
           const TeamAssets& assets);
  ~TeamPlay();
  TeamPlay(const TeamPlay&) = delete;
  TeamPlay& operator=(const TeamPlay&) = delete;

  /// Every player standing at its formation spot (a beam, allowed before a kick-off): the
  /// kick-off pair at its start poses when `own_kickoff` and the team plays the set play.
  void Beam(bool own_kickoff);
  /// This cycle's joint velocities of every player (the world is not stepped).
  void Command();
  /// After the world's step: the perceptors' fall detectors, the counts.
  void Observe();

  /// Where Command takes the FieldView from each cycle (default: GroundTruthView).
  void SetViewSource(std::function<FieldView()> source) { view_source_ = std::move(source); }
  /// The world's ground truth: the ball, the controlled players' robots, every other robot
  /// of the world as an opponent.
  FieldView GroundTruthView() const;

  const TeamStats& stats() const { return stats_; }
  sim::Team side() const { return side_; }
  /// the player (index into the config's players) going to the ball, -1 none
  int ball_player() const { return ball_player_; }
  Mode mode(int player) const;
  static const char* ModeName(Mode m);

 private:
  struct Player;
  // the world's ground truth in the team's own frame (its goal at x = -15)
  Vec2 ToOwn(const Vec2& world) const;
  Vec2 ToWorld(const Vec2& own) const;
  Vec2 BallOwn() const;
  void ChooseBallPlayer();
  void Formation(Player& p, const Vec2& spot, double face_rad);
  void GoToBall(Player& p);
  void Dribble(Player& p);
  void Approach(Player& p);
  void StartWalk(Player& p);
  void Recover(Player& p);
  bool OwnKickOff() const;
  bool IsOwn(int robot) const;
  double NearestOpponentToBall() const;  ///< m, by the view
  bool ExcludedFromBall(const Player& p) const;

  sim::Simulator& world_;
  sim::Team side_;
  const TeamAssets& assets_;
  std::vector<std::unique_ptr<Player>> players_;
  int ball_player_ = -1;
  int excluded_robot_ = -1;  ///< a set piece's taker, until another robot touches the ball
  sim::PlayMode last_mode_ = sim::PlayMode::kBeforeKickOff;
  int setplay_cycle_ = -1;  ///< cycles since the own kick-off began (set play), -1 none
  TeamStats stats_;
  std::function<FieldView()> view_source_;
  FieldView view_;  ///< this cycle's
};

}  // namespace ksobi::behavior
