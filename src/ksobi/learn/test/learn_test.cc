// the run layer: records read back exactly (also the flat records of earlier runs), and a
// kick optimization stopped and resumed that ends as the uninterrupted one
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/demo.h"
#include "ksobi/learn/kick_run.h"
#include "ksobi/learn/kickoff_run.h"
#include "ksobi/learn/records.h"
#include "ksobi/learn/test/temp_dir.h"

namespace ksobi::learn {
namespace {

namespace fs = std::filesystem;

const std::string kData = KSOBI_DATA_DIR;

using testing::TempDir;

TEST(Records, AKickRunConfigReadsBackWithEveryField) {
  KickRunConfig c;
  c.skill = "a.skl";
  c.skill_params = {"p.txt"};
  c.robot_type = 4;
  c.objective.trials = 3;
  c.objective.task.settle = 0.5;
  c.objective.task.noise.ball_xy = 0.02;
  c.objective.task.fall_height = 0.3;
  c.objective.fitness.name = "touch";
  c.objective.fitness.touch_weight = 4;
  c.optimize.seed = 99;
  c.optimize.restarts = "bipop";
  c.world.sims = {"simspark://127.0.0.1:3100"};
  c.world.physics = {"armature=0.01"};
  c.validate = 20;
  c.skill_copy = "seed.json";
  const nlohmann::json j = ToRecord(c);
  KickRunConfig back;
  FromRecord(j, "config.json", &back);
  EXPECT_EQ(ToRecord(back), j);
  EXPECT_EQ(back.objective.task.noise.ball_xy, 0.02);
  EXPECT_EQ(back.objective.task.fall_height, 0.3);
  EXPECT_EQ(back.world.sims, c.world.sims);
  EXPECT_EQ(back.optimize.seed, 99u);
}

TEST(Records, TheFlatRecordsOfEarlierRunsAreRead) {
  const nlohmann::json old = nlohmann::json::parse(R"({
    "skill": "/x/kick.json", "skill_name": "", "skill_params": [], "reduced": "",
    "fitness": "air", "population": 12, "generations": 40, "trials": 2, "seed": 5,
    "sigma0": 1.5, "settle": 0.8, "robot_type": 0, "restarts": "none", "validate": 10,
    "touch_weight": 1.0, "ball_x": -10, "sim": [], "physics": ["armature=0.03"],
    "skill_copy": "seed.json", "slot_executor": false})");
  const KickRunConfig c = ReadKickRunConfig(old, "old/config.json");
  EXPECT_EQ(c.objective.fitness.name, "air");
  EXPECT_EQ(c.optimize.population, 12);
  EXPECT_EQ(c.optimize.generations, 40);
  EXPECT_EQ(c.optimize.sigma0, 1.5);
  EXPECT_EQ(c.objective.trials, 2);
  EXPECT_EQ(c.objective.task.settle, 0.8);
  EXPECT_EQ(c.objective.task.ball_x, -10);
  EXPECT_EQ(c.validate, 10);
  EXPECT_EQ(c.world.physics, std::vector<std::string>{"armature=0.03"});
  EXPECT_EQ(c.skill_copy, "seed.json");
  // a kick-off record from before the settle setting: 1 s, as those runs used
  const KickoffRunConfig k = ReadKickoffRunConfig(
      nlohmann::json::parse(R"({"toucher": "t.json", "kicker": "k.json", "population": 8,
        "generations": 3, "trials": 1, "seed": 2, "sigma0": 2.0, "delay0": null,
        "delay_max": 3.0, "kicker_last_frame": -1, "fixed_toucher": true})"),
      "k/config.json");
  EXPECT_EQ(k.objective.task.settle, 1.0);
  EXPECT_FALSE(k.objective.optimize_toucher);
  EXPECT_TRUE(std::isnan(k.objective.delay0));
  EXPECT_EQ(k.optimize.generations, 3);
}

TEST(Records, AWrongTypeInARecordNamesTheField) {
  nlohmann::json j = ToRecord(KickRunConfig{});
  j["record"] = 2;
  j["objective"]["trials"] = "many";
  try {
    ReadKickRunConfig(j, "run/config.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objective.trials"), std::string::npos) << e.what();
  }
}

KickRunConfig SmallRun(int generations) {
  KickRunConfig c;
  c.skill = kData + "/skills/kick_short_left.json";
  c.optimize.population = 4;
  c.optimize.generations = generations;
  c.optimize.seed = 7;
  c.threads = 2;
  return c;
}

