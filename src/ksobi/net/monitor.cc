#include "ksobi/net/monitor.h"

#include <charconv>
#include <cmath>

#include "ksobi/common/check.h"

namespace ksobi::net {

namespace {

constexpr std::string_view kBallModel = "models/soccerball.obj";
// rcssserver3d 0.7.3 loads the torso mesh models/naobody<type>.obj (nao_hetero.rsg); older
// ksobi servers sent models/naobodyT.obj: any models/naobody*.obj is a torso
constexpr std::string_view kTorsoModelPrefix = "models/naobody";
constexpr std::string_view kTorsoModelSuffix = ".obj";

bool IsTorsoModel(std::string_view m) {
  return m.size() >= kTorsoModelPrefix.size() + kTorsoModelSuffix.size() &&
         m.substr(0, kTorsoModelPrefix.size()) == kTorsoModelPrefix &&
         m.substr(m.size() - kTorsoModelSuffix.size()) == kTorsoModelSuffix;
}
constexpr double kDeltaThreshold = 0.005;  // a transform entry must move more to be resent
constexpr int kSignificant = 6;            // digits of the stream's numbers

struct EnvField {
  std::string_view name;
  double MonitorEnvironment::*field;
};

// the environment header in the server's order
constexpr EnvField kEnvFields[] = {
    {"FieldLength", &MonitorEnvironment::field_length},
    {"FieldWidth", &MonitorEnvironment::field_width},
    {"FieldHeight", &MonitorEnvironment::field_height},
    {"GoalWidth", &MonitorEnvironment::goal_width},
    {"GoalDepth", &MonitorEnvironment::goal_depth},
    {"GoalHeight", &MonitorEnvironment::goal_height},
    {"BorderSize", &MonitorEnvironment::border_size},
    {"FreeKickDistance", &MonitorEnvironment::free_kick_distance},
    {"WaitBeforeKickOff", &MonitorEnvironment::wait_before_kick_off},
    {"AgentRadius", &MonitorEnvironment::agent_radius},
    {"BallRadius", &MonitorEnvironment::ball_radius},
    {"BallMass", &MonitorEnvironment::ball_mass},
    {"RuleGoalPauseTime", &MonitorEnvironment::rule_goal_pause_time},
    {"RuleKickInPauseTime", &MonitorEnvironment::rule_kick_in_pause_time},
    {"RuleHalfTime", &MonitorEnvironment::rule_half_time},
    {"PassModeMinOppBallDist", &MonitorEnvironment::pass_mode_min_opp_ball_dist},
    {"PassModeDuration", &MonitorEnvironment::pass_mode_duration},
};

ParseStatus Bad(Sexp at, const char* detail) { return MalformedAt(at, detail); }

bool ReadVec3(Sexp list, Vec3d* v) { return ReadNumbers(list, v->data(), 3); }

// the trainer protocol's spelling
std::string_view TrainerSideName(Side side) {
  switch (side) {
    case Side::kLeft:
      return "Left";
    case Side::kRight:
      return "Right";
    case Side::kNone:
      break;
  }
  return "None";
}

Matrix4 BallMatrix(const Vec3d& p) {
  Matrix4 m = kIdentityMatrix;
  m[12] = p[0];
  m[13] = p[1];
  m[14] = p[2];
  return m;
}

bool Moved(const Matrix4& a, const Matrix4& b) {
  for (int i = 0; i < 16; ++i)
    if (!(std::fabs(a[i] - b[i]) <= kDeltaThreshold)) return true;  // NaN counts as moved
  return false;
}

bool SameRobots(const std::vector<MonitorRobot>& a, const std::vector<MonitorRobot>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].team != b[i].team || a[i].unum != b[i].unum) return false;
  return true;
}

void WriteSlt(SexpWriter& w, const Matrix4& m) {
  w.Open("SLT");
  for (double v : m) w.General(v, kSignificant);
  w.Close();
}

void WriteVisible(SexpWriter& w) { w.Open("setVisible").Int(1).Close(); }

