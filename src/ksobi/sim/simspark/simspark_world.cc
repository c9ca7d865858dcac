#include "ksobi/sim/simspark/simspark_world.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/net/framing.h"
#include "ksobi/net/messages.h"
#include "ksobi/net/monitor.h"
#include "ksobi/net/sexp.h"
#include "ksobi/net/socket.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/simspark/monitor_link.h"

namespace ksobi::sim {

namespace {

constexpr std::string_view kPrefix = "simspark://";

int ParsePort(std::string_view text, std::string_view option, std::string_view what,
              std::string_view whole) {
  if (text.empty() || text.size() > 5) {
    throw InputError(std::string(option), 0,
                     "bad " + std::string(what) + " '" + std::string(text) + "' in '" +
                         std::string(whole) + "' (expected simspark://HOST:PORT[,MONITOR_PORT])");
  }
  int v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') {
      throw InputError(std::string(option), 0,
                       "bad " + std::string(what) + " '" + std::string(text) + "' in '" +
                           std::string(whole) + "' (expected simspark://HOST:PORT[,MONITOR_PORT])");
    }
    v = v * 10 + (c - '0');
  }
  if (v < 1 || v > 65535) {
    throw InputError(std::string(option), 0,
                     std::string(what) + " " + std::to_string(v) + " in '" + std::string(whole) +
                         "' is outside 1..65535");
  }
  return v;
}

net::Side ToSide(Team t) {
  return t == Team::kLeft ? net::Side::kLeft
                          : (t == Team::kRight ? net::Side::kRight : net::Side::kNone);
}

int FootIndex(std::string_view name) {
  if (name == "lf") return kLeftFoot;
  if (name == "rf") return kRightFoot;
  if (name == "lf1") return kLeftToe;
  if (name == "rf1") return kRightToe;
  return -1;
}

using Clock = std::chrono::steady_clock;
using net::MsLeft;

// the time left for one blocking call: at least 1 ms
int Budget(Clock::time_point deadline) { return std::max(1, MsLeft(deadline)); }

}  // namespace

// ---- address ----

std::string SimsparkAddress::ToString() const {
  return std::string(kPrefix) + host + ":" + std::to_string(agent_port) + "," +
         std::to_string(monitor_port);
}

bool IsSimsparkAddress(std::string_view text) { return text.starts_with(kPrefix); }

SimsparkAddress ParseSimsparkAddress(std::string_view text, std::string_view option) {
  if (!IsSimsparkAddress(text)) {
    throw InputError(
        std::string(option), 0,
        "expected simspark://HOST:PORT[,MONITOR_PORT], got '" + std::string(text) + "'");
  }
  SimsparkAddress a;
  std::string_view rest = text.substr(kPrefix.size());
  std::string_view ports;
  if (const size_t colon = rest.find(':'); colon != std::string_view::npos) {
    ports = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
    if (ports.empty()) {
      throw InputError(std::string(option), 0,
                       "missing port after ':' in '" + std::string(text) + "'");
    }
  } else if (rest.find(',') != std::string_view::npos) {
    throw InputError(std::string(option), 0,
                     "a monitor port needs an agent port first (simspark://HOST:PORT,MONITOR_PORT)"
                     ", got '" +
                         std::string(text) + "'");
  }
  for (char c : rest) {
    if (c == ' ' || c == '\t' || c == '/' || c == ',' || c == '@' ||
        static_cast<unsigned char>(c) < 0x21) {
      throw InputError(std::string(option), 0,
                       "bad host '" + std::string(rest) + "' in '" + std::string(text) + "'");
    }
  }
  if (!rest.empty()) a.host = std::string(rest);
  if (!ports.empty()) {
    std::string_view agent = ports, monitor;
    if (const size_t comma = ports.find(','); comma != std::string_view::npos) {
      agent = ports.substr(0, comma);
      monitor = ports.substr(comma + 1);
      if (monitor.empty()) {
        throw InputError(std::string(option), 0,
                         "missing monitor port after ',' in '" + std::string(text) + "'");
      }
    }
    a.agent_port = ParsePort(agent, option, "agent port", text);
    if (!monitor.empty()) a.monitor_port = ParsePort(monitor, option, "monitor port", text);
  }
  if (a.agent_port == a.monitor_port) {
    throw InputError(std::string(option), 0,
                     "agent and monitor port are the same in '" + std::string(text) + "'");
  }
  return a;
}

