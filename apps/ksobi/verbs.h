#pragma once
// each verb registers its CLI11 subcommand

#include <CLI/CLI.hpp>

namespace ksobi::app {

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

}  // namespace ksobi::app
