#include "ksobi/learn/server_game.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <utility>

#include "ksobi/behavior/team/team_config.h"
#include "ksobi/common/error.h"
#include "ksobi/learn/supervise.h"
#include "ksobi/sim/perception.h"
#include "ksobi/sim/simspark/monitor_link.h"

namespace ksobi::learn {

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Child {
  int pid = -1;
  std::string side;
  int unum = 0;
  std::string output;
  bool running = true;
  bool ended_early = false;
  std::string end;  // how it ended (LaunchEnd::Describe)
};

// reaps children that ended; `early`: they ended before being stopped
void Reap(std::vector<Child>& children, bool early) {
  for (Child& c : children) {
    if (!c.running) continue;
    int status = 0;
    if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      c.ended_early = early;
      c.end = LaunchEnd::FromWaitStatus(status).Describe();
    }
  }
}

int Running(const std::vector<Child>& children) {
  return static_cast<int>(
      std::count_if(children.begin(), children.end(), [](const Child& c) { return c.running; }));
}

// the robots of `side` on the monitor
int OnField(const net::MonitorState& s, net::Side side) {
  return static_cast<int>(
      std::count_if(s.robots.begin(), s.robots.end(),
                    [&](const net::MonitorRobot& r) { return r.team == side; }));
}

// deg: the torso's z axis from the world's
double TorsoTilt(const net::Matrix4& m) {
  return RadToDeg(std::acos(std::clamp(m[10], -1.0, 1.0)));
}

// the last line of an agent's output that is a JSON object with its result
std::optional<nlohmann::json> AgentResultIn(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::optional<nlohmann::json> found;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '{') continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("ended")) found = std::move(j);
  }
  return found;
}

}  // namespace

std::string ServerGameConfig::Validate() const {
  if (left.empty() || right.empty()) return "both team files are needed";
  if (players < 0 || players > 11) return "players must be in 0..11";
  if (agent_program.empty()) return "agent_program is empty";
  if (!(half_time_s > 0)) return "half_time_s must be above 0";
  if (!(game_time_s > 0 && game_time_s <= 2 * half_time_s))
    return "game_time_s must be in (0, 2 x half_time_s]";
  if (!(kickoff_wait_s >= 0)) return "kickoff_wait_s must be >= 0";
  if (connect_timeout_ms <= 0 || stall_timeout_ms <= 0) return "timeouts must be above 0";
  if (out_dir.empty() || !std::filesystem::is_directory(out_dir))
    return "out_dir '" + out_dir + "' is not a directory";
  return "";
}

nlohmann::json ServerGameResultToJson(const ServerGameResult& r) {
  nlohmann::json goals = nlohmann::json::array();
  for (const behavior::GoalRecord& g : r.goals)
    goals.push_back({{"time", g.time}, {"side", g.side}});
  return {{"score_left", r.score_left},
          {"score_right", r.score_right},
          {"goals", goals},
          {"falls", {{"left", r.falls_left}, {"right", r.falls_right}}},
          {"agents", r.agents},
          {"agents_joined", r.agents_joined},
          {"agents_crashed", r.agents_crashed},
          {"agent_results", r.agent_results},
          {"game_time_s", r.game_time_s},
          {"wall_s", r.wall_s},
          {"real_time_factor", r.real_time_factor},
          {"fault", r.fault},
          {"fault_what", r.fault_what}};
}