std::vector<SimsparkAddress> ParseSimOption(const std::vector<std::string>& values,
                                            std::string_view option) {
  std::vector<SimsparkAddress> out;
  if (values.empty() || (values.size() == 1 && values[0] == "embedded")) return out;
  for (const std::string& v : values) {
    if (v == "embedded") {
      throw InputError(std::string(option), 0,
                       "'embedded' cannot be mixed with simspark:// addresses");
    }
    SimsparkAddress a = ParseSimsparkAddress(v, option);
    for (const SimsparkAddress& b : out) {
      if (b == a) {
        throw InputError(std::string(option), 0,
                         a.ToString() + " given twice (a server hosts one episode at a time)");
      }
    }
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<SimsparkAgent> SimsparkConfig::Agents() const {
  if (!agents.empty()) return agents;
  return {SimsparkAgent{robot_type, unum, team_name}};
}

std::string SimsparkConfig::Validate() const {
  const std::vector<SimsparkAgent> all = Agents();
  if (all.size() > 22) return "at most 22 agents";
  for (size_t i = 0; i < all.size(); ++i) {
    const SimsparkAgent& a = all[i];
    const std::string who = all.size() > 1 ? "agents[" + std::to_string(i) + "]." : "";
    if (a.robot_type < 0 || a.robot_type >= robot::kNumTypes)
      return who + "robot_type must be 0..4";
    if (a.unum < 0 || a.unum > 11) return who + "unum must be 0..11";
    if (a.team_name.empty() || a.team_name.size() > 64 || !net::IsAtomText(a.team_name)) {
      return who + "team_name must be a non-empty atom (no space or parenthesis)";
    }
    for (size_t j = 0; j < i; ++j) {
      if (a.unum != 0 && all[j].unum == a.unum && all[j].team_name == a.team_name) {
        return who + "unum " + std::to_string(a.unum) + " twice in team " + a.team_name;
      }
    }
  }
  if (scene.empty() || !net::IsAtomText(scene)) return "scene must be an atom";
  if (timeout_ms < 1) return "timeout_ms must be >= 1";
  if (connect_timeout_ms < 1) return "connect_timeout_ms must be >= 1";
  if (join_cycles < 1) return "join_cycles must be >= 1";
  if (monitor_quiet_ms < 0) return "monitor_quiet_ms must be >= 0";
  if (address.agent_port < 1 || address.agent_port > 65535 || address.monitor_port < 1 ||
      address.monitor_port > 65535) {
    return "address ports must be 1..65535";
  }
  return "";
}

// ---- the world ----

struct SimsparkWorld::Link {
  MonitorLink monitor;
  std::vector<net::Socket> agent;
  std::vector<net::FrameDecoder> agent_decoder;
  net::SexpParser parser;
  net::PerceptorMessage percept;
  net::AgentMessage out;
  std::string text, scratch;
};

SimsparkWorld::SimsparkWorld(SimsparkConfig config) : config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty()) {
    throw InputError("simspark config", 0, e);
  }
  label_ = "simspark " + config_.address.host + ":" + std::to_string(config_.address.agent_port);
  for (const SimsparkAgent& spec : config_.Agents()) {
    Agent a;
    a.spec = spec;
    a.nao = robot::MakeNao(spec.robot_type);
    a.perception.num_joints = a.nao.num_joints();
    a.unum = spec.unum;
    agents_.push_back(std::move(a));
  }
  Connect();
}

SimsparkWorld::~SimsparkWorld() = default;

