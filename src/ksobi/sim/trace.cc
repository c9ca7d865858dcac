#include "ksobi/sim/trace.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ksobi/common/check.h"
#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"

namespace ksobi::sim {

// ---- recording ----

TracingWorld::TracingWorld(Simulator& inner, std::string world_label) : inner_(inner) {
  trace_.world = std::move(world_label);
  trace_.robot_type = inner.description(0).type;
  trace_.num_joints = inner.num_joints(0);
}

Trace TracingWorld::TakeTrace() {
  Trace t = std::move(trace_);
  trace_ = Trace{};
  trace_.world = t.world;
  trace_.robot_type = t.robot_type;
  trace_.num_joints = t.num_joints;
  return t;
}

void TracingWorld::Add(TraceEvent e) {
  e.cycle = static_cast<int>(trace_.cycles.size());
  trace_.events.push_back(std::move(e));
}

void TracingWorld::Reset() {
  inner_.Reset();
  command_.fill(0.0);
  Add(TraceEvent{});
}

void TracingWorld::SetJointVelocity(int robot, int joint, double rad_per_s) {
  inner_.SetJointVelocity(robot, joint, rad_per_s);
  // a NaN command is dropped by every world: the previous one stays in force
  if (robot == 0 && std::isfinite(rad_per_s)) command_[joint] = rad_per_s;
}

void TracingWorld::Step() {
  inner_.Step();
  trace_.cycles.push_back(TraceCycle{command_, inner_.perception(0)});
}

void TracingWorld::PlaceRobot(int robot, double x, double y, double heading_deg, bool noise) {
  inner_.PlaceRobot(robot, x, y, heading_deg, noise);
  TraceEvent e;
  e.kind = TraceEvent::Kind::kPlaceRobot;
  e.robot = robot;
  e.x = x;
  e.y = y;
  e.heading_deg = heading_deg;
  e.noise = noise;
  Add(e);
}

void TracingWorld::PlaceBall(const Vec3& pos, const Vec3& vel) {
  inner_.PlaceBall(pos, vel);
  TraceEvent e;
  e.kind = TraceEvent::Kind::kPlaceBall;
  e.pos = pos;
  e.vel = vel;
  Add(e);
}

bool TracingWorld::SetJointAngles(int robot, const robot::JointArray<double>& deg) {
  const bool ok = inner_.SetJointAngles(robot, deg);
  TraceEvent e;
  e.kind = TraceEvent::Kind::kSetJointAngles;
  e.robot = robot;
  e.deg = deg;
  e.applied = ok;
  Add(e);
  if (ok && robot == 0) command_.fill(0.0);  // worlds zero the commands with the angles
  return ok;
}

void TracingWorld::SetPlayMode(PlayMode mode) {
  inner_.SetPlayMode(mode);
  TraceEvent e;
  e.kind = TraceEvent::Kind::kSetPlayMode;
  e.mode = mode;
  Add(e);
}

void TracingWorld::KickOff(Team team) {
  inner_.KickOff(team);
  TraceEvent e;
  e.kind = TraceEvent::Kind::kKickOff;
  e.team = team;
  Add(e);
}

// ---- replay ----

Trace ReplayTrace(const Trace& trace, Simulator& w, const ReplayOptions& options) {
  TracingWorld rec(w, "replay");
  const int nj = std::min(trace.num_joints, w.num_joints(0));
  bool placed = false;
  size_t next_event = 0;
  auto issue_events = [&](int cycle) {
    for (; next_event < trace.events.size() && trace.events[next_event].cycle == cycle;
         ++next_event) {
      const TraceEvent& e = trace.events[next_event];
      switch (e.kind) {
        case TraceEvent::Kind::kReset:
          rec.Reset();
          break;
        case TraceEvent::Kind::kPlaceRobot:
          if (e.robot >= w.num_robots()) break;
          if (e.robot == 0 && !placed && options.match_initial_pose && cycle > 0) {
            rec.SetJointAngles(0, trace.cycles[cycle - 1].perception.joint_deg);
          }
          if (e.robot == 0) placed = true;
          rec.PlaceRobot(e.robot, e.x, e.y, e.heading_deg, e.noise);
          break;
        case TraceEvent::Kind::kPlaceBall:
          rec.PlaceBall(e.pos, e.vel);
          break;
        case TraceEvent::Kind::kSetJointAngles:
          if (e.applied && e.robot < w.num_robots()) rec.SetJointAngles(e.robot, e.deg);
          break;
        case TraceEvent::Kind::kSetPlayMode:
          rec.SetPlayMode(e.mode);
          break;
        case TraceEvent::Kind::kKickOff:
          rec.KickOff(e.team);
          break;
      }
    }
  };
  for (size_t c = 0; c < trace.cycles.size(); ++c) {
    issue_events(static_cast<int>(c));
    if (w.fault().active) break;
    for (int j = 0; j < nj; ++j) rec.SetJointVelocity(0, j, trace.cycles[c].command[j]);
    rec.Step();
  }
  Trace out = rec.TakeTrace();
  out.world = "replay";
  out.note = "open-loop replay of: " + trace.note;
  return out;
}

// ---- comparison ----

namespace {

struct Accumulator {
  double sum_sq = 0;
  ErrorStat s;
  void Add(double err, int cycle) {
    const double a = std::abs(err);
    sum_sq += a * a;
    ++s.count;
    if (a > s.worst || s.worst_cycle < 0) {
      s.worst = a;
      s.worst_cycle = cycle;
    }
  }
  ErrorStat Done() const {
    ErrorStat r = s;
    r.rms = s.count ? std::sqrt(sum_sq / s.count) : 0.0;
    return r;
  }
};

Vec3 Up(const Quat& q) { return q * Vec3::UnitZ(); }

}  // namespace

TraceComparison CompareTraces(const Trace& reference, const Trace& replay, int from_cycle) {
  TraceComparison c;
  const int n = static_cast<int>(std::min(reference.cycles.size(), replay.cycles.size()));
  const int nj = std::min(reference.num_joints, replay.num_joints);
  Accumulator joints, height, tilt, xy, force, ball, gyro, acc;
  std::vector<Accumulator> per_joint(nj);
  int contact_same = 0, contact_total = 0;
  for (int k = std::max(0, from_cycle); k < n; ++k) {
    const Perception& a = reference.cycles[k].perception;
    const Perception& b = replay.cycles[k].perception;
    for (int j = 0; j < nj; ++j) {
      const double e = a.joint_deg[j] - b.joint_deg[j];
      joints.Add(e, k);
      per_joint[j].Add(e, k);
    }
    height.Add(a.torso_pos.z() - b.torso_pos.z(), k);
    const double cosang = std::clamp(Up(a.torso_rot).dot(Up(b.torso_rot)), -1.0, 1.0);
    tilt.Add(std::acos(cosang) * 180.0 / M_PI, k);
    xy.Add((a.torso_pos - b.torso_pos).head<2>().norm(), k);
    for (int f : {kLeftFoot, kRightFoot}) {
      const double fa = a.frp[f].contact ? a.frp[f].force.z() : 0.0;
      const double fb = b.frp[f].contact ? b.frp[f].force.z() : 0.0;
      force.Add(fa - fb, k);
      ++contact_total;
      if (a.frp[f].contact == b.frp[f].contact) ++contact_same;
    }
    ball.Add((a.ball_pos - b.ball_pos).norm(), k);
    for (int i = 0; i < 3; ++i) {
      gyro.Add(a.gyro[i] - b.gyro[i], k);
      acc.Add(a.acc[i] - b.acc[i], k);
    }
    ++c.cycles;
  }
  c.joint_deg = joints.Done();
  c.torso_height = height.Done();
  c.torso_tilt_deg = tilt.Done();
  c.torso_xy = xy.Done();
  c.foot_force_z = force.Done();
  c.ball = ball.Done();
  c.gyro = gyro.Done();
  c.acc = acc.Done();
  c.foot_contact_agreement =
      contact_total ? static_cast<double>(contact_same) / contact_total : 1.0;
  for (const auto& pj : per_joint) c.joint_rms_deg.push_back(pj.Done().rms);
  return c;
}

// ---- text format ----

namespace {

constexpr const char* kMagic = "# ksobi trace 1";

const char* KindName(TraceEvent::Kind k) {
  switch (k) {
    case TraceEvent::Kind::kReset:
      return "reset";
    case TraceEvent::Kind::kPlaceRobot:
      return "place_robot";
    case TraceEvent::Kind::kPlaceBall:
      return "place_ball";
    case TraceEvent::Kind::kSetJointAngles:
      return "set_joint_angles";
    case TraceEvent::Kind::kSetPlayMode:
      return "play_mode";
    case TraceEvent::Kind::kKickOff:
      return "kick_off";
  }
  return "?";
}

const char* TeamName(Team t) {
  return t == Team::kLeft ? "Left" : (t == Team::kRight ? "Right" : "None");
}

// the number of values a cycle row has
int RowWidth(int nj) { return 1 + nj + nj + 3 + 3 + 4 * 7 + 3 + 4 + 3; }

}  // namespace

void WriteTrace(const Trace& t, std::ostream& out) {
  out << std::setprecision(7);  // the wire has 2 decimals; 7 digits keep commands to 1e-6 relative
  out << kMagic << "\n";
  out << "# world " << t.world << "\n";
  std::string note = t.note;
  std::replace(note.begin(), note.end(), '\n', ' ');
  out << "# note " << note << "\n";
  out << "# robot_type " << t.robot_type << "\n";
  out << "# joints " << t.num_joints << "\n";
  for (const TraceEvent& e : t.events) {
    out << "# event " << e.cycle << " " << KindName(e.kind);
    switch (e.kind) {
      case TraceEvent::Kind::kReset:
        break;
      case TraceEvent::Kind::kPlaceRobot:
        out << " " << e.robot << " " << e.x << " " << e.y << " " << e.heading_deg << " "
            << (e.noise ? 1 : 0);
        break;
      case TraceEvent::Kind::kPlaceBall:
        out << " " << e.pos.x() << " " << e.pos.y() << " " << e.pos.z() << " " << e.vel.x() << " "
            << e.vel.y() << " " << e.vel.z();
        break;
      case TraceEvent::Kind::kSetJointAngles:
        out << " " << e.robot << " " << (e.applied ? 1 : 0);
        for (int j = 0; j < t.num_joints; ++j) out << " " << e.deg[j];
        break;
      case TraceEvent::Kind::kSetPlayMode:
        out << " " << PlayModeName(e.mode);
        break;
      case TraceEvent::Kind::kKickOff:
        out << " " << TeamName(e.team);
        break;
    }
    out << "\n";
  }
  // header row
  out << "time";
  for (int j = 0; j < t.num_joints; ++j) out << ",cmd_" << robot::EffectorName(j);
  for (int j = 0; j < t.num_joints; ++j) out << "," << robot::PerceptorName(j);
  out << ",gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z";
  for (const char* f : {"lf", "rf", "lf1", "rf1"}) {
    out << "," << f << "_contact," << f << "_px," << f << "_py," << f << "_pz," << f << "_fx," << f
        << "_fy," << f << "_fz";
  }
  out << ",torso_x,torso_y,torso_z,torso_qw,torso_qx,torso_qy,torso_qz,ball_x,ball_y,ball_z\n";
  for (const TraceCycle& c : t.cycles) {
    const Perception& p = c.perception;
    out << p.time;
    for (int j = 0; j < t.num_joints; ++j) out << "," << c.command[j];
    for (int j = 0; j < t.num_joints; ++j) out << "," << p.joint_deg[j];
    out << "," << p.gyro.x() << "," << p.gyro.y() << "," << p.gyro.z() << "," << p.acc.x() << ","
        << p.acc.y() << "," << p.acc.z();
    for (const ForceResistance& f : p.frp) {
      out << "," << (f.contact ? 1 : 0) << "," << f.point.x() << "," << f.point.y() << ","
          << f.point.z() << "," << f.force.x() << "," << f.force.y() << "," << f.force.z();
    }
    out << "," << p.torso_pos.x() << "," << p.torso_pos.y() << "," << p.torso_pos.z() << ","
        << p.torso_rot.w() << "," << p.torso_rot.x() << "," << p.torso_rot.y() << ","
        << p.torso_rot.z() << "," << p.ball_pos.x() << "," << p.ball_pos.y() << ","
        << p.ball_pos.z() << "\n";
  }
}

void WriteTrace(const Trace& t, const std::string& path) {
  std::ostringstream os;
  WriteTrace(t, os);
  WriteFileAtomic(path, os.str());
}

namespace {

double ParseNumber(const std::string& text, const std::string& name, int line,
                   const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw InputError(name, line, "bad number '" + text + "' for " + what);
  }
  if (!std::isfinite(v)) throw InputError(name, line, what + " is not finite ('" + text + "')");
  return v;
}

// one event line's fields after '# event ': the cycle, the kind and its values
TraceEvent ParseEvent(const std::string& rest, int num_joints, const std::string& name, int ln) {
  std::istringstream es(rest);
  std::vector<std::string> f;
  for (std::string w; es >> w;) f.push_back(w);
  if (f.size() < 2) throw InputError(name, ln, "an event needs a cycle and a kind");
  TraceEvent e;
  e.cycle = static_cast<int>(ParseNumber(f[0], name, ln, "the event's cycle"));
  if (e.cycle < 0) throw InputError(name, ln, "the event's cycle is negative");
  auto num = [&](size_t i, const char* what) {
    if (i >= f.size()) throw InputError(name, ln, std::string("missing ") + what);
    return ParseNumber(f[i], name, ln, what);
  };
  const std::string& kind = f[1];
  if (kind == "reset") {
    e.kind = TraceEvent::Kind::kReset;
  } else if (kind == "place_robot") {
    e.kind = TraceEvent::Kind::kPlaceRobot;
    e.robot = static_cast<int>(num(2, "robot"));
    e.x = num(3, "x");
    e.y = num(4, "y");
    e.heading_deg = num(5, "heading");
    e.noise = num(6, "noise") != 0;
  } else if (kind == "place_ball") {
    e.kind = TraceEvent::Kind::kPlaceBall;
    e.pos = Vec3(num(2, "x"), num(3, "y"), num(4, "z"));
    e.vel = Vec3(num(5, "vx"), num(6, "vy"), num(7, "vz"));
  } else if (kind == "set_joint_angles") {
    e.kind = TraceEvent::Kind::kSetJointAngles;
    e.robot = static_cast<int>(num(2, "robot"));
    e.applied = num(3, "applied") != 0;
    for (int j = 0; j < num_joints; ++j) e.deg[j] = num(4 + j, "joint angle");
  } else if (kind == "play_mode") {
    e.kind = TraceEvent::Kind::kSetPlayMode;
    if (f.size() < 3) throw InputError(name, ln, "missing play mode");
    const auto m = PlayModeFromName(f[2]);
    if (!m) throw InputError(name, ln, "unknown play mode '" + f[2] + "'");
    e.mode = *m;
  } else if (kind == "kick_off") {
    e.kind = TraceEvent::Kind::kKickOff;
    if (f.size() < 3) throw InputError(name, ln, "missing team");
    e.team = f[2] == "Left" ? Team::kLeft : f[2] == "Right" ? Team::kRight : Team::kNone;
  } else {
    throw InputError(name, ln, "unknown event '" + kind + "'");
  }
  if (e.robot < 0) throw InputError(name, ln, "negative robot index");
  return e;
}

// a '#' line: the world, note, robot type, joints and events go into t; other comments are
// ignored
void ParseCommentLine(const std::string& line, const std::string& name, int ln, Trace& t) {
  std::istringstream is(line.substr(1));
  std::string key;
  is >> key;
  std::string rest;
  std::getline(is, rest);
  if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
  if (key == "world") {
    t.world = rest;
  } else if (key == "note") {
    t.note = rest;
  } else if (key == "robot_type" || key == "joints") {
    const double v = ParseNumber(rest, name, ln, key);
    if (key == "robot_type") {
      if (v < 0 || v > 4 || v != std::floor(v))
        throw InputError(name, ln, "robot_type must be 0..4");
      t.robot_type = static_cast<int>(v);
    } else {
      if (v != 22 && v != 24) throw InputError(name, ln, "joints must be 22 or 24");
      t.num_joints = static_cast<int>(v);
    }
  } else if (key == "event") {
    t.events.push_back(ParseEvent(rest, t.num_joints, name, ln));
  }
}

// one cycle row: the time, the commands and the perception, in WriteTrace's column order
TraceCycle ParseCycleRow(const std::string& line, int nj, const std::string& name, int ln) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  if (static_cast<int>(f.size()) != RowWidth(nj)) {
    throw InputError(name, ln,
                     "a cycle row has " + std::to_string(f.size()) + " values, expected " +
                         std::to_string(RowWidth(nj)));
  }
  size_t i = 0;
  auto next = [&](const char* what) { return ParseNumber(f[i++], name, ln, what); };
  TraceCycle c;
  Perception& p = c.perception;
  p.num_joints = nj;
  p.time = next("time");
  for (int j = 0; j < nj; ++j) c.command[j] = next("a command");
  for (int j = 0; j < nj; ++j) p.joint_deg[j] = next("a joint angle");
  for (int k = 0; k < 3; ++k) p.gyro[k] = next("gyro");
  for (int k = 0; k < 3; ++k) p.acc[k] = next("acc");
  for (ForceResistance& fr : p.frp) {
    fr.contact = next("contact") != 0;
    for (int k = 0; k < 3; ++k) fr.point[k] = next("contact point");
    for (int k = 0; k < 3; ++k) fr.force[k] = next("force");
  }
  for (int k = 0; k < 3; ++k) p.torso_pos[k] = next("torso position");
  const double qw = next("torso quaternion"), qx = next("torso quaternion"),
               qy = next("torso quaternion"), qz = next("torso quaternion");
  p.torso_rot = Quat(qw, qx, qy, qz);
  if (std::abs(p.torso_rot.norm() - 1.0) > 1e-3) {
    throw InputError(name, ln, "the torso quaternion is not a unit quaternion");
  }
  p.torso_rot.normalize();
  for (int k = 0; k < 3; ++k) p.ball_pos[k] = next("ball position");
  return c;
}

}  // namespace

Trace ReadTrace(std::istream& in, const std::string& name) {
  Trace t;
  std::string line;
  int ln = 0;
  if (!std::getline(in, line) || line != kMagic) {
    throw InputError(name, 1, std::string("not a ksobi trace (expected '") + kMagic + "')");
  }
  ++ln;
  bool header = false;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      ParseCommentLine(line, name, ln, t);
      continue;
    }
    if (!header) {  // the column names
      if (line.rfind("time,", 0) != 0)
        throw InputError(name, ln, "expected the header row 'time,...'");
      header = true;
      continue;
    }
    t.cycles.push_back(ParseCycleRow(line, t.num_joints, name, ln));
  }
  if (!header) throw InputError(name, ln, "no header row: a truncated trace");
  for (const TraceEvent& e : t.events) {
    if (e.cycle > static_cast<int>(t.cycles.size())) {
      throw InputError(name, 0,
                       "an event at cycle " + std::to_string(e.cycle) + " after the last of " +
                           std::to_string(t.cycles.size()) + " cycles");
    }
  }
  return t;
}

Trace ReadTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the trace");
  return ReadTrace(in, path);
}

}  // namespace ksobi::sim
