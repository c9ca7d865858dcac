#include <gtest/gtest.h>

#include <string>

#include "ksobi/common/error.h"
#include "ksobi/sim/simspark/simspark_world.h"

namespace ksobi::sim {
namespace {

TEST(SimsparkAddress, ParsesHostAndPorts) {
  const SimsparkAddress a = ParseSimsparkAddress("simspark://10.0.0.2:3300,3400");
  EXPECT_EQ(a.host, "10.0.0.2");
  EXPECT_EQ(a.agent_port, 3300);
  EXPECT_EQ(a.monitor_port, 3400);
  EXPECT_EQ(a.ToString(), "simspark://10.0.0.2:3300,3400");
  EXPECT_EQ(ParseSimsparkAddress(a.ToString()), a);
}

TEST(SimsparkAddress, Defaults) {
  const SimsparkAddress d = ParseSimsparkAddress("simspark://");
  EXPECT_EQ(d.host, "127.0.0.1");
  EXPECT_EQ(d.agent_port, 3100);
  EXPECT_EQ(d.monitor_port, 3200);
  EXPECT_EQ(ParseSimsparkAddress("simspark://localhost").host, "localhost");
  EXPECT_EQ(ParseSimsparkAddress("simspark://localhost").agent_port, 3100);
  const SimsparkAddress p = ParseSimsparkAddress("simspark://:3105");
  EXPECT_EQ(p.host, "127.0.0.1");
  EXPECT_EQ(p.agent_port, 3105);
  EXPECT_EQ(p.monitor_port, 3200);
}

TEST(SimsparkAddress, RecognisesTheScheme) {
  EXPECT_TRUE(IsSimsparkAddress("simspark://x"));
  EXPECT_FALSE(IsSimsparkAddress("embedded"));
  EXPECT_FALSE(IsSimsparkAddress("simspark:/x"));
}

TEST(SimsparkAddress, BadInputNamesTheOption) {
  for (const char* bad :
       {"embedded", "tcp://host:3100", "simspark://host:", "simspark://host:31x0",
        "simspark://host:0", "simspark://host:70000", "simspark://host:3100,",
        "simspark://host:3100,abc", "simspark://host:3100,3100", "simspark://ho st:3100",
        "simspark://host,3200", "simspark://host:-1", "simspark://host:123456"}) {
    try {
      ParseSimsparkAddress(bad, "--sim");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--sim"), std::string::npos) << e.what();
    }
  }
}

TEST(SimsparkAddress, SimOption) {
  EXPECT_TRUE(ParseSimOption({}).empty());
  EXPECT_TRUE(ParseSimOption({"embedded"}).empty());
  const auto two = ParseSimOption({"simspark://:3100,3200", "simspark://:3101,3201"});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].agent_port, 3101);
  EXPECT_THROW(ParseSimOption({"simspark://", "simspark://127.0.0.1:3100,3200"}), InputError);
  EXPECT_THROW(ParseSimOption({"embedded", "simspark://"}), InputError);
  EXPECT_THROW(ParseSimOption({"mujoco"}), InputError);
}

TEST(SimsparkConfig, ValidateNamesTheField) {
  SimsparkConfig c;
  EXPECT_EQ(c.Validate(), "");
  c.team_name = "two words";
  EXPECT_NE(c.Validate().find("team_name"), std::string::npos);
  // a fresh config, not one assigned from a temporary (GCC 12 warns that the temporary's
  // strings may be used uninitialized)
  SimsparkConfig type7;
  type7.robot_type = 7;
  EXPECT_NE(type7.Validate().find("robot_type"), std::string::npos);
  EXPECT_THROW(SimsparkWorld{type7}, InputError);
}

}  // namespace
}  // namespace ksobi::sim