int SimsparkWorld::num_joints(int robot) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  return agents_[robot].nao.num_joints();
}

const robot::NaoDescription& SimsparkWorld::description(int robot) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  return agents_[robot].nao;
}

const Perception& SimsparkWorld::perception(int robot) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  return agents_[robot].perception;
}

double SimsparkWorld::time() const { return agents_[0].perception.time; }

Team SimsparkWorld::team(int robot) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  return agents_[robot].team;
}

int SimsparkWorld::unum(int robot) const {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  return agents_[robot].unum;
}

bool SimsparkWorld::connected() const {
  if (!link_ || (config_.trainer && !link_->monitor.valid())) return false;
  for (const net::Socket& s : link_->agent)
    if (!s.valid()) return false;
  return true;
}

void SimsparkWorld::Fail(const std::string& what) {
  if (!fault_.active) {
    fault_.active = true;
    fault_.what = label_ + ": " + what;
    if (config_.log) std::fprintf(stderr, "%s\n", fault_.what.c_str());
  }
  Disconnect();
}

void SimsparkWorld::Disconnect() {
  link_.reset();
  joining_ = false;
  for (Agent& a : agents_) {
    a.team = Team::kNone;
    a.beam_pending.clear();
  }
  trainer_pending_.clear();
  ball_placed_ = false;
}

bool SimsparkWorld::Connect() {
  Disconnect();
  link_ = std::make_unique<Link>();
  const int n = num_robots();
  link_->agent.resize(n);
  link_->agent_decoder.resize(n);
  // one budget from the TCP connects to the confirmed inits (the server builds the scenes)
  const auto deadline = Clock::now() + std::chrono::milliseconds(config_.connect_timeout_ms);
  if (!OpenSockets(deadline)) return false;
  joining_ = true;
  for (Agent& ag : agents_) {
    ag.unum = ag.spec.unum;
    ag.team = Team::kNone;
  }
  if (!SendScenes(deadline) || !JoinAgents(deadline) || !CatchUp(deadline)) return false;
  joining_ = false;
  bool got = false;
  if (!DrainMonitor(false, &got)) return false;
  if (got && link_->monitor.has_full_state()) TakeGroundTruth();
  if (config_.log) {
    for (const Agent& ag : agents_) {
      std::fprintf(stderr, "%s: connected as %s %d\n", label_.c_str(),
                   ag.team == Team::kLeft ? "left" : "right", ag.unum);
    }
  }
  return true;
}

bool SimsparkWorld::OpenSockets(Clock::time_point deadline) {
  Link& l = *link_;
  const SimsparkAddress& a = config_.address;
  try {
    // the monitor first, so that its full state arrives while the robots join
    if (config_.trainer) {
      if (const std::string e = l.monitor.Connect(a.host, a.monitor_port, Budget(deadline));
          !e.empty()) {
        Fail(e);
        return false;
      }
    }
    for (int i = 0; i < num_robots(); ++i) {
      if (net::IoResult r = net::Connect(a.host, a.agent_port, Budget(deadline), &l.agent[i]);
          !r.ok()) {
        Fail(r.Message());
        return false;
      }
    }
  } catch (const InputError& e) {  // a host that does not resolve
    Fail(e.what());
    return false;
  }
  return true;
}

bool SimsparkWorld::SendScenes(Clock::time_point deadline) {
  // every scene, each with one unprompted (syn) (simspark-domain.md 5.4)
  Link& l = *link_;
  for (int i = 0; i < num_robots(); ++i) {
    l.out.Clear();
    l.out.scene = net::SceneEffector{config_.scene, agents_[i].spec.robot_type};
    l.out.syn = true;
    l.text.clear();
    net::AppendAgentMessage(l.out, &l.text);
    if (!Send(i, l.text, Budget(deadline))) return false;
  }
  return true;
}

