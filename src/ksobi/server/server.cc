#include "ksobi/server/server.h"
#include "ksobi/server/trainer_limits.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <random>
#include <variant>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/robot/joints.h"
#include "ksobi/server/vision.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/see.h"

namespace ksobi::server {

namespace {

void Log(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void Log(const char* fmt, ...) {
  char line[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(line, sizeof line, fmt, args);
  va_end(args);
  std::fprintf(stderr, "ksobi serve: %s\n", line);
}

constexpr double kHearDistance = 50.0;       // m
constexpr size_t kMaxTeamName = 64;          // characters
constexpr int kSnapshotCycles = 25;          // the last good state is at most 0.5 s old
constexpr int kMaxRestoresInARow = 3;        // then the world is reset
constexpr size_t kMaxPendingTrainer = 4096;  // queued while no cycle runs
constexpr auto kInputWindow = std::chrono::milliseconds(20);
constexpr auto kAcceptPause = std::chrono::milliseconds(100);

// a team name: 1..64 printable characters, none of them space, parenthesis or quote
bool IsValidTeamName(std::string_view name) {
  if (name.empty() || name.size() > kMaxTeamName) return false;
  for (char c : name)
    if (c <= ' ' || c >= 127 || c == '(' || c == ')' || c == '"') return false;
  return true;
}

std::string Seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}
constexpr int kHearCapacity = 2;  // a message costs 2, +1 per cycle

// the HJ order of the server's perceptor message (right side before left)
constexpr int kPerceptOrder[robot::kMaxJoints] = {
    robot::kHe1,  robot::kHe2,  robot::kRae1, robot::kRae2, robot::kRae3, robot::kRae4,
    robot::kLae1, robot::kLae2, robot::kLae3, robot::kLae4, robot::kRle1, robot::kRle2,
    robot::kRle3, robot::kRle4, robot::kRle5, robot::kRle6, robot::kRle7, robot::kLle1,
    robot::kLle2, robot::kLle3, robot::kLle4, robot::kLle5, robot::kLle6, robot::kLle7};

using sim::Camera;
using sim::DrawCalibration;
using sim::kSeenParts;

int JointsOfType(int type) { return type == 4 ? robot::kMaxJoints : robot::kNumBaseJoints; }

net::Side ToSide(sim::Team t) {
  return t == sim::Team::kLeft ? net::Side::kLeft
                               : (t == sim::Team::kRight ? net::Side::kRight : net::Side::kNone);
}
sim::Team ToTeam(net::Side s) {
  return s == net::Side::kLeft ? sim::Team::kLeft
                               : (s == net::Side::kRight ? sim::Team::kRight : sim::Team::kNone);
}

// SimSpark's automatic start slot of uniform number `unum`: columns of 16 from the corner
void StartSlot(sim::Team team, int unum, double* x, double* y, double* heading) {
  const int k = unum - 1;
  *x = -sim::kHalfLength + 0.8 + 0.8 * (k / 16);
  *y = 9.2 - 1.2 * (k % 16);
  *heading = 0;
  if (team == sim::Team::kRight) {
    *x = -*x;
    *heading = 180;
  }
}

}  // namespace

// one agent connection (port 3100)
struct Server::Agent {
  int id = 0;
  net::Socket socket;
  net::FrameDecoder decoder;
  std::string out;                  // framed bytes not yet sent
  Clock::time_point last_rx;        // the last complete message
  Clock::time_point last_syn;       // sync mode: the last (syn), or the scene
  Clock::time_point partial_since;  // a message began and is not complete ({} = none)
  size_t window_bytes = 0;          // received in the current input window
  bool drop = false;
  std::string drop_reason;
  bool quiet_drop = false;  // an orderly disconnect (logged only with log_connections)
  // robot
  bool has_scene = false;
  int type = 0;
  int robot = -1;  // index in the world, -1 = not built yet
  int head_body = -1;
  int part_body[5] = {-1, -1, -1, -1, -1};
  Vec3 calibration = Vec3::Zero();
  // team
  sim::Team team = sim::Team::kNone;
  int unum = 0;
  bool announce = false;       // the next GS carries unum and team
  bool place_at_slot = false;  // init accepted: move to the start slot
  std::optional<net::BeamEffector> beam;
  // cycle
  bool syn = false;
  robot::JointArray<double> command{};  // rad/s, the latest of each joint
  int64_t percepts = 0;
  int hear_capacity[2] = {kHearCapacity, kHearCapacity};  // teammates, opponents
  net::PerceptorMessage percept;                          // reused

  explicit Agent(size_t max_frame) : decoder(max_frame) {}
};

// one monitor / trainer connection (port 3200)
struct Server::Monitor {
  int id = 0;
  net::Socket socket;
  net::FrameDecoder decoder;
  std::string out;
  bool drop = false;
  std::string drop_reason;
  bool quiet_drop = false;
  net::MonitorEncoder encoder;
  Clock::time_point partial_since;
  size_t window_bytes = 0;
  int window_commands = 0;