// per-update predicates; all of them when `sent` is null, else only those that changed
void WritePredicates(SexpWriter& w, const MonitorState& s, const MonitorState* sent) {
  w.Open("time").General(s.time, kSignificant).Close();
  if (!s.team_left.empty() && (!sent || s.team_left != sent->team_left))
    w.AtomList("team_left", s.team_left);
  if (!s.team_right.empty() && (!sent || s.team_right != sent->team_right))
    w.AtomList("team_right", s.team_right);
  if (!sent || s.half != sent->half) w.IntList("half", s.half);
  if (!sent || s.score_left != sent->score_left) w.IntList("score_left", s.score_left);
  if (!sent || s.score_right != sent->score_right) w.IntList("score_right", s.score_right);
  if (!sent || s.play_mode != sent->play_mode) w.IntList("play_mode", s.play_mode);
}

void RememberPredicates(const MonitorState& s, MonitorState* sent) {
  sent->time = s.time;
  if (!s.team_left.empty()) sent->team_left = s.team_left;
  if (!s.team_right.empty()) sent->team_right = s.team_right;
  sent->half = s.half;
  sent->score_left = s.score_left;
  sent->score_right = s.score_right;
  sent->play_mode = s.play_mode;
}

// "(load MODEL ...)" of a mesh node -> MODEL
std::string_view MeshModel(Sexp nd) {
  const Sexp model = nd.Find("load").child(1);
  return model.is_atom() ? model.text() : std::string_view();
}

// "matNum7" -> 7 for prefix "matNum"; false when `t` is not prefix + a number
bool NumberAfter(std::string_view t, std::string_view prefix, int* n) {
  if (t.size() <= prefix.size() || t.substr(0, prefix.size()) != prefix) return false;
  const auto r = std::from_chars(t.data() + prefix.size(), t.data() + t.size(), *n);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

// team, number and type from the materials matLeft / matRight / matNumN / matTypeN
void ReadRobotMaterials(Sexp nd, MonitorRobot* robot) {
  for (Sexp c : nd.children()) {
    if (c.head() != "resetMaterials" && c.head() != "sMat") continue;
    for (Sexp a : c.children()) {
      const std::string_view t = a.text();
      if (t == "matLeft") robot->team = Side::kLeft;
      if (t == "matRight") robot->team = Side::kRight;
      int n = 0;
      if (NumberAfter(t, "matNum", &n)) robot->unum = n;
      if (NumberAfter(t, "matType", &n)) robot->type = n;
    }
  }
}

bool ReadMatrix(Sexp slt, Matrix4* m) {
  Matrix4 v;
  if (!ReadNumbers(slt, v.data(), 16)) return false;
  *m = v;
  return true;
}

}  // namespace

int PlayModeIndex(std::string_view name) {
  for (size_t i = 0; i < kPlayModeNames.size(); ++i)
    if (kPlayModeNames[i] == name) return static_cast<int>(i);
  return -1;
}

Matrix4 PoseMatrix(const Vec3d& p, const std::array<double, 9>& r) {
  // column-major: m[col * 4 + row]
  return {r[0], r[3], r[6], 0, r[1], r[4], r[7], 0, r[2], r[5], r[8], 0, p[0], p[1], p[2], 1};
}

