#include "ksobi/sim/referee.h"

#include <algorithm>
#include <cmath>

#include "ksobi/sim/field.h"

// Choices where the domain notes leave room (see also referee.h):
// * Touches are contacts per cycle. For the taker's double touch only a *new* contact
//   counts (the robot did not touch the ball in the previous cycle), so one kick that
//   stays in contact for a few cycles is a single touch.
// * Set pieces (kick-in, corner, goal kick, free kicks, offside, pass): during the
//   kick-in pause the ball is held at its spot and touches are ignored; after it any
//   touch takes the set piece (-> PlayOn). A set piece started by the trainer
//   (SetPlayMode) does not hold the ball. "_left"/"_right" is the team taking it.
// * Spots: kick-in where the ball crossed the side line (x clamped to the field);
//   corner at the corner flag (x = +/-15, y = +/-10) on the side the ball left;
//   goal kick 1 m in front of the goal centre (x = +/-14, y = 0); free kick after a
//   double touch where the ball is (clamped to the field). All on the ground.
// * Ball out over a side line with no touch yet: kick-in for the team whose half it is;
//   over a goal line with no touch yet: goal kick.
// * The kick-off team's scoring restriction ends at any mode change other than the
//   kick-off -> PlayOn switch (out, foul, drop ball, trainer).
// * Players (PlacePlayers): "pushed out of the opponent half" puts a player at x = -/+2.5 m
//   (its own side) keeping y; a kick-off's cleared defenders the same; the kicking team's
//   players in the opponent half go back there too unless their centre is inside the centre
//   circle. A set piece's defenders within 2 m of the ball go to 2.5 m from it on the line to
//   their own goal centre, every cycle of the set piece. A robot that stood too long not
//   standing, or lay too long, goes to its own half's touch line (x = -/+7.5 m, y = +10 m,
//   outside play) with its timers reset; beyond three of a team in its own penalty area,
//   the goalie and those nearest the ball stay, the others go 0.5 m in front of the area.
//   A spot is safe when no other player is within 0.5 m; else it moves along y by 0.6 m
//   steps, alternating sides, inside the field (up to 100 tries, then the last one).
// * A touch group (players in contact, transitively) larger than two keeps the two nearest
//   the ball; the others go 1 m from the group's centre toward their own goal.
// * Not modelled: offside, goals from indirect free kicks / kick-ins, charging,
//   self-collision fouls.