bool SimsparkWorld::JoinAgents(Clock::time_point deadline) {
  // each agent in lockstep: its first percept -> init, later ones -> (syn) until the server
  // confirms its number; a joined agent answers (syn) so that the server steps on
  Link& l = *link_;
  const int n = num_robots();
  enum class Stage { kScene, kInit, kJoined };
  std::vector<Stage> stage(n, Stage::kScene);
  std::vector<int> waited(n, 0);
  const std::string syn = config_.sync_mode ? "(syn)" : "";
  auto all_joined = [&] {
    return std::all_of(stage.begin(), stage.end(), [](Stage s) { return s == Stage::kJoined; });
  };
  while (!all_joined()) {
    for (int i = 0; i < n; ++i) {
      // a short look at each connection in turn (the scenes come at the server's pace)
      bool timed_out = false;
      if (!Receive(i, n > 1 ? 5 : Budget(deadline), &timed_out)) {
        if (!timed_out) return false;
        if (MsLeft(deadline) <= 0) {
          FailNoPercept(config_.connect_timeout_ms);
          return false;
        }
        continue;
      }
      std::string reply = syn;
      if (stage[i] == Stage::kScene) {
        l.out.Clear();
        l.out.init = net::InitEffector{agents_[i].spec.unum, agents_[i].spec.team_name};
        l.out.syn = config_.sync_mode;
        reply.clear();
        net::AppendAgentMessage(l.out, &reply);
        stage[i] = Stage::kInit;
      } else if (stage[i] == Stage::kInit) {
        if (agents_[i].team != Team::kNone) {
          stage[i] = Stage::kJoined;
        } else if (++waited[i] >= config_.join_cycles) {
          if (agents_[i].spec.unum == 0) {
            Fail("the server did not confirm the init (no GS unum) within " +
                 std::to_string(config_.join_cycles) + " cycles");
            return false;
          }
          agents_[i].team = Team::kLeft;  // assume the first team
          stage[i] = Stage::kJoined;
        }
      }
      if (!reply.empty() && !Send(i, reply, Budget(deadline))) return false;
    }
    bool got = false;
    if (!DrainMonitor(false, &got)) return false;
  }
  return true;
}

bool SimsparkWorld::CatchUp(Clock::time_point deadline) {
  // every agent answered its last percept; one whose percept of the newest cycle is still
  // unread is brought up to it (the server waits for its answer), then the next percept of
  // each is taken unanswered, so that each Step sends first and then reads one per agent
  const int n = num_robots();
  const std::string syn = config_.sync_mode ? "(syn)" : "";
  double newest = 0;
  for (const Agent& ag : agents_) newest = std::max(newest, ag.perception.time);
  for (int i = 0; i < n; ++i) {
    while (agents_[i].perception.time < newest - 0.005) {
      if (!Receive(i, Budget(deadline)) || !Send(i, syn, Budget(deadline))) return false;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!Receive(i, Budget(deadline))) return false;
  }
  return true;
}

bool SimsparkWorld::Send(int agent, const std::string& text, int timeout_ms) {
  if (text.empty()) return true;
  Link& l = *link_;
  if (net::IoResult r = net::SendFrame(l.agent[agent], text, timeout_ms, &l.scratch); !r.ok()) {
    Fail(r.status == net::IoStatus::kClosed ? std::string("connection closed")
         : r.status == net::IoStatus::kTimeout
             ? "send timed out after " + std::to_string(timeout_ms) + " ms"
             : r.Message());
    return false;
  }
  return true;
}

void SimsparkWorld::FailNoPercept(int timeout_ms) {
  Fail(joining_ ? "no perceptor message within " + std::to_string(config_.connect_timeout_ms) +
                      " ms of connecting (the scene and the init: the connect timeout)"
                : "no perceptor message within " + std::to_string(timeout_ms) +
                      " ms (the cycle timeout)");
}