  explicit Monitor(size_t max_frame) : decoder(max_frame) {}
};

std::string ServerConfig::Validate() const {
  if (agent_port < 0 || agent_port > 65535) return "agent_port must be 0..65535";
  if (monitor_port < 0 || monitor_port > 65535) return "monitor_port must be 0..65535";
  if (agent_port != 0 && agent_port == monitor_port) return "agent_port equals monitor_port";
  if (max_agents < 1 || max_agents > 22) return "max_agents must be 1..22";
  if (nao_types.empty()) return "nao_types is empty";
  for (int t : nao_types)
    if (t < 0 || t >= robot::kNumTypes) return "nao_types must be 0..4";
  if (sync_wait_ms < 1) return "sync_wait_ms must be >= 1";
  if (silent_timeout_s < 0) return "silent_timeout_s must be >= 0";
  if (monitor_interval < 1) return "monitor_interval must be >= 1";
  if (max_frame_bytes < 64) return "max_frame_bytes must be >= 64";
  if (max_pending_bytes < 64 * 1024) return "max_pending_bytes must be >= 64 KiB";
  if (max_read_bytes < 1024) return "max_read_bytes must be >= 1 KiB";
  if (max_input_bytes_per_cycle < max_read_bytes)
    return "max_input_bytes_per_cycle must be >= max_read_bytes";
  if (max_trainer_commands_per_cycle < 1) return "max_trainer_commands_per_cycle must be >= 1";
  if (max_agent_connections < max_agents) return "max_agent_connections must be >= max_agents";
  if (max_monitor_connections < 1) return "max_monitor_connections must be >= 1";
  sim::SceneConfig scene;
  scene.robots.clear();
  scene.physics = physics;
  return scene.Validate();
}

Server::Server(ServerConfig config) : config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty()) throw InputError("server", 0, e);
  seed_ = config_.seed;
  if (seed_ == 0) seed_ = (uint64_t{std::random_device{}()} << 32) | std::random_device{}();
  rng_ = Rng(seed_ ^ 0x9e3779b97f4a7c15ULL);  // a stream apart from the world's
  sim::SceneConfig scene;
  scene.robots.clear();
  scene.physics = config_.physics;
  world_ = std::make_unique<sim::MujocoWorld>(sim::WorldModel::Create(scene), seed_);
  // the caps fit the descriptor limit (with room for the listeners, logs and MuJoCo)
  agent_cap_ = config_.max_agent_connections;
  monitor_cap_ = config_.max_monitor_connections;
  rlimit lim{};
  if (::getrlimit(RLIMIT_NOFILE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
    const int budget = static_cast<int>(std::min<rlim_t>(lim.rlim_cur, 1 << 20)) - 32;
    if (agent_cap_ + monitor_cap_ > budget) {
      monitor_cap_ = std::clamp(budget / 8, 1, monitor_cap_);
      agent_cap_ = std::max(config_.max_agents, budget - monitor_cap_);
      Log("descriptor limit %d: at most %d agent and %d monitor connections",
          static_cast<int>(lim.rlim_cur), agent_cap_, monitor_cap_);
    }
  }
  spare_fd_ = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (net::IoResult r = agent_listener_.Listen(config_.host, config_.agent_port, 64); !r.ok()) {
    throw InputError(
        "agent port", config_.agent_port,
        r.Message() + " (" + config_.host + ":" + std::to_string(config_.agent_port) + ")");
  }
  if (net::IoResult r = monitor_listener_.Listen(config_.host, config_.monitor_port, 64); !r.ok()) {
    throw InputError(
        "monitor port", config_.monitor_port,
        r.Message() + " (" + config_.host + ":" + std::to_string(config_.monitor_port) + ")");
  }
  next_tick_ = wait_start_ = window_start_ = last_silence_check_ = Clock::now();
}

Server::~Server() {
  if (spare_fd_ >= 0) ::close(spare_fd_);
}

const std::string& Server::team_name(net::Side side) const {
  return team_names_[static_cast<int>(ToTeam(side))];
}

void Server::LogLimited(RateLimit& limit, const std::string& line, int burst) {
  const auto now = Clock::now();
  if (now - limit.window >= std::chrono::seconds(1)) {
    if (limit.suppressed > 0)
      Log("(%d more log lines like the following held back in the last second)", limit.suppressed);
    limit = RateLimit{now, 0, 0};
  }
  if (limit.lines >= burst) {
    ++limit.suppressed;
    return;
  }
  ++limit.lines;
  Log("%s", line.c_str());
}

int Server::agent_port() const { return agent_listener_.port(); }
int Server::monitor_port() const { return monitor_listener_.port(); }

// ---- network ----

void Server::Poll(int timeout_ms) {
  const auto start = Clock::now();
  if (start - window_start_ >= kInputWindow) ResetInputWindows(start);
  // at the descriptor limit the listeners rest a while (a pending client keeps them readable)
  const bool listen = start >= accept_paused_until_;
  if (!listen) {
    const int rest = static_cast<int>(
        std::chrono::ceil<std::chrono::milliseconds>(accept_paused_until_ - start).count());
    timeout_ms = timeout_ms < 0 ? rest : std::min(timeout_ms, rest);
  }
  poller_.Clear();
  const int agent_l = listen ? poller_.Add(agent_listener_.fd()) : -1;
  const int monitor_l = listen ? poller_.Add(monitor_listener_.fd()) : -1;
  const int first = static_cast<int>(poller_.size());
  for (const auto& a : agents_) poller_.Add(a->socket.fd(), true, !a->out.empty());
  for (const auto& m : monitors_) poller_.Add(m->socket.fd(), true, !m->out.empty());
  poller_.Wait(timeout_ms);
  // the clients polled (Accept below appends new ones); each gets one read of at most
  // max_read_bytes per pass, so that one flooding client cannot starve the others
  const size_t na = agents_.size(), nm = monitors_.size();
  for (size_t i = 0; i < na; ++i) {
    const int k = first + static_cast<int>(i);
    if (poller_.readable(k) || poller_.failed(k)) ReadAgent(*agents_[i]);
  }
  for (size_t i = 0; i < nm; ++i) {
    const int k = first + static_cast<int>(na + i);
    if (poller_.readable(k) || poller_.failed(k)) ReadMonitor(*monitors_[i]);
  }
  if (listen && (poller_.readable(agent_l) || poller_.readable(monitor_l))) Accept();
  Flush();
  const auto now = Clock::now();
  if (now - last_silence_check_ >= std::chrono::milliseconds(100)) CheckSilence(now);
  RemoveDropped();
}

void Server::ResetInputWindows(Clock::time_point now) {
  window_start_ = now;
  for (auto& a : agents_) a->window_bytes = 0;
  for (auto& m : monitors_) {
    m->window_bytes = 0;
    m->window_commands = 0;
  }
}

void Server::Accept() {
  AcceptFrom(agent_listener_, "agent", agents_, agent_cap_);
  AcceptFrom(monitor_listener_, "monitor", monitors_, monitor_cap_);
}

template <typename Client>
void Server::AcceptFrom(net::TcpListener& listener, const char* kind,
                        std::vector<std::unique_ptr<Client>>& clients, int cap) {
  const auto now = Clock::now();
  for (int k = 0; k < 64; ++k) {  // a bounded batch: a connect storm cannot hold a cycle
    net::Socket s;
    const net::IoResult r = listener.Accept(&s);
    if (r.status == net::IoStatus::kWouldBlock) break;
    if (!r.ok()) {
      if (r.error == EMFILE || r.error == ENFILE) {
        // out of descriptors: give the spare one up to accept and close the client, so
        // that it is told at once instead of waiting in the backlog
        if (spare_fd_ >= 0) {
          ::close(spare_fd_);
          net::Socket shed;
          if (listener.Accept(&shed).ok()) ++summary_.refused;
          shed.Close();
          spare_fd_ = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
        }
        accept_paused_until_ = now + kAcceptPause;
      }
      LogLimited(accept_log_, std::string(kind) + " accept failed: " + r.Message());
      break;
    }
    if (static_cast<int>(clients.size()) >= cap) {
      ++summary_.refused;
      LogLimited(refuse_log_, std::string(kind) + " connection refused: " + std::to_string(cap) +
                                  " " + kind + " connections open (the cap)");
      continue;  // s closes here
    }
    auto c = std::make_unique<Client>(config_.max_frame_bytes);
    c->id = next_id_++;
    c->socket = std::move(s);
    if (config_.log_connections)
      LogLimited(client_log_, std::string(kind) + " " + std::to_string(c->id) + " connected", 50);
    if constexpr (std::is_same_v<Client, Agent>) {
      c->last_rx = c->last_syn = now;
      ++summary_.agents_served;
    } else {
      StartMonitor(*c);
      ++summary_.monitors_served;
    }
    clients.push_back(std::move(c));
  }
}

void Server::StartMonitor(Monitor& m) {
  // a full state right away, as SimSpark (also while a sync-mode server waits)
  UpdateMonitorState();
  const size_t begin = net::BeginFrame(&m.out);
  m.encoder.AppendUpdate(monitor_state_, &m.out);
  net::EndFrame(&m.out, begin);
}

namespace {

/// One read of at most `max_read` bytes from a client; hands each complete frame to
/// `on_frame` (which returns false once the client is dropped). `drop(why, quiet)` ends the
/// client on a bad frame, more than `window_max` bytes in the input window, an error or a
/// disconnect. *partial_since tracks a message left incomplete. Returns the frames handled.
/// Shared by the agent and the monitor connections.
template <typename OnFrame, typename Drop>
int ReadFrames(net::Socket& socket, net::FrameDecoder& decoder, size_t max_read, size_t* window,
               size_t window_max, std::chrono::steady_clock::time_point* partial_since,
               OnFrame on_frame, Drop drop) {
  const net::IoResult r = net::Receive(socket, &decoder, max_read);
  *window += r.bytes;
  if (*window > window_max) {
    drop("sent more than " + std::to_string(window_max) + " bytes within one cycle", false);
    return 0;
  }
  int frames = 0;
  std::string_view msg;
  for (;;) {
    const auto st = decoder.Next(&msg);
    if (st == net::FrameDecoder::Status::kFrame) {
      ++frames;
      if (!on_frame(msg)) return frames;
      continue;
    }
    if (st == net::FrameDecoder::Status::kError) {
      drop("bad frame: " + decoder.error(), false);
      return frames;
    }
    break;
  }
  // a message incomplete since its last progress (a dripping client is dropped on it)
  if (decoder.buffered() == 0)
    *partial_since = {};
  else if (frames > 0 || *partial_since == std::chrono::steady_clock::time_point{})
    *partial_since = std::chrono::steady_clock::now();
  if (r.status == net::IoStatus::kOk || r.status == net::IoStatus::kWouldBlock) return frames;
  if (r.status == net::IoStatus::kClosed) {
    if (decoder.buffered() > 0)
      drop("disconnected in the middle of a message", false);
    else
      drop("disconnected", true);
    return frames;
  }
  drop(r.Message(), false);
  return frames;
}

}  // namespace

void Server::ReadAgent(Agent& a) {
  if (a.drop) return;
  const int frames = ReadFrames(
      a.socket, a.decoder, config_.max_read_bytes, &a.window_bytes,
      config_.max_input_bytes_per_cycle, &a.partial_since,
      [&](std::string_view msg) {
        HandleAgentMessage(a, msg);
        return !a.drop;
      },
      [&](const std::string& why, bool quiet) {
        Drop(a, why);
        if (quiet) a.quiet_drop = true;
      });
  if (frames > 0) a.last_rx = Clock::now();
}

void Server::ReadMonitor(Monitor& m) {
  if (m.drop) return;
  ReadFrames(
      m.socket, m.decoder, config_.max_read_bytes, &m.window_bytes,
      config_.max_input_bytes_per_cycle, &m.partial_since,
      [&](std::string_view msg) {
        HandleTrainerMessage(m, msg);
        return !m.drop;
      },
      [&](const std::string& why, bool quiet) {
        Drop(m, why);
        if (quiet) m.quiet_drop = true;
      });
}

void Server::Drop(Agent& a, const std::string& why) {
  if (a.drop) return;
  a.drop = true;
  a.drop_reason = why;
}

void Server::Drop(Monitor& m, const std::string& why) {
  if (m.drop) return;
  m.drop = true;
  m.drop_reason = why;
}

void Server::RemoveDropped() {
  for (auto it = agents_.begin(); it != agents_.end();) {
    Agent& a = **it;
    if (!a.drop) {
      ++it;
      continue;
    }
    if (!a.quiet_drop) {
      ++summary_.dropped;
      LogLimited(client_log_, "agent " + std::to_string(a.id) + " dropped: " + a.drop_reason, 50);
    } else if (config_.log_connections) {
      LogLimited(client_log_, "agent " + std::to_string(a.id) + " left", 50);
    }
    if (a.has_scene) roster_dirty_ = true;
    if (selected_agent_ == a.id) selected_agent_ = -1;
    it = agents_.erase(it);
  }
  for (auto it = monitors_.begin(); it != monitors_.end();) {
    Monitor& m = **it;
    if (!m.drop) {
      ++it;
      continue;
    }
    if (!m.quiet_drop) {
      ++summary_.dropped;
      LogLimited(client_log_, "monitor " + std::to_string(m.id) + " dropped: " + m.drop_reason, 50);
    } else if (config_.log_connections) {
      LogLimited(client_log_, "monitor " + std::to_string(m.id) + " left", 50);
    }
    it = monitors_.erase(it);
  }
  if (config_.free_empty_sides) FreeEmptySides();
}

void Server::FreeEmptySides() {
  for (sim::Team t : {sim::Team::kLeft, sim::Team::kRight}) {
    std::string& name = team_names_[static_cast<int>(t)];
    if (name.empty()) continue;
    bool players = false;
    for (const auto& a : agents_) players = players || (!a->drop && a->team == t);
    if (players) continue;
    if (config_.log_connections) Log("team %s has no players left: its side is free", name.c_str());
    name.clear();
  }
}

void Server::ReleaseTeam(sim::Team team, Monitor* trainer) {
  std::string& name = team_names_[static_cast<int>(team)];
  int players = 0;
  for (const auto& a : agents_) players += !a->drop && a->team == team;
  if (players > 0) {
    const std::string why = "releaseTeam: team " + name + " has " + std::to_string(players) +
                            " player(s); kill them first";
    Log("trainer: refused (%s)", why.c_str());
    if (trainer) trainer->encoder.AddRefusal(why);
    return;
  }
  if (!name.empty()) Log("trainer: team %s released, its side is free", name.c_str());
  name.clear();
}

void Server::Flush() {
  auto flush = [&](net::Socket& s, std::string& out, auto& client) {
    if (out.empty() || client.drop) return;
    const net::IoResult r = net::SendAll(s, out, 0);
    out.erase(0, r.bytes);
    if (r.status == net::IoStatus::kClosed || r.status == net::IoStatus::kError) {
      Drop(client, r.Message());
      client.quiet_drop = r.status == net::IoStatus::kClosed;
    } else if (out.size() > config_.max_pending_bytes) {
      Drop(client, "does not read (" + std::to_string(out.size()) + " bytes pending)");
    }
  };
  for (auto& a : agents_) flush(a->socket, a->out, *a);
  for (auto& m : monitors_) flush(m->socket, m->out, *m);
}

// ---- agent messages ----

void Server::HandleAgentMessage(Agent& a, std::string_view payload) {
  if (const net::ParseStatus st = net::ParseAgentMessage(payload, &parser_, &agent_message_);
      !st.ok()) {
    Drop(a, "bad message: " + st.ToString());
    return;
  }
  const net::AgentMessage& msg = agent_message_;
  if (msg.scene) {
    const int type = msg.scene->robot_type < 0 ? 0 : msg.scene->robot_type;
    int robots = 0;
    for (const auto& o : agents_) robots += o->has_scene && !o->drop;
    if (a.has_scene) {
      Log("agent %d: second scene ignored", a.id);
    } else if (std::find(config_.nao_types.begin(), config_.nao_types.end(), type) ==
               config_.nao_types.end()) {
      Drop(a, "robot type " + std::to_string(type) + " not allowed");
      return;
    } else if (robots >= config_.max_agents) {
      Drop(a, "server full (" + std::to_string(config_.max_agents) + " robots)");
      return;
    } else {
      a.has_scene = true;
      a.last_syn = Clock::now();
      a.type = type;
      a.calibration = DrawCalibration(rng_);
      roster_dirty_ = true;
      if (config_.log_connections) Log("agent %d: robot of type %d", a.id, type);
    }
  }
  if (msg.init) {
    if (!a.has_scene) {
      Log("agent %d: init before scene ignored", a.id);
    } else if (a.team != sim::Team::kNone) {
      Log("agent %d: second init ignored", a.id);
    } else {
      // the first team name seen is Left, the second Right, for the whole run
      const std::string& name = msg.init->team_name;
      if (!IsValidTeamName(name)) {
        Drop(a, "team name of " + std::to_string(name.size()) + " characters refused (1.." +
                    std::to_string(kMaxTeamName) +
                    " printable characters, no space, parenthesis or quote)");
        return;
      }
      sim::Team team = sim::Team::kNone;
      for (sim::Team t : {sim::Team::kLeft, sim::Team::kRight}) {
        std::string& known = team_names_[static_cast<int>(t)];
        if (known == name || known.empty()) {
          known = name;
          team = t;
          break;
        }
      }
      if (team == sim::Team::kNone) {
        Drop(a, "third team '" + name + "' refused");
        return;
      }
      bool used[12] = {};
      for (const auto& o : agents_)
        if (o.get() != &a && !o->drop && o->team == team) used[o->unum] = true;
      int unum = msg.init->unum;
      if (unum == 0) {
        for (int k = 1; k <= 11 && unum == 0; ++k)
          if (!used[k]) unum = k;
      }
      if (unum < 1 || unum > 11 || used[unum]) {
        Drop(a,
             "uniform number " + std::to_string(msg.init->unum) + " not available in team " + name);
        return;
      }
      a.team = team;
      a.unum = unum;
      a.announce = true;
      a.place_at_slot = true;
      roster_dirty_ = true;  // the world's scene carries team and number
      if (config_.log_connections)
        Log("agent %d: %s %d (%s)", a.id, name.c_str(), unum,
            team == sim::Team::kLeft ? "left" : "right");
    }
  }
  if (msg.beam) a.beam = *msg.beam;
  const int nj = JointsOfType(a.type);
  for (const auto& h : msg.hinges) {
    const std::optional<int> j = robot::JointFromName(h.name);
    if (j && *j < nj && std::isfinite(h.velocity)) a.command[*j] = h.velocity;
  }
  if (msg.say && a.has_scene && net::IsValidSayMessage(*msg.say)) {
    // one message per agent and cycle (the last one), so that says_ stays bounded
    auto it =
        std::find_if(says_.begin(), says_.end(), [&](const Say& s) { return s.speaker == a.id; });
    if (it != says_.end())
      it->message = *msg.say;
    else
      says_.push_back({a.id, *msg.say});
  }
  if (msg.syn) {
    a.syn = true;
    a.last_syn = Clock::now();
  }
}

// ---- trainer messages ----

namespace {

// the lists at the top level of a message, counted without parsing it (a flood is refused
// before the parser's work)
int TopLevelLists(std::string_view text) {
  int depth = 0, lists = 0;
  for (char c : text) {
    if (c == '(') lists += depth++ == 0;
    if (c == ')' && depth > 0) --depth;
  }
  return lists;
}

}  // namespace

void Server::HandleTrainerMessage(Monitor& m, std::string_view payload) {
  if (m.window_commands + TopLevelLists(payload) > config_.max_trainer_commands_per_cycle) {
    Drop(m, "sent more than " + std::to_string(config_.max_trainer_commands_per_cycle) +
                " trainer commands within one cycle");
    return;
  }
  int unknown = 0;
  if (const net::ParseStatus st =
          net::ParseTrainerCommands(payload, &parser_, &trainer_commands_, &unknown);
      !st.ok()) {
    Drop(m, "bad trainer message: " + st.ToString());
    return;
  }
  if (unknown > 0) Log("monitor %d: %d unknown command(s) ignored", m.id, unknown);
  m.window_commands += static_cast<int>(trainer_commands_.size());
  if (m.window_commands > config_.max_trainer_commands_per_cycle) {
    Drop(m, "sent more than " + std::to_string(config_.max_trainer_commands_per_cycle) +
                " trainer commands within one cycle");
    return;
  }
  for (auto& c : trainer_commands_) {
    // absurd values would fault the physics and reset the match: refused, and the trainer
    // is told in its next update
    if (const std::string why = CheckTrainerCommand(c); !why.empty()) {
      Log("monitor %d: trainer command refused (%s)", m.id, why.c_str());
      m.encoder.AddRefusal(why);
      continue;
    }
    if (std::holds_alternative<net::ReqFullStateCommand>(c)) {
      m.encoder.RequestFullState();
    } else if (std::holds_alternative<net::KillSimCommand>(c)) {
      Log("monitor %d: killsim", m.id);
      stopped_ = true;
    } else if (const auto* rt = std::get_if<net::ReleaseTeamCommand>(&c)) {
      ReleaseTeam(ToTeam(rt->side), &m);
    } else if (pending_trainer_.size() >= kMaxPendingTrainer) {
      Drop(m, "trainer queue full (" + std::to_string(kMaxPendingTrainer) +
                  " commands wait for a cycle)");
      return;
    } else {
      pending_trainer_.push_back(std::move(c));
    }
  }
}

Server::Agent* Server::FindAgent(net::Side side, int unum) {
  for (auto& a : agents_)
    if (!a->drop && a->robot >= 0 && a->team == ToTeam(side) && a->unum == unum) return a.get();
  return nullptr;
}

void Server::ApplyTrainerCommands() {
  sim::MujocoWorld& w = *world_;
  for (const auto& c : pending_trainer_) {
    if (const auto* pm = std::get_if<net::PlayModeCommand>(&c)) {
      if (const auto mode = sim::PlayModeFromName(pm->mode))
        w.SetPlayMode(*mode);
      else
        Log("trainer: unknown play mode '%s'", pm->mode.c_str());
    } else if (const auto* ko = std::get_if<net::KickOffCommand>(&c)) {
      w.KickOff(ToTeam(ko->side));
    } else if (std::holds_alternative<net::DropBallCommand>(c)) {
      Vec3 pos;
      Quat rot;
      w.BodyPose(w.model().ball_body(), &pos, &rot);
      pos.y() = std::clamp(pos.y(), -sim::kHalfWidth, sim::kHalfWidth);
      pos.x() = std::clamp(pos.x(), -sim::kHalfLength, sim::kHalfLength);
      w.PlaceBall(Vec3(pos.x(), pos.y(), sim::kBallRadius));
      w.SetPlayMode(sim::PlayMode::kPlayOn);
    } else if (const auto* b = std::get_if<net::BallCommand>(&c)) {
      Vec3 pos;
      Quat rot;
      w.BodyPose(w.model().ball_body(), &pos, &rot);
      Vec3 vel = w.num_robots() > 0 ? w.perception(0).ball_vel : Vec3::Zero();
      if (b->pos) pos = Vec3((*b->pos)[0], (*b->pos)[1], (*b->pos)[2]);
      if (b->vel) vel = Vec3((*b->vel)[0], (*b->vel)[1], (*b->vel)[2]);
      w.PlaceBall(pos, vel);
    } else if (const auto* ag = std::get_if<net::AgentCommand>(&c)) {
      Agent* a = FindAgent(ag->team, ag->unum);
      if (!a) {
        Log("trainer: no agent %d of team %s", ag->unum,
            std::string(net::SideName(ag->team)).c_str());
        continue;
      }
      if (ag->move) {
        // the trainer's angle is the model frame's yaw: 0 faces +y
        w.PlaceRobot(a->robot, ag->move->x, ag->move->y, ag->move->rot_deg + 90.0);
      } else if (ag->pos) {
        w.PlaceRobot(a->robot, (*ag->pos)[0], (*ag->pos)[1],
                     sim::Heading(w.perception(a->robot).torso_rot));
      }
    } else if (const auto* sel = std::get_if<net::SelectCommand>(&c)) {
      if (sel->agent.unum && *sel->agent.unum < 0) {
        selected_agent_ = -1;
      } else if (sel->agent.unum) {
        Agent* a = FindAgent(sel->agent.team, *sel->agent.unum);
        selected_agent_ = a ? a->id : -1;
      } else {
        // the next agent after the selected one
        int next = -1;
        for (const auto& a : agents_)
          if (a->robot >= 0 && a->id > selected_agent_) {
            next = a->id;
            break;
          }
        if (next < 0 && !agents_.empty()) next = agents_.front()->id;
        selected_agent_ = next;
      }
    } else if (const auto* k = std::get_if<net::KillCommand>(&c)) {
      Agent* a = nullptr;
      if (k->agent.unum) {
        a = FindAgent(k->agent.team, *k->agent.unum);
      } else {
        for (auto& o : agents_)
          if (o->id == selected_agent_) a = o.get();
      }
      if (a) Drop(*a, "killed by the trainer");
    } else if (std::holds_alternative<net::ReposCommand>(c)) {
      Log("trainer: repos is not supported");
    } else if (const auto* t = std::get_if<net::TimeCommand>(&c)) {
      w.mutable_referee().SetGameTime(t->time);
    } else if (const auto* s = std::get_if<net::ScoreCommand>(&c)) {
      sim::Referee& ref = w.mutable_referee();
      ref.SetScore(s->left.value_or(ref.score_left()), s->right.value_or(ref.score_right()));
    }
  }
  pending_trainer_.clear();
}

// ---- the world ----

void Server::RebuildWorld() {
  roster_dirty_ = false;
  std::vector<Agent*> order;
  for (auto& a : agents_)
    if (!a->drop && a->robot >= 0) order.push_back(a.get());
  std::sort(order.begin(), order.end(), [](Agent* x, Agent* y) { return x->robot < y->robot; });
  for (auto& a : agents_)
    if (!a->drop && a->has_scene && a->robot < 0) order.push_back(a.get());
  sim::SceneConfig scene;
  scene.robots.clear();
  scene.physics = config_.physics;
  for (Agent* a : order) {
    scene.robots.push_back({a->type, a->team == sim::Team::kNone ? sim::Team::kLeft : a->team,
                            a->unum > 0 ? a->unum : 1});
  }
  const auto model = sim::WorldModel::Create(scene);
  auto w = std::make_unique<sim::MujocoWorld>(model, seed_);
  std::vector<int> from(order.size());
  for (size_t i = 0; i < order.size(); ++i) from[i] = order[i]->robot;
  w->CopyStateFrom(*world_, from);
  world_ = std::move(w);
  good_.reset();  // of the old robots
  TakeSnapshot();
  for (size_t i = 0; i < order.size(); ++i) {
    Agent& a = *order[i];
    a.robot = static_cast<int>(i);
    a.head_body = world_->BodyId(a.robot, "head");
    for (int p = 0; p < 5; ++p) a.part_body[p] = world_->BodyId(a.robot, kSeenParts[p]);
    KSOBI_CHECK(a.head_body >= 0);
  }
}

void Server::TakeSnapshot() {
  if (!good_) good_ = std::make_unique<sim::MujocoWorld>(world_->shared_model(), seed_);
  good_->RestorePhysicsFrom(*world_);
  good_cycle_ = world_->cycle();
}

void Server::RecoverFromFault() {
  ++summary_.world_faults;
  const std::string what = world_->fault().what;
  if (good_cycle_ >= 0 && faults_in_a_row_ < kMaxRestoresInARow) {
    ++faults_in_a_row_;
    ++summary_.restored;
    world_->RestorePhysicsFrom(*good_);
    Log("world fault: %s; the robots and the ball are back where they were at cycle %lld, "
        "the game goes on",
        what.c_str(), static_cast<long long>(good_cycle_));
    return;
  }
  Log("world fault: %s; %d faults in a row, the world is reset", what.c_str(),
      faults_in_a_row_ + 1);
  faults_in_a_row_ = 0;
  world_->Reset();
  TakeSnapshot();
}

void Server::ApplyAgentActions() {
  sim::MujocoWorld& w = *world_;
  const sim::PlayMode pm = w.referee().play_mode();
  const bool beam_ok = sim::BeamAllowed(pm);
  for (auto& ap : agents_) {
    Agent& a = *ap;
    if (a.drop || a.robot < 0) continue;
    if (a.place_at_slot) {
      double x, y, h;
      StartSlot(a.team, a.unum, &x, &y, &h);
      w.PlaceRobot(a.robot, x, y, h);
      a.place_at_slot = false;
    }
    if (a.beam) {
      if (beam_ok) {
        // own-team view, clamped to the own half; the right team is mirrored
        double x = std::clamp(a.beam->x, -sim::kHalfLength, 0.0);
        double y = std::clamp(a.beam->y, -sim::kHalfWidth, sim::kHalfWidth);
        double h = a.beam->rot_deg;
        if (a.team == sim::Team::kRight) {
          x = -x;
          y = -y;
          h += 180.0;
        }
        w.PlaceRobot(a.robot, x, y, h, config_.beam_noise);
      }
      a.beam.reset();
    }
    for (int j = 0; j < w.num_joints(a.robot); ++j) w.SetJointVelocity(a.robot, j, a.command[j]);
  }
}

bool Server::AllSynced(int* with_robot) const {
  int n = 0;
  bool all = true;
  for (const auto& a : agents_) {
    if (a->drop || !a->has_scene) continue;
    ++n;
    all = all && a->syn;
  }
  *with_robot = n;
  return all;
}

bool Server::ReadyToStep() const {
  if (stopped_) return false;
  const bool due = !config_.real_time || Clock::now() >= next_tick_;
  if (!config_.sync_mode) return due;
  int n = 0;
  const bool all = AllSynced(&n);
  if (n == 0) return config_.real_time && due;
  return due && all;
}

void Server::StepCycle() {
  RemoveDropped();
  if (roster_dirty_) RebuildWorld();
  ApplyTrainerCommands();
  ApplyAgentActions();
  world_->Step();
  if (world_->fault().active) {
    RecoverFromFault();
  } else {
    faults_in_a_row_ = 0;
    if (world_->cycle() - good_cycle_ >= kSnapshotCycles || good_cycle_ < 0) TakeSnapshot();
  }
  ++summary_.cycles;
  for (auto& a : agents_) a->syn = false;
  SendPercepts();
  says_.clear();
  if (!monitors_.empty() && summary_.cycles % config_.monitor_interval == 0) SendMonitorUpdates();
  Flush();
  const auto now = Clock::now();
  ResetInputWindows(now);
  if (now - last_silence_check_ >= std::chrono::milliseconds(100)) CheckSilence(now);
  if (config_.real_time) {
    next_tick_ += std::chrono::milliseconds(20);
    if (next_tick_ + std::chrono::milliseconds(20) < now) next_tick_ = now;  // drop lost time
  }
  wait_start_ = now;
}

namespace {

// the game state: time, play mode, score, and the agent's number and team once after its init
void SenseGameState(const sim::Referee& ref, std::string_view mode, Server::Agent& a) {
  net::GameStatePerception& gs = a.percept.game_state;
  a.percept.has_game_state = true;
  gs.time = ref.game_time();
  gs.play_mode.assign(mode);
  gs.unum.reset();
  gs.team = net::Side::kNone;
  if (a.announce) {
    gs.unum = a.unum;
    gs.team = ToSide(a.team);
    a.announce = false;
  }
  gs.score_left = ref.score_left();
  gs.score_right = ref.score_right();
}

// the body's own senses: gyro, accelerometer, joint angles (in the server's order), foot forces
void SenseBody(const sim::Perception& p, net::PerceptorMessage& m) {
  if (!m.gyro) m.gyro.emplace();
  if (!m.accelerometer) m.accelerometer.emplace();
  m.gyro->rate_deg_s = {p.gyro.x(), p.gyro.y(), p.gyro.z()};
  m.accelerometer->acceleration = {p.acc.x(), p.acc.y(), p.acc.z()};
  const int nj = p.num_joints;
  m.joints.resize(nj);
  for (int i = 0, k = 0; i < robot::kMaxJoints; ++i) {
    const int j = kPerceptOrder[i];
    if (j >= nj) continue;
    net::HingeJointPerception& hj = m.joints[k++];
    if (hj.name.empty()) hj.name.assign(robot::PerceptorName(j));
    hj.angle_deg = p.joint_deg[j];
  }
  m.force_resistance.clear();
  static constexpr std::string_view kFrpNames[4] = {"lf", "rf", "lf1", "rf1"};
  for (int f = 0; f < 4; ++f) {
    const sim::ForceResistance& fr = p.frp[f];
    if (!fr.contact) continue;
    m.force_resistance.push_back({std::string(kFrpNames[f]),
                                  {fr.point.x(), fr.point.y(), fr.point.z()},
                                  {fr.force.x(), fr.force.y(), fr.force.z()}});
  }
}

}  // namespace

void Server::SendPercepts() {
  const sim::MujocoWorld& w = *world_;
  const std::string_view mode = sim::PlayModeName(w.referee().play_mode());
  for (auto& ap : agents_) {
    Agent& a = *ap;
    if (a.drop || a.robot < 0) continue;
    const sim::Perception& p = w.perception(a.robot);
    net::PerceptorMessage& m = a.percept;
    m.time = w.time();
    SenseGameState(w.referee(), mode, a);
    Hear(a, p);
    SenseBody(p, m);
    m.has_vision = a.percepts % 3 == 0;
    ++a.percepts;
    if (m.has_vision) See(a);
    const size_t begin = net::BeginFrame(&a.out);
    net::AppendPerceptorMessage(m, &a.out, 2, net::GroundTruthOrder::kBeforeLines);
    net::EndFrame(&a.out, begin);
  }
}

void Server::Hear(Agent& a, const sim::Perception& p) {
  // own messages, and within 50 m one teammate and one opponent message per 2 cycles
  const sim::MujocoWorld& w = *world_;
  net::PerceptorMessage& m = a.percept;
  m.hear.clear();
  for (int& c : a.hear_capacity) c = std::min(kHearCapacity, c + 1);
  for (const Say& s : says_) {
    const Agent* sp = nullptr;
    for (const auto& o : agents_)
      if (o->id == s.speaker) sp = o.get();
    if (!sp || sp->robot < 0) continue;
    net::HearPerception h;
    h.team = team_names_[static_cast<int>(sp->team)];
    h.time = w.referee().game_time();
    h.message = s.message;
    if (sp == &a) {
      h.self = true;
    } else {
      Vec3 d = w.perception(sp->robot).torso_pos - p.torso_pos;
      if (d.head<2>().norm() > kHearDistance) continue;
      int& cap = a.hear_capacity[sp->team == a.team ? 0 : 1];
      if (cap < kHearCapacity) continue;
      cap -= kHearCapacity;
      if (a.team == sim::Team::kRight) d = -d;
      h.direction_deg = RadToDeg(std::atan2(d.y(), d.x()));
    }
    m.hear.push_back(std::move(h));
  }
}

void Server::See(Agent& a) {
  // the noise is drawn in this order (landmarks, ball, players, lines): seeded runs repeat
  const sim::MujocoWorld& w = *world_;
  net::VisionPerception& v = a.percept.vision;
  v.Clear();
  Camera cam;
  w.BodyPose(a.head_body, &cam.pos, &cam.rot);
  cam.calibration = a.calibration;
  Vec3 ball;
  Quat rot;
  w.BodyPose(w.model().ball_body(), &ball, &rot);
  std::vector<sim::VisibleRobot> robots;
  for (const auto& op : agents_) {
    const Agent& o = *op;
    if (o.drop || o.robot < 0 || o.team == sim::Team::kNone) continue;
    sim::VisibleRobot r;
    r.team = team_names_[static_cast<int>(o.team)];
    r.unum = o.unum;
    for (int k = 0; k < 5; ++k) {
      r.has[k] = o.part_body[k] >= 0;
      if (r.has[k]) w.BodyPose(o.part_body[k], &r.parts[k], &rot);
    }
    robots.push_back(r);
  }
  sim::SeeScene(cam, ball, robots, rng_, &v.landmarks, &v.ball, &v.players, &v.lines);
  if (config_.ground_truth) SenseGroundTruth(cam, ball, a.team == sim::Team::kRight, &v);
}

void Server::SendMonitorUpdates() {
  UpdateMonitorState();
  for (auto& m : monitors_) {
    if (m->drop) continue;
    const size_t begin = net::BeginFrame(&m->out);
    m->encoder.AppendUpdate(monitor_state_, &m->out);
    net::EndFrame(&m->out, begin);
  }
}

void Server::UpdateMonitorState() {
  const sim::MujocoWorld& w = *world_;
  const sim::Referee& ref = w.referee();
  net::MonitorState& s = monitor_state_;
  s.time = ref.game_time();
  s.play_mode = static_cast<int>(ref.play_mode());
  s.team_left = team_names_[1];
  s.team_right = team_names_[2];
  s.half = ref.half();
  s.score_left = ref.score_left();
  s.score_right = ref.score_right();
  Vec3 ball;
  Quat rot;
  w.BodyPose(w.model().ball_body(), &ball, &rot);
  s.ball = {ball.x(), ball.y(), ball.z()};
  s.robots.clear();
  std::vector<const Agent*> order;
  for (const auto& a : agents_)
    if (!a->drop && a->robot >= 0 && a->team != sim::Team::kNone) order.push_back(a.get());
  std::sort(order.begin(), order.end(),
            [](const Agent* x, const Agent* y) { return x->robot < y->robot; });
  for (const Agent* a : order) {
    const sim::Perception& p = w.perception(a->robot);
    s.robots.push_back({ToSide(a->team), a->unum,
                        net::PoseMatrixFromQuaternion(
                            {p.torso_pos.x(), p.torso_pos.y(), p.torso_pos.z()},
                            {p.torso_rot.w(), p.torso_rot.x(), p.torso_rot.y(), p.torso_rot.z()}),
                        a->type});
  }
}

// ---- driving ----

CycleStatus Server::RunCycle(int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  for (;;) {
    if (stopped_) return CycleStatus::kStopped;
    if (ReadyToStep()) {
      StepCycle();
      return CycleStatus::kStepped;
    }
    const auto now = Clock::now();
    if (timeout_ms >= 0 && now >= deadline) return CycleStatus::kNotReady;
    auto wait = timeout_ms >= 0 ? deadline - now : std::chrono::hours(1);
    if (config_.real_time && next_tick_ > now)
      wait = std::min<Clock::duration>(wait, next_tick_ - now);
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(wait).count();
    Poll(static_cast<int>(std::clamp<int64_t>(ms, 0, 3600 * 1000)));
  }
}

void Server::CheckSilence(Clock::time_point now) {
  last_silence_check_ = now;
  if (config_.silent_timeout_s <= 0) return;
  const auto limit = std::chrono::duration<double>(config_.silent_timeout_s);
  const auto t = [&] { return Seconds(config_.silent_timeout_s); };
  auto incomplete = [&](Clock::time_point since) {
    return since != Clock::time_point{} && now - since > limit;
  };
  for (auto& a : agents_) {
    if (a->drop) continue;
    if (incomplete(a->partial_since))
      Drop(*a, "left a message incomplete for " + t() + " (too slow a sender)");
    else if (now - a->last_rx > limit)
      Drop(*a, a->has_scene ? "silent for " + t() : "sent no scene within " + t());
    else if (config_.sync_mode && a->has_scene && now - a->last_syn > limit)
      Drop(*a, "sent no (syn) for " + t() + " in sync mode");
  }
  for (auto& m : monitors_)
    if (!m->drop && incomplete(m->partial_since))
      Drop(*m, "left a message incomplete for " + t() + " (too slow a sender)");
}

ServeSummary Server::Run(const std::atomic<bool>& stop) {
  while (!stop.load() && !stopped_) {
    const CycleStatus s = RunCycle(50);  // slices, so that the stop flag is seen
    if (s == CycleStatus::kStopped) break;
    if (s == CycleStatus::kStepped) continue;
    CheckSilence(Clock::now());
    RemoveDropped();
    if (!config_.sync_mode) continue;
    int n = 0;
    AllSynced(&n);
    const auto now = Clock::now();
    if (n == 0) {
      wait_start_ = now;
      continue;
    }
    const bool due = !config_.real_time || now >= next_tick_;
    if (due && now - wait_start_ >= std::chrono::milliseconds(config_.sync_wait_ms)) {
      StepCycle();  // as SimSpark after its 1 s wait: run without the missing syns
      ++summary_.forced_cycles;
    }
  }
  summary_.reason = stopped_ ? "killsim" : "stop requested";
  Flush();
  return summary_;
}

}  // namespace ksobi::server
