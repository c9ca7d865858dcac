#include "ksobi/behavior/team/game.h"

#include "ksobi/behavior/team/model_view.h"
#include "ksobi/behavior/worldmodel/modelled_world.h"

#include <chrono>
#include <cmath>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"
#include "ksobi/net/monitor.h"

namespace ksobi::behavior {
namespace {

// the referee's moves that are fouls (not the kick-off's and set pieces' clearing)
bool IsFoulMove(const std::string& why) {
  return why == "not_standing" || why == "on_ground" || why == "own_area" || why == "touch_group";
}

net::MonitorState MonitorStateOf(const sim::Simulator& w, const TeamConfig& left,
                                 const TeamConfig& right) {
  const sim::Referee& ref = w.referee();
  net::MonitorState s;
  s.time = ref.game_time();
  s.play_mode = static_cast<int>(ref.play_mode());
  s.team_left = left.name;
  s.team_right = right.name;
  s.half = ref.half();
  s.score_left = ref.score_left();
  s.score_right = ref.score_right();
  const Vec3 ball = w.perception(0).ball_pos;
  s.ball = {ball.x(), ball.y(), ball.z()};
  const int nl = static_cast<int>(left.players.size());
  for (int r = 0; r < w.num_robots(); ++r) {
    const sim::Perception& p = w.perception(r);
    const bool l = r < nl;
    const PlayerConfig& pc = l ? left.players[r] : right.players[r - nl];
    s.robots.push_back({l ? net::Side::kLeft : net::Side::kRight, pc.unum,
                        net::PoseMatrixFromQuaternion(
                            {p.torso_pos.x(), p.torso_pos.y(), p.torso_pos.z()},
                            {p.torso_rot.w(), p.torso_rot.x(), p.torso_rot.y(), p.torso_rot.z()}),
                        pc.type});
  }
  return s;
}

}  // namespace

std::string GameConfig::Validate() const {
  if (!(half_time_s > 0) || !std::isfinite(half_time_s) || half_time_s > 3600)
    return "half_time_s must be in (0, 3600]";
  if (!(kickoff_wait_s >= 0) || kickoff_wait_s > 60) return "kickoff_wait_s must be in [0, 60]";
  if (log_interval < 1) return "log_interval must be >= 1";
  return "";
}

sim::SceneConfig GameScene(const TeamConfig& left, const TeamConfig& right) {
  sim::SceneConfig scene;
  scene.robots.clear();
  // 22 robots and a ball in one constraint solve: at the default 50 Newton iterations the solve
  // stops unconverged once a ball player dribbles and every robot's contacts go soft (a
  // scratch test of both shipped teams: 24 falls in 20 s; at 200: 2, for 5 % more time)
  scene.physics.solver_iterations = kGameSolverIterations;
  // the motors' constraint rows softer than the calibrated 0.9999: the one Newton solve of 22
  // robots then takes 11.4 iterations instead of 20.1 (a 2 x 30 s game 1.6-1.7x less CPU
  // time), the replayed traces keep their figures, and falls stay as they were within the
  // games' spread (2 x 30 s games, seeds 1-5: 37 falls in all against 32; docs/physics.md)
  scene.physics.motor_constraint_solimp = 0.999;
  // a team on its world models needs its cameras (every robot's: they see each other)
  scene.vision = !left.ground_truth || !right.ground_truth;
  for (const PlayerConfig& p : left.players)
    scene.robots.push_back({p.type, sim::Team::kLeft, p.unum});
  for (const PlayerConfig& p : right.players)
    scene.robots.push_back({p.type, sim::Team::kRight, p.unum});
  return scene;
}

GameResult RunGame(sim::Simulator& world, const TeamAssets& left, const TeamAssets& right,
                   const GameConfig& c, std::string* log) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError("game: " + e);
  const int nl = static_cast<int>(left.config.players.size());
  const int nr = static_cast<int>(right.config.players.size());
  KSOBI_CHECK(world.num_robots() == nl + nr);
  const auto t0 = std::chrono::steady_clock::now();
  GameResult r;
  r.seed = c.seed;
  sim::RefereeConfig rc = world.referee().config();
  rc.half_time = c.half_time_s;
  rc.second_touch_allows_goal = c.thesis_kickoff_rule;
  rc.self_collision_fouls = true;
  world.SetRefereeConfig(rc);
  world.Reset();
  std::vector<int> lr, rr;
  for (int i = 0; i < nl; ++i) lr.push_back(i);
  for (int i = 0; i < nr; ++i) rr.push_back(nl + i);
  // each team plays on the world itself (its ground truth) or on its players' world models
  // of it (the perceptors'; the embedded world's vision names the teams left and right)
  auto modelled = [&](const TeamAssets& a, const std::vector<int>& robots,
                      const char* name) -> std::unique_ptr<ModelledWorld> {
    if (a.config.ground_truth) return nullptr;
    return std::make_unique<ModelledWorld>(world, TeamModels(a.config, robots, name));
  };
  const std::unique_ptr<ModelledWorld> lm = modelled(left, lr, "left");
  const std::unique_ptr<ModelledWorld> rm = modelled(right, rr, "right");
  TeamPlay L(lm ? static_cast<sim::Simulator&>(*lm) : world, sim::Team::kLeft, lr, left);
  TeamPlay R(rm ? static_cast<sim::Simulator&>(*rm) : world, sim::Team::kRight, rr, right);
  if (lm) L.SetViewSource([&] { return ModelView(*lm, lr, left.config); });
  if (rm) R.SetViewSource([&] { return ModelView(*rm, rr, right.config); });
  std::vector<sim::FallLatch> falls(static_cast<size_t>(nl + nr));
  auto heads = [](const std::unique_ptr<ModelledWorld>& m, const TeamPlay& t,
                  const std::vector<int>& robots) {
    if (!m) return;
    for (size_t i = 0; i < robots.size(); ++i)
      MoveHead(*m, robots[i], m->model(robots[i]), t.mode(static_cast<int>(i)), HeadConfig{});
  };
  Rng coin(c.seed);
  const sim::Team first = coin.Uniform(0, 1) < 0.5 ? sim::Team::kLeft : sim::Team::kRight;
  sim::Team next = first;
  auto beam = [&](sim::Team kicks_off) {
    L.Beam(kicks_off == sim::Team::kLeft);
    R.Beam(kicks_off == sim::Team::kRight);
  };
  beam(next);
  net::MonitorEncoder encoder;
  const int wait = sim::CyclesIn(c.kickoff_wait_s);
  int before_cycles = 0;
  long play_cycles = 0, left_cycles = 0;
  sim::PlayMode last = world.referee().play_mode();
  // a guard against a game that does not end: both halves, every pause, a margin
  const long max_cycles = sim::CyclesIn(2 * c.half_time_s) + sim::CyclesIn(600);
  while (world.referee().play_mode() != sim::PlayMode::kGameOver && r.cycles < max_cycles) {
    const sim::PlayMode m = world.referee().play_mode();
    if (m == sim::PlayMode::kBeforeKickOff) {
      if (++before_cycles > wait) {
        world.KickOff(next);
        before_cycles = 0;
      }
    }
    L.Command();
    R.Command();
    heads(lm, L, lr);
    heads(rm, R, rr);
    world.Step();
    ++r.cycles;
    if (world.fault().active) {
      r.fault = true;
      r.fault_what = world.fault().what;
      break;
    }
    if (lm) lm->Update();
    if (rm) rm->Update();
    // the falls by the world's ground truth (a team on its models judges its own by theirs)
    for (int k = 0; k < nl + nr; ++k) {
      const sim::Perception& p = world.perception(k);
      if (falls[k].Update(sim::Fallen(p), sim::TiltDeg(p.torso_rot)))
        ++(k < nl ? r.falls_left : r.falls_right);
    }
    L.Observe();
    R.Observe();
    const sim::Referee& ref = world.referee();
    for (const sim::RefereeEvent e : world.events()) {
      if (e == sim::RefereeEvent::kGoalLeft || e == sim::RefereeEvent::kGoalRight) {
        GoalRecord g;
        g.time = ref.game_time();
        const sim::Team scored =
            e == sim::RefereeEvent::kGoalLeft ? sim::Team::kLeft : sim::Team::kRight;
        g.side = sim::SideName(scored);
        const int t = ref.last_touch_robot();
        if (t >= 0 && t < nl + nr) {
          g.scorer = t < nl ? left.config.players[t].unum : right.config.players[t - nl].unum;
          g.scorer_side = t < nl ? "left" : "right";
        }
        r.goals.push_back(g);
        beam(sim::Opponent(scored));  // the team that conceded kicks off
      } else if (e == sim::RefereeEvent::kHalfTime) {
        next = sim::Opponent(first);
        beam(next);
      } else if (e == sim::RefereeEvent::kDoubleTouchFoul) {
        ++r.fouls;
        ++r.foul_kinds["double_touch"];
      } else if (e == sim::RefereeEvent::kSelfCollisionFoul) {
        ++r.fouls;
        ++r.foul_kinds["self_collision"];
      }
    }
    for (const sim::Reposition& mv : world.repositions()) {
      if (!IsFoulMove(mv.why)) continue;
      ++r.fouls;
      ++r.foul_kinds[mv.why];
    }
    const sim::PlayMode now = ref.play_mode();
    if (now != last) {
      if (now == sim::PlayMode::kKickOffLeft) ++r.kickoffs_left;
      if (now == sim::PlayMode::kKickOffRight) ++r.kickoffs_right;
      last = now;
    }
    if (now == sim::PlayMode::kPlayOn && ref.last_touch_team() != sim::Team::kNone) {
      ++play_cycles;
      if (ref.last_touch_team() == sim::Team::kLeft) ++left_cycles;
    }
    if (log && r.cycles % c.log_interval == 0) {
      encoder.AppendUpdate(MonitorStateOf(world, left.config, right.config), log);
      log->push_back('\n');
    }
  }
  const sim::Referee& ref = world.referee();
  r.score_left = ref.score_left();
  r.score_right = ref.score_right();
  r.game_time_s = ref.game_time();
  r.possession_left = play_cycles > 0 ? static_cast<double>(left_cycles) / play_cycles : 0.5;
  r.left = L.stats();
  r.right = R.stats();
  r.left.falls = r.falls_left;
  r.right.falls = r.falls_right;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.real_time_factor = r.wall_s > 0 ? r.cycles * sim::kCycle / r.wall_s : 0;
  if (!r.fault && ref.play_mode() != sim::PlayMode::kGameOver) {
    r.fault = true;
    r.fault_what = "the game did not end within " + std::to_string(max_cycles) + " cycles";
  }
  return r;
}