ServerGameResult RunServerGame(const ServerGameConfig& c) {
  if (const std::string e = c.Validate(); !e.empty()) throw InputError("server game: " + e);
  const behavior::TeamConfig teams[2] = {behavior::LoadTeamConfig(c.left),
                                         behavior::LoadTeamConfig(c.right)};
  const std::string files[2] = {c.left, c.right};
  std::string names[2] = {teams[0].name, teams[1].name};
  if (names[1] == names[0]) names[1] = names[1].substr(0, 18) + "2";  // the server needs two
  const auto t0 = Clock::now();
  ServerGameResult r;
  auto fail = [&](const std::string& what) {
    if (!r.fault) {
      r.fault = true;
      r.fault_what = what;
    }
  };

  sim::MonitorLink mon;
  if (std::string e = mon.Connect(c.address.host, c.address.monitor_port, 10000); !e.empty())
    fail(e);
  std::vector<Child> children;
  bool got = false;
  // the left team's agents, then the right's (the first team to connect is the left one),
  // each once the one before it is on the monitor
  for (int t = 0; t < 2 && !r.fault; ++t) {
    const std::string side = t == 0 ? "left" : "right";
    const int n = c.players > 0 ? std::min<int>(c.players, teams[t].players.size())
                                : static_cast<int>(teams[t].players.size());
    for (int i = 0; i < n; ++i) {
      Child ch;
      ch.side = side;
      ch.unum = teams[t].players[i].unum;
      ch.output = c.out_dir + "/agent_" + side + "_" + std::to_string(ch.unum) + ".txt";
      std::filesystem::remove(ch.output);
      std::vector<std::string> argv = {c.agent_program,
                                       "agent",
                                       "--host",
                                       c.address.host,
                                       "--port",
                                       std::to_string(c.address.agent_port),
                                       "--unum",
                                       std::to_string(ch.unum),
                                       "--team-file",
                                       files[t],
                                       "--team",
                                       names[t],
                                       "--half-time",
                                       std::to_string(c.half_time_s),
                                       "--connect-timeout",
                                       std::to_string(c.connect_timeout_ms),
                                       "--json"};
      if (c.sync_mode) argv.push_back("--sync");
      ch.pid = SpawnCommand(argv, ch.output, "server game");
      children.push_back(ch);
      ++r.agents;
      // one at a time: rcssserver3d builds each robot's scene in turn, and agents that
      // connect together wait for each other's scenes past any budget
      const net::Side want = t == 0 ? net::Side::kLeft : net::Side::kRight;
      const auto start = Clock::now();
      for (;;) {
        if (std::string e = mon.Drain(sim::MonitorLink::Wait::kFrame, 200, &got); !e.empty()) {
          fail(e);
          break;
        }
        Reap(children, true);
        if (mon.has_full_state() && OnField(mon.state(), want) > i) break;
        if (!children.back().running) {
          fail(side + " agent " + std::to_string(ch.unum) + " ended while joining (" +
               children.back().end + ", see " + ch.output + ")");
          break;
        }
        if (Since(start) * 1000 > c.connect_timeout_ms) {
          fail(side + " agent " + std::to_string(ch.unum) + " did not join within " +
               std::to_string(c.connect_timeout_ms) + " ms");
          break;
        }
      }
      if (r.fault) break;
    }
  }
  if (mon.has_full_state()) r.agents_joined = static_cast<int>(mon.state().robots.size());

  // the game: the referee's kick-offs, the goals, the falls
  std::map<std::pair<int, int>, sim::FallLatch> falls;  // (side, unum)
  int last_left = 0, last_right = 0;
  int before_msgs = -1;  // monitor messages since the BeforeKickOff began
  auto before_since = Clock::now();
  auto last_msg = Clock::now();
  long long msgs = mon.messages();
  while (!r.fault) {
    if (std::string e = mon.Drain(sim::MonitorLink::Wait::kFrame, 200, &got); !e.empty()) {
      fail(e);
      break;
    }
    Reap(children, true);
    if (mon.messages() != msgs) {
      msgs = mon.messages();
      last_msg = Clock::now();
    } else if (Since(last_msg) * 1000 > c.stall_timeout_ms) {
      fail("the monitor was silent for " + std::to_string(c.stall_timeout_ms) + " ms");
      break;
    }
    if (!mon.has_full_state()) continue;
    const net::MonitorState& s = mon.state();
    // an index the list does not have counts as play going on
    const sim::PlayMode mode =
        s.play_mode >= 0 && s.play_mode < static_cast<int>(net::kPlayModeNames.size())
            ? sim::PlayModeFromName(net::kPlayModeNames[s.play_mode])
                  .value_or(sim::PlayMode::kPlayOn)
            : sim::PlayMode::kPlayOn;
    if (mode == sim::PlayMode::kBeforeKickOff) {
      if (before_msgs < 0) {
        before_msgs = 0;
        before_since = Clock::now();
      }
      ++before_msgs;
      if (before_msgs > 25 && Since(before_since) >= c.kickoff_wait_s) {
        net::KickOffCommand k;
        k.side = s.time < c.half_time_s - 1e-6 ? net::Side::kLeft : net::Side::kRight;
        std::string cmd;
        net::AppendTrainerCommand(k, &cmd);
        if (std::string e = mon.Send(cmd, 5000); !e.empty()) fail(e);
        before_msgs = 0;  // again after another wait if it did not take
        before_since = Clock::now();
      }
    } else {
      before_msgs = -1;
    }
    if (s.score_left != last_left || s.score_right != last_right) {
      for (int k = last_left; k < s.score_left; ++k) r.goals.push_back({s.time, "left", 0, ""});
      for (int k = last_right; k < s.score_right; ++k) r.goals.push_back({s.time, "right", 0, ""});
      last_left = s.score_left;
      last_right = s.score_right;
    }
    for (const net::MonitorRobot& rb : s.robots) {
      // sim::Fallen's rule on the monitor's torso, counted as a team counts its own
      const double tilt = TorsoTilt(rb.torso);
      const bool f = tilt > sim::kFallTiltDeg || rb.torso[14] < sim::kFallTorsoHeight;
      if (falls[{static_cast<int>(rb.team), rb.unum}].Update(f, tilt))
        (rb.team == net::Side::kLeft ? r.falls_left : r.falls_right) += 1;
    }
    r.game_time_s = s.time;
    r.score_left = s.score_left;
    r.score_right = s.score_right;
    if (s.time >= c.game_time_s - 1e-6 || mode == sim::PlayMode::kGameOver) break;
  }

  // stop the agents: SIGTERM, then up to 15 s for their results, then SIGKILL
  Reap(children, true);
  for (const Child& ch : children)
    if (ch.running) ::kill(ch.pid, SIGTERM);
  const auto stop = Clock::now();
  while (Running(children) > 0 && Since(stop) < 15) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    Reap(children, false);
  }
  for (Child& ch : children) {
    if (!ch.running) continue;
    ::kill(ch.pid, SIGKILL);
    ::waitpid(ch.pid, nullptr, 0);
    ch.running = false;
    ch.end = "killed after 15 s";
  }
  for (const Child& ch : children) {
    std::optional<nlohmann::json> j = AgentResultIn(ch.output);
    nlohmann::json a = j ? *j : nlohmann::json::object();
    a["process_side"] = ch.side;
    a["process_unum"] = ch.unum;
    a["process_end"] = ch.end;
    if (!j || ch.ended_early) {
      ++r.agents_crashed;
      a["crashed"] = true;
    }
    r.agent_results.push_back(std::move(a));
  }
  r.wall_s = Since(t0);
  r.real_time_factor = r.wall_s > 0 ? r.game_time_s / r.wall_s : 0;
  return r;
}

}  // namespace ksobi::learn
