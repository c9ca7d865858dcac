#include "ksobi/server/trainer_limits.h"

#include <cmath>
#include <cstdio>
#include <variant>

namespace ksobi::server {

namespace {

std::string Outside(const char* what, double v, double lo, double hi, const char* unit) {
  if (v >= lo && v <= hi) return "";
  char b[160];
  std::snprintf(b, sizeof b, "%s %g outside [%g, %g] %s", what, v, lo, hi, unit);
  return b;
}

std::string CheckPosition(const char* what, double x, double y, double z) {
  std::string e = Outside("x", x, -kTrainerMaxAbsX, kTrainerMaxAbsX, "m");
  if (e.empty()) e = Outside("y", y, -kTrainerMaxAbsY, kTrainerMaxAbsY, "m");
  if (e.empty()) e = Outside("z", z, kTrainerMinZ, kTrainerMaxZ, "m");
  return e.empty() ? "" : std::string(what) + " " + e;
}

}  // namespace

std::string CheckTrainerCommand(const net::TrainerCommand& c) {
  if (const auto* b = std::get_if<net::BallCommand>(&c)) {
    if (b->pos) {
      const auto& p = *b->pos;
      if (auto e = CheckPosition("ball: pos", p[0], p[1], p[2]); !e.empty()) return e;
    }
    if (b->vel) {
      const auto& v = *b->vel;
      const double speed = std::hypot(v[0], v[1], v[2]);  // no overflow
      if (auto e = Outside("ball: speed", speed, 0, kTrainerMaxSpeed, "m/s"); !e.empty()) return e;
    }
  } else if (const auto* a = std::get_if<net::AgentCommand>(&c)) {
    if (a->move) {
      if (auto e = CheckPosition("agent: move", a->move->x, a->move->y, a->move->z); !e.empty())
        return e;
      if (auto e = Outside("agent: move rotation", a->move->rot_deg, -kTrainerMaxAbsRotDeg,
                           kTrainerMaxAbsRotDeg, "deg");
          !e.empty())
        return e;
    }
    if (a->pos) {
      const auto& p = *a->pos;
      if (auto e = CheckPosition("agent: pos", p[0], p[1], p[2]); !e.empty()) return e;
    }
  } else if (const auto* t = std::get_if<net::TimeCommand>(&c)) {
    return Outside("time:", t->time, 0, kTrainerMaxTime, "s");
  } else if (const auto* s = std::get_if<net::ScoreCommand>(&c)) {
    for (const auto& v : {s->left, s->right})
      if (v && (*v < 0 || *v > kTrainerMaxScore))
        return Outside("score:", *v, 0, kTrainerMaxScore, "goals");
  }
  return "";
}

}  // namespace ksobi::server