bool SimsparkWorld::Receive(int agent, int timeout_ms, bool* timed_out) {
  Link& l = *link_;
  std::string_view payload;
  const net::IoResult r =
      net::ReceiveFrame(l.agent[agent], &l.agent_decoder[agent], timeout_ms, &payload);
  if (!r.ok()) {
    if (r.status == net::IoStatus::kTimeout && timed_out) {
      *timed_out = true;  // the caller's to judge
    } else if (r.status == net::IoStatus::kClosed) {
      Fail("connection closed");
    } else if (r.status == net::IoStatus::kTimeout) {
      FailNoPercept(timeout_ms);
    } else {
      Fail(r.Message());
    }
    return false;
  }
  return ApplyPerceptorMessage(agent, payload);
}

bool SimsparkWorld::CatchUpAgent(int agent) {
  Perception& out = agents_[agent].perception;
  bool vision = out.has_vision;
  for (;;) {
    bool timed_out = false;
    if (!Receive(agent, 0, &timed_out)) return timed_out;  // none waiting, or a fault
    vision = vision || out.has_vision;  // `vision` keeps the newest See among them
    out.has_vision = vision;
  }
}

bool SimsparkWorld::ApplyPerceptorMessage(int agent, std::string_view payload) {
  Link& l = *link_;
  net::PerceptorMessage& p = l.percept;
  if (const net::ParseStatus st = net::ParsePerceptorMessage(payload, &l.parser, &p); !st.ok()) {
    Fail("bad perceptor message: " + st.ToString());
    return false;
  }
  ++messages_;
  Agent& ag = agents_[agent];
  Perception& out = ag.perception;
  if (p.time) out.time = *p.time;
  const PlayMode before = ag.server_play_mode;
  if (p.has_game_state) {
    const net::GameStatePerception& gs = p.game_state;
    out.game_time = gs.time;
    if (auto m = PlayModeFromName(gs.play_mode)) {
      ag.server_play_mode = *m;
      // a percept from before a play mode we set still shows the old mode: keep ours
      if (pending_mode_ && *m == *pending_mode_) pending_confirmed_ = true;
      if (!pending_mode_ || pending_confirmed_ || *m == *pending_mode_) out.play_mode = *m;
    }
    if (gs.score_left) out.score_left = *gs.score_left;
    if (gs.score_right) out.score_right = *gs.score_right;
    if (gs.unum && gs.team != net::Side::kNone) {
      ag.unum = *gs.unum;
      ag.team = gs.team == net::Side::kLeft ? Team::kLeft : Team::kRight;
    }
  }
  // the only touch the protocol reveals: the server's own kick-off -> PlayOn (not a mode we
  // set and the server has not shown yet); which robot touched is not said (InferTouches)
  out.touching_ball = IsKickOff(before) && ag.server_play_mode == PlayMode::kPlayOn;
  if (agent == 0) {
    if (out.play_mode != referee_.play_mode()) referee_.SetPlayMode(out.play_mode);
    referee_.SetGameTime(out.game_time);
    referee_.SetScore(out.score_left, out.score_right);
  }
  if (p.gyro) out.gyro = Vec3(p.gyro->rate_deg_s[0], p.gyro->rate_deg_s[1], p.gyro->rate_deg_s[2]);
  if (p.accelerometer) {
    const auto& acc = p.accelerometer->acceleration;
    out.acc = Vec3(acc[0], acc[1], acc[2]);
  }
  for (const auto& hj : p.joints) {
    if (auto j = robot::JointFromName(hj.name); j && *j < ag.nao.num_joints()) {
      out.joint_deg[*j] = hj.angle_deg;
    }
  }
  for (auto& f : out.frp) f = ForceResistance{};
  for (const auto& f : p.force_resistance) {
    const int k = FootIndex(f.name);
    if (k < 0) continue;
    out.frp[k].contact = true;
    out.frp[k].point = Vec3(f.contact[0], f.contact[1], f.contact[2]);
    out.frp[k].force = Vec3(f.force[0], f.force[1], f.force[2]);
  }
  // the camera's See (the same parts as the embedded world's; lines with a nan end dropped)
  out.has_vision = p.has_vision;
  if (p.has_vision) {
    out.vision.landmarks = p.vision.landmarks;
    out.vision.ball = p.vision.ball;
    out.vision.players = p.vision.players;
    out.vision.lines = p.vision.lines;
  }
  // See's ground-truth options (mypos, myorien, ballpos) stand in until the monitor has a
  // full state
  if (p.has_vision && !(link_->monitor.has_full_state())) {
    const net::VisionPerception& v = p.vision;
    if (v.my_pos) out.torso_pos = Vec3((*v.my_pos)[0], (*v.my_pos)[1], (*v.my_pos)[2]);
    if (v.my_orien) {
      out.torso_rot = Quat(Eigen::AngleAxisd(DegToRad(*v.my_orien - 90.0), Vec3::UnitZ()));
    }
    if (v.ball_pos) out.ball_pos = Vec3((*v.ball_pos)[0], (*v.ball_pos)[1], (*v.ball_pos)[2]);
  }
  return true;
}

