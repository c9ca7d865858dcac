#pragma once
/// Many games between two team files (issue 21, the thesis's Table 2): game i is seeded with
/// task::TrialSeed(seed, i) (its world and its coin), so a game's result does not depend on
/// the backend, the number of workers or the order; the games go to an eval::Backend (threads,
/// or MPI ranks: one game per rank at a time), each result carried whole as its record. With
/// a run directory the run is resumable: DIR/config.json records it, DIR/games.jsonl gets one
/// line per finished game as it lands (a torn last line is dropped with a warning), and a run
/// started again in DIR plays only the games missing; DIR/logs/game_NNNN.log holds each game's
/// monitor stream when asked.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ksobi/behavior/team/game.h"
#include "ksobi/learn/run.h"

namespace ksobi::learn {

struct GamesConfig {
  std::string left, right;  ///< team files (data/teams/NAME.json)
  int games = 10;
  uint64_t seed = 1;
  behavior::GameConfig game;        ///< its seed is each game's
  int threads = 1;                  ///< 0: all cores
  std::string backend = "threads";  ///< threads | mpi
  double job_timeout_s = 0;         ///< 0: from the half time
  std::string out;                  ///< run directory ("": no files, no resume)
  bool logs = false;                ///< DIR/logs/game_NNNN.log
  std::string data_dir;             ///< walk/, skills/, approach/ (the shipped data/)
  /// KEY=VALUE physics settings over GameScene's (sim::ApplyPhysicsSettings; `ksobi game
  /// --physics`, for measuring a setting in a game); not part of a run directory's record
  std::vector<std::string> physics;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("left", s.left);
    v("right", s.right);
    v("games", s.games);
    v("seed", s.seed);
    v("half_time_s", s.game.half_time_s);
    v("kickoff_wait_s", s.game.kickoff_wait_s);
    v("thesis_kickoff_rule", s.game.thesis_kickoff_rule);
    v("log_interval", s.game.log_interval);
  }
};

struct GamesSummary {
  int games = 0;                               ///< played (the per-game results below)
  int wins = 0, losses = 0, ties = 0;          ///< the left team's
  double mean_goal_difference = 0;             ///< left minus right
  double stderr_goal_difference = 0;           ///< its standard error
  double goals_left = 0, goals_right = 0;      ///< means per game
  double possession_left = 0;                  ///< mean
  int faults = 0;                              ///< games a world fault ended
  double falls_left = 0, falls_right = 0;      ///< means per game
  double wall_s = 0;                           ///< of this process
  std::vector<behavior::GameResult> per_game;  ///< by game index
  std::string backend;
  int workers = 0;
  bool mpi_worker = false;  ///< this process was an MPI worker rank (no summary)
};
/// The summary's JSON (issue 21's keys: games, wins, losses, ties, mean_goal_difference,
/// stderr, per_game).
nlohmann::json GamesSummaryToJson(const GamesSummary& s, bool per_game = true);
/// The figures of `results` (games in order).
GamesSummary Summarize(const std::vector<behavior::GameResult>& results);

/// A games run directory as it stands (a finished run, or one still playing): its record
/// (DIR/config.json: kind "games", left, right, games, seed, half_time_s, ...) and
/// its finished games in index order. A torn last line of games.jsonl (a write under way or
/// interrupted) is skipped with a message to `warn` (standard error without one); the files are not
/// changed. InputError naming the file (and line) for a missing or malformed record or result.
struct GamesRun {
  std::string dir;
  nlohmann::json config;
  std::vector<behavior::GameResult> games;
};
GamesRun LoadGamesRun(const std::string& dir,
                      const std::function<void(const std::string&)>& warn = {});

/// Game `index` of the run `config` describes (the same game RunGames plays as game
/// `index`), in this thread; `log`, if given, gets its monitor stream.
behavior::GameResult PlayGame(const GamesConfig& config, int index, std::string* log = nullptr);

/// Plays the games (a resumed run: those missing). Progress after each batch through
/// `control.log` (games done, score so far, games/s, ETA); control.stop ends it after the
/// batch (everything finished is on disk). InputError for bad team files or a run directory
/// that holds a different run.
GamesSummary RunGames(const GamesConfig& config, const RunControl& control);

}  // namespace ksobi::learn
