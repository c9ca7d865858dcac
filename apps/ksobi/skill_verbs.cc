// `ksobi skill validate | convert | mirror | run`

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/skill/executor.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/skill/runner.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

skill::RunResult Run(const skill::Skill& s, int type, double settle, skill::ExecutorKind executor,
                     const std::string& record_path) {
  const std::unique_ptr<sim::Simulator> w = sim::MakeWorldFactory(sim::MakeScene(1, type))();
  skill::RunOptions opt;
  opt.settle = settle;
  opt.executor = executor;
  std::ofstream rec;
  if (!record_path.empty()) {
    rec.open(record_path);
    if (!rec)
      throw InputError(record_path, 0,
                       std::string("cannot write the recording: ") + std::strerror(errno));
    opt.record = &rec;
  }
  return skill::RunSkill(*w, 0, w->description(0), s, opt);
}

}  // namespace

namespace {

// the options of the skill verbs (one set: each verb reads its own)
struct SkillOpts {
  std::vector<std::string> files;
  std::string in;
  std::vector<std::string> params;
  std::string name;
  std::string out;
  int type = 0;
  double settle = skill::kDefaultSettle;
  std::string record;
  bool json = false;
  bool slot = false;
  bool strict = false;
};
void AddValidate(CLI::App* skill, const std::shared_ptr<SkillOpts>& o) {
  CLI::App* validate =
      skill->add_subcommand("validate", "check skill files; report file:line: what is wrong");
  validate->add_option("files", o->files, "skill files (.json, .skl, .xml)")->required();
  validate->add_option("--params", o->params, "parameter files for .skl (later override)");
  validate->add_option("--type", o->type, "NAO type the skills are for")->check(CLI::Range(0, 4));
  validate->add_flag(
      "--strict", o->strict,
      "refuse targets outside the joint ranges in .skl and .xml files (default: clamp them as "
      "the league's agents do, with a warning each)");
  validate->callback([o] {
    int bad = 0;
    const auto robot = robot::MakeNao(o->type);
    for (const auto& f : o->files) {
      try {
        std::vector<std::string> warnings;
        const auto skills =
            skill::LoadSkills(f, o->params, {.strict = o->strict, .warnings = &warnings});
        for (const auto& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
        for (const auto& s : skills) {
          if (const std::string e = skill::Validate(s, robot); !e.empty())
            throw InputError(f, 0, "skill " + s.name + ": " + e);
          std::printf("%s: %s ok (%zu keyframes, %.2f s)\n", f.c_str(), s.name.c_str(),
                      s.keyframes.size(), s.Duration());
        }
        if (!warnings.empty()) {
          std::printf(
              "%s: %zu target(s) clamped to the joint ranges, as the league's agents do (--strict "
              "refuses them)\n",
              f.c_str(), warnings.size());
        }
      } catch (const InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        ++bad;
      }
    }
    if (bad) throw CLI::RuntimeError(1);
  });
}

void AddConvert(CLI::App* skill, const std::shared_ptr<SkillOpts>& o) {
  CLI::App* convert = skill->add_subcommand("convert", "convert between formats (by extension)");
  convert->add_option("in", o->in, "input skill file")->required();
  convert->add_option("out", o->out, "output skill file")->required();
  convert->add_option("--params", o->params, "parameter files for .skl input");
  convert->add_option("--skill", o->name,
                      "pick one skill by name (default: all; for .xml output the first)");
  convert->callback([o] {
    auto skills = skill::LoadSkills(o->in, o->params);
    if (!o->name.empty() || skill::FormatOf(o->out) == skill::Format::kFcpXml) {
      skills = {skill::LoadSkill(o->in, o->name, o->params)};
    }
    skill::SaveSkills(o->out, skills);
    std::printf("wrote %zu skill(s) to %s\n", skills.size(), o->out.c_str());
  });
}

void AddMirror(CLI::App* skill, const std::shared_ptr<SkillOpts>& o) {
  CLI::App* mirror =
      skill->add_subcommand("mirror", "swap left and right (the league's REFLECTSKILL rule)");
  mirror->add_option("in", o->in, "input skill file")->required();
  mirror->add_option("out", o->out, "output skill file")->required();
  mirror->add_option("--params", o->params, "parameter files for .skl input");
  mirror->add_option("--skill", o->name, "skill to mirror (default: the first)");
  mirror->callback([o] {
    const auto s = skill::LoadSkill(o->in, o->name, o->params);
    skill::SaveSkills(o->out, {skill::Mirror(s)});
    std::printf("wrote %s (mirror of %s)\n", o->out.c_str(), s.name.c_str());
  });
}

void AddRun(CLI::App* skill, const std::shared_ptr<SkillOpts>& o) {
  CLI::App* run = skill->add_subcommand(
      "run", "run a skill on the embedded simulation: did it fall, where did the ball go");
  run->add_option("file", o->in, "skill file")->required();
  run->add_option("--params", o->params, "parameter files for .skl");
  run->add_option("--skill", o->name, "skill name (default: the first)");
  run->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  run->add_option("--settle", o->settle, "seconds standing in the start pose before the skill")
      ->check(kNonNegative);
  run->add_option("--record", o->record,
                  "write a CSV: time, measured angles (perceptor names), targets, commands");
  run->add_flag("--slot", o->slot, "run with the FC Portugal slot executor (default for .xml)");
  run->add_flag("--json", o->json, "print one JSON object");
  run->callback([o] {
    const auto s = skill::LoadSkill(o->in, o->name, o->params);
    const skill::ExecutorKind executor = skill::ChooseExecutor(o->in, s, o->slot);
    const skill::RunResult r = Run(s, o->type, o->settle, executor, o->record);
    nlohmann::json j = {{"skill", s.name},
                        {"fell", r.fell},
                        {"fell_at_s", r.fell_at},
                        {"ball_final", {r.ball.x(), r.ball.y()}},
                        {"ball_max_height", r.ball_max_height},
                        {"duration_s", r.duration},
                        {"executor", skill::ExecutorName(executor)},
                        {"fault", r.fault ? nlohmann::json(r.fault_what) : nlohmann::json()}};
    if (o->json) {
      std::printf("%s\n", j.dump().c_str());
      return;
    }
    std::printf(
        "%s (%s executor, type %d): %s; ball at (%.2f, %.2f), max height %.2f m, %.2f s%s%s\n",
        s.name.c_str(), std::string(skill::ExecutorName(executor)).c_str(), o->type,
        r.fell ? "FELL" : "stayed up", r.ball.x(), r.ball.y(), r.ball_max_height, r.duration,
        r.fault ? "; world fault: " : "", r.fault_what.c_str());
  });
}

}  // namespace

void RegisterSkill(CLI::App& app) {
  CLI::App* skill = app.add_subcommand("skill", "keyframe skills: validate, convert, mirror, run");
  skill->require_subcommand(1);

  auto o = std::make_shared<SkillOpts>();
  AddValidate(skill, o);
  AddConvert(skill, o);
  AddMirror(skill, o);
  AddRun(skill, o);
}

}  // namespace ksobi::app