nlohmann::json TeamStatsToJson(const TeamStats& s) {
  return {{"falls", s.falls},
          {"kicks", s.kicks},
          {"getups", s.getups},
          {"set_plays", s.set_plays},
          {"approaches", s.approaches},
          {"approach_restarts", s.approach_restarts},
          {"approach_failures", s.approach_failures},
          {"dribble_pushes", s.dribble_pushes}};
}
namespace {
TeamStats StatsFromJson(const nlohmann::json& j) {
  TeamStats s;
  s.falls = j.at("falls").get<int>();
  s.kicks = j.at("kicks").get<int>();
  s.getups = j.at("getups").get<int>();
  s.set_plays = j.at("set_plays").get<int>();
  // counts added in session 20: absent from older results
  s.approaches = j.value("approaches", 0);
  s.approach_restarts = j.value("approach_restarts", 0);
  s.approach_failures = j.value("approach_failures", std::map<std::string, int>{});
  s.dribble_pushes = j.value("dribble_pushes", 0);
  return s;
}
}  // namespace

nlohmann::json GameResultToJson(const GameResult& r) {
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalRecord& g : r.goals)
    goals.push_back(
        {{"time", g.time}, {"side", g.side}, {"scorer", g.scorer}, {"scorer_side", g.scorer_side}});
  return {{"score_left", r.score_left},
          {"score_right", r.score_right},
          {"goals", goals},
          {"possession_left", r.possession_left},
          {"fouls", r.fouls},
          {"foul_kinds", r.foul_kinds},
          {"falls", {{"left", r.falls_left}, {"right", r.falls_right}}},
          {"left", TeamStatsToJson(r.left)},
          {"right", TeamStatsToJson(r.right)},
          {"kickoffs", {{"left", r.kickoffs_left}, {"right", r.kickoffs_right}}},
          {"game_time_s", r.game_time_s},
          {"cycles", r.cycles},
          {"wall_s", r.wall_s},
          {"real_time_factor", r.real_time_factor},
          {"fault", r.fault},
          {"fault_what", r.fault_what},
          {"game_seed", r.seed},
          {"world_seed", r.world_seed}};
}

