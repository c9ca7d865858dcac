#pragma once
// each verb registers its CLI11 subcommand

#include <CLI/CLI.hpp>
#include <string>

#include "ksobi/task/kick_task.h"

namespace ksobi::app {

/// "DX,DY,YAW" (m, m, deg) of a --start option; throws InputError naming --start.
task::StartPose ParseStart(const std::string& text);

void RegisterBenchSim(CLI::App& bench);
void RegisterCalibrate(CLI::App& app);
void RegisterSkill(CLI::App& app);
void RegisterEvaluate(CLI::App& app);
void RegisterReduce(CLI::App& app);
void RegisterObserve(CLI::App& app);
void RegisterOptimize(CLI::App& app);
void RegisterReport(CLI::App& app);
void RegisterDemo(CLI::App& app);
void RegisterBenchCmaes(CLI::App& bench);
void RegisterBenchEvaluate(CLI::App& bench);
void RegisterServe(CLI::App& app);
void RegisterBenchServe(CLI::App& bench);
void RegisterKickoff(CLI::App& app);

}  // namespace ksobi::app
