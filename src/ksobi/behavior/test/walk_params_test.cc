#include "ksobi/behavior/walk/walk_params.h"

#include <gtest/gtest.h>

#include <string>

#include "ksobi/common/error.h"

namespace ksobi::behavior {
namespace {

std::string ErrorOf(const nlohmann::json& j, int type = 0) {
  try {
    WalkParamsFromJson(j, type, "set.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkParams, DefaultsValidate) {
  EXPECT_EQ(WalkParams{}.Validate(), "");
  EXPECT_GT(WalkParamKeys().size(), 30u);
}

TEST(WalkParams, ShippedSetsLoadForEveryType) {
  for (const char* set : kWalkSets) {
    for (int type = 0; type < 5; ++type) {
      const WalkParams p =
          LoadWalkParams(std::string(KSOBI_DATA_DIR) + "/walk/" + set + ".json", type);
      EXPECT_EQ(p.name, set);
      EXPECT_EQ(p.Validate(), "");
    }
  }
}

TEST(WalkParams, TypeOverridesApplyToTheirTypeOnly) {
  const nlohmann::json j = {{"phase_s", 0.4}, {"types", {{"3", {{"foot_separation_m", 0.14}}}}}};
  const WalkParams p0 = WalkParamsFromJson(j, 0, "x"), p3 = WalkParamsFromJson(j, 3, "x");
  EXPECT_EQ(p0.phase_s, 0.4);
  EXPECT_EQ(p3.phase_s, 0.4);
  EXPECT_EQ(p0.foot_separation_m, WalkParams{}.foot_separation_m);
  EXPECT_EQ(p3.foot_separation_m, 0.14);
}

TEST(WalkParams, ErrorsNameFileAndField) {
  EXPECT_NE(ErrorOf({{"phase_s", "fast"}}).find("set.json: field 'phase_s': expected a number"),
            std::string::npos)
      << ErrorOf({{"phase_s", "fast"}});
  EXPECT_NE(ErrorOf({{"phase_seconds", 0.3}}).find("field 'phase_seconds': not a walk parameter"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"phase_s", -1}}).find("field 'phase_s': must be within"), std::string::npos);
  EXPECT_NE(ErrorOf({{"types", {{"2", {{"sway_m", 1.0}}}}}}).find("(type 2) field 'sway_m'"),
            std::string::npos)
      << ErrorOf({{"types", {{"2", {{"sway_m", 1.0}}}}}});
  EXPECT_NE(ErrorOf({{"types", {{"1", {{"swayy", 1.0}}}}}}).find("field 'types.1.swayy'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"types", {{"7", nlohmann::json::object()}}}}).find("field 'types.7'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"swing_start_fraction", 0.95}}).find("field 'swing_start_fraction'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(nlohmann::json::array()).find("set.json"), std::string::npos);
}

TEST(WalkParams, JsonRoundTrip) {
  WalkParams p;
  p.phase_s = 0.33;
  p.name = "x";
  const WalkParams q = WalkParamsFromJson(WalkParamsToJson(p), 0, "rt");
  EXPECT_EQ(WalkParamsToJson(q), WalkParamsToJson(p));
}

}  // namespace
}  // namespace ksobi::behavior
