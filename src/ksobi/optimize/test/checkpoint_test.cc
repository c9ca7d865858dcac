#include "ksobi/optimize/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/optimize/benchmark_functions.h"
#include "ksobi/optimize/cmaes.h"

namespace ksobi::optimize {
namespace {

namespace fs = std::filesystem;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ksobi_optimize_checkpoint_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteAll(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// the trailer of checkpoint.h, recomputed (to build well-signed but wrong files)
std::string Resign(const std::string& text) {
  const size_t pos = text.rfind("\n#ksobi-cmaes-checkpoint-end ");
  const std::string body = text.substr(0, pos + 1);
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : body) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return body + "#ksobi-cmaes-checkpoint-end bytes=" + std::to_string(body.size()) +
         " fnv1a64=" + hex + "\n";
}

using Population = std::vector<Eigen::MatrixXd>;

// runs generations until `stop(es)` or Done, recording every population
void Advance(Cmaes& es, const Objective& f, Population* pops,
             const std::function<bool(const Cmaes&)>& stop = {}) {
  std::vector<double> values;
  while (!es.Done() && !(stop && stop(es))) {
    const Eigen::MatrixXd& x = es.Ask();
    pops->push_back(x);
    values.resize(x.cols());
    for (Eigen::Index k = 0; k < x.cols(); ++k) values[k] = f(x.col(k));
    es.Tell(values);
  }
}

void ExpectSameState(const CmaesState& a, const CmaesState& b) {
  EXPECT_TRUE(a.mean == b.mean);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_TRUE(a.cov == b.cov);
  EXPECT_TRUE(a.eigvec == b.eigvec);
  EXPECT_TRUE(a.axis_len == b.axis_len);
  EXPECT_TRUE(a.p_sigma == b.p_sigma);
  EXPECT_TRUE(a.p_c == b.p_c);
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.rng.ToString(), b.rng.ToString());
  EXPECT_EQ(a.best_f, b.best_f);
  EXPECT_TRUE(a.best_x == b.best_x);
  EXPECT_EQ(a.restarts, b.restarts);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.reason, b.reason);
}

void ExpectSamePopulations(const Population& full, const Population& head, const Population& tail) {
  ASSERT_EQ(full.size(), head.size() + tail.size());
  for (size_t g = 0; g < tail.size(); ++g) {
    ASSERT_TRUE(full[head.size() + g] == tail[g]) << "generation " << head.size() + g + 1;
  }
}

Options LazyEllipsoid() {
  Options o;
  o.n = 10;
  o.x0 = Eigen::VectorXd::Constant(10, 3.0);
  o.sigma0 = 2.0;
  o.seed = 42;
  o.eigen_gap = 3;  // lazy: the checkpoint at generation 50 falls between decompositions
  o.max_generations = 120;
  return o;
}

TEST_F(CheckpointTest, ResumeAtGenerationKIsBitIdentical) {
  const Options o = LazyEllipsoid();
  Population full;
  Cmaes reference(o);
  Advance(reference, Ellipsoid, &full);

  Population head, tail;
  {
    Cmaes es(o);
    Advance(es, Ellipsoid, &head, [](const Cmaes& e) { return e.generation() == 50; });
    ASSERT_NE(es.state().run_updates % 3, 0);
    es.Save(Path("k50.ckpt"));
  }
  Cmaes resumed = Cmaes::Load(Path("k50.ckpt"));
  EXPECT_EQ(resumed.generation(), 50);
  Advance(resumed, Ellipsoid, &tail);
  ExpectSamePopulations(full, head, tail);
  ExpectSameState(reference.state(), resumed.state());
  EXPECT_EQ(reference.GetSummary().BriefReport(), resumed.GetSummary().BriefReport());
}