TEST(KickRun, AStoppedRunResumedEndsAsTheUninterruptedOne) {
  TempDir whole, parts;
  const KickRunResult a = RunKickOptimization(SmallRun(3), whole.path, {});
  ASSERT_EQ(a.summary.generations, 3);
  std::atomic<bool> stop{false};
  RunControl control;
  control.stop = &stop;
  control.progress = [&](const Progress& p) {
    EXPECT_EQ(p.step, "optimize");
    EXPECT_EQ(p.total_generations, 3);
    if (p.stats.generation == 1) stop = true;
  };
  const KickRunResult b = RunKickOptimization(SmallRun(3), parts.path, control);
  EXPECT_TRUE(b.summary.interrupted);
  EXPECT_EQ(b.summary.generations, 1);
  // the record holds what changes a result; resume reads it (and the seed's copy)
  const nlohmann::json rec = ReadRunRecord(parts.path);
  EXPECT_EQ(rec.at("record"), kRecordVersion);
  EXPECT_EQ(rec.at("optimize").at("seed"), 7);
  EXPECT_TRUE(fs::exists(parts.path + "/seed.json"));
  const KickRunResult c = ResumeKickOptimization(parts.path, {}, {});
  EXPECT_FALSE(c.summary.interrupted);
  EXPECT_EQ(c.summary.generations, 3);
  EXPECT_EQ(c.summary.best_fitness, a.summary.best_fitness);
  EXPECT_EQ(c.summary.mean_x, a.summary.mean_x);
  EXPECT_EQ(ReadFile(parts.path + "/checkpoint.json"), ReadFile(whole.path + "/checkpoint.json"));
  EXPECT_EQ(ReadFile(parts.path + "/best.json"), ReadFile(whole.path + "/best.json"));
  // a new run refuses the directory of a run
  EXPECT_THROW(RunKickOptimization(SmallRun(3), parts.path, {}), InputError);
  // and a directory without a record is not a run
  TempDir empty;
  fs::create_directories(empty.path);
  EXPECT_THROW(ResumeKickOptimization(empty.path, {}, {}), InputError);
}

