#include "ksobi/behavior/team/team.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"
#include "ksobi/sim/field.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/kick_task.h"
#include "ksobi/task/kickoff_task.h"

namespace ksobi::behavior {
namespace {

constexpr int kRecoverCycles = 25;  // 0.5 s from a skill's last pose to the walk's stance
// a beamed robot lands from its placement (centimetres: the world places it upright) and
// stands still this long before it walks
constexpr int kSettleCycles = 50;
constexpr double kReplanBallMoved = 0.25;  // m the ball may roll before an approach starts anew
constexpr double kBallPlayerKeep = 1.0;    // m a new ball player must be nearer by

// a formation walk's request at a share of the walk's limits: the walk falls when it is
// asked for its top speed forward, sideways and turning at once
constexpr double kGentleSpeed = 0.6, kGentleTurn = 0.6;  // share, rad/s
WalkRequest Gentle(WalkRequest r) {
  r.forward_mps *= kGentleSpeed;
  r.sideways_mps *= kGentleSpeed;
  r.turn_radps = std::clamp(r.turn_radps, -kGentleTurn, kGentleTurn);
  return r;
}

std::unique_ptr<TeamKick> LoadKick(const std::string& name, const std::string& data_dir,
                                   const TeamAssets& a, const std::array<bool, 5>& types,
                                   const TypeWorld& type_world) {
  auto k = std::make_unique<TeamKick>();
  k->name = name;
  k->skill = skill::LoadSkill(data_dir + "/skills/" + name + ".json");
  const std::string params = data_dir + "/approach/" + name + ".json";
  if (std::filesystem::exists(params)) k->params = LoadApproachParams(params);
  for (int t = 0; t < 5; ++t) {
    if (!types[t]) continue;
    const std::unique_ptr<sim::Simulator> w = type_world(t);
    k->kicks[t] =
        MakeApproachKicks(k->skill, w->description(0), a.walk[t], true, &k->mirror[t], w.get());
  }
  return k;
}

}  // namespace

std::unique_ptr<const TeamAssets> LoadTeamAssets(const TeamConfig& team,
                                                 const std::string& data_dir,
                                                 const TypeWorld& type_world) {
  if (const std::string e = team.Validate(); !e.empty())
    throw InputError("team " + team.name + ": " + e);
  auto a = std::make_unique<TeamAssets>();
  a->config = team;
  std::array<bool, 5> types{};
  for (const PlayerConfig& p : team.players) types[p.type] = true;
  for (int t = 0; t < 5; ++t) {
    if (!types[t]) continue;
    a->walk[t] = LoadWalkParams(data_dir + "/walk/normal.json", t);
    a->getup[t] = LoadGetupSkills(data_dir + "/skills", t);
  }
  if (team.long_kicks) {
    a->long_kick = LoadKick(team.long_kick, data_dir, *a, types, type_world);
    a->short_kick = LoadKick(team.short_kick, data_dir, *a, types, type_world);
  }
  if (team.kickoff_set_play) {
    a->toucher = skill::LoadSkill(data_dir + "/skills/kickoff_toucher.json");
    a->kicker = skill::LoadSkill(data_dir + "/skills/kickoff_kicker.json");
    const task::StartPose ts = task::SkillStartPose(a->toucher),
                          ks = task::SkillStartPose(a->kicker);
    a->toucher_x = ts.dx, a->toucher_y = ts.dy, a->toucher_yaw = ts.yaw;
    a->kicker_x = ks.dx, a->kicker_y = ks.dy, a->kicker_yaw = ks.yaw;
    a->kicker_delay_s = task::SkillKickoffDelay(a->kicker) - task::SkillKickoffDelay(a->toucher);
    // the two field players of type 0 nearest the centre spot
    std::vector<const PlayerConfig*> c;
    for (const PlayerConfig& p : team.players)
      if (p.type == 0 && p.role != "goalkeeper") c.push_back(&p);
    std::stable_sort(c.begin(), c.end(), [](const PlayerConfig* x, const PlayerConfig* y) {
      return std::hypot(x->home_x, x->home_y) < std::hypot(y->home_x, y->home_y);
    });
    if (c.size() < 2)
      throw InputError("team " + team.name +
                       ": kickoff_set_play needs two field players of type 0 (the pair's type)");
    a->kicker_unum = c[0]->unum;
    a->toucher_unum = c[1]->unum;
  }
  return a;
}

struct TeamPlay::Player {
  int index = 0, robot = 0, type = 0;
  const PlayerConfig* cfg = nullptr;
  Mode mode = Mode::kFormation;
  std::unique_ptr<WalkDriver> driver;
  std::unique_ptr<ApproachBehavior> approach;
  Vec2 approach_ball = Vec2::Zero();
  FallDetector detector;
  std::unique_ptr<skill::Executor> hold;  // the get-up's and the recovery's executor
  std::unique_ptr<GetupBehavior> getup;
  std::unique_ptr<skill::SkillEpisode> setplay;
  int setplay_start = -1;  // cycle of the team's kick-off clock its skill starts
  int mode_cycles = 0;
  sim::FallLatch fall;   // by its perception, for the counts
  bool pushing = false;  // dribbling: behind the ball, walking it forward
  bool at_spot = false;  // formation: standing at the spot (hysteresis)
  int settle = 0;        // cycles left standing still after a beam
  robot::JointArray<double> command{};
  bool goalkeeper() const { return cfg->role == "goalkeeper"; }
};

TeamPlay::TeamPlay(sim::Simulator& world, sim::Team side, std::vector<int> robots,
                   const TeamAssets& assets)
    : world_(world), side_(side), assets_(assets) {
  KSOBI_CHECK(robots.size() == assets.config.players.size());
  for (size_t i = 0; i < robots.size(); ++i) {
    auto p = std::make_unique<Player>();
    p->index = static_cast<int>(i);
    p->robot = robots[i];
    p->cfg = &assets.config.players[i];
    p->type = p->cfg->type;
    KSOBI_CHECK(p->robot < 0 || world.description(p->robot).type == p->type);
    players_.push_back(std::move(p));
  }
}

TeamPlay::~TeamPlay() = default;

const char* TeamPlay::ModeName(Mode m) {
  switch (m) {
    case Mode::kFormation:
      return "formation";
    case Mode::kApproach:
      return "approach";
    case Mode::kDribble:
      return "dribble";
    case Mode::kSetPlay:
      return "set_play";
    case Mode::kGetup:
      return "getup";
    case Mode::kRecover:
      return "recover";
  }
  return "?";
}

TeamPlay::Mode TeamPlay::mode(int player) const { return players_.at(player)->mode; }

Vec2 TeamPlay::ToOwn(const Vec2& w) const { return side_ == sim::Team::kRight ? Vec2(-w) : w; }
Vec2 TeamPlay::ToWorld(const Vec2& o) const { return side_ == sim::Team::kRight ? Vec2(-o) : o; }
Vec2 TeamPlay::BallOwn() const { return ToOwn(view_.ball); }

FieldView TeamPlay::GroundTruthView() const {
  FieldView v;
  v.own.resize(players_.size());
  for (const auto& p : players_) {
    if (p->robot < 0) continue;
    const sim::Perception& per = world_.perception(p->robot);
    v.ball = per.ball_pos.head<2>();
    v.own[p->index] = per.torso_pos.head<2>();
  }
  for (int r = 0; r < world_.num_robots(); ++r)
    if (!IsOwn(r)) v.opponents.push_back(world_.perception(r).torso_pos.head<2>());
  return v;
}

bool TeamPlay::OwnKickOff() const {
  const sim::PlayMode m = world_.referee().play_mode();
  return side_ == sim::Team::kLeft ? m == sim::PlayMode::kKickOffLeft
                                   : m == sim::PlayMode::kKickOffRight;
}

void TeamPlay::StartWalk(Player& p) {
  WalkStart s;
  s.settle = 0;
  s.place = false;
  s.beam_noise = false;
  p.approach.reset();
  p.driver = std::make_unique<WalkDriver>(world_, p.robot, assets_.walk[p.type], s);
  p.mode = Mode::kFormation;
  p.mode_cycles = 0;
  p.pushing = false;
  p.at_spot = false;
}

void TeamPlay::Recover(Player& p) {
  p.approach.reset();
  p.setplay.reset();
  p.getup.reset();
  p.hold = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, world_.description(p.robot));
  const WalkEngine engine(world_.description(p.robot), assets_.walk[p.type]);
  p.hold->SetTargets(engine.standing_pose());
  p.mode = Mode::kRecover;
  p.mode_cycles = 0;
}