bool SimsparkWorld::DrainMonitor(bool wait_quiet, bool* got) {
  if (!config_.trainer) return true;  // no monitor: nothing to read
  MonitorLink& m = link_->monitor;
  const long long before = m.messages();
  const std::string e = m.Drain(wait_quiet ? MonitorLink::Wait::kQuiet : MonitorLink::Wait::kNone,
                                config_.monitor_quiet_ms, got, config_.timeout_ms);
  monitor_messages_ += m.messages() - before;
  if (!e.empty()) {
    Fail(e);
    return false;
  }
  return true;
}

void SimsparkWorld::TakeGroundTruth() {
  const net::MonitorState& s = link_->monitor.state();
  Vec3 ball(s.ball[0], s.ball[1], s.ball[2]);
  if (ball_placed_) {
    if (ball == monitor_ball_at_place_)
      ball = placed_ball_;  // no transform sent since: within the monitor's 5 mm step
    else
      ball_placed_ = false;
  }
  const double now = time();
  Vec3 vel = agents_[0].perception.ball_vel;
  if (truth_valid_ && now > last_ball_time_ + 1e-9)
    vel = (ball - last_ball_) / (now - last_ball_time_);
  last_ball_ = ball;
  last_ball_time_ = now;
  truth_valid_ = true;
  for (Agent& ag : agents_) {
    Perception& out = ag.perception;
    out.ball_pos = ball;
    out.ball_vel = vel;
    const net::Side side = ToSide(ag.team);
    for (const net::MonitorRobot& r : s.robots) {
      if (r.team != side || r.unum != ag.unum) continue;
      const net::Matrix4& m = r.torso;
      out.torso_pos = Vec3(m[12], m[13], m[14]);
      Eigen::Matrix3d rot;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) rot(i, j) = m[j * 4 + i];
      }
      out.torso_rot = Quat(rot).normalized();
      break;
    }
  }
}

void SimsparkWorld::QueueTrainer(const std::string& text) {
  if (config_.trainer) trainer_pending_ += text;
}

void SimsparkWorld::Reset() {
  if (fault_.active || !connected()) {
    fault_ = Fault{};
    if (!Connect()) return;
  }
  for (Agent& ag : agents_) {
    ag.command.fill(0.0);
    ag.beam_pending.clear();
  }
  referee_.Reset();
  if (!config_.trainer) return;  // a league agent: the game is the server's
  std::string t;
  net::AppendTrainerCommand(net::PlayModeCommand{"BeforeKickOff"}, &t);
  net::AppendTrainerCommand(net::TimeCommand{0.0}, &t);
  net::AppendTrainerCommand(net::ScoreCommand{0, 0}, &t);
  QueueTrainer(t);
  ExpectPlayMode(PlayMode::kBeforeKickOff);
  // the init slots (simspark-domain.md 5.2), facing the opponent goal
  for (int i = 0; i < num_robots(); ++i) {
    const int k = std::max(0, agents_[i].unum - 1);
    const double x = -14.2 + 0.8 * (k / 17), y = 9.2 - 1.2 * (k % 17);
    if (agents_[i].team == Team::kRight)
      PlaceRobot(i, -x, y, 180.0);
    else
      PlaceRobot(i, x, y, 0.0);
  }
  PlaceBall(Vec3(0, 0, kBallRadius));
  for (Agent& ag : agents_) {
    ag.perception.game_time = 0;
    ag.perception.score_left = ag.perception.score_right = 0;
    ag.perception.touching_ball = false;
  }
}

