// eval::OptimizationRun against a small problem with no robot: a run in a directory, resume
// after an interruption (byte for byte the uninterrupted run), extension to more
// generations, a run whose every candidate failed, and a corrupt checkpoint.
#include "ksobi/eval/optimization_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/rng.h"

namespace ksobi::eval {
namespace {

namespace fs = std::filesystem;

// maximise -(x - 1)^2 with seeded noise; every candidate fails when `fail_all`, every
// evaluation is a world fault (a dead server) when `faults`
class Bowl final : public RunProblem, public Worker {
 public:
  explicit Bowl(bool fail_all = false, bool faults = false)
      : fail_all_(fail_all), faults_(faults) {}
  std::vector<double> Initial() const override { return {3, -2, 0.5}; }
  std::vector<double> Lower() const override { return {-10, -10, -10}; }
  std::vector<double> Upper() const override { return {10, 10, 10}; }
  std::vector<double> Units() const override { return {1, 2, 0.5}; }
  void SaveBest(const std::string& dir, const std::vector<double>& x,
                const BestCandidate& b) const override {
    std::ofstream out(dir + "/best.txt");
    out.precision(17);
    out << b.fitness << ' ' << b.trial_seed << ' ' << b.generation << ' ' << b.run_seed;
    for (double v : x) out << ' ' << v;
    out << '\n';
  }
  bool LoadBest(const std::string& dir, BestCandidate* b) const override {
    std::ifstream in(dir + "/best.txt");
    return static_cast<bool>(in >> b->fitness >> b->trial_seed >> b->generation >> b->run_seed);
  }
  EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    Rng r(seed);
    EvalResult e;
    double f = 0;
    for (double v : x) f -= (v - 1) * (v - 1);
    e.fitness = f + 0.01 * r.Normal();
    if (fail_all_) {
      e.status = EvalStatus::kFailed;
      e.penalty = e.fitness;
      e.fitness = -1;
    }
    if (faults_) e.status = EvalStatus::kRetry;
    return e;
  }

