// `ksobi reduce SKILL ... -o PARAMS.json`: the parametrization of a skill and what each
// reduction heuristic removed

#include <cstdio>
#include <fstream>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/reduce/parametrization.h"
#include "ksobi/skill/formats/skill_io.h"
#include "verbs.h"

namespace ksobi::app {

void RegisterReduce(CLI::App& app) {
  struct Opts {
    std::string file, name, out;
    std::vector<std::string> params;
    int type = 0, plant = -1, last = -1;
    double threshold = 0.5, start_xy = 0.1, start_yaw = 20;
    bool keep_head = false, no_fuse = false, no_plant = false, holds = false, no_start = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd =
      app.add_subcommand("reduce", "parametrize a skill with the thesis's reduction heuristics");
  cmd->add_option("skill", o->file, "skill file")->required();
  cmd->add_option("--skill", o->name, "skill name in the file");
  cmd->add_option("--params", o->params, "parameter files for .skl");
  cmd->add_option("--type", o->type, "NAO type")->check(CLI::Range(0, 4));
  cmd->add_option("--plant-frame", o->plant, "plant keyframe (default: the skill's metadata)");
  cmd->add_option("--last-frame", o->last,
                  "freeze the keyframes after this one too (default: none)");
  cmd->add_option("--threshold", o->threshold,
                  "fuse a joint across keyframes changing by at most this (deg)")
      ->check(kNonNegative);
  cmd->add_flag("--keep-head", o->keep_head, "optimize the head joints too");
  cmd->add_flag("--no-fuse", o->no_fuse, "do not fuse");
  cmd->add_flag("--no-plant-drop", o->no_plant, "keep the keyframes before the plant keyframe");
  cmd->add_flag("--holds", o->holds, "make hold times parameters");
  cmd->add_flag("--no-start", o->no_start, "do not optimize the start pose");
  cmd->add_option("--start-xy-range", o->start_xy, "m, half-width of the start dx/dy bounds")
      ->check(kNonNegative);
  cmd->add_option("--start-yaw-range", o->start_yaw, "deg, half-width of the start yaw bounds")
      ->check(kNonNegative);
  cmd->add_option("-o,--out", o->out, "write the parametrization (JSON)")->required();
  cmd->callback([o] {
    const skill::Skill s = skill::LoadSkill(o->file, o->name, o->params);
    reduce::ReductionConfig c;
    c.freeze_head = !o->keep_head;
    c.fuse = !o->no_fuse;
    c.fuse_threshold_deg = o->threshold;
    c.drop_before_plant = !o->no_plant;
    c.plant_keyframe = o->plant;
    c.last_keyframe = o->last;
    c.optimize_holds = o->holds;
    c.optimize_start = !o->no_start;
    c.start_xy_range = o->start_xy;
    c.start_yaw_range = o->start_yaw;
    if (const auto e = c.Validate(); !e.empty()) throw InputError("reduce options", 0, e);
    const auto p = reduce::Parametrization::Build(s, robot::MakeNao(o->type), c);
    WriteFileAtomic(o->out, p.ToJson());
    std::printf("%s: %s\n%s\nwrote %s (%d parameters)\n", o->file.c_str(), s.name.c_str(),
                p.summary().Report().c_str(), o->out.c_str(), p.size());
  });
}

}  // namespace ksobi::app