TEST_F(CheckpointTest, ResumeMidGenerationKeepsFinishedResults) {
  Options o = LazyEllipsoid();
  o.maximize = true;  // and with bounds, so the genotype/phenotype map is exercised
  o.lower = Eigen::VectorXd::Constant(10, -4.0);
  o.upper = Eigen::VectorXd::Constant(10, 3.5);
  const auto f = [](const Vector& x) { return -Ellipsoid(x); };
  Population full;
  Cmaes reference(o);
  Advance(reference, f, &full);

  Population head, tail;
  Eigen::MatrixXd in_flight;
  {
    Cmaes es(o);
    Advance(es, f, &head, [](const Cmaes& e) { return e.generation() == 20; });
    in_flight = es.Ask();
    // 4 of 10 results known, one of them a crash to be retried
    for (int k : {7, 2, 5}) es.Report(k, f(in_flight.col(k)));
    es.Report(0, 0.0, EvalStatus::kRetry);
    es.Save(Path("mid.ckpt"));
  }
  Cmaes resumed = Cmaes::Load(Path("mid.ckpt"));
  const Eigen::MatrixXd again = resumed.Ask();
  EXPECT_TRUE(again == in_flight);
  EXPECT_EQ(resumed.Pending(), (std::vector<int>{0, 1, 3, 4, 6, 8, 9}));
  for (int k : resumed.Pending()) resumed.Report(k, f(again.col(k)));
  ASSERT_TRUE(resumed.Tell().completed);
  head.push_back(in_flight);
  Advance(resumed, f, &tail);
  ExpectSamePopulations(full, head, tail);
  EXPECT_TRUE(reference.state().mean == resumed.state().mean);
  EXPECT_TRUE(reference.state().cov == resumed.state().cov);
  EXPECT_EQ(reference.state().sigma, resumed.state().sigma);
  EXPECT_EQ(resumed.GetSummary().retried_evaluations, 1);
  EXPECT_EQ(resumed.evaluations(), reference.evaluations() + 1);
}

TEST_F(CheckpointTest, ResumeAcrossBipopRestarts) {
  Options o;
  o.n = 6;
  o.x0 = Eigen::VectorXd::Constant(6, 3.0);
  o.sigma0 = 2.0;
  o.seed = 3;
  o.restarts = RestartStrategy::kBipop;
  o.max_restarts = 4;
  o.max_evaluations = 60000;
  Population full;
  Cmaes reference(o);
  Advance(reference, Rastrigin, &full);
  ASSERT_GE(reference.state().restarts, 2);

  Population head, tail;
  {
    Cmaes es(o);
    // stop a few generations into the third run
    Advance(es, Rastrigin, &head, [](const Cmaes& e) {
      return e.state().restarts == 2 && e.state().run_generation == 3;
    });
    es.Save(Path("bipop.ckpt"));
  }
  Cmaes resumed = Cmaes::Load(Path("bipop.ckpt"));
  Advance(resumed, Rastrigin, &tail);
  ExpectSamePopulations(full, head, tail);
  ExpectSameState(reference.state(), resumed.state());
  EXPECT_EQ(reference.GetSummary().FullReport(), resumed.GetSummary().FullReport());
}

TEST_F(CheckpointTest, TextRoundTripIsExact) {
  Options o = LazyEllipsoid();
  o.target_f = std::numeric_limits<double>::quiet_NaN();
  o.lower = Eigen::VectorXd::Constant(10, -std::numeric_limits<double>::infinity());
  o.upper = Eigen::VectorXd::Constant(10, 1e300);
  Cmaes es(o);
  Population pops;
  Advance(es, Ellipsoid, &pops, [](const Cmaes& e) { return e.generation() == 7; });
  const std::string text = CheckpointToText(es.options(), es.state());
  const CheckpointData d = CheckpointFromText(text, "memory");
  EXPECT_EQ(CheckpointToText(d.options, d.state), text);
  EXPECT_TRUE(std::isnan(d.options.target_f));
  EXPECT_EQ(d.options.lower[0], -std::numeric_limits<double>::infinity());
}

TEST_F(CheckpointTest, SaveIsAtomicAndOverwrites) {
  Cmaes es(LazyEllipsoid());
  Population pops;
  Advance(es, Ellipsoid, &pops, [](const Cmaes& e) { return e.generation() == 3; });
  es.Save(Path("a.ckpt"));
  Advance(es, Ellipsoid, &pops, [](const Cmaes& e) { return e.generation() == 4; });
  es.Save(Path("a.ckpt"));
  EXPECT_EQ(Cmaes::Load(Path("a.ckpt")).generation(), 4);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.ckpt");  // no temporary left behind
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(es.Save(Path("no/such/dir/a.ckpt")), InputError);
}

