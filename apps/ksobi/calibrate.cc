// `ksobi calibrate`: the embedded world's figures next to the real server's measurements
// (domain spec section 10), so a user can see what transfers.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "ksobi/common/error.h"
#include "ksobi/sim/field.h"
#include "ksobi/sim/trace.h"
#include "ksobi/sim/worlds/worlds.h"
#include "verbs.h"

namespace ksobi::app {

namespace {

void Hold(sim::Simulator& w, const robot::JointArray<double>& pose) {
  const auto& p = w.perception(0);
  for (int j = 0; j < w.num_joints(0); ++j)
    w.SetJointVelocity(0, j, 0.15 * (pose[j] - p.joint_deg[j]));
}

nlohmann::json Measure(int type) {
  const sim::WorldFactory make = sim::MakeWorldFactory(sim::MakeScene(1, type));
  const robot::NaoDescription nao = robot::MakeNao(type);
  nlohmann::json out;
  const auto pose = nao.StandingPose();
  {  // standing: torso height, foot forces, accelerometer
    const auto world = make();
    sim::Simulator& w = *world;
    w.SetJointAngles(0, pose);
    w.PlaceRobot(0, -2, 1, 0);
    for (int i = 0; i < 100; ++i) {
      Hold(w, pose);
      w.Step();
    }
    const auto& p = w.perception(0);
    out["stand_torso_z"] = p.torso_pos.z();
    out["stand_sole_depth"] = nao.SoleDepth();
    out["stand_left_foot_fz"] = p.frp[sim::kLeftFoot].force.z();
    out["stand_right_foot_fz"] = p.frp[sim::kRightFoot].force.z();
    out["stand_acc_z"] = p.acc.z();
  }
  {  // joint speed: 1 rad/s and 100 rad/s commands on the head yaw
    const auto world = make();
    sim::Simulator& w = *world;
    w.SetJointAngles(0, pose);
    w.PlaceRobot(0, -2, 1, 0);
    for (int i = 0; i < 10; ++i) w.Step();
    for (double v : {1.0, 100.0}) {
      w.SetJointAngles(0, pose);
      w.SetJointVelocity(0, robot::kHe1, v);
      double prev = 0, step = 0;
      for (int i = 0; i < 8; ++i) {
        w.Step();
        step = w.perception(0).joint_deg[robot::kHe1] - prev;
        prev = w.perception(0).joint_deg[robot::kHe1];
      }
      out[v < 2 ? "joint_deg_per_cycle_at_1" : "joint_deg_per_cycle_at_100"] = step;
    }
  }
  {  // ball rolling 0.677 m per m/s, dropped ball rebound
    nlohmann::json roll = nlohmann::json::object();
    for (double v0 : {1.0, 2.0, 4.0, 8.0}) {
      const auto world = make();
      sim::Simulator& w = *world;
      w.PlaceRobot(0, -10, 8, 0);
      w.SetPlayMode(sim::PlayMode::kPlayOn);
      w.PlaceBall(Vec3(-5, 0, sim::kBallRadius), Vec3(v0, 0, 0));
      double at2 = 0;
      for (int i = 0; i < 500; ++i) {
        w.Step();
        if (i == 99) at2 = w.perception(0).ball_pos.x() + 5;
      }
      const double d = w.perception(0).ball_pos.x() + 5;
      roll[std::to_string(static_cast<int>(v0))] = {
          {"distance", d}, {"per_mps", d / v0}, {"share_in_2s", at2 / d}};
    }
    out["ball_roll"] = roll;
    const auto world = make();
    sim::Simulator& w = *world;
    w.PlaceRobot(0, -10, 8, 0);
    w.SetPlayMode(sim::PlayMode::kPlayOn);
    w.PlaceBall(Vec3(3, 0, 1.0));
    double apex = 0, prev_vz = 0;
    bool bounced = false;
    for (int i = 0; i < 60; ++i) {
      w.Step();
      const double vz = w.perception(0).ball_vel.z();
      if (prev_vz < 0 && vz > 0) bounced = true;
      if (bounced) apex = std::max(apex, w.perception(0).ball_pos.z());
      prev_vz = vz;
    }
    out["ball_rebound_apex_from_1m"] = apex;
    for (int i = 0; i < 150; ++i) w.Step();
    out["ball_rest_z"] = w.perception(0).ball_pos.z();
  }
  return out;
}

nlohmann::json StatJson(const sim::ErrorStat& e) {
  return {{"rms", e.rms}, {"worst", e.worst}, {"worst_cycle", e.worst_cycle}};
}

/// The trace files named by `paths` (a directory stands for its *.csv files, sorted).
std::vector<std::string> TraceFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (std::filesystem::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.path().extension() == ".csv") in_dir.push_back(e.path().string());
      }
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) throw InputError(p, 0, "no trace (*.csv) in this directory");
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.push_back(p);
    }
  }
  return files;
}

