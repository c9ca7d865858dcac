#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ksobi/common/error.h"
#include "ksobi/results/kick_summary.h"
#include "ksobi/results/proportion.h"
#include "ksobi/results/sample.h"
#include "ksobi/results/stats.h"

namespace ksobi::results {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kHeader =
    "generation,best,mean,median,best_so_far,sigma,condition,evaluations,failures,wall_s,evals_per_"
    "s\n";

TEST(ParseTest, StatsCsvAcceptsInfAndNan) {
  const std::string csv = std::string(kHeader) +
                          "1,-1,-1,-1,-inf,0.5,1,200,200,1.5,133.3\n"
                          "\n"
                          "2,12.5,3.25,nan,12.5,0.48,1.2,400,10,3.0,133.3\r\n";
  const auto rows = ParseStatsCsv(csv, "stats.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].generation, 1);
  EXPECT_TRUE(std::isinf(rows[0].best_so_far));
  EXPECT_EQ(rows[1].best, 12.5);
  EXPECT_TRUE(std::isnan(rows[1].median));
  EXPECT_EQ(rows[1].evaluations, 400);
  EXPECT_EQ(rows[1].failures, 10);
}

TEST(ParseTest, StatsCsvErrorsNameFileAndLine) {
  const std::string h = kHeader;
  EXPECT_NE(ErrorOf([&] {
              ParseStatsCsv(h + "1,2,3\n", "x/stats.csv");
            }).find("x/stats.csv:2: expected 11 fields, got 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              ParseStatsCsv(h + "1,2,3,4,5,6,7,8,9,10,11\n1,abc,3,4,5,6,7,8,9,10,11\n", "s.csv");
            }).find("s.csv:3: column 'best': not a number: \"abc\""),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseStatsCsv("", "e.csv"); }).find("e.csv:1: empty"), std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              ParseStatsCsv("gen,best\n", "h.csv");
            }).find("h.csv:1: header lacks column 'generation'"),
            std::string::npos);
}

TEST(ParseTest, SummaryJson) {
  const auto rows = ParseSummary(
      R"({"air": {"name": "a", "mean_distance": 19.2, "air_distance": 11.4, "trials": 100},
          "extra": {"mean_distance": 1}, "version": 3,
          "teacher": {"name": "t", "mean_distance": 17, "ci95": [16.5, 17.5], "stderr": null}})",
      "summary.json");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].key, "teacher");
  EXPECT_EQ(rows[0].ci_hi, 17.5);
  EXPECT_TRUE(std::isnan(rows[0].stderr_m));
  EXPECT_EQ(rows[1].key, "air");
  EXPECT_EQ(rows[1].trials, 100);
  EXPECT_EQ(rows[2].key, "extra");
}

TEST(ParseTest, JsonErrorsNameFileLineAndField) {
  EXPECT_NE(ErrorOf([] {
              ParseSummary("{\n  \"teacher\": {,\n}", "run/summary.json");
            }).find("run/summary.json:2: malformed JSON"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ParseSummary(R"({"teacher": {"mean_distance": "far"}})", "s.json");
            }).find("teacher.mean_distance"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSummary("[1, 2]", "s.json"); }).find("s.json"), std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ParseKickEval(R"({"trials": [{"ball_final": [1]}]})", "e.json", "seed");
            }).find("trials[0].ball_final"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ParseKickEval(R"({"trajectory": [[1, 2, 3], "x"]})", "e.json", "seed");
            }).find("trajectory[1]"),
            std::string::npos);
}

TEST(StatsCsv, TheWriterAndTheReaderAgree) {
  GenerationStats a;
  a.generation = 3;
  a.best = 8.123456789012345;
  a.mean = -1;
  a.median = 0.1;
  a.best_so_far = -HUGE_VAL;
  a.sigma = 0.25;
  a.condition = 12.5;
  a.evaluations = 60;
  a.failures = 4;
  a.wall_s = 1.5;
  a.evals_per_s = 40;
  const std::string text = StatsCsvHeader() + FormatStatsRow(a);
  EXPECT_EQ(StatsCsvHeader(),
            "generation,best,mean,median,best_so_far,sigma,condition,evaluations,failures,wall_s,"
            "evals_per_s\n");
  const auto rows = ParseStatsCsv(text, "stats.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].generation, 3);
  EXPECT_EQ(rows[0].best, a.best);  // 17 digits: exact
  EXPECT_TRUE(std::isinf(rows[0].best_so_far));
  EXPECT_EQ(rows[0].failures, 4);
  EXPECT_EQ(rows[0].wall_s, 1.5);
}

TEST(StatsCsv, RowsAfterTheCheckpointAreDroppedAndTheWallTimeIsTheSum) {
  GenerationStats g;
  std::string text = StatsCsvHeader();
  for (int i = 1; i <= 4; ++i) {
    g.generation = i;
    g.wall_s = 0.5 * i;
    text += FormatStatsRow(g);
  }
  const auto kept = ParseStatsCsv(StatsCsvUpTo(text, 2), "s");
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.back().generation, 2);
  EXPECT_DOUBLE_EQ(TotalWallSeconds(ParseStatsCsv(text, "s")), 5.0);
  EXPECT_TRUE(std::isnan(TotalWallSeconds({})));
}