void SimsparkWorld::SetJointVelocity(int robot, int joint, double rad_per_s) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  KSOBI_CHECK(joint >= 0 && joint < agents_[robot].nao.num_joints());
  if (!std::isfinite(rad_per_s)) return;  // dropped, as the embedded world does
  agents_[robot].command[joint] = rad_per_s;
}

void SimsparkWorld::Step() {
  if (fault_.active) return;
  if (!connected()) {
    Fail("not connected");
    return;
  }
  Link& l = *link_;
  if (!trainer_pending_.empty()) {
    // what the monitor sent before these commands take effect is no ground truth any more
    bool got = false;
    if (!DrainMonitor(true, &got)) return;
    if (const std::string e = l.monitor.Send(trainer_pending_, config_.timeout_ms); !e.empty()) {
      Fail(e);
      return;
    }
    trainer_pending_.clear();
  }
  for (int i = 0; i < num_robots(); ++i) {
    Agent& ag = agents_[i];
    l.out.Clear();
    for (int j = 0; j < ag.nao.num_joints(); ++j) {
      l.out.hinges.push_back(
          net::HingeEffector{std::string(robot::EffectorName(j)), ag.command[j]});
    }
    l.out.syn = config_.sync_mode;
    l.text = ag.beam_pending;
    ag.beam_pending.clear();
    net::AppendAgentMessage(l.out, &l.text);
    if (!Send(i, l.text, config_.timeout_ms)) return;
  }
  for (int i = 0; i < num_robots(); ++i) {
    if (!Receive(i, config_.timeout_ms)) return;
    if (!config_.sync_mode && !CatchUpAgent(i)) return;
  }
  if (!config_.trainer) return;  // no ground truth, no touches
  if (pending_mode_ && (pending_confirmed_ || --pending_cycles_ <= 0)) pending_mode_.reset();
  bool got = false;
  if (!DrainMonitor(false, &got)) return;
  const Vec3 vel_before = agents_[0].perception.ball_vel;
  const bool fresh = got && link_->monitor.has_full_state();
  if (fresh) TakeGroundTruth();
  InferTouches(fresh, vel_before);
}

void SimsparkWorld::InferTouches(bool fresh, const Vec3& vel_before) {
  // the robots by horizontal torso distance to the ball
  const Vec3 ball = agents_[0].perception.ball_pos;
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_robots(); ++i) {
    const double d = (agents_[i].perception.torso_pos - ball).head<2>().norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  // the kick-off's first touch (every robot saw the play mode change): somebody touched the
  // ball, the nearest robot is the best guess
  const bool kickoff_touch = agents_[0].perception.touching_ball;
  // a later touch: the ball's velocity jumped near a robot while low (not a bounce in flight)
  const bool jump = fresh && truth_valid_ && best < kTouchReach && ball.z() < kTouchMaxHeight &&
                    (agents_[0].perception.ball_vel - vel_before).norm() > kTouchVelocityJump;
  for (int i = 0; i < num_robots(); ++i) {
    agents_[i].perception.touching_ball = (kickoff_touch || jump) && i == nearest;
  }
}