void TeamPlay::Beam(bool own_kickoff) {
  const bool set_play = own_kickoff && assets_.config.kickoff_set_play;
  const double turn = side_ == sim::Team::kRight ? 180.0 : 0.0;
  for (auto& pp : players_) {
    Player& p = *pp;
    if (p.robot < 0) continue;
    p.detector.Reset();
    p.getup.reset();
    p.fall.Reset();
    const int unum = p.cfg->unum;
    if (set_play && (unum == assets_.toucher_unum || unum == assets_.kicker_unum)) {
      const bool kicker = unum == assets_.kicker_unum;
      p.approach.reset();
      p.setplay =
          std::make_unique<skill::SkillEpisode>(world_, p.robot, world_.description(p.robot),
                                                kicker ? &assets_.kicker : &assets_.toucher);
      const Vec2 at = ToWorld(kicker ? Vec2(assets_.kicker_x, assets_.kicker_y)
                                     : Vec2(assets_.toucher_x, assets_.toucher_y));
      p.setplay->Place(at.x(), at.y(), (kicker ? assets_.kicker_yaw : assets_.toucher_yaw) + turn);
      // the earlier of the two starts with the kick-off, the other after their delay
      const int lead = sim::CyclesIn(std::abs(assets_.kicker_delay_s));
      const bool later = kicker ? assets_.kicker_delay_s > 0 : assets_.kicker_delay_s < 0;
      p.setplay_start = later ? lead : 0;
      p.mode = Mode::kSetPlay;
      p.mode_cycles = 0;
      continue;
    }
    StartWalk(p);
    p.settle = kSettleCycles;
    const Vec2 at = ToWorld(Vec2(p.cfg->home_x, p.cfg->home_y));
    skill::PlaceInPose(world_, p.robot, p.driver->targets(), at.x(), at.y(), turn);
    world_.PlaceRobot(p.robot, at.x(), at.y(), turn, true);
  }
  setplay_cycle_ = -1;
  ball_player_ = -1;
  excluded_robot_ = -1;
  if (set_play) ++stats_.set_plays;
}

