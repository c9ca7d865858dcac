#include "ksobi/report/kickoff_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ksobi/common/error.h"

namespace ksobi::report {
namespace {

TEST(KickoffReport, RendersCurveAndTable) {
  const std::string dir = ::testing::TempDir() + "/kickoff_report";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/stats.csv")
      << "generation,best,mean,median,best_so_far,sigma,condition,evaluations,failures,wall_s,"
         "evals_per_s\n"
         "1,105,50,60,105,2,1,8,2,1,8\n2,110,70,80,110,2,1,16,1,1,8\n";
  std::ofstream(dir + "/kickoff_eval.json")
      << R"({"formation": "none", "trials": 10, "goal_rate": 0.3, "mean_time_to_goal_s": 9.5,
             "mean_time_touch_to_goal_s": 8.1, "mean_ball_x": 7.2, "failures": 2, "ball_x": [7, 8],
             "formations": [{"formation": "keeper", "trials": 10, "goal_rate": 0.1, "failures": 3}]})";
  const std::string html = RenderKickoffSection(dir);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("<td>keeper</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>30.0</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>9.50</td>"), std::string::npos);
}

TEST(KickoffReport, EmptyAndMalformed) {
  const std::string dir = ::testing::TempDir() + "/kickoff_report_empty";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_NE(RenderKickoffSection(dir).find("No kickoff results"), std::string::npos);
  std::ofstream(dir + "/kickoff_eval.json") << "{";
  try {
    RenderKickoffSection(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kickoff_eval.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace ksobi::report