void SimsparkWorld::PlaceRobot(int robot, double x, double y, double heading_deg, bool noise) {
  KSOBI_CHECK(robot >= 0 && robot < num_robots());
  Agent& ag = agents_[robot];
  if (noise || !config_.trainer) {
    // the server's own beam, in the team's view (mirrored for the right team)
    net::AgentMessage m;
    m.beam = ag.team == Team::kRight ? net::BeamEffector{-x, -y, WrapDeg(heading_deg - 180.0)}
                                     : net::BeamEffector{x, y, heading_deg};
    net::AppendAgentMessage(m, &ag.beam_pending);
  } else {
    net::AgentCommand c;
    c.unum = ag.unum;
    c.team = ag.team == Team::kRight ? net::Side::kRight : net::Side::kLeft;
    c.move = net::AgentMove{x, y, ag.nao.SoleDepth() + 0.015, heading_deg - 90.0};
    std::string t;
    net::AppendTrainerCommand(c, &t);
    QueueTrainer(t);
  }
  // until the monitor reports, the commanded pose stands for the ground truth
  ag.perception.torso_pos = Vec3(x, y, ag.nao.SoleDepth() + 0.015);
  ag.perception.torso_rot = Quat(Eigen::AngleAxisd(DegToRad(heading_deg - 90.0), Vec3::UnitZ()));
}

void SimsparkWorld::PlaceBall(const Vec3& pos, const Vec3& vel) {
  if (!config_.trainer) return;  // a league agent cannot
  net::BallCommand c;
  c.pos = net::Vec3d{pos.x(), pos.y(), pos.z()};
  c.vel = net::Vec3d{vel.x(), vel.y(), vel.z()};
  std::string t;
  net::AppendTrainerCommand(c, &t);
  QueueTrainer(t);
  for (Agent& ag : agents_) {
    ag.perception.ball_pos = pos;
    ag.perception.ball_vel = vel;
  }
  ball_placed_ = link_ != nullptr && link_->monitor.has_full_state();
  if (ball_placed_) {
    const auto& b = link_->monitor.state().ball;
    monitor_ball_at_place_ = Vec3(b[0], b[1], b[2]);
    placed_ball_ = pos;
  }
  last_ball_ = pos;
  last_ball_time_ = time();
  truth_valid_ = true;
}

bool SimsparkWorld::SetJointAngles(int, const robot::JointArray<double>&) { return false; }

void SimsparkWorld::ExpectPlayMode(PlayMode mode) {
  pending_mode_ = mode;
  pending_confirmed_ = false;
  pending_cycles_ = kPendingPlayModeCycles;
  for (Agent& ag : agents_) ag.perception.play_mode = mode;
  referee_.SetPlayMode(mode);
}

void SimsparkWorld::SetPlayMode(PlayMode mode) {
  if (!config_.trainer) return;  // a league agent cannot
  std::string t;
  net::AppendTrainerCommand(net::PlayModeCommand{std::string(PlayModeName(mode))}, &t);
  QueueTrainer(t);
  ExpectPlayMode(mode);
}

void SimsparkWorld::KickOff(Team team) {
  if (!config_.trainer) return;  // a league agent cannot
  std::string t;
  net::AppendTrainerCommand(net::KickOffCommand{ToSide(team)}, &t);
  QueueTrainer(t);
  if (team != Team::kNone)
    ExpectPlayMode(team == Team::kLeft ? PlayMode::kKickOffLeft : PlayMode::kKickOffRight);
}

std::function<std::unique_ptr<Simulator>()> MakeSimsparkFactory(
    std::vector<SimsparkAddress> servers, SimsparkConfig base) {
  KSOBI_CHECK(!servers.empty());
  if (const std::string e = base.Validate(); !e.empty()) throw InputError("simspark config", 0, e);
  auto next = std::make_shared<std::atomic<size_t>>(0);
  return
      [servers = std::move(servers), base = std::move(base), next]() -> std::unique_ptr<Simulator> {
        SimsparkConfig c = base;
        c.address = servers[(*next)++ % servers.size()];
        return std::make_unique<SimsparkWorld>(c);
      };
}

}  // namespace ksobi::sim