 private:
  bool fail_all_, faults_;
};

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// stats.csv without its wall-time columns (wall_s, evals_per_s: the last two)
std::string StatsWithoutTimes(const std::string& dir) {
  std::istringstream in(Read(dir + "/stats.csv"));
  std::string line, out;
  while (std::getline(in, line)) {
    size_t cut = line.size();
    for (int k = 0; k < 2; ++k) cut = line.rfind(',', cut - 1);
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

class RunDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("ksobi_run_test_" + std::to_string(::getpid()) + "_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const char* name) const { return (root_ / name).string(); }

  static OptimizeConfig Config(int generations) {
    OptimizeConfig c;
    c.population = 6;
    c.generations = generations;
    c.sigma0 = 1.0;
    c.seed = 11;
    return c;
  }

  fs::path root_;
};

TEST_F(RunDir, AResumedRunIsTheUninterruptedRunByteForByte) {
  Bowl bowl;
  auto backend = MakeSerialBackend([&] { return std::make_unique<Bowl>(); });
  const RunSummary whole = OptimizationRun::Start(bowl, *backend, Config(8), Dir("whole"))->Run();
  EXPECT_EQ(whole.generations, 8);
  EXPECT_FALSE(whole.interrupted);

  // stopped after 3 generations (the stop request is checked between generations) ...
  std::atomic<bool> stop{false};
  int seen = 0;
  const RunSummary part = OptimizationRun::Start(bowl, *backend, Config(8), Dir("parts"))
                              ->Run(
                                  [&](const GenerationStats&, int) {
                                    if (++seen == 3) stop = true;
                                  },
                                  &stop);
  EXPECT_TRUE(part.interrupted);
  EXPECT_EQ(part.generations, 3);
  // ... and killed in the middle of the fourth: its statistics row is on disk, its
  // checkpoint is not
  {
    std::ofstream csv(Dir("parts") + "/stats.csv", std::ios::app);
    csv << "4,0,0,0,0,0,1,99,0,0,0\n";
  }
  const RunSummary rest = OptimizationRun::Resume(bowl, *backend, Config(8), Dir("parts"))->Run();
  EXPECT_EQ(rest.generations, 8);
  EXPECT_EQ(rest.evaluations, whole.evaluations);
  EXPECT_EQ(rest.best_fitness, whole.best_fitness);
  EXPECT_EQ(rest.mean_x, whole.mean_x);
  EXPECT_EQ(Read(Dir("parts") + "/checkpoint.json"), Read(Dir("whole") + "/checkpoint.json"));
  EXPECT_EQ(Read(Dir("parts") + "/best.txt"), Read(Dir("whole") + "/best.txt"));
  EXPECT_EQ(StatsWithoutTimes(Dir("parts")), StatsWithoutTimes(Dir("whole")));
}

TEST_F(RunDir, AFinishedRunExtendsToMoreGenerations) {
  Bowl bowl;
  auto backend = MakeThreadBackend([&] { return std::make_unique<Bowl>(); }, 2);
  OptimizationRun::Start(bowl, *backend, Config(4), Dir("a"))->Run();
  const RunSummary more = OptimizationRun::Resume(bowl, *backend, Config(7), Dir("a"))->Run();
  EXPECT_EQ(more.generations, 7);
  const RunSummary straight = OptimizationRun::Start(bowl, *backend, Config(7), Dir("b"))->Run();
  EXPECT_EQ(more.best_fitness, straight.best_fitness);
  EXPECT_EQ(StatsWithoutTimes(Dir("a")), StatsWithoutTimes(Dir("b")));
  // the same result on a serial backend: results do not depend on the workers
  auto serial = MakeSerialBackend([&] { return std::make_unique<Bowl>(); });
  const RunSummary one = OptimizationRun::Start(bowl, *serial, Config(7), Dir("c"))->Run();
  EXPECT_EQ(one.best_fitness, straight.best_fitness);
  // the run got better than its start
  EXPECT_GT(straight.best_fitness, -(4 + 9 + 0.25));
}

TEST_F(RunDir, ARunWhoseEveryCandidateFailedHasNoBest) {
  Bowl bowl(true);
  auto backend = MakeSerialBackend([&] { return std::make_unique<Bowl>(true); });
  const RunSummary s = OptimizationRun::Start(bowl, *backend, Config(3), Dir("f"))->Run();
  EXPECT_EQ(s.generations, 3);
  EXPECT_FALSE(std::isfinite(s.best_fitness));
  EXPECT_FALSE(fs::exists(Dir("f") + "/best.txt"));
  EXPECT_EQ(s.mean_x.size(), 3u);  // the final mean is still there
  // resumable like any other run
  const RunSummary r = OptimizationRun::Resume(bowl, *backend, Config(4), Dir("f"))->Run();
  EXPECT_EQ(r.generations, 4);
  EXPECT_FALSE(s.AllWorldFaults());  // failures are the candidates' own results
  EXPECT_GT(s.judged_evaluations, 0);
}

TEST_F(RunDir, ARunWhoseEveryEvaluationHitAWorldFaultSaysSo) {
  Bowl bowl(false, true);
  auto backend = MakeSerialBackend([&] { return std::make_unique<Bowl>(false, true); });
  const RunSummary s = OptimizationRun::Start(bowl, *backend, Config(2), Dir("w"))->Run();
  EXPECT_EQ(s.generations, 2);  // retried, then counted as failed: the run ends
  EXPECT_TRUE(s.AllWorldFaults());
  EXPECT_EQ(s.judged_evaluations, 0);
  EXPECT_GT(s.evaluations_this_call, 0);
  EXPECT_FALSE(std::isfinite(s.best_fitness));
}

TEST_F(RunDir, ACorruptCheckpointIsRefusedNamingTheFile) {
  Bowl bowl;
  auto backend = MakeSerialBackend([&] { return std::make_unique<Bowl>(); });
  OptimizationRun::Start(bowl, *backend, Config(2), Dir("c"))->Run();
  const std::string ck = Dir("c") + "/checkpoint.json";
  const std::string good = Read(ck);
  {
    std::ofstream out(ck, std::ios::trunc);
    out << good.substr(0, good.size() / 2);  // truncated, as by a full disk
  }
  try {
    OptimizationRun::Resume(bowl, *backend, Config(4), Dir("c"));
    FAIL() << "a truncated checkpoint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.json"), std::string::npos) << e.what();
  }
  // a run directory with a checkpoint is not started again from scratch
  {
    std::ofstream out(ck, std::ios::trunc);
    out << good;
  }
  EXPECT_THROW(OptimizationRun::Start(bowl, *backend, Config(2), Dir("c")), InputError);
  // and a directory without one cannot be resumed
  fs::create_directories(Dir("empty"));
  EXPECT_THROW(OptimizationRun::Resume(bowl, *backend, Config(2), Dir("empty")), InputError);
}

}  // namespace
}  // namespace ksobi::eval