/// Each trace replayed open loop in the embedded world and compared cycle by cycle.
nlohmann::json CompareWithTraces(const std::vector<std::string>& paths,
                                 const std::string& replay_dir,
                                 const std::vector<std::string>& physics) {
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& f : TraceFiles(paths)) {
    const sim::Trace t = sim::ReadTrace(f);
    const auto w = sim::MakeWorldFactory(WithPhysics(sim::MakeScene(1, t.robot_type), physics))();
    const sim::Trace r = sim::ReplayTrace(t, *w);
    if (!replay_dir.empty()) {
      std::filesystem::create_directories(replay_dir);
      sim::WriteTrace(
          r, (std::filesystem::path(replay_dir) / std::filesystem::path(f).filename()).string());
    }
    const sim::TraceComparison c = sim::CompareTraces(t, r);
    nlohmann::json joints = nlohmann::json::object();
    for (size_t j = 0; j < c.joint_rms_deg.size(); ++j) {
      joints[std::string(robot::PerceptorName(static_cast<int>(j)))] = c.joint_rms_deg[j];
    }
    rows.push_back(
        {{"file", f},
         {"world", t.world},
         {"note", t.note},
         {"cycles", c.cycles},
         {"replay_fault", w->fault().active ? nlohmann::json(w->fault().what) : nlohmann::json()},
         {"joint_deg", StatJson(c.joint_deg)},
         {"joint_rms_deg", joints},
         {"torso_height", StatJson(c.torso_height)},
         {"torso_tilt_deg", StatJson(c.torso_tilt_deg)},
         {"torso_xy", StatJson(c.torso_xy)},
         {"foot_force_z", StatJson(c.foot_force_z)},
         {"foot_contact_agreement", c.foot_contact_agreement},
         {"gyro", StatJson(c.gyro)},
         {"acc", StatJson(c.acc)},
         {"ball", StatJson(c.ball)}});
  }
  return rows;
}

// the replays of real traces: RMS and worst error per quantity
void PrintTraceComparison(const std::vector<std::string>& traces, const std::string& replay_dir,
                          const std::vector<std::string>& physics, bool json) {
  const nlohmann::json rows = CompareWithTraces(traces, replay_dir, physics);
  if (json) {
    std::printf("%s\n", nlohmann::json({{"traces", rows}}).dump().c_str());
    return;
  }
  std::printf("%-34s %6s %14s %14s %12s %12s %8s %12s\n", "trace (replayed embedded)", "cycles",
              "joints deg", "torso z m", "tilt deg", "foot fz N", "contact", "ball m");
  for (const auto& r : rows) {
    auto cell = [&](const char* k) {
      char b[64];
      std::snprintf(b, sizeof b, "%.3g/%.3g", r[k]["rms"].get<double>(),
                    r[k]["worst"].get<double>());
      return std::string(b);
    };
    std::printf("%-34s %6d %14s %14s %12s %12s %7.1f%% %12s\n",
                std::filesystem::path(r["file"].get<std::string>()).filename().string().c_str(),
                r["cycles"].get<int>(), cell("joint_deg").c_str(), cell("torso_height").c_str(),
                cell("torso_tilt_deg").c_str(), cell("foot_force_z").c_str(),
                100 * r["foot_contact_agreement"].get<double>(), cell("ball").c_str());
  }
  std::printf(
      "(RMS/worst over every cycle; goals: joints 1 deg RMS, torso height 1 cm, contact 95 "
      "%%)\n");
}

