#pragma once
/// Test helper: two skills run side by side on one executor type.

#include <gtest/gtest.h>

#include <vector>

#include "ksobi/robot/nao.h"
#include "ksobi/skill/skill.h"

namespace ksobi::skill {

/// Runs `a` and `b` on two executors of type Executor, both fed the same measured angles
/// (all 0), until `a`'s is done; expects equal targets and commands at every cycle and
/// `b`'s executor to be done too. Returns the targets of every cycle.
template <typename Executor>
std::vector<robot::JointArray<double>> RunInLockstep(const robot::NaoDescription& nao,
                                                     const Skill& a, const Skill& b) {
  Executor ea(nao), eb(nao);
  const robot::JointArray<double> measured{};
  ea.Start(a, measured);
  eb.Start(b, measured);
  robot::JointArray<double> ca{}, cb{};
  std::vector<robot::JointArray<double>> targets;
  while (!ea.done()) {
    ea.Cycle(measured, &ca);
    eb.Cycle(measured, &cb);
    EXPECT_EQ(ea.targets(), eb.targets()) << "cycle " << targets.size();
    EXPECT_EQ(ca, cb) << "cycle " << targets.size();
    targets.push_back(ea.targets());
  }
  EXPECT_TRUE(eb.done());
  return targets;
}

}  // namespace ksobi::skill
