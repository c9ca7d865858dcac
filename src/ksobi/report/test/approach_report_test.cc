// The report's approach section: the table of experiments, a heatmap per experiment, the
// binning of the trials into cells, and a malformed file named.

#include "ksobi/report/approach_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/report/svg.h"

namespace ksobi::report {
namespace {

TEST(Heatmap, BinsRatesIntoCells) {
  Heatmap h;
  h.x0 = 0;
  h.x1 = 2;
  h.y0 = 0;
  h.y1 = 1;
  h.nx = 2;
  h.ny = 1;
  BinRates({0.5, 0.6, 1.5, 3.0}, {0.5, 0.5, 0.5, 0.5}, {true, false, true, true}, &h);
  ASSERT_EQ(h.value.size(), 2u);
  EXPECT_DOUBLE_EQ(h.value[0], 0.5);  // one of the two in the left cell
  EXPECT_DOUBLE_EQ(h.value[1], 1.0);  // the right one; (3, 0.5) lies outside
  EXPECT_EQ(h.count[0], 2);
  EXPECT_EQ(h.count[1], 1);
  h.nx = 3;
  BinRates({}, {}, {}, &h);
  EXPECT_TRUE(std::isnan(h.value[2]));
  const std::string svg = HeatmapSvg(h, 300, 200);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(ApproachReport, TableAndHeatmaps) {
  const std::string dir = ::testing::TempDir() + "/approach_report";
  std::filesystem::remove_all(dir);  // an earlier run's files would be read too
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir + "/box_momentum.json", R"({"experiment": "box", "stabilize": "momentum",
    "box_m": 0.1, "trials": 2, "success_rate": 0.5, "ci95": [0.09, 0.91], "fall_rate": 0.5,
    "mean_distance_m": 7.1, "mean_time_to_kick_s": 4.9, "failures": {"fell": 1},
    "per_trial": [{"start_right_m": 0.01, "start_forward_m": -0.02, "success": true},
                  {"start_right_m": -0.04, "start_forward_m": 0.03, "success": false}]})");
  WriteFileAtomic(dir + "/anywhere.json", R"({"experiment": "anywhere", "stabilize": "momentum",
    "trials": 1, "success_rate": 1, "ci95": [0.2, 1], "fall_rate": 0, "mean_distance_m": 7,
    "mean_time_to_kick_s": 12, "failures": {},
    "per_trial": [{"start": [-2, 0, 0], "ball": [0, 0], "success": true}]})");
  const std::string h = RenderApproachSection(dir);
  EXPECT_NE(h.find("id=\"approach\""), std::string::npos);
  EXPECT_NE(h.find("<td>box 0.1 m</td><td>momentum</td><td>2</td><td>50.0</td>"), std::string::npos)
      << h;
  EXPECT_NE(h.find("fell 1"), std::string::npos);
  EXPECT_EQ(std::count(h.begin(), h.end(), '<') > 10, true);
  size_t svgs = 0;
  for (size_t p = h.find("<svg"); p != std::string::npos; p = h.find("<svg", p + 1)) ++svgs;
  EXPECT_EQ(svgs, 2u);  // one heatmap per experiment
  // the anywhere start 2 m straight behind the ball, a success: its cell reads 100 %
  EXPECT_NE(h.find("100% (1)"), std::string::npos);
}

TEST(ApproachReport, EmptyAndMalformed) {
  const std::string dir = ::testing::TempDir() + "/approach_report_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_NE(RenderApproachSection(dir).find("no approach experiments"), std::string::npos);
  WriteFileAtomic(dir + "/box.json", "{\"experiment\": ");
  try {
    RenderApproachSection(dir);
    FAIL() << "a truncated file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ksobi::report