// the message of the InputError `f` throws ("" if none)
template <class F>
std::string Refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunDirectory, ANewRunRefusesAPathThatCannotHoldItBeforeWritingAnything) {
  TempDir t;
  fs::create_directories(t.path);
  const auto refusal = [](const std::string& dir) {
    return Refusal([&] { RefuseExistingRun(dir); });
  };
  EXPECT_NE(refusal("/").find("/: is the root directory"), std::string::npos) << refusal("/");
  EXPECT_NE(refusal("/.").find("is the root directory"), std::string::npos);
  EXPECT_NE(refusal("").find("an empty path"), std::string::npos);
  // an existing file, and a new path below it
  WriteFileAtomic(t.path + "/file", "x");
  EXPECT_NE(refusal(t.path + "/file").find("exists and is not a directory"), std::string::npos);
  const std::string below = refusal(t.path + "/file/run/x");
  EXPECT_NE(below.find("cannot be created: " + t.path + "/file is not a directory"),
            std::string::npos)
      << below;
  // a directory with other files and no run record: the run's files would mix with them
  fs::create_directories(t.path + "/other");
  WriteFileAtomic(t.path + "/other/notes.txt", "x");
  EXPECT_NE(refusal(t.path + "/other").find("holds no ksobi run (no config.json)"),
            std::string::npos);
  EXPECT_NE(refusal(t.path + "/other/notes.txt/").find("notes.txt is not a directory"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(t.path + "/other/config.json"));
  if (::geteuid() != 0) {  // root may write anywhere
    fs::create_directories(t.path + "/locked");
    fs::permissions(t.path + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(refusal(t.path + "/locked/run").find("cannot be created in"), std::string::npos);
    fs::permissions(t.path + "/locked", fs::perms::owner_all);
  }
  // fit: a new path (its parents created), an empty directory, a run without a checkpoint
  EXPECT_EQ(refusal(t.path + "/new/run"), "");
  EXPECT_TRUE(fs::is_directory(t.path + "/new/run"));
  fs::create_directories(t.path + "/empty");
  EXPECT_EQ(refusal(t.path + "/empty"), "");
  WriteFileAtomic(t.path + "/empty/config.json", "{}");
  WriteFileAtomic(t.path + "/empty/seed.json", "{}");
  EXPECT_EQ(refusal(t.path + "/empty"), "");
  WriteFileAtomic(t.path + "/empty/checkpoint.json", "{}");
  EXPECT_NE(refusal(t.path + "/empty").find("holds a checkpoint already"), std::string::npos);
}

TEST(RunDirectory, RecordDifferencesNameTheKeysButTheIgnoredOnes) {
  const nlohmann::json a = nlohmann::json::parse(
      R"({"x": 1, "o": {"seed": 7, "generations": 4, "deep": {"k": [1, 2]}}, "only_a": 1})");
  const nlohmann::json b = nlohmann::json::parse(
      R"({"x": 1, "o": {"seed": 8, "generations": 9, "deep": {"k": [1, 3]}}, "only_b": 2})");
  EXPECT_EQ(RecordDifferences(a, b, {"o.generations"}),
            (std::vector<std::string>{"o.deep.k", "o.seed", "only_a", "only_b"}));
  EXPECT_EQ(RecordDifferences(a, b, {"o", "only_a", "only_b"}), std::vector<std::string>{});
  EXPECT_EQ(RecordDifferences(a, a, {}), std::vector<std::string>{});
}

TEST(KickRun, OrResumeStartsOrContinuesTheRunAndRefusesAnotherConfiguration) {
  TempDir whole, parts;
  const KickRunResult a = RunKickOptimization(SmallRun(2), whole.path, {});
  EXPECT_TRUE(RunFinished(whole.path));
  // a new directory: a new run; stopped after its first generation
  std::atomic<bool> stop{false};
  RunControl control;
  control.stop = &stop;
  control.progress = [&](const Progress&) { stop = true; };
  const KickRunResult b = RunOrResumeKickOptimization(SmallRun(2), parts.path, {}, control);
  EXPECT_TRUE(b.summary.interrupted);
  EXPECT_FALSE(RunFinished(parts.path));
  // the same options again: the run resumed, ending as the uninterrupted one
  const KickRunResult c = RunOrResumeKickOptimization(SmallRun(2), parts.path, {}, {});
  EXPECT_FALSE(c.summary.interrupted);
  EXPECT_EQ(c.summary.generations, 2);
  EXPECT_EQ(c.summary.best_fitness, a.summary.best_fitness);
  EXPECT_EQ(ReadFile(parts.path + "/best.json"), ReadFile(whole.path + "/best.json"));
  EXPECT_TRUE(RunFinished(parts.path));
  // other options: refused, naming what differs
  KickRunConfig other = SmallRun(2);
  other.optimize.seed = 8;
  other.job_timeout = 5;
  const std::string why = Refusal([&] { RunOrResumeKickOptimization(other, parts.path, {}, {}); });
  EXPECT_NE(why.find("holds a run with another configuration (job_timeout: recorded 0.0, given "
                     "5.0; optimize.seed: recorded 7, given 8)"),
            std::string::npos)
      << why;
  // more generations, as --resume --generations: resumed, and finished again only at the end
  ResumeOptions more;
  more.generations = 3;
  const KickRunResult d = RunOrResumeKickOptimization(SmallRun(3), parts.path, more, {});
  EXPECT_EQ(d.summary.generations, 3);
  EXPECT_TRUE(RunFinished(parts.path));
}

TEST(KickRun, TheJobTimeoutIsRecordedAndDerivedFromTheEpisode) {
  KickRunConfig c;
  EXPECT_EQ(c.JobTimeout(), 30 + 10 * (c.objective.task.settle + c.objective.task.time_limit));
  c.objective.trials = 3;
  EXPECT_EQ(c.JobTimeout(), 30 + 30 * (c.objective.task.settle + c.objective.task.time_limit));
  c.job_timeout = 2;
  EXPECT_EQ(c.JobTimeout(), 2);
  nlohmann::json j = ToRecord(c);
  EXPECT_EQ(j.at("job_timeout"), 2.0);
  j["record"] = 2;
  EXPECT_EQ(ReadKickRunConfig(j, "config.json").job_timeout, 2);
  j.erase("job_timeout");  // a record from before the option: derived
  EXPECT_EQ(ReadKickRunConfig(j, "config.json").job_timeout, 0);
  c.skill = "kick.json";
  EXPECT_EQ(c.Validate(), "");
  c.job_timeout = -1;
  EXPECT_NE(c.Validate().find("--job-timeout"), std::string::npos) << c.Validate();
}

TEST(KickRun, ValidationWritesTheChoice) {
  TempDir d;
  KickRunConfig c = SmallRun(1);
  c.validate = 2;
  const KickRunResult r = RunKickOptimization(c, d.path, {});
  ASSERT_TRUE(r.choice.has_value());
  EXPECT_TRUE(fs::exists(d.path + "/chosen.json"));
  EXPECT_TRUE(fs::exists(d.path + "/validation.json"));
  const nlohmann::json j = r.ToJson();
  EXPECT_EQ(j.at("chosen_from"), r.choice->label);
  EXPECT_EQ(j.at("parameters"), r.parameters);
  EXPECT_GT(r.parameters, 0);
}

TEST(Demo, BudgetsAreNamedAndAnUnknownOneIsRefused) {
  EXPECT_EQ(BudgetFor("full").population, 200);
  EXPECT_EQ(BudgetFor("tiny").generations_initial, 3);
  EXPECT_EQ(BudgetFor("quick").population, 20);
  EXPECT_THROW(BudgetFor("huge"), InputError);
}

TEST(WorldConfig, ThreadsZeroIsAllCoresAndNegativeIsRefused) {
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_THROW(ResolveThreads(-3), InputError);
  WorldConfig w;
  w.sims = {"simspark://127.0.0.1:3100", "simspark://127.0.0.1:3400"};
  EXPECT_EQ(w.Workers(8), 2);  // one per server
}

}  // namespace
}  // namespace ksobi::learn