namespace ksobi::sim {
namespace {

constexpr double kTimeEps = 1e-6;  // float accumulation of dt
constexpr double kGoalHalfWidth = kGoalWidth / 2;
constexpr double kGoalKickDist = 1.0;  // goal-kick spot in front of the goal line

Vec3 OnGround(double x, double y) { return Vec3(x, y, kBallRadius); }
Vec3 Centre() { return OnGround(0, 0); }

PlayMode ForTeam(Team t, PlayMode left, PlayMode right) { return t == Team::kLeft ? left : right; }

double Sign(double v) { return v < 0 ? -1.0 : 1.0; }

// fraction along a -> b where |coordinate| reaches `limit` (0 if a is already there)
double CrossFraction(double a, double b, double limit) {
  if (std::abs(a) >= limit || a == b) return 0.0;
  return std::clamp((Sign(b) * limit - a) / (b - a), 0.0, 1.0);
}

// +1: ball in the goal at x > 0, -1: at x < 0, 0: no goal
int GoalSide(const Vec3& prev, const Vec3& ball) {
  const double s = Sign(ball.x());
  const double ax = std::abs(ball.x());
  // goal sensor box: centre past the goal line, inside the posts, below the sensor top
  if (ax > kHalfLength && ax <= kHalfLength + kGoalDepth + kBallRadius &&
      std::abs(ball.y()) <= kGoalHalfWidth && ball.z() <= kGoalSensorTop) {
    return static_cast<int>(s);
  }
  // fast ball: fully past the line and its path crossed the line inside the goal mouth
  if (ax >= kHalfLength + kBallRadius && s * prev.x() < kHalfLength) {
    const double t = (s * kHalfLength - prev.x()) / (ball.x() - prev.x());
    const Vec3 p = prev + t * (ball - prev);
    if (std::abs(p.y()) < kGoalHalfWidth && p.z() < kGoalHeight) return static_cast<int>(s);
  }
  return 0;
}

}  // namespace

void Referee::Reset() { *this = Referee(config_); }

void Referee::EnterMode(PlayMode mode) {
  mode_ = mode;
  mode_time_ = 0;
  taker_ = -1;
  taker_team_ = Team::kNone;
  taker_may_not_touch_ = false;
  kickoff_team_ = Team::kNone;
  kickoff_no_score_ = false;
  hold_ball_ = false;
}

void Referee::SetPlayMode(PlayMode mode) {
  if (mode == PlayMode::kKickOffLeft) {
    KickOff(Team::kLeft);
  } else if (mode == PlayMode::kKickOffRight) {
    KickOff(Team::kRight);
  } else {
    EnterMode(mode);
  }
}

void Referee::KickOff(Team team, double coin) {
  if (team == Team::kNone) {
    if (half_ == 2 && first_half_kickoff_ != Team::kNone) {
      team = Opponent(first_half_kickoff_);
    } else {
      team = coin < 0.5 ? Team::kLeft : Team::kRight;
    }
  }
  if (half_ == 1 && first_half_kickoff_ == Team::kNone) first_half_kickoff_ = team;
  EnterMode(ForTeam(team, PlayMode::kKickOffLeft, PlayMode::kKickOffRight));
  kickoff_team_ = team;
  // cleared in Update when the >2-agents rules do not apply
  kickoff_no_score_ = config_.enforce_kickoff_rules;
}

void Referee::StartSetPiece(PlayMode mode, const Vec3& spot, RefereeOutput* out) {
  EnterMode(mode);
  out_position_ = spot;
  hold_ball_ = true;
  out->place_ball = spot;
}

bool Referee::WasTouching(int robot) const {
  return std::find(prev_touching_.begin(), prev_touching_.end(), robot) != prev_touching_.end();
}

RefereeOutput Referee::Update(double dt, const Vec3& prev_ball, const Vec3& ball,
                              const std::vector<Touch>& touches, int num_agents) {
  RefereeOutput out;
  const bool restrict =
      config_.enforce_kickoff_rules && num_agents >= std::max(2, config_.kickoff_rules_min_agents);
  if (!restrict) {
    kickoff_no_score_ = false;
    taker_may_not_touch_ = false;
  }

  mode_time_ += dt;
  if (mode_ != PlayMode::kBeforeKickOff && mode_ != PlayMode::kGameOver) {
    game_time_ += dt;
    CheckTime(&out);
  }

  switch (mode_) {
    case PlayMode::kBeforeKickOff:
      out.place_ball = Centre();
      break;
    case PlayMode::kGameOver:
      break;
    case PlayMode::kGoalLeft:
    case PlayMode::kGoalRight:
      if (mode_time_ >= config_.goal_pause_time - kTimeEps) {
        // kick-off for the team that conceded
        KickOff(mode_ == PlayMode::kGoalLeft ? Team::kRight : Team::kLeft);
        out.place_ball = Centre();
        out.events.push_back(RefereeEvent::kKickOff);
      }
      break;
    default: {
      // kick-off, PlayOn, set pieces
      const bool waiting = mode_ != PlayMode::kPlayOn;
      HandleTouches(ball, touches, restrict, &out);
      if (waiting && mode_ != PlayMode::kPlayOn &&
          mode_time_ >= config_.drop_ball_time - kTimeEps) {
        // nobody took it: drop ball where it is
        EnterMode(PlayMode::kPlayOn);
        out.events.push_back(RefereeEvent::kDropBall);
      }
      if (mode_ == PlayMode::kPlayOn) CheckBall(prev_ball, ball, &out);
      break;
    }
  }

  prev_touching_.clear();
  for (const Touch& t : touches) prev_touching_.push_back(t.robot);
  return out;
}

void Referee::CheckTime(RefereeOutput* out) {
  if (half_ == 1 && game_time_ >= config_.half_time - kTimeEps) {
    EnterMode(PlayMode::kBeforeKickOff);
    half_ = 2;
    out->events.push_back(RefereeEvent::kHalfTime);
  } else if (half_ == 2 && game_time_ >= 2 * config_.half_time - kTimeEps) {
    EnterMode(PlayMode::kGameOver);
    out->events.push_back(RefereeEvent::kGameOver);
  }
}

void Referee::HandleTouches(const Vec3& ball, const std::vector<Touch>& touches, bool restrict,
                            RefereeOutput* out) {
  const Team set_piece_team = SetPieceTeam(mode_);
  if (set_piece_team != Team::kNone && mode_time_ < config_.kick_in_pause_time - kTimeEps) {
    // pause: nobody may take it yet
    if (hold_ball_) out->place_ball = out_position_;
    return;
  }
  std::vector<int> seen;  // robots already handled this cycle
  for (const Touch& t : touches) {
    const bool fresh =
        !WasTouching(t.robot) && std::find(seen.begin(), seen.end(), t.robot) == seen.end();
    seen.push_back(t.robot);
    last_touch_robot_ = t.robot;
    last_touch_team_ = t.team;

    if (mode_ != PlayMode::kPlayOn) {
      // the first touch takes the kick-off / set piece
      const Team awarded = IsKickOff(mode_) ? kickoff_team_ : set_piece_team;
      mode_ = PlayMode::kPlayOn;
      mode_time_ = 0;
      hold_ball_ = false;
      taker_ = t.robot;
      taker_team_ = t.team;
      taker_may_not_touch_ = restrict && t.team == awarded;
      out->events.push_back(RefereeEvent::kPlayOn);
    } else if (taker_may_not_touch_) {
      if (t.robot != taker_) {
        taker_may_not_touch_ = false;
      } else if (fresh) {
        // double touch by the taker: indirect free kick for the opponents
        const Team to = Opponent(taker_team_);
        const Vec3 spot = OnGround(std::clamp(ball.x(), -kHalfLength, kHalfLength),
                                   std::clamp(ball.y(), -kHalfWidth, kHalfWidth));
        StartSetPiece(ForTeam(to, PlayMode::kFreeKickLeft, PlayMode::kFreeKickRight), spot, out);
        out->events.push_back(RefereeEvent::kDoubleTouchFoul);
        return;
      }
    }

    if (kickoff_no_score_ &&
        (t.team != kickoff_team_ || ball.head<2>().norm() > kCentreCircleRadius ||
         (config_.second_touch_allows_goal && taker_ >= 0 && t.robot != taker_))) {
      kickoff_no_score_ = false;
    }
  }
}

void Referee::CheckBall(const Vec3& prev_ball, const Vec3& ball, RefereeOutput* out) {
  if (const int side = GoalSide(prev_ball, ball); side != 0) {
    Goal(side, ball, out);
    return;
  }
  if (std::abs(ball.x()) >= kOutX || std::abs(ball.y()) >= kOutY) BallOut(prev_ball, ball, out);
}

void Referee::Goal(int side, const Vec3& ball, RefereeOutput* out) {
  const Team scorer = side > 0 ? Team::kLeft : Team::kRight;
  if (kickoff_no_score_) {
    out->events.push_back(RefereeEvent::kGoalDisallowed);
    if (scorer == kickoff_team_) {
      // straight from the kick-off: goal kick for the defenders
      StartSetPiece(ForTeam(Opponent(scorer), PlayMode::kGoalKickLeft, PlayMode::kGoalKickRight),
                    OnGround(side * (kHalfLength - kGoalKickDist), 0), out);
    } else {
      // own goal of the kick-off team: corner kick for the opponents
      StartSetPiece(ForTeam(scorer, PlayMode::kCornerKickLeft, PlayMode::kCornerKickRight),
                    OnGround(side * kHalfLength, Sign(ball.y()) * kHalfWidth), out);
    }
    return;
  }
  if (scorer == Team::kLeft) {
    ++score_left_;
    EnterMode(PlayMode::kGoalLeft);
    out->events.push_back(RefereeEvent::kGoalLeft);
  } else {
    ++score_right_;
    EnterMode(PlayMode::kGoalRight);
    out->events.push_back(RefereeEvent::kGoalRight);
  }
}

void Referee::BallOut(const Vec3& prev_ball, const Vec3& ball, RefereeOutput* out) {
  const bool over_x = std::abs(ball.x()) >= kOutX;
  const bool over_y = std::abs(ball.y()) >= kOutY;
  bool goal_line = over_x;
  if (over_x && over_y) {
    // out over both lines in one cycle: the one crossed first
    goal_line = CrossFraction(prev_ball.x(), ball.x(), kOutX) <=
                CrossFraction(prev_ball.y(), ball.y(), kOutY);
  }
  out->events.push_back(RefereeEvent::kOut);

  if (!goal_line) {
    // kick-in where the ball crossed the side line
    const double t = CrossFraction(prev_ball.y(), ball.y(), kHalfWidth);
    const double x =
        std::clamp(prev_ball.x() + t * (ball.x() - prev_ball.x()), -kHalfLength, kHalfLength);
    const Team to = last_touch_team_ != Team::kNone ? Opponent(last_touch_team_)
                                                    : (x < 0 ? Team::kLeft : Team::kRight);
    StartSetPiece(ForTeam(to, PlayMode::kKickInLeft, PlayMode::kKickInRight),
                  OnGround(x, Sign(ball.y()) * kHalfWidth), out);
    return;
  }

  const double s = Sign(ball.x());
  // the goal at x > 0 is defended by Right
  const Team defender = s > 0 ? Team::kRight : Team::kLeft;
  if (last_touch_team_ == defender) {
    StartSetPiece(
        ForTeam(Opponent(defender), PlayMode::kCornerKickLeft, PlayMode::kCornerKickRight),
        OnGround(s * kHalfLength, Sign(ball.y()) * kHalfWidth), out);
  } else {
    StartSetPiece(ForTeam(defender, PlayMode::kGoalKickLeft, PlayMode::kGoalKickRight),
                  OnGround(s * (kHalfLength - kGoalKickDist), 0), out);
  }
}

namespace {

// the own half's sign of x: -1 for Left (its goal at x < 0)
double OwnSide(Team t) { return t == Team::kLeft ? -1.0 : 1.0; }

bool InOwnArea(const PlayerState& p) {
  const double s = OwnSide(p.team);
  return s * p.pos.x() >= kHalfLength - kPenaltyLength && std::abs(p.pos.y()) <= kPenaltyHalfWidth;
}

}  // namespace

double Referee::not_standing_time(int robot) const {
  return robot >= 0 && robot < static_cast<int>(not_standing_s_.size()) ? not_standing_s_[robot]
                                                                        : 0.0;
}
double Referee::ground_time(int robot) const {
  return robot >= 0 && robot < static_cast<int>(ground_s_.size()) ? ground_s_[robot] : 0.0;
}

namespace {
constexpr double kMovedJump = 0.3;  // m in one cycle: the player was moved, not walking
// deg between two directions, in [0, 180]
double AngleBetween(double a_rad, double b_rad) {
  return std::abs(RadToDeg(std::remainder(a_rad - b_rad, 2 * kPi)));
}
}  // namespace

Referee::PlayerIndex::PlayerIndex(const std::vector<PlayerState>& players) {
  for (size_t i = 0; i < players.size(); ++i) {
    const int r = players[i].robot;
    if (r < 0) continue;
    if (static_cast<int>(by_robot_.size()) <= r) by_robot_.resize(static_cast<size_t>(r) + 1, -1);
    by_robot_[static_cast<size_t>(r)] = static_cast<int>(i);
  }
}

int Referee::PlayerIndex::of(int robot) const {
  return robot >= 0 && robot < static_cast<int>(by_robot_.size())
             ? by_robot_[static_cast<size_t>(robot)]
             : -1;
}

std::vector<size_t> Referee::Charging(double dt, const std::vector<PlayerState>& players,
                                      const PlayerIndex& index, const Vec3& ball) {
  for (const PlayerState& p : players) {
    const auto r = static_cast<size_t>(std::max(0, p.robot));
    if (charge_.size() <= r) charge_.resize(r + 1);
    ChargeState& c = charge_[r];
    c.since_touch += dt;
    c.since_moved += dt;
    c.charging += dt;
    if (!c.trail.empty() && (p.pos - c.trail.front()).norm() > kMovedJump) {
      c.trail.clear();
      c.since_moved = 0;
    }
    c.trail.insert(c.trail.begin(), p.pos);
    if (c.trail.size() > 4) c.trail.pop_back();
    if (WasTouching(p.robot)) c.since_touch = 0;
  }
  std::vector<size_t> fouls;
  if (!config_.charging || IsPaused(mode_)) return fouls;
  const RefereeConfig& k = config_;
  const Vec2 b = ball.head<2>();
  // the mean velocity over the last 3 cycles (fewer after a move)
  auto velocity = [&](const ChargeState& c) -> Vec2 {
    if (c.trail.size() < 2) return Vec2::Zero();
    return (c.trail.front() - c.trail.back()) / (dt * static_cast<double>(c.trail.size() - 1));
  };
  auto goalie_in_area = [](const PlayerState& p) {
    const double s = p.team == Team::kLeft ? -1.0 : 1.0;
    return p.goalie && s * p.pos.x() >= kHalfLength - kPenaltyLength &&
           std::abs(p.pos.y()) <= kPenaltyHalfWidth;
  };
  for (size_t i = 0; i < players.size(); ++i) {
    for (size_t t = 0; t < players[i].touching.size(); ++t) {
      const int jj = index.of(players[i].touching[t]);
      if (jj <= static_cast<int>(i)) continue;  // each pair once
      const size_t idx[2] = {i, static_cast<size_t>(jj)};
      const PlayerState* pl[2] = {&players[idx[0]], &players[idx[1]]};
      if (pl[0]->team == pl[1]->team || !pl[0]->standing || !pl[1]->standing) continue;
      ChargeState* cs[2] = {&charge_[static_cast<size_t>(pl[0]->robot)],
                            &charge_[static_cast<size_t>(pl[1]->robot)]};
      if (cs[0]->since_moved < 1.0 - kTimeEps || cs[1]->since_moved < 1.0 - kTimeEps) continue;
      Vec2 v[2], pos[2];
      double sp[2], d[2], avb[2], avo[2];
      bool goalie[2], charging[2];
      for (int q = 0; q < 2; ++q) {
        pos[q] = pl[q]->pos;
        v[q] = velocity(*cs[q]);
        sp[q] = v[q].norm();
        d[q] = (pos[q] - b).norm();
        const double heading = std::atan2(v[q].y(), v[q].x());
        avb[q] = AngleBetween(heading, std::atan2(b.y() - pos[q].y(), b.x() - pos[q].x()));
        goalie[q] = goalie_in_area(*pl[q]);
        charging[q] = true;
      }
      for (int q = 0; q < 2; ++q) {
        const Vec2 to = pos[1 - q] - pos[q];
        avo[q] = AngleBetween(std::atan2(v[q].y(), v[q].x()), std::atan2(to.y(), to.x()));
      }
      if (d[0] < k.charging_max_ball_rules_dist || d[1] < k.charging_max_ball_rules_dist) {
        // near the ball: one heading for the ball rather than for the other is not charging
        for (int q = 0; q < 2; ++q)
          charging[q] = avb[q] >= avo[q] && avb[q] >= k.charging_min_ball_speed_angle &&
                        sp[q] >= k.charging_min_speed;
        if (!charging[0] && !charging[1] && std::abs(d[0] - d[1]) > k.charging_min_delta_dist) {
          // both for the ball: the one farther from it, unless both head alike at the other
          const double dav = std::abs(avo[0] - avo[1]);
          charging[0] =
              d[0] > d[1] && (dav > k.charging_min_delta_angle || sp[1] < k.charging_min_speed);
          charging[1] =
              d[1] > d[0] && (dav > k.charging_min_delta_angle || sp[0] < k.charging_min_speed);
        }
      }
      // the collision point: the mean of the pair's contact points
      const Vec2 cp = t < players[i].touch_points.size() ? players[i].touch_points[t]
                                                         : Vec2(0.5 * (pos[0] + pos[1]));
      for (int q = 0; q < 2; ++q) {
        Vec2 u = 0.5 * (cp + pos[1 - q]) - pos[q];
        u = u.norm() > 1e-9 ? Vec2(u.normalized()) : Vec2::Zero();
        charging[q] = charging[q] && sp[q] >= k.charging_min_speed &&
                      v[q].dot(u) >= k.charging_min_collision_speed;
      }
      // the charged one shares the charger's immunity and its clock
      for (int q = 0; q < 2; ++q) {
        if (!charging[q]) continue;
        if (goalie[q])
          cs[1 - q]->since_touch = 0;
        else if (cs[q]->since_touch < k.charging_immunity_s - kTimeEps)
          cs[1 - q]->since_touch = std::min(cs[1 - q]->since_touch, cs[q]->since_touch);
        cs[1 - q]->charging = std::min(cs[1 - q]->charging, cs[q]->charging);
      }
      if ((charging[0] && charging[1]) || (cp - b).norm() < k.charging_min_coll_ball_dist)
        charging[0] = charging[1] = false;
      for (int q = 0; q < 2; ++q) {
        if (charging[q] && !goalie[q] && cs[q]->charging >= k.charging_collision_min_s - kTimeEps &&
            cs[q]->since_touch >= k.charging_immunity_s - kTimeEps)
          fouls.push_back(idx[q]);
      }
      if (!charging[0] && !charging[1]) cs[0]->charging = cs[1]->charging = 0;
    }
  }
  return fouls;
}

std::vector<Reposition> Referee::PlacePlayers(double dt, const std::vector<PlayerState>& players,
                                              const Vec3& ball) {
  std::vector<Reposition> out;
  if (!config_.player_rules) return out;
  const PlayerIndex index(players);
  const std::vector<size_t> charging = Charging(dt, players, index, ball);
  // where every player stands (moved ones at their new spot): safe spots keep away from them
  std::vector<Vec2> at;
  for (const PlayerState& p : players) at.push_back(p.pos);
  auto safe = [&](size_t self, Vec2 spot) {
    spot.x() = std::clamp(spot.x(), -kHalfLength, kHalfLength);
    const double y0 = std::clamp(spot.y(), -kHalfWidth - 0.5, kHalfWidth + 0.5);
    for (int k = 0; k < config_.safe_attempts; ++k) {
      // 0, +0.6, -0.6, +1.2, ... inside the field (the touch line spot may be on it)
      const double step = 0.6 * ((k + 1) / 2) * (k % 2 ? 1.0 : -1.0);
      spot.y() = std::clamp(y0 + step, -kHalfWidth - 0.5, kHalfWidth + 0.5);
      bool clear = true;
      for (size_t j = 0; j < at.size() && clear; ++j)
        clear = j == self || (at[j] - spot).norm() >= config_.safe_distance_m;
      if (clear) break;
    }
    return spot;
  };
  // a player moves at most once a cycle (the first rule that moves it); true if it moved
  std::vector<char> moved(players.size(), 0);
  auto move_once = [&](size_t i, const Vec2& spot, const char* why) {
    if (moved[i]) return false;
    moved[i] = 1;
    const Vec2 to = safe(i, spot);
    at[i] = to;
    out.push_back({players[i].robot, to, why});
    return true;
  };
  const double clear = config_.clear_distance_m;
  const bool paused = IsPaused(mode_);

  if (paused && mode_ != PlayMode::kGameOver) {
    for (size_t i = 0; i < players.size(); ++i) {
      const double s = OwnSide(players[i].team);
      if (s * players[i].pos.x() < 0)
        move_once(i, Vec2(s * clear, players[i].pos.y()), "before_kickoff");
    }
  } else if (IsKickOff(mode_)) {
    const Team kicking = mode_ == PlayMode::kKickOffLeft ? Team::kLeft : Team::kRight;
    for (size_t i = 0; i < players.size(); ++i) {
      const PlayerState& p = players[i];
      const double s = OwnSide(p.team);
      const bool in_opponent_half = s * p.pos.x() < 0;
      const bool in_circle = p.pos.norm() < kCentreCircleRadius;
      if (p.team != kicking ? (in_opponent_half || in_circle) : (in_opponent_half && !in_circle))
        move_once(i, Vec2(s * clear, p.pos.y()), "kickoff");
    }
  } else if (const Team taker = SetPieceTeam(mode_); taker != Team::kNone) {
    const Vec2 b = ball.head<2>();
    for (size_t i = 0; i < players.size(); ++i) {
      const PlayerState& p = players[i];
      if (p.team == taker || (p.pos - b).norm() >= config_.free_kick_distance_m) continue;
      const Vec2 goal(OwnSide(p.team) * kHalfLength, 0);
      const Vec2 d = goal - b;
      const Vec2 u = d.norm() > 1e-9 ? Vec2(d.normalized()) : Vec2(OwnSide(p.team), 0);
      move_once(i, b + clear * u, "set_piece");
    }
  }

  if (!paused) {
    // charging: off to the touch line on the side away from the ball (its team's half)
    for (const size_t i : charging) {
      const PlayerState& p = players[i];
      const double x = (p.team == Team::kLeft ? -0.6 : 0.6) * (7 - p.unum);
      const double y = (ball.y() < 0 ? 1.0 : -1.0) * (kHalfWidth + 0.5);
      move_once(i, Vec2(x, y), "charging");
    }
    // the automatic referee: robots down too long
    for (size_t i = 0; i < players.size(); ++i) {
      const PlayerState& p = players[i];
      const auto r = static_cast<size_t>(std::max(0, p.robot));
      if (not_standing_s_.size() <= r) not_standing_s_.resize(r + 1, 0.0);
      if (ground_s_.size() <= r) ground_s_.resize(r + 1, 0.0);
      not_standing_s_[r] = p.standing ? 0.0 : not_standing_s_[r] + dt;
      ground_s_[r] = p.on_ground ? ground_s_[r] + dt : 0.0;
      const double ns_max =
          p.goalie ? config_.goalie_not_standing_max_s : config_.not_standing_max_s;
      const double g_max = p.goalie ? config_.goalie_ground_max_s : config_.ground_max_s;
      const char* why = ground_s_[r] > g_max - kTimeEps          ? "on_ground"
                        : not_standing_s_[r] > ns_max - kTimeEps ? "not_standing"
                                                                 : nullptr;
      if (why && move_once(i, Vec2(OwnSide(p.team) * kHalfLength / 2, kHalfWidth), why))
        not_standing_s_[r] = ground_s_[r] = 0;
    }
    // at most max_players_in_own_area of a team in its own penalty area
    for (const Team t : {Team::kLeft, Team::kRight}) {
      std::vector<size_t> inside;
      for (size_t i = 0; i < players.size(); ++i)
        if (players[i].team == t && !moved[i] && InOwnArea(players[i])) inside.push_back(i);
      if (static_cast<int>(inside.size()) <= config_.max_players_in_own_area) continue;
      // the goalie first, then the nearest to the ball
      const Vec2 b = ball.head<2>();
      std::stable_sort(inside.begin(), inside.end(), [&](size_t a, size_t c) {
        if (players[a].goalie != players[c].goalie) return players[a].goalie;
        return (players[a].pos - b).norm() < (players[c].pos - b).norm();
      });
      const double s = OwnSide(t);
      for (size_t k = static_cast<size_t>(std::max(0, config_.max_players_in_own_area));
           k < inside.size(); ++k) {
        const size_t i = inside[k];
        move_once(i, Vec2(s * (kHalfLength - kPenaltyLength - 0.5), players[i].pos.y()),
                  "own_area");
      }
    }
    // touch groups: connected components of the contact graph
    if (config_.max_touch_group > 0) {
      std::vector<int> group(players.size(), -1);
      int groups = 0;
      for (size_t i = 0; i < players.size(); ++i) {
        if (group[i] >= 0) continue;
        std::vector<size_t> todo = {i};
        group[i] = groups;
        while (!todo.empty()) {
          const size_t a = todo.back();
          todo.pop_back();
          for (const int other : players[a].touching) {
            const int b = index.of(other);
            if (b >= 0 && group[b] < 0) {
              group[b] = groups;
              todo.push_back(static_cast<size_t>(b));
            }
          }
        }
        ++groups;
      }
      const Vec2 b = ball.head<2>();
      for (int g = 0; g < groups; ++g) {
        std::vector<size_t> members;
        Vec2 centre = Vec2::Zero();
        for (size_t i = 0; i < players.size(); ++i)
          if (group[i] == g) {
            members.push_back(i);
            centre += players[i].pos;
          }
        if (static_cast<int>(members.size()) <= config_.max_touch_group) continue;
        centre /= static_cast<double>(members.size());
        std::stable_sort(members.begin(), members.end(), [&](size_t a, size_t c) {
          return (players[a].pos - b).norm() < (players[c].pos - b).norm();
        });
        for (size_t k = static_cast<size_t>(config_.max_touch_group); k < members.size(); ++k) {
          const size_t i = members[k];
          const Vec2 goal(OwnSide(players[i].team) * kHalfLength, 0);
          const Vec2 d = goal - centre;
          const Vec2 u = d.norm() > 1e-9 ? Vec2(d.normalized()) : Vec2(OwnSide(players[i].team), 0);
          move_once(i, centre + 1.0 * u, "touch_group");
        }
      }
    }
  }
  return out;
}

}  // namespace ksobi::sim