bool TeamPlay::ExcludedFromBall(const Player& p) const { return p.robot == excluded_robot_; }

void TeamPlay::ChooseBallPlayer() {
  const sim::PlayMode m = world_.referee().play_mode();
  const sim::Team kickoff_or_set = sim::AwardedTeam(m);
  const bool paused = sim::IsPaused(m);
  // nobody goes to the ball while the game is paused or the other team has a set piece
  if (paused || (kickoff_or_set != sim::Team::kNone && kickoff_or_set != side_)) {
    ball_player_ = -1;
    return;
  }
  const Vec2 ball = BallOwn();
  const bool in_own_area = ball.x() < -sim::kHalfLength + sim::kPenaltyLength + 0.5 &&
                           std::abs(ball.y()) < sim::kPenaltyHalfWidth + 0.5;
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& pp : players_) {
    const Player& p = *pp;
    if (p.mode == Mode::kGetup || p.mode == Mode::kSetPlay || ExcludedFromBall(p)) continue;
    if (p.goalkeeper() && !in_own_area) continue;
    if (!view_.own[p.index]) continue;
    const Vec2 at = ToOwn(*view_.own[p.index]);
    double cost = (ball - at).norm();
    if (p.mode == Mode::kRecover) cost += 0.5;
    if (p.index == ball_player_) cost -= kBallPlayerKeep;
    if (cost < best_cost) {
      best_cost = cost;
      best = p.index;
    }
  }
  ball_player_ = best;
}