GameResult GameResultFromJson(const nlohmann::json& j) {
  try {
    GameResult r;
    r.score_left = j.at("score_left").get<int>();
    r.score_right = j.at("score_right").get<int>();
    for (const auto& g : j.at("goals"))
      r.goals.push_back({g.at("time").get<double>(), g.at("side").get<std::string>(),
                         g.at("scorer").get<int>(), g.at("scorer_side").get<std::string>()});
    r.possession_left = j.at("possession_left").get<double>();
    r.fouls = j.at("fouls").get<int>();
    r.foul_kinds = j.at("foul_kinds").get<std::map<std::string, int>>();
    r.falls_left = j.at("falls").at("left").get<int>();
    r.falls_right = j.at("falls").at("right").get<int>();
    r.left = StatsFromJson(j.at("left"));
    r.right = StatsFromJson(j.at("right"));
    r.kickoffs_left = j.at("kickoffs").at("left").get<int>();
    r.kickoffs_right = j.at("kickoffs").at("right").get<int>();
    r.game_time_s = j.at("game_time_s").get<double>();
    r.cycles = j.at("cycles").get<int>();
    r.wall_s = j.at("wall_s").get<double>();
    r.real_time_factor = j.at("real_time_factor").get<double>();
    r.fault = j.at("fault").get<bool>();
    r.fault_what = j.at("fault_what").get<std::string>();
    r.seed = j.at("game_seed").get<uint64_t>();
    r.world_seed = j.at("world_seed").get<uint64_t>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("game result: ") + e.what());
  }
}

}  // namespace ksobi::behavior
