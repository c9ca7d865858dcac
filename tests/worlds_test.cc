// sim::MakeWorldFactory: a scene as embedded worlds, and as network worlds against
// `ksobi serve` in-process (loopback): the same robots in both.
#include "ksobi/sim/worlds/worlds.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "ksobi/common/error.h"
#include "ksobi/server/server.h"

namespace ksobi::sim {
namespace {

TEST(Worlds, ASceneBecomesEmbeddedWorldsSharingOneModel) {
  SceneConfig scene = MakeScene(2, 3);
  const WorldFactory make = MakeWorldFactory(scene);
  const auto a = make(), b = make();
  ASSERT_EQ(a->num_robots(), 2);
  EXPECT_NE(a.get(), b.get());
  EXPECT_EQ(a->description(1).type, 3);
  EXPECT_EQ(&a->description(0), &b->description(0));  // one shared immutable model
  a->Step();
  EXPECT_GT(a->time(), b->time());  // per-run state apart
  scene.physics.timestep = 0.003;   // does not divide the cycle
  EXPECT_THROW(MakeWorldFactory(scene), InputError);
}

TEST(Worlds, TheScenesRobotsAreTheAgents) {
  SceneConfig scene = MakeScene(3, 0);
  scene.robots[2].type = 4;
  const std::vector<SimsparkAgent> agents = SceneAgents(scene);
  ASSERT_EQ(agents.size(), 3u);
  EXPECT_EQ(agents[0].team_name, "KSOBI");
  EXPECT_EQ(agents[1].unum, 2);
  EXPECT_EQ(agents[2].team_name, "OPPONENT");
  EXPECT_EQ(agents[2].robot_type, 4);
}

TEST(Worlds, WithAServerTheFactoryConnectsTheScenesRobots) {
  server::ServerConfig sc;
  sc.agent_port = sc.monitor_port = 0;
  sc.sync_mode = true;
  sc.real_time = false;
  sc.max_agents = 2;
  sc.log_connections = false;
  server::Server srv(sc);
  std::atomic<bool> stop{false};
  std::thread t([&] { srv.Run(stop); });
  NetworkOptions net;
  net.servers = {SimsparkAddress{"127.0.0.1", srv.agent_port(), srv.monitor_port()}};
  SceneConfig scene = MakeScene(1, 0);
  scene.robots.push_back({2, Team::kLeft, 2});
  {
    const auto w = MakeWorldFactory(scene, net)();
    EXPECT_FALSE(w->fault().active) << w->fault().what;
    ASSERT_EQ(w->num_robots(), 2);
    EXPECT_EQ(w->description(1).type, 2);
    w->Reset();
    w->Step();
    EXPECT_FALSE(w->fault().active) << w->fault().what;
  }
  stop = true;
  t.join();
}

}  // namespace
}  // namespace ksobi::sim