void TeamPlay::Formation(Player& p, const Vec2& spot_own, double face_world) {
  const Pose2 pose = FieldPoseOf(world_.perception(p.robot));
  const Vec2 at = ToWorld(spot_own);
  const double dist = std::hypot(at.x() - pose.x, at.y() - pose.y);
  const double err = std::abs(WrapRad(face_world - pose.heading));
  if (p.at_spot && (dist > 0.6 || err > 0.6)) p.at_spot = false;
  if (!p.at_spot && dist < 0.25 && err < 0.3) p.at_spot = true;
  WalkRequest r;
  if (!p.at_spot) {
    GoToConfig g;
    g.reach_m = 0.2;
    g.reach_deg = 15;
    r = Gentle(GoToRequest(pose, Pose2{at.x(), at.y(), face_world}, true, assets_.walk[p.type], g));
  }
  p.driver->Command(r);
}

void TeamPlay::Dribble(Player& p) {
  const Pose2 pose = FieldPoseOf(world_.perception(p.robot));
  const Vec2 ball = view_.ball;
  const Vec2 goal = ToWorld(Vec2(sim::kHalfLength, 0));
  Vec2 dir = goal - ball;
  dir = dir.norm() > 1e-6 ? Vec2(dir.normalized()) : Vec2(1, 0);
  const Vec2 perp(-dir.y(), dir.x());
  const Vec2 rel = Vec2(pose.x, pose.y) - ball;
  const double dir_heading = std::atan2(dir.y(), dir.x());
  const WalkParams& w = assets_.walk[p.type];
  // the ball in the robot's frame
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const Vec2 b(-rel.x() * c - rel.y() * s, rel.x() * s - rel.y() * c);  // forward, left
  const double heading_err = WrapRad(dir_heading - pose.heading);
  if (p.pushing &&
      !(b.x() > -0.02 && b.x() < 0.5 && std::abs(b.y()) < 0.14 && std::abs(heading_err) < 0.7))
    p.pushing = false;
  WalkRequest r;
  if (p.pushing) {
    r.forward_mps = w.max_forward_mps();
    r.sideways_mps = std::clamp(2.0 * b.y(), -w.max_sideways_mps(), w.max_sideways_mps());
    r.turn_radps = std::clamp(1.5 * heading_err, -w.max_turn_radps(), w.max_turn_radps());
  } else {
    const Vec2 behind = ball - 0.22 * dir;
    Pose2 target{behind.x(), behind.y(), dir_heading};
    if (rel.dot(dir) > -0.12) {  // not behind the ball: around it, on the robot's side
      const double side = rel.dot(perp) >= 0 ? 1.0 : -1.0;
      const Vec2 way = ball - 0.4 * dir + side * 0.45 * perp;
      target = Pose2{way.x(), way.y(), dir_heading};
    }
    GoToConfig g;
    g.reach_m = 0.06;
    g.reach_deg = 12;
    r = GoToRequest(pose, target, true, w, g);
    const double off = std::hypot(pose.x - behind.x(), pose.y - behind.y());
    if (off < 0.1 && std::abs(heading_err) < 0.3) {
      p.pushing = true;
      ++stats_.dribble_pushes;
    }
  }
  p.mode = Mode::kDribble;
  p.driver->Command(r);
}