// the error names the file and what is wrong
void ExpectRefused(const std::string& path, const std::string& what) {
  try {
    Cmaes::Load(path);
    ADD_FAILURE() << "loaded " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST_F(CheckpointTest, CorruptOrTruncatedIsRefused) {
  Cmaes es(LazyEllipsoid());
  Population pops;
  Advance(es, Ellipsoid, &pops, [](const Cmaes& e) { return e.generation() == 10; });
  es.Save(Path("good.ckpt"));
  const std::string text = ReadAll(Path("good.ckpt"));
  ASSERT_NO_THROW(Cmaes::Load(Path("good.ckpt")));

  // one digit changed in the middle of the covariance matrix
  std::string corrupt = text;
  const size_t at = corrupt.find("\"cov\"");
  size_t digit = corrupt.find_first_of("123456789", at + 40);
  corrupt[digit] = corrupt[digit] == '9' ? '8' : corrupt[digit] + 1;
  WriteAll(Path("corrupt.ckpt"), corrupt);
  ExpectRefused(Path("corrupt.ckpt"), "checksum mismatch");

  WriteAll(Path("half.ckpt"), text.substr(0, text.size() / 2));
  ExpectRefused(Path("half.ckpt"), "truncated");
  WriteAll(Path("tail.ckpt"), text.substr(0, text.size() - 5));
  ExpectRefused(Path("tail.ckpt"), "truncated");
  WriteAll(Path("empty.ckpt"), "");
  ExpectRefused(Path("empty.ckpt"), "empty");
  // a line lost in the middle, trailer intact
  const size_t line = text.find('\n', text.size() / 3);
  const size_t next = text.find('\n', line + 1);
  WriteAll(Path("gap.ckpt"), text.substr(0, line) + text.substr(next));
  ExpectRefused(Path("gap.ckpt"), "truncated or corrupt");
  ExpectRefused(Path("missing.ckpt"), "cannot open");
}

TEST_F(CheckpointTest, WellSignedButWrongIsRefused) {
  Cmaes es(LazyEllipsoid());
  Population pops;
  Advance(es, Ellipsoid, &pops, [](const Cmaes& e) { return e.generation() == 2; });
  const std::string text = CheckpointToText(es.options(), es.state());

  std::string v2 = text;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  WriteAll(Path("v2.ckpt"), Resign(v2));
  ExpectRefused(Path("v2.ckpt"), "unsupported checkpoint version 2");

  std::string other = text;
  other.replace(other.find("ksobi-cmaes-checkpoint\""), 22, "something-else-format!");
  WriteAll(Path("other.ckpt"), Resign(other));
  ExpectRefused(Path("other.ckpt"), "not a ksobi CMA-ES checkpoint");

  std::string no_sigma = text;
  no_sigma.replace(no_sigma.find("\"sigma\":"), 8, "\"sigmb\":");
  WriteAll(Path("nosigma.ckpt"), Resign(no_sigma));
  ExpectRefused(Path("nosigma.ckpt"), "state.sigma': missing");

  std::string bad_mean = text;
  const size_t m = bad_mean.find("\"mean\": [");
  bad_mean.insert(m + 9, "1.5, ");
  WriteAll(Path("mean.ckpt"), Resign(bad_mean));
  ExpectRefused(Path("mean.ckpt"), "mean");

  std::string bad_rng = text;
  const size_t r = bad_rng.find("\"rng\": \"");
  bad_rng.insert(r + 8, "x");
  WriteAll(Path("rng.ckpt"), Resign(bad_rng));
  ExpectRefused(Path("rng.ckpt"), "generator");

  WriteAll(Path("json.ckpt"), Resign("{not json\n#ksobi-cmaes-checkpoint-end x"));
  ExpectRefused(Path("json.ckpt"), "not valid JSON");
}

}  // namespace
}  // namespace ksobi::optimize