Matrix4 PoseMatrixFromQuaternion(const Vec3d& p, const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return PoseMatrix(p, {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
}

Matrix4 Multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  return c;
}

// ---- trainer commands ----

namespace {

void WriteAgentRef(SexpWriter& w, const AgentRef& a) {
  if (a.unum) w.IntList("unum", *a.unum);
  if (a.team != Side::kNone) w.AtomList("team", TrainerSideName(a.team));
}

struct CommandWriter {
  SexpWriter& w;
  int d;

  void operator()(const PlayModeCommand& c) { w.AtomList("playMode", c.mode); }
  void operator()(const KickOffCommand& c) { w.AtomList("kickOff", TrainerSideName(c.side)); }
  void operator()(const DropBallCommand&) { w.Open("dropBall").Close(); }
  void operator()(const BallCommand& c) {
    w.Open("ball");
    if (c.pos) Vec("pos", *c.pos);
    if (c.vel) Vec("vel", *c.vel);
    w.Close();
  }
  void operator()(const AgentCommand& c) {
    w.Open("agent").IntList("unum", c.unum).AtomList("team", TrainerSideName(c.team));
    if (c.pos) Vec("pos", *c.pos);
    if (c.move)
      w.Open("move")
          .Fixed(c.move->x, d)
          .Fixed(c.move->y, d)
          .Fixed(c.move->z, d)
          .Fixed(c.move->rot_deg, d)
          .Close();
    if (c.battery) w.FixedList("battery", *c.battery, d);
    if (c.temperature) w.FixedList("temperature", *c.temperature, d);
    w.Close();
  }
  void operator()(const SelectCommand& c) { Ref("select", c.agent); }
  void operator()(const KillCommand& c) { Ref("kill", c.agent); }
  void operator()(const ReposCommand& c) { Ref("repos", c.agent); }
  void operator()(const TimeCommand& c) { w.FixedList("time", c.time, d); }
  void operator()(const ScoreCommand& c) {
    w.Open("score");
    if (c.left) w.IntList("left", *c.left);
    if (c.right) w.IntList("right", *c.right);
    w.Close();
  }
  void operator()(const ReqFullStateCommand&) { w.Open("reqfullstate").Close(); }
  void operator()(const GetAckCommand&) { w.Open("getAck").Close(); }
  void operator()(const ReleaseTeamCommand& c) {
    w.AtomList("releaseTeam", TrainerSideName(c.side));
  }
  void operator()(const KillSimCommand&) { w.Open("killsim").Close(); }

  void Vec(std::string_view name, const Vec3d& v) {
    w.Open(name).Fixed(v[0], d).Fixed(v[1], d).Fixed(v[2], d).Close();
  }
  void Ref(std::string_view name, const AgentRef& a) {
    w.Open(name);
    WriteAgentRef(w, a);
    w.Close();
  }
};

ParseStatus ReadTeam(Sexp c, Side* team) {
  std::string_view t;
  std::optional<Side> side;
  if (!ReadAtom(c, &t) || !(side = SideFromName(t))) return Bad(c, "expected (team Left|Right)");
  *team = *side;
  return ParseStatus::Ok();
}

ParseStatus ReadAgentRef(Sexp e, AgentRef* a) {
  for (Sexp c : e.children()) {
    if (c.head() == "unum") {
      int n = 0;
      if (!ReadInt(c, &n)) return Bad(c, "expected (unum N)");
      a->unum = n;
    } else if (c.head() == "team") {
      if (ParseStatus st = ReadTeam(c, &a->team); !st.ok()) return st;
    }
  }
  return ParseStatus::Ok();
}

ParseStatus ParseAgentCommand(Sexp e, AgentCommand* a) {
  bool has_unum = false;
  for (Sexp c : e.children()) {
    const std::string_view h = c.head();
    if (h == "unum") {
      if (!ReadInt(c, &a->unum)) return Bad(c, "agent: expected (unum N)");
      has_unum = true;
    } else if (h == "team") {
      if (ParseStatus st = ReadTeam(c, &a->team); !st.ok()) return st;
    } else if (h == "pos") {
      Vec3d p;
      if (!ReadVec3(c, &p)) return Bad(c, "agent: expected (pos X Y Z)");
      a->pos = p;
    } else if (h == "move") {
      double v[4];
      if (!ReadNumbers(c, v, 4)) return Bad(c, "agent: expected (move X Y Z ROT)");
      a->move = AgentMove{v[0], v[1], v[2], v[3]};
    } else if (h == "battery" || h == "temperature") {
      double v = 0;
      if (!ReadDouble(c, &v)) return Bad(c, "agent: expected (battery B) / (temperature T)");
      (h == "battery" ? a->battery : a->temperature) = v;
    }
  }
  if (!has_unum || a->team == Side::kNone) return Bad(e, "agent: (unum N) and (team T) required");
  return ParseStatus::Ok();
}

}  // namespace

void AppendTrainerCommand(const TrainerCommand& command, std::string* out, int decimals) {
  SexpWriter w(out);
  w.set_space_between_lists(false);
  std::visit(CommandWriter{w, decimals}, command);
}

ParseStatus ParseTrainerCommands(std::string_view text, SexpParser* parser,
                                 std::vector<TrainerCommand>* out, int* unknown) {
  out->clear();
  if (unknown) *unknown = 0;
  if (ParseStatus st = parser->Parse(text); !st.ok()) return st;
  for (Sexp e : parser->roots()) {
    const std::string_view h = e.head();
    if (h == "playMode") {
      std::string_view mode;
      if (!ReadAtom(e, &mode)) return Bad(e, "playMode: expected (playMode MODE)");
      out->push_back(PlayModeCommand{std::string(mode)});
    } else if (h == "kickOff") {
      std::string_view side;
      if (!ReadAtom(e, &side)) return Bad(e, "kickOff: expected (kickOff Left|Right|None)");
      KickOffCommand k;
      if (const auto s = SideFromName(side)) {
        k.side = *s;
      } else if (side != "None" && side != "none") {
        return Bad(e, "kickOff: expected Left, Right or None");
      }
      out->push_back(k);
    } else if (h == "dropBall") {
      out->push_back(DropBallCommand{});
    } else if (h == "ball") {
      BallCommand b;
      for (Sexp c : e.children()) {
        if (c.head() != "pos" && c.head() != "vel") continue;
        Vec3d v;
        if (!ReadVec3(c, &v)) return Bad(c, "ball: expected (pos X Y Z) / (vel X Y Z)");
        (c.head() == "pos" ? b.pos : b.vel) = v;
      }
      if (!b.pos && !b.vel) return Bad(e, "ball: expected (pos X Y Z) and/or (vel X Y Z)");
      out->push_back(b);
    } else if (h == "agent") {
      AgentCommand a;
      if (ParseStatus st = ParseAgentCommand(e, &a); !st.ok()) return st;
      out->push_back(a);
    } else if (h == "select" || h == "kill" || h == "repos") {
      AgentRef a;
      if (ParseStatus st = ReadAgentRef(e, &a); !st.ok()) return st;
      if (h == "select") out->push_back(SelectCommand{a});
      if (h == "kill") out->push_back(KillCommand{a});
      if (h == "repos") out->push_back(ReposCommand{a});
    } else if (h == "time") {
      double t = 0;
      if (!ReadDouble(e, &t)) return Bad(e, "time: expected (time T)");
      out->push_back(TimeCommand{t});
    } else if (h == "score") {
      ScoreCommand s;
      for (Sexp c : e.children()) {
        if (c.head() != "left" && c.head() != "right") continue;
        int n = 0;
        if (!ReadInt(c, &n)) return Bad(c, "score: expected (left A) / (right B)");
        (c.head() == "left" ? s.left : s.right) = n;
      }
      out->push_back(s);
    } else if (h == "reqfullstate") {
      out->push_back(ReqFullStateCommand{});
    } else if (h == "getAck") {
      out->push_back(GetAckCommand{});
    } else if (h == "releaseTeam") {
      std::string_view side;
      const auto s = ReadAtom(e, &side) ? SideFromName(side) : std::nullopt;
      if (!s) return Bad(e, "releaseTeam: expected (releaseTeam Left|Right)");
      out->push_back(ReleaseTeamCommand{*s});
    } else if (h == "killsim") {
      out->push_back(KillSimCommand{});
    } else if (h.empty()) {
      return Bad(e, "command without a name");
    } else if (unknown) {
      ++*unknown;
    }
  }
  return ParseStatus::Ok();
}

// ---- encoder ----

MonitorEncoder::MonitorEncoder(MonitorEnvironment environment)
    : environment_(std::move(environment)) {}

bool MonitorEncoder::AppendUpdate(const MonitorState& state, std::string* out) {
  if (need_full_ || !SameRobots(state.robots, sent_.robots)) {
    AppendFullState(state, out);
    return true;
  }
  AppendDelta(state, out);
  return false;
}

void MonitorEncoder::AppendFullState(const MonitorState& s, std::string* out) {
  SexpWriter w(out);
  w.set_space_between_lists(false);
  w.Open();
  for (const EnvField& f : kEnvFields)
    w.Open(f.name).General(environment_.*f.field, kSignificant).Close();
  w.Open("play_modes");
  for (const std::string& m : environment_.play_modes) w.Atom(m);
  w.Close();
  WritePredicates(w, s, nullptr);
  WriteRefusals(w);
  w.Close();
  w.Open("RSG").Int(0).Int(1).Close();

  w.set_space_between_lists(true);
  w.Open();
  const Matrix4 ball = BallMatrix(s.ball);
  const double r = environment_.ball_radius;
  w.Open("nd").Atom("TRF");
  WriteSlt(w, ball);
  w.Open("nd").Atom("SMN");
  WriteVisible(w);
  w.AtomList("load", kBallModel);
  w.Open("sSc").General(r, kSignificant).General(r, kSignificant).General(r, kSignificant).Close();
  w.Close().Close();
  for (const MonitorRobot& robot : s.robots) {
    w.Open("nd").Atom("TRF");
    WriteSlt(w, robot.torso);
    w.Open("nd").Atom("TRF");
    WriteSlt(w, kIdentityMatrix);
    w.Open("nd").Atom("StaticMesh");
    WriteVisible(w);
    // as rcssserver3d 0.7.3: (load models/naobody0.obj) (sSc 0.1 0.1 0.1)
    // (resetMaterials matNum1 matLeft matType0 naowhite)
    const std::string model = std::string(kTorsoModelPrefix) + std::to_string(robot.type) +
                              std::string(kTorsoModelSuffix);
    w.AtomList("load", model);
    w.Open("sSc").General(0.1).General(0.1).General(0.1).Close();
    w.Open("resetMaterials");
    w.Atom("matNum" + std::to_string(robot.unum));
    if (robot.team != Side::kNone) w.Atom(robot.team == Side::kLeft ? "matLeft" : "matRight");
    w.Atom("matType" + std::to_string(robot.type));
    w.Atom("naowhite");
    w.Close();
    w.Close().Close().Close();
  }
  w.Close();

  sent_ = s;
  ball_sent_ = ball;
  need_full_ = false;
  first_delta_ = true;
}

void MonitorEncoder::AddRefusal(std::string_view why) {
  if (refusals_.size() < kMaxNotices)
    refusals_.emplace_back(why);
  else
    ++refusals_dropped_;
}

void MonitorEncoder::WriteRefusals(SexpWriter& w) {
  // words as atoms: every byte that could end an atom becomes '_'
  for (const std::string& why : refusals_) {
    w.Open("refused");
    std::string word;
    for (size_t i = 0; i <= why.size(); ++i) {
      const char c = i < why.size() ? why[i] : ' ';
      if (c == ' ') {
        if (!word.empty()) w.Atom(word);
        word.clear();
      } else {
        const bool plain = c > ' ' && c < 127 && c != '(' && c != ')' && c != '"' && c != ';';
        word += plain ? c : '_';
      }
    }
    w.Close();
  }
  if (refusals_dropped_ > 0)
    w.Open("refused").Int(refusals_dropped_).Atom("more").Atom("refusals").Close();
  refusals_.clear();
  refusals_dropped_ = 0;
}

void MonitorEncoder::AppendDelta(const MonitorState& s, std::string* out) {
  SexpWriter w(out);
  w.set_space_between_lists(false);
  w.Open();
  WritePredicates(w, s, &sent_);
  WriteRefusals(w);
  w.Close();
  w.Open("RDS").Int(0).Int(1).Close();

  w.set_space_between_lists(true);
  w.Open();
  const Matrix4 ball = BallMatrix(s.ball);
  w.Open("nd");
  if (Moved(ball, ball_sent_)) {
    WriteSlt(w, ball);
    ball_sent_ = ball;
  }
  w.Open("nd").Atom("SMN");
  if (first_delta_) WriteVisible(w);
  w.Close().Close();
  for (size_t i = 0; i < s.robots.size(); ++i) {
    w.Open("nd");
    Matrix4& sent = sent_.robots[i].torso;
    if (Moved(s.robots[i].torso, sent)) {
      WriteSlt(w, s.robots[i].torso);
      sent = s.robots[i].torso;
    }
    w.Open("nd").Open("nd").Atom("StaticMesh");
    if (first_delta_) WriteVisible(w);
    w.Close().Close().Close();
  }
  w.Close();

  RememberPredicates(s, &sent_);
  first_delta_ = false;
}

// ---- decoder ----

MonitorDecoder::MonitorDecoder(SexpLimits limits) : parser_(limits) {}

std::string_view MonitorDecoder::play_mode_name() const {
  const int i = state_.play_mode;
  if (i < 0 || static_cast<size_t>(i) >= environment_.play_modes.size()) return {};
  return environment_.play_modes[i];
}

ParseStatus MonitorDecoder::Parse(std::string_view message) {
  if (ParseStatus st = parser_.Parse(message); !st.ok()) return st;
  Sexp parts[3];
  int n = 0;
  for (Sexp r : parser_.roots()) {
    if (n == 3) return Bad(r, "monitor message: more than (predicates)(RSG|RDS 0 1)(scene)");
    parts[n++] = r;
  }
  if (n != 3)
    return Bad(n > 0 ? parts[n - 1] : Sexp(),
               "monitor message: expected (predicates)(RSG|RDS 0 1)(scene)");
  const std::string_view kind = parts[1].head();
  if (kind != "RSG" && kind != "RDS") return Bad(parts[1], "expected (RSG 0 1) or (RDS 0 1)");
  if (ParseStatus st = ParsePredicates(parts[0]); !st.ok()) return st;
  const bool full = kind == "RSG";
  if (full) {
    if (ParseStatus st = ParseFullScene(parts[2]); !st.ok()) return st;
  } else if (has_full_state_) {
    if (ParseStatus st = ParseDeltaScene(parts[2]); !st.ok()) {
      has_full_state_ = false;
      return st;
    }
  }
  last_was_full_ = full;
  return ParseStatus::Ok();
}

ParseStatus MonitorDecoder::ParsePredicates(Sexp list) {
  refusals_.clear();
  for (Sexp c : list.children()) {
    const std::string_view h = c.head();
    if (h.empty()) return Bad(c, "predicates: expected (NAME VALUE ...) lists");
    bool ok = true;
    if (h == "time") {
      ok = ReadDouble(c, &state_.time);
    } else if (h == "play_mode") {
      ok = ReadInt(c, &state_.play_mode);
    } else if (h == "score_left") {
      ok = ReadInt(c, &state_.score_left);
    } else if (h == "score_right") {
      ok = ReadInt(c, &state_.score_right);
    } else if (h == "half") {
      ok = ReadInt(c, &state_.half);
    } else if (h == "team_left" || h == "team_right") {
      std::string_view name;
      ok = ReadAtom(c, &name);
      if (ok) (h == "team_left" ? state_.team_left : state_.team_right).assign(name);
    } else if (h == "play_modes") {
      environment_.play_modes.clear();
      int i = 0;
      for (Sexp m : c.children())
        if (i++ > 0) {
          if (!m.is_atom()) return Bad(m, "play_modes: expected names");
          environment_.play_modes.emplace_back(m.text());
        }
    } else if (h == "refused") {
      std::string why;
      int i = 0;
      for (Sexp m : c.children())
        if (i++ > 0 && m.is_atom()) why.append(why.empty() ? "" : " ").append(m.text());
      refusals_.push_back(std::move(why));
    } else {
      for (const EnvField& f : kEnvFields)
        if (h == f.name) ok = ReadDouble(c, &(environment_.*f.field));
      // other predicates (pass-mode timers, fouls, ...) are skipped
    }
    if (!ok) return Bad(c, "predicates: a known predicate with a bad value");
  }
  return ParseStatus::Ok();
}

int MonitorDecoder::TransformAncestor(int node) const {
  for (int p = nodes_[node].parent; p >= 0; p = nodes_[p].parent)
    if (nodes_[p].transform) return p;
  return -1;
}

Matrix4 MonitorDecoder::World(int node) const {
  Matrix4 m = nodes_[node].local;
  for (int p = nodes_[node].parent; p >= 0; p = nodes_[p].parent)
    if (nodes_[p].transform) m = Multiply(nodes_[p].local, m);
  return m;
}

void MonitorDecoder::UpdatePoses() {
  if (ball_node_ >= 0) {
    const Matrix4 m = World(ball_node_);
    state_.ball = {m[12], m[13], m[14]};
  }
  for (size_t i = 0; i < torso_nodes_.size(); ++i) state_.robots[i].torso = World(torso_nodes_[i]);
}

ParseStatus MonitorDecoder::ParseFullScene(Sexp list) {
  nodes_.clear();
  ball_node_ = -1;
  torso_nodes_.clear();
  state_.robots.clear();
  has_full_state_ = false;
  for (Sexp c : list.children()) {
    if (c.head() != "nd") return Bad(c, "scene: expected (nd ...) nodes");
    if (ParseStatus st = WalkFull(c, -1); !st.ok()) return st;
  }
  has_full_state_ = true;
  UpdatePoses();
  return ParseStatus::Ok();
}

ParseStatus MonitorDecoder::WalkFull(Sexp nd, int parent) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(SceneNode{parent, false, kIdentityMatrix});
  const Sexp type = nd.child(1);
  const std::string_view kind = type.is_atom() ? type.text() : std::string_view();
  if (kind == "TRF") {
    nodes_[index].transform = true;
    if (const Sexp slt = nd.Find("SLT"); slt && !ReadMatrix(slt, &nodes_[index].local))
      return Bad(slt, "SLT: expected 16 numbers");
  } else if (kind == "SMN" || kind == "StaticMesh") {
    const std::string_view model = MeshModel(nd);
    if (model == kBallModel) {
      ball_node_ = TransformAncestor(index);
    } else if (IsTorsoModel(model)) {
      // the torso holds the mesh through an inner fixed rotation node
      const int inner = TransformAncestor(index);
      const int outer = inner >= 0 ? TransformAncestor(inner) : -1;
      const int torso = outer >= 0 ? outer : inner;
      if (torso >= 0) {
        MonitorRobot robot;
        ReadRobotMaterials(nd, &robot);
        state_.robots.push_back(robot);
        torso_nodes_.push_back(torso);
      }
    }
  }
  for (Sexp c : nd.children())
    if (c.head() == "nd")
      if (ParseStatus st = WalkFull(c, index); !st.ok()) return st;
  return ParseStatus::Ok();
}

ParseStatus MonitorDecoder::ParseDeltaScene(Sexp list) {
  size_t next = 0;
  for (Sexp c : list.children()) {
    if (c.head() != "nd") return Bad(c, "scene: expected (nd ...) nodes");
    if (ParseStatus st = WalkDelta(c, &next); !st.ok()) return st;
  }
  if (next != nodes_.size()) return Bad(list, "delta: fewer scene nodes than the full state");
  UpdatePoses();
  return ParseStatus::Ok();
}

ParseStatus MonitorDecoder::WalkDelta(Sexp nd, size_t* next) {
  const size_t index = (*next)++;
  if (index >= nodes_.size()) return Bad(nd, "delta: more scene nodes than the full state");
  if (const Sexp slt = nd.Find("SLT")) {
    if (!nodes_[index].transform) return Bad(slt, "delta: SLT on a node that is no transform");
    if (!ReadMatrix(slt, &nodes_[index].local)) return Bad(slt, "SLT: expected 16 numbers");
  }
  for (Sexp c : nd.children())
    if (c.head() == "nd")
      if (ParseStatus st = WalkDelta(c, next); !st.ok()) return st;
  return ParseStatus::Ok();
}

}  // namespace ksobi::net