void TeamPlay::Approach(Player& p) {
  const Vec2 ball = view_.ball;
  if (p.approach && p.approach->phase() == ApproachBehavior::Phase::kWalk &&
      (ball - p.approach_ball).norm() > kReplanBallMoved) {
    p.approach.reset();
    ++stats_.approach_restarts;
  }
  if (!p.approach) {
    const Vec2 goal = ToWorld(Vec2(sim::kHalfLength, 0));
    const double to_goal = (goal - ball).norm();
    // the goal is open: no opponent near the line from the ball to the goal (its last metre,
    // the goalkeeper's, aside)
    bool open = true;
    for (const Vec2& o : view_.opponents) {
      const Vec2 d = goal - ball;
      const double t = std::clamp((o - ball).dot(d) / d.squaredNorm(), 0.0, 1.0);
      if ((o - goal).norm() > 1.0 && (ball + t * d - o).norm() < 0.5) open = false;
    }
    const TeamKick& k = to_goal < assets_.config.shoot_distance_m && open ? *assets_.long_kick
                                                                          : *assets_.short_kick;
    p.approach = std::make_unique<ApproachBehavior>(
        world_, p.robot, *p.driver, k.kicks[p.type], k.params, assets_.walk[p.type],
        Vec3(ball.x(), ball.y(), sim::kBallRadius), goal, true);
    p.approach_ball = ball;
    ++stats_.approaches;
  }
  p.mode = Mode::kApproach;
  const ApproachBehavior::Phase ph = p.approach->Command();
  if (ph == ApproachBehavior::Phase::kFailed) {
    ++stats_.approach_failures[p.approach->failure()];
    p.approach.reset();  // anew next cycle
    p.driver->Command(WalkRequest{});
  } else if (ph == ApproachBehavior::Phase::kKick && p.approach->kick_done()) {
    ++stats_.kicks;
    Recover(p);
  }
}

double TeamPlay::NearestOpponentToBall() const {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& o : view_.opponents) best = std::min(best, (o - view_.ball).norm());
  return best;
}

bool TeamPlay::IsOwn(int robot) const {
  for (const auto& q : players_)
    if (q->robot == robot) return true;
  return false;
}

void TeamPlay::GoToBall(Player& p) {
  const TeamConfig& c = assets_.config;
  bool dribble = !c.long_kicks;
  if (c.long_kicks && c.dribble_pressure_m > 0) {
    // under pressure the ball player dribbles (hysteresis: 0.3 m), unless its kick is under way
    const bool kicking = p.mode == Mode::kApproach && p.approach &&
                         p.approach->phase() != ApproachBehavior::Phase::kWalk;
    const double near = NearestOpponentToBall();
    const double limit = c.dribble_pressure_m + (p.mode == Mode::kDribble ? 0.3 : 0.0);
    dribble = !kicking && near < limit;
  }
  if (dribble) {
    if (p.mode == Mode::kApproach) {
      p.approach.reset();
      p.pushing = false;
    }
    Dribble(p);
  } else {
    if (p.mode == Mode::kDribble) p.pushing = false;
    Approach(p);
  }
}