// the embedded world's figures next to the real server's measurements
void PrintMeasurements(int type, bool json) {
  nlohmann::json m = Measure(type);
  const nlohmann::json real = {{"stand_torso_z", "0.381-0.384"},
                               {"stand_foot_fz", 22.59},
                               {"stand_acc_z", 9.81},
                               {"joint_deg_per_cycle_at_1", 1.146},
                               {"joint_deg_per_cycle_at_100", 7.02},
                               {"ball_roll_per_mps", 0.677},
                               {"ball_roll_share_in_2s", 0.88},
                               {"ball_rebound_apex_from_1m", 0.387},
                               {"ball_rest_z", 0.04028}};
  if (json) {
    std::printf(
        "%s\n",
        nlohmann::json({{"type", type}, {"embedded", m}, {"real_server", real}}).dump().c_str());
    return;
  }
  std::printf("ksobi calibrate (type %d): embedded world vs real server (rcssserver3d 0.7.3)\n",
              type);
  std::printf("  standing torso centre z    %.4f m        real 0.381-0.384 m\n",
              m["stand_torso_z"].get<double>());
  std::printf("  foot force z (left/right)  %.2f / %.2f N   real 22.59 N each\n",
              m["stand_left_foot_fz"].get<double>(), m["stand_right_foot_fz"].get<double>());
  std::printf("  standing ACC z             %.2f m/s^2    real 9.81\n",
              m["stand_acc_z"].get<double>());
  std::printf("  joint at 1 rad/s           %.3f deg/cycle real 1.146\n",
              m["joint_deg_per_cycle_at_1"].get<double>());
  std::printf("  joint at 100 rad/s         %.3f deg/cycle real 7.02 (clamped)\n",
              m["joint_deg_per_cycle_at_100"].get<double>());
  for (auto& [k, v] : m["ball_roll"].items()) {
    std::printf(
        "  ball rolled at %s m/s       %.3f m = %.3f m per m/s (%.0f %% in 2 s)  real 0.677 (88 "
        "%%)\n",
        k.c_str(), v["distance"].get<double>(), v["per_mps"].get<double>(),
        100 * v["share_in_2s"].get<double>());
  }
  std::printf("  ball dropped from 1 m      apex %.3f m    real 0.387 m\n",
              m["ball_rebound_apex_from_1m"].get<double>());
  std::printf("  resting ball centre z      %.4f m        real 0.04028 m\n",
              m["ball_rest_z"].get<double>());
}

}  // namespace

void RegisterCalibrate(CLI::App& app) {
  auto type = std::make_shared<int>(0);
  auto json = std::make_shared<bool>(false);
  auto traces = std::make_shared<std::vector<std::string>>();
  auto replay_dir = std::make_shared<std::string>();
  auto physics = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "the embedded world's figures next to the real server's (spec section 10)");
  cmd->add_option("--type", *type, "NAO type 0..4")->check(CLI::Range(0, 4));
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->add_option("--trace", *traces,
                  "per-cycle traces (files or directories of *.csv, from `ksobi trace`) to replay "
                  "open loop in the "
                  "embedded world: RMS and worst error per quantity");
  cmd->add_option("--replay-out", *replay_dir,
                  "with --trace: write each embedded replay there (same file names)");
  AddPhysicsOption(cmd, physics.get(), "with --trace (a replay): ");
  cmd->callback([type, json, traces, replay_dir, physics] {
    if (!traces->empty())
      PrintTraceComparison(*traces, *replay_dir, *physics, *json);
    else
      PrintMeasurements(*type, *json);
  });
}

}  // namespace ksobi::app