TEST(Summary, TheWriterAndTheReaderAgree) {
  KickSummary k;
  k.key = "learned";
  k.name = "learned";
  k.mean_distance = 7.25;
  k.stderr_m = 0.1;
  k.ci_lo = 7.05;
  k.ci_hi = 7.45;
  k.fall_rate = 0.05;
  k.failure_rate = 0.1;
  k.trials = 20;
  k.fitness = 6.5;
  k.angle_error_deg = 3;
  k.kicks_without_failure = 18;
  k.max_height = 0.2;
  KickSummary t = k;
  t.key = "teacher";
  const auto rows = ParseSummary(SummaryJson({k, t}), "summary.json");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].key, "teacher");  // Table 1 order
  EXPECT_EQ(rows[1].mean_distance, 7.25);
  EXPECT_EQ(rows[1].trials, 20);
  EXPECT_EQ(rows[1].kicks_without_failure, 18);
  EXPECT_EQ(rows[1].ci_hi, 7.45);
  EXPECT_TRUE(std::isnan(rows[1].air_distance));  // NaN: written as null
}

TEST(KickEvalFile, TheWriterAndTheReaderAgree) {
  KickEval e;
  e.name = "seed";
  e.trials = {{1.5, -0.25, 4, 0.5, 0.1, 42, ""}, {0.1, 0, kNaN, 0, 0.05, 43, "fell"}};
  e.trajectory = {{0, 0, 0.042}, {0.1, 0, 0.05}};
  const KickEval b = ParseKickEval(KickEvalJson(e), "eval/seed.json", "seed");
  EXPECT_EQ(b.key, "seed");
  ASSERT_EQ(b.trials.size(), 2u);
  EXPECT_EQ(b.trials[0].x, 1.5);
  EXPECT_EQ(b.trials[0].seed, 42u);
  EXPECT_EQ(b.trials[1].failure, "fell");
  EXPECT_TRUE(std::isnan(b.trials[1].angle_offset_deg));
  ASSERT_EQ(b.trajectory.size(), 2u);
  EXPECT_EQ(b.trajectory[0][2], 0.042);
}

TEST(Sample, MeanSampleSdAndStandardError) {
  EXPECT_EQ(Mean({}), 0.0);
  EXPECT_EQ(SampleSd({3.0}), 0.0);
  EXPECT_EQ(StandardError({}), 0.0);
  const std::vector<double> v = {1, 2, 3, 6};
  EXPECT_DOUBLE_EQ(Mean(v), 3.0);
  EXPECT_DOUBLE_EQ(SampleSd(v), std::sqrt(14.0 / 3.0));
  EXPECT_DOUBLE_EQ(StandardError(v), std::sqrt(14.0 / 3.0) / 2.0);
}

}  // namespace
TEST(Proportion, WilsonIntervals) {
  // 0 of 10: [0, 0.2775]; 5 of 10: [0.2366, 0.7634]; 2911 of 10000 (the thesis's keyframe
  // figure): +- 0.0089
  Proportion p = WilsonInterval(0, 10);
  EXPECT_EQ(p.rate, 0);
  EXPECT_EQ(p.lo, 0);
  EXPECT_NEAR(p.hi, 0.2775, 1e-4);
  p = WilsonInterval(5, 10);
  EXPECT_NEAR(p.lo, 0.2366, 1e-4);
  EXPECT_NEAR(p.hi, 0.7634, 1e-4);
  p = WilsonInterval(2911, 10000);
  EXPECT_NEAR(p.rate, 0.2911, 1e-12);
  EXPECT_NEAR(p.hi - p.lo, 2 * 0.0089, 4e-4);
  p = WilsonInterval(10, 10);
  EXPECT_NEAR(p.hi, 1, 1e-12);
  EXPECT_LT(p.lo, 1);
  EXPECT_THROW(WilsonInterval(3, 2), std::invalid_argument);
  EXPECT_EQ(WilsonInterval(0, 0).trials, 0);
}

}  // namespace ksobi::results