void TeamPlay::Command() {
  const sim::Referee& ref = world_.referee();
  const sim::PlayMode m = ref.play_mode();
  if (m != last_mode_) {
    if (OwnKickOff()) setplay_cycle_ = 0;
    // a set piece's taker of this team may not touch the ball again before another robot
    if (m == sim::PlayMode::kPlayOn && sim::AwardedTeam(last_mode_) == side_) {
      for (const auto& p : players_)
        if (p->robot == ref.set_piece_taker()) excluded_robot_ = p->robot;
    }
    last_mode_ = m;
  }
  if (excluded_robot_ >= 0 && ref.last_touch_robot() != excluded_robot_) excluded_robot_ = -1;
  view_ = view_source_ ? view_source_() : GroundTruthView();
  view_.own.resize(players_.size());

  // a committed approach keeps the ball; otherwise the team chooses
  bool committed = false;
  if (ball_player_ >= 0) {
    const Player& b = *players_[ball_player_];
    committed = b.mode == Mode::kApproach && b.approach &&
                b.approach->phase() != ApproachBehavior::Phase::kWalk;
  }
  if (!committed) ChooseBallPlayer();

  const Vec2 ball = BallOwn();
  const double follow = assets_.config.formation_follow;
  for (auto& pp : players_) {
    Player& p = *pp;
    if (p.robot < 0) continue;
    if (!p.driver) StartWalk(p);  // a player that joined without a beam (mid-game)
    ++p.mode_cycles;
    const sim::Perception& per = world_.perception(p.robot);
    switch (p.mode) {
      case Mode::kGetup:
        p.getup->Command(world_, p.robot);
        if (!p.getup->running() && !p.detector.fallen() && p.mode_cycles > 10) Recover(p);
        continue;
      case Mode::kRecover:
        p.hold->Cycle(per.joint_deg, &p.command);
        for (int j = 0, n = world_.num_joints(p.robot); j < n; ++j)
          world_.SetJointVelocity(p.robot, j, p.command[j]);
        if (p.mode_cycles >= kRecoverCycles) StartWalk(p);
        continue;
      case Mode::kSetPlay:
        if (!p.setplay->started() && setplay_cycle_ >= p.setplay_start) p.setplay->Start();
        p.setplay->Drive();
        if (p.setplay->done()) Recover(p);
        continue;
      default:
        break;
    }
    if (p.settle > 0) {  // a beamed player lands first
      --p.settle;
      p.driver->Command(WalkRequest{});
      continue;
    }
    // walking players: the ball player goes to the ball, the others keep their spots
    if (p.index == ball_player_) {
      GoToBall(p);
      continue;
    }
    if (p.mode == Mode::kApproach && p.approach &&
        p.approach->phase() != ApproachBehavior::Phase::kWalk) {
      Approach(p);  // a kick under way is finished
      continue;
    }
    p.approach.reset();
    p.mode = Mode::kFormation;
    const Vec2 ball_w = view_.ball;
    const Pose2 pose = FieldPoseOf(per);
    const double face = std::atan2(ball_w.y() - pose.y, ball_w.x() - pose.x);
    Vec2 spot;
    if (p.goalkeeper()) {
      spot = Vec2(-sim::kHalfLength + 0.4, std::clamp(0.4 * ball.y(), -0.9, 0.9));
    } else {
      spot = Vec2(p.cfg->home_x, p.cfg->home_y) + follow * ball;
      spot.x() = std::clamp(spot.x(), -sim::kHalfLength + 1.0, sim::kHalfLength - 1.0);
      spot.y() = std::clamp(spot.y(), -sim::kHalfWidth + 0.5, sim::kHalfWidth - 0.5);
      // before a kick-off every player stays in its own half
      if (m == sim::PlayMode::kKickOffLeft || m == sim::PlayMode::kKickOffRight)
        spot.x() = std::min(spot.x(), -0.5);
    }
    Formation(p, spot, face);
  }
  if (setplay_cycle_ >= 0) ++setplay_cycle_;
}

void TeamPlay::Observe() {
  for (auto& pp : players_) {
    Player& p = *pp;
    if (p.robot < 0) continue;
    const sim::Perception& per = world_.perception(p.robot);
    if (p.fall.Update(sim::Fallen(per), sim::TiltDeg(per.torso_rot))) ++stats_.falls;
    if (p.mode == Mode::kGetup) {
      p.getup->Observe(per);
      continue;
    }
    p.detector.Update(per.acc, per.gyro);
    if (p.detector.fallen()) {
      if (p.mode == Mode::kApproach && p.approach) ++stats_.approach_failures["fell"];
      p.approach.reset();
      p.setplay.reset();
      p.hold = skill::MakeExecutor(skill::ExecutorKind::kKeyframe, world_.description(p.robot));
      p.hold->SetTargets(per.joint_deg);
      p.getup = std::make_unique<GetupBehavior>(assets_.getup[p.type], p.hold.get(), &p.detector);
      p.mode = Mode::kGetup;
      p.mode_cycles = 0;
      ++stats_.getups;
      if (ball_player_ == p.index) ball_player_ = -1;
    }
  }
}

}  // namespace ksobi::behavior
