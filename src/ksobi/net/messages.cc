#include "ksobi/net/messages.h"

#include <cstdint>

#include "ksobi/common/check.h"

namespace ksobi::net {

namespace {

ParseStatus Bad(Sexp at, const char* detail) { return MalformedAt(at, detail); }

bool ReadVec3(Sexp list, Vec3d* v) { return ReadNumbers(list, v->data(), 3); }

// "(pol D THETA PHI)"
bool ReadPolar(Sexp list, Polar* p) {
  double v[3];
  if (list.head() != "pol" || !ReadNumbers(list, v, 3)) return false;
  *p = {v[0], v[1], v[2]};
  return true;
}

// "(pol D T P)" with numbers of which one at least is nan or inf
bool IsNonFinitePolar(Sexp list) {
  if (list.head() != "pol" || !list.is_list() || list.size() != 4) return false;
  bool non_finite = false;
  for (int i = 1; i < 4; ++i) {
    const Sexp a = list.child(i);
    if (!a.is_atom()) return false;
    std::string_view t = a.text();
    if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.remove_prefix(1);
    if (t == "nan" || t == "inf" || t == "-nan(ind)") {
      non_finite = true;
    } else if (double d; !a.ToDouble(&d)) {
      return false;
    }
  }
  return non_finite;
}

// "(NAME (pol ...))" as written for landmarks, the ball and body parts
bool ReadSeenPolar(Sexp item, Polar* p) { return item.size() == 2 && ReadPolar(item.child(1), p); }

// hinge effector names: lowercase letters ending in 'e', then digits (he1, lae3, rle7)
bool IsHingeEffectorName(std::string_view name) {
  size_t i = 0;
  while (i < name.size() && name[i] >= 'a' && name[i] <= 'z') ++i;
  if (i < 2 || name[i - 1] != 'e' || i == name.size()) return false;
  for (size_t k = i; k < name.size(); ++k)
    if (name[k] < '0' || name[k] > '9') return false;
  return true;
}

void WritePolar(SexpWriter& w, const Polar& p, int d) {
  w.Open("pol").Fixed(p.distance, d).Fixed(p.azimuth_deg, d).Fixed(p.elevation_deg, d).Close();
}

void WriteVec3(SexpWriter& w, std::string_view name, const Vec3d& v, int d) {
  w.Open(name).Fixed(v[0], d).Fixed(v[1], d).Fixed(v[2], d).Close();
}

}  // namespace

std::string_view SideName(Side side) {
  switch (side) {
    case Side::kLeft:
      return "left";
    case Side::kRight:
      return "right";
    case Side::kNone:
      break;
  }
  return "none";
}

std::optional<Side> SideFromName(std::string_view name) {
  if (name == "left" || name == "Left") return Side::kLeft;
  if (name == "right" || name == "Right") return Side::kRight;
  return std::nullopt;
}

// ---- effectors ----

void AgentMessage::Clear() {
  scene.reset();
  init.reset();
  beam.reset();
  hinges.clear();
  say.reset();
  pass = false;
  syn = false;
  unknown = 0;
}

bool IsValidSayMessage(std::string_view message) {
  if (message.empty() || message.size() > 20) return false;
  for (char ch : message)
    if (ch <= 0x20 || ch > 0x7E || ch == '(' || ch == ')') return false;
  return true;
}

void AppendAgentMessage(const AgentMessage& m, std::string* out, int decimals) {
  SexpWriter w(out);
  w.set_space_between_lists(false);
  const int d = decimals;
  if (m.scene) {
    w.Open("scene").Atom(m.scene->path);
    if (m.scene->robot_type >= 0) w.Int(m.scene->robot_type);
    w.Close();
  }
  if (m.init)
    w.Open("init").IntList("unum", m.init->unum).AtomList("teamname", m.init->team_name).Close();
  if (m.beam)
    w.Open("beam").Fixed(m.beam->x, d).Fixed(m.beam->y, d).Fixed(m.beam->rot_deg, d).Close();
  for (const HingeEffector& h : m.hinges) w.Open(h.name).Fixed(h.velocity, d).Close();
  if (m.say) w.AtomList("say", *m.say);
  if (m.pass) w.Open("pass").Close();
  if (m.syn) w.Open("syn").Close();
}

ParseStatus ParseAgentMessage(std::string_view text, SexpParser* parser, AgentMessage* out) {
  out->Clear();
  if (ParseStatus st = parser->Parse(text); !st.ok()) return st;
  for (Sexp e : parser->roots()) {
    const std::string_view name = e.head();
    if (name.empty()) return Bad(e, "effector without a name");
    if (name == "syn") {
      out->syn = true;
    } else if (IsHingeEffectorName(name)) {
      double v = 0;
      if (!ReadDouble(e, &v)) return Bad(e, "hinge effector: expected (NAME VELOCITY)");
      out->hinges.push_back({std::string(name), v});
    } else if (name == "beam") {
      double v[3];
      if (!ReadNumbers(e, v, 3)) return Bad(e, "beam: expected (beam X Y ROT)");
      out->beam = BeamEffector{v[0], v[1], v[2]};
    } else if (name == "say") {
      std::string_view msg;
      if (!ReadAtom(e, &msg)) return Bad(e, "say: expected (say MESSAGE)");
      out->say.emplace(msg);
    } else if (name == "scene") {
      SceneEffector s;
      const Sexp path = e.child(1);
      if (!path.is_atom() || e.size() > 3) return Bad(e, "scene: expected (scene PATH [TYPE])");
      s.path = std::string(path.text());
      s.robot_type = -1;
      if (e.size() == 3 && !e.child(2).ToInt(&s.robot_type))
        return Bad(e.child(2), "scene: the robot type is not an integer");
      out->scene = std::move(s);
    } else if (name == "init") {
      InitEffector init;
      std::string_view team;
      bool has_team = false;
      for (Sexp c : e.children()) {
        if (c.head() == "unum") {
          if (!ReadInt(c, &init.unum)) return Bad(c, "init: expected (unum N)");
        } else if (c.head() == "teamname") {
          if (!ReadAtom(c, &team)) return Bad(c, "init: expected (teamname NAME)");
          has_team = true;
        }
      }
      if (!has_team) return Bad(e, "init: (teamname NAME) missing");
      init.team_name = std::string(team);
      out->init = std::move(init);
    } else if (name == "pass") {
      out->pass = true;
    } else {
      ++out->unknown;
    }
  }
  return ParseStatus::Ok();
}

// ---- perceptors ----

void VisionPerception::Clear() {
  landmarks.clear();
  ball.reset();
  players.clear();
  lines.clear();
  skipped_lines = 0;
  my_pos.reset();
  my_orien.reset();
  ball_pos.reset();
}

void PerceptorMessage::Clear() {
  time.reset();
  has_game_state = false;
  game_state.unum.reset();
  game_state.team = Side::kNone;
  game_state.score_left.reset();
  game_state.score_right.reset();
  game_state.time = 0;
  game_state.play_mode.clear();
  hear.clear();
  gyro.reset();
  accelerometer.reset();
  joints.clear();
  force_resistance.clear();
  has_vision = false;
  vision.Clear();
  unknown = 0;
}

bool PerceptorMessage::operator==(const PerceptorMessage& o) const {
  return time == o.time && has_game_state == o.has_game_state &&
         (!has_game_state || game_state == o.game_state) && hear == o.hear && gyro == o.gyro &&
         accelerometer == o.accelerometer && joints == o.joints &&
         force_resistance == o.force_resistance && has_vision == o.has_vision &&
         (!has_vision || vision == o.vision) && unknown == o.unknown;
}

namespace {

void WriteGameState(SexpWriter& w, const GameStatePerception& gs, int d) {
  w.Open("GS");
  if (gs.unum) w.IntList("unum", *gs.unum);
  if (gs.team != Side::kNone) w.AtomList("team", SideName(gs.team));
  if (gs.score_left) w.IntList("sl", *gs.score_left);
  if (gs.score_right) w.IntList("sr", *gs.score_right);
  w.FixedList("t", gs.time, d);
  if (!gs.play_mode.empty()) w.AtomList("pm", gs.play_mode);
  w.Close();
}

// (mypos X Y Z) (myorien DEG) (ballpos X Y Z), those present
void WriteGroundTruth(SexpWriter& w, const VisionPerception& v, int d) {
  if (v.my_pos) WriteVec3(w, "mypos", *v.my_pos, d);
  if (v.my_orien) w.FixedList("myorien", *v.my_orien, d);
  if (v.ball_pos) WriteVec3(w, "ballpos", *v.ball_pos, d);
}

void WriteVision(SexpWriter& w, const VisionPerception& v, int d, GroundTruthOrder order) {
  w.Open("See");
  for (const SeenObject& o : v.landmarks) {
    w.Open(o.name);
    WritePolar(w, o.pol, d);
    w.Close();
  }
  if (v.ball) {
    w.Open("B");
    WritePolar(w, *v.ball, d);
    w.Close();
  }
  for (const SeenPlayer& p : v.players) {
    w.Open("P");
    if (!p.team.empty()) w.AtomList("team", p.team);
    w.IntList("id", p.id);
    for (const SeenBodyPart& part : p.parts) {
      w.Open(part.name);
      WritePolar(w, part.pol, d);
      w.Close();
    }
    w.Close();
  }
  if (order == GroundTruthOrder::kBeforeLines) WriteGroundTruth(w, v, d);
  for (const SeenLine& l : v.lines) {
    w.Open("L");
    WritePolar(w, l.begin, d);
    WritePolar(w, l.end, d);
    w.Close();
  }
  if (order == GroundTruthOrder::kAfterLines) WriteGroundTruth(w, v, d);
  w.Close();
}

void WriteForceResistance(SexpWriter& w, const ForceResistancePerception& f, int d) {
  w.Open("FRP").AtomList("n", f.name);
  WriteVec3(w, "c", f.contact, d);
  WriteVec3(w, "f", f.force, d);
  w.Close();
}

// the joint after which the server sends a foot's FRP (scene-graph order)
std::string_view FrpAnchor(std::string_view frp) {
  if (frp == "rf") return "rlj5";
  if (frp == "lf") return "llj5";
  if (frp == "rf1") return "rlj6";
  if (frp == "lf1") return "llj6";
  return {};
}

}  // namespace

void AppendPerceptorMessage(const PerceptorMessage& m, std::string* out, int decimals,
                            GroundTruthOrder ground_truth_order) {
  SexpWriter w(out);
  const int d = decimals;
  if (m.time) w.Open("time").FixedList("now", *m.time, d).Close();
  if (m.has_game_state) WriteGameState(w, m.game_state, d);
  for (const HearPerception& h : m.hear) {
    w.Open("hear");
    if (!h.team.empty()) w.Atom(h.team);
    w.Fixed(h.time, d);
    if (h.self) {
      w.Atom("self");
    } else {
      w.Fixed(h.direction_deg, d);
    }
    w.Atom(h.message).Close();
  }
  if (m.gyro) {
    w.Open("GYR").AtomList("n", m.gyro->name);
    WriteVec3(w, "rt", m.gyro->rate_deg_s, d);
    w.Close();
  }
  if (m.accelerometer) {
    w.Open("ACC").AtomList("n", m.accelerometer->name);
    WriteVec3(w, "a", m.accelerometer->acceleration, d);
    w.Close();
  }

  // joints in order, with See and the FRPs at their places in the scene graph
  bool vision_done = !m.has_vision;
  const size_t num_frp = m.force_resistance.size();
  uint64_t frp_done = 0;  // bit k: FRP k written (the 64 first; more go to the end)
  for (const HingeJointPerception& j : m.joints) {
    w.Open("HJ").AtomList("n", j.name).FixedList("ax", j.angle_deg, d).Close();
    if (!vision_done && j.name == "hj2") {
      WriteVision(w, m.vision, d, ground_truth_order);
      vision_done = true;
    }
    for (size_t k = 0; k < num_frp && k < 64; ++k) {
      if ((frp_done >> k) & 1) continue;
      const ForceResistancePerception& f = m.force_resistance[k];
      if (FrpAnchor(f.name) == j.name) {
        WriteForceResistance(w, f, d);
        frp_done |= uint64_t{1} << k;
      }
    }
  }
  if (!vision_done) WriteVision(w, m.vision, d, ground_truth_order);
  for (size_t k = 0; k < num_frp; ++k)
    if (k >= 64 || !((frp_done >> k) & 1)) WriteForceResistance(w, m.force_resistance[k], d);
}

namespace {

ParseStatus ParseGameState(Sexp e, GameStatePerception* gs) {
  for (Sexp c : e.children()) {
    const std::string_view h = c.head();
    if (h == "t") {
      if (!ReadDouble(c, &gs->time)) return Bad(c, "GS: expected (t TIME)");
    } else if (h == "pm") {
      std::string_view pm;
      if (!ReadAtom(c, &pm)) return Bad(c, "GS: expected (pm MODE)");
      gs->play_mode.assign(pm);
    } else if (h == "unum") {
      int v = 0;
      if (!ReadInt(c, &v)) return Bad(c, "GS: expected (unum N)");
      gs->unum = v;
    } else if (h == "team") {
      std::string_view t;
      std::optional<Side> side;
      if (!ReadAtom(c, &t) || !(side = SideFromName(t)))
        return Bad(c, "GS: expected (team left|right)");
      gs->team = *side;
    } else if (h == "sl" || h == "sr") {
      int v = 0;
      if (!ReadInt(c, &v)) return Bad(c, "GS: expected (sl N) / (sr N)");
      (h == "sl" ? gs->score_left : gs->score_right) = v;
    }
  }
  return ParseStatus::Ok();
}

ParseStatus ParseHear(Sexp e, HearPerception* h) {
  // (hear [TEAM] T self|DIR MSG): 4 or 5 items with the name
  if (e.size() != 4 && e.size() != 5) return Bad(e, "hear: expected (hear [TEAM] T DIR MSG)");
  int i = 1;
  h->team.clear();
  if (e.size() == 5) {
    const Sexp team = e.child(i++);
    if (!team.is_atom()) return Bad(team, "hear: the team is not an atom");
    h->team.assign(team.text());
  }
  if (!e.child(i++).ToDouble(&h->time)) return Bad(e, "hear: the time is not a number");
  const Sexp dir = e.child(i++);
  h->self = dir.is_atom() && dir.text() == "self";
  h->direction_deg = 0;
  if (!h->self && !dir.ToDouble(&h->direction_deg))
    return Bad(dir, "hear: the direction is neither self nor a number");
  const Sexp msg = e.child(i);
  if (!msg.is_atom()) return Bad(msg, "hear: the message is not an atom");
  h->message.assign(msg.text());
  return ParseStatus::Ok();
}

// (n NAME) and (KEY X Y Z) of GYR / ACC
ParseStatus ParseNamedVec3(Sexp e, std::string_view key, std::string* name, Vec3d* v,
                           const char* detail) {
  std::string_view n;
  if (!ReadAtom(e.Find("n"), &n) || !ReadVec3(e.Find(key), v)) return Bad(e, detail);
  name->assign(n);
  return ParseStatus::Ok();
}

ParseStatus ParsePlayer(Sexp e, SeenPlayer* p) {
  std::string_view team;
  p->team.clear();
  p->id = 0;
  p->parts.clear();
  for (Sexp c : e.children()) {
    if (!c.is_list()) continue;  // the head
    const std::string_view h = c.head();
    if (h == "team") {
      if (!ReadAtom(c, &team)) return Bad(c, "See P: expected (team NAME)");
      p->team.assign(team);
    } else if (h == "id") {
      if (!ReadInt(c, &p->id)) return Bad(c, "See P: expected (id N)");
    } else if (!h.empty()) {
      SeenBodyPart& part = p->parts.emplace_back();
      if (!ReadSeenPolar(c, &part.pol)) return Bad(c, "See P: expected (PART (pol D T P))");
      part.name.assign(h);
    }
  }
  return ParseStatus::Ok();
}

ParseStatus ParseVision(Sexp e, VisionPerception* v) {
  // everything but the players, which are reused in place
  std::vector<SeenPlayer> players = std::move(v->players);
  v->Clear();
  v->players = std::move(players);
  size_t num_players = 0;
  for (Sexp c : e.children()) {
    if (!c.is_list()) continue;  // the head "See"
    const std::string_view h = c.head();
    if (h == "B") {
      Polar p;
      if (!ReadSeenPolar(c, &p)) return Bad(c, "See: expected (B (pol D T P))");
      v->ball = p;
    } else if (h == "P") {
      if (num_players == v->players.size()) v->players.emplace_back();
      if (ParseStatus st = ParsePlayer(c, &v->players[num_players]); !st.ok()) return st;
      ++num_players;
    } else if (h == "L") {
      SeenLine l;
      if (c.size() == 3 && ReadPolar(c.child(1), &l.begin) && ReadPolar(c.child(2), &l.end)) {
        v->lines.push_back(l);
      } else if (const bool nan_begin = c.size() == 3 && IsNonFinitePolar(c.child(1)),
                 nan_end = c.size() == 3 && IsNonFinitePolar(c.child(2));
                 (nan_begin || nan_end) && (nan_begin || ReadPolar(c.child(1), &l.begin)) &&
                 (nan_end || ReadPolar(c.child(2), &l.end))) {
        ++v->skipped_lines;  // rcssserver3d sends nan for some line ends; agents drop them
      } else {
        return Bad(c, "See: expected (L (pol D T P) (pol D T P))");
      }
    } else if (h == "mypos" || h == "ballpos") {
      Vec3d p;
      if (!ReadVec3(c, &p)) return Bad(c, "See: expected (mypos X Y Z) / (ballpos X Y Z)");
      (h == "mypos" ? v->my_pos : v->ball_pos) = p;
    } else if (h == "myorien") {
      double a = 0;
      if (!ReadDouble(c, &a)) return Bad(c, "See: expected (myorien DEG)");
      v->my_orien = a;
    } else if (!h.empty() && c.size() == 2 && c.child(1).head() == "pol") {
      SeenObject& o = v->landmarks.emplace_back();
      if (!ReadSeenPolar(c, &o.pol)) return Bad(c, "See: expected (NAME (pol D T P))");
      o.name.assign(h);
    }
    // anything else in a See is skipped
  }
  v->players.resize(num_players);
  return ParseStatus::Ok();
}

}  // namespace

ParseStatus ParsePerceptorMessage(std::string_view text, SexpParser* parser,
                                  PerceptorMessage* out) {
  // the vision is kept as it is (stale) until a See arrives, so its buffers survive the
  // cycles without vision
  VisionPerception vision = std::move(out->vision);
  out->Clear();
  out->vision = std::move(vision);
  if (ParseStatus st = parser->Parse(text); !st.ok()) return st;
  for (Sexp e : parser->roots()) {
    const std::string_view name = e.head();
    ParseStatus st;
    if (name == "HJ") {
      std::string_view n;
      double ax = 0;
      if (!ReadAtom(e.Find("n"), &n) || !ReadDouble(e.Find("ax"), &ax))
        st = Bad(e, "HJ: expected (HJ (n NAME) (ax DEG))");
      else
        out->joints.push_back({std::string(n), ax});
    } else if (name == "time") {
      double t = 0;
      if (!ReadDouble(e.Find("now"), &t))
        st = Bad(e, "time: expected (time (now T))");
      else
        out->time = t;
    } else if (name == "GS") {
      out->has_game_state = true;
      st = ParseGameState(e, &out->game_state);
    } else if (name == "GYR") {
      GyroPerception& g = out->gyro.emplace();
      st = ParseNamedVec3(e, "rt", &g.name, &g.rate_deg_s,
                          "GYR: expected (GYR (n NAME) (rt X Y Z))");
    } else if (name == "ACC") {
      AccelerometerPerception& a = out->accelerometer.emplace();
      st = ParseNamedVec3(e, "a", &a.name, &a.acceleration,
                          "ACC: expected (ACC (n NAME) (a X Y Z))");
    } else if (name == "FRP") {
      ForceResistancePerception& f = out->force_resistance.emplace_back();
      std::string_view n;
      if (!ReadAtom(e.Find("n"), &n) || !ReadVec3(e.Find("c"), &f.contact) ||
          !ReadVec3(e.Find("f"), &f.force))
        st = Bad(e, "FRP: expected (FRP (n NAME) (c X Y Z) (f X Y Z))");
      else
        f.name.assign(n);
    } else if (name == "See") {
      out->has_vision = true;
      st = ParseVision(e, &out->vision);
    } else if (name == "hear") {
      st = ParseHear(e, &out->hear.emplace_back());
    } else if (name.empty()) {
      st = Bad(e, "perceptor without a name");
    } else {
      ++out->unknown;
    }
    if (!st.ok()) return st;
  }
  return ParseStatus::Ok();
}

}  // namespace ksobi::net
