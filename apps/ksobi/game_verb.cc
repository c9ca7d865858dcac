// `ksobi game --left TEAM.json --right TEAM.json [--half-time S] [--seed N] [--log FILE]
// [--json]`: one game (learn::RunGames of one). `ksobi games ... --games N [--threads T]
// [--backend mpi] [--out DIR] [--logs]`: many, resumable in DIR (learn::RunGames).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/learn/games_run.h"
#include "ksobi/learn/server_game.h"
#include "verbs.h"

namespace ksobi::app {
namespace {

std::string Team(const std::string& name) {
  return std::string(KSOBI_DATA_DIR) + "/teams/" + name + ".json";
}

struct GameOpts {
  learn::GamesConfig c;
  std::string log;
  bool json = false, quiet = false;
};

void Common(CLI::App* cmd, GameOpts* o) {
  o->c.left = Team("ksobi");
  o->c.right = Team("baseline");
  cmd->add_option("--left", o->c.left, "the left team's file")->capture_default_str();
  cmd->add_option("--right", o->c.right, "the right team's file")->capture_default_str();
  cmd->add_option("--half-time", o->c.game.half_time_s, "s of game time per half")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--seed", o->c.seed, "seed (game i: its world and its coin)")
      ->capture_default_str();
  cmd->add_flag("!--server-kickoff-rule", o->c.game.thesis_kickoff_rule,
                "the current server's kick-off rule instead of the thesis's (2014: a second "
                "player's touch lets the kick-off team score)");
  cmd->add_flag("--json", o->json, "print one JSON object");
}

void Print(const learn::GamesSummary& s, const GameOpts& o, bool one) {
  if (o.json) {
    nlohmann::json j = one && s.games == 1 ? behavior::GameResultToJson(s.per_game[0])
                                           : learn::GamesSummaryToJson(s);
    j["left_team"] = o.c.left;
    j["right_team"] = o.c.right;
    j["half_time_s"] = o.c.game.half_time_s;
    j["seed"] = o.c.seed;
    j["thesis_kickoff_rule"] = o.c.game.thesis_kickoff_rule;
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  for (const behavior::GameResult& r : s.per_game) {
    std::printf("%d:%d  (possession left %.0f %%, falls %d/%d, fouls %d, %.1f x real time)%s\n",
                r.score_left, r.score_right, 100 * r.possession_left, r.falls_left, r.falls_right,
                r.fouls, r.real_time_factor, r.fault ? (" fault: " + r.fault_what).c_str() : "");
  }
  if (!one)
    std::printf("%d games: W-L-T %d-%d-%d, goal difference %+.3f +/- %.3f (left minus right)\n",
                s.games, s.wins, s.losses, s.ties, s.mean_goal_difference,
                s.stderr_goal_difference);
}

// this program, for the agents of a server game
std::string SelfPath() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

std::string MakeTempDir(const std::string& stem) {
  std::string t = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
  if (!::mkdtemp(t.data())) throw InputError("cannot make a directory in " + t);
  return t;
}

learn::RunControl Control(const GameOpts& o, const std::atomic<bool>* stop) {
  learn::RunControl rc;
  rc.stop = stop;
  if (!o.quiet) rc.log = [](const std::string& l) { std::fprintf(stderr, "%s\n", l.c_str()); };
  return rc;
}

}  // namespace

void RegisterGame(CLI::App& app) {
  auto* one = app.add_subcommand("game", "one game between two team files (issue 21)");
  auto o1 = std::make_shared<GameOpts>();
  Common(one, o1.get());
  one->add_option("--log", o1->log, "write the game's monitor stream here (one message per line)");
  AddPhysicsOption(one, &o1->c.physics, "over the game's own (behavior::GameScene): ");
  auto server = std::make_shared<learn::ServerGameConfig>();
  auto server_address = std::make_shared<std::string>();
  one->add_option("--server", *server_address,
                  "play on this league server instead (simspark://HOST:PORT,MONITOR_PORT): "
                  "each player a `ksobi agent` process, this one the referee and watcher");
  one->add_option("--players", server->players, "with --server: players per team (0: all)")
      ->check(CLI::Range(0, 11))
      ->capture_default_str();
  one->add_option("--play-time", server->game_time_s,
                  "with --server: s of game time to play (default: both halves)");
  one->add_flag("!--realtime", server->sync_mode,
                "with --server: the agents do not send (syn) (a server in real-time mode)");
  one->add_option("--agents-out", server->out_dir,
                  "with --server: the agents' output files go here (default: a new directory "
                  "in /tmp)");
  one->callback([o1, one, server, server_address] {
    if (!server_address->empty()) {
      learn::ServerGameConfig c = *server;
      c.address = sim::ParseSimsparkAddress(*server_address, "--server");
      c.left = o1->c.left;
      c.right = o1->c.right;
      c.half_time_s = o1->c.game.half_time_s;
      if (one->count("--play-time") == 0) c.game_time_s = 2 * c.half_time_s;
      c.agent_program = SelfPath();
      if (c.out_dir.empty()) c.out_dir = MakeTempDir("ksobi-server-game");
      const learn::ServerGameResult r = learn::RunServerGame(c);
      nlohmann::json j = learn::ServerGameResultToJson(r);
      j["left_team"] = c.left;
      j["right_team"] = c.right;
      j["agents_out"] = c.out_dir;
      if (o1->json) {
        std::printf("%s\n", j.dump().c_str());
      } else {
        std::printf(
            "%d:%d after %.1f s of game time (%.2f x real time), falls %d/%d, agents %d "
            "(joined %d, crashed %d)%s\n",
            r.score_left, r.score_right, r.game_time_s, r.real_time_factor, r.falls_left,
            r.falls_right, r.agents, r.agents_joined, r.agents_crashed,
            r.fault ? (" fault: " + r.fault_what).c_str() : "");
      }
      return;
    }
    GameOpts o = *o1;
    o.c.games = 1;
    o.c.data_dir = KSOBI_DATA_DIR;
    std::string log;
    learn::GamesSummary s =
        learn::Summarize({learn::PlayGame(o.c, 0, o.log.empty() ? nullptr : &log)});
    if (!o.log.empty()) WriteFileAtomic(o.log, log);
    Print(s, o, true);
  });

  auto* many = app.add_subcommand("games", "many games between two team files (Table 2)");
  auto o2 = std::make_shared<GameOpts>();
  Common(many, o2.get());
  many->add_option("--games", o2->c.games, "games")->check(kPositive)->capture_default_str();
  many->add_option("--threads", o2->c.threads, "worker threads (0: all cores)")
      ->check(kNonNegative)
      ->capture_default_str();
  many->add_option("--backend", o2->c.backend, "threads or mpi (under mpirun)")
      ->check(CLI::IsMember({"threads", "mpi"}))
      ->capture_default_str();
  many->add_option("--out", o2->c.out,
                   "run directory: config.json, games.jsonl (one line per game), resumable by "
                   "running the same command again");
  many->add_flag("--logs", o2->c.logs, "DIR/logs/game_NNNN.log: each game's monitor stream");
  many->add_flag("--quiet", o2->quiet, "no progress lines");
  many->callback([o2] {
    GameOpts o = *o2;
    o.c.data_dir = KSOBI_DATA_DIR;
    if (o.c.logs && o.c.out.empty()) throw InputError("--logs needs --out DIR");
    learn::StopOnSignals signals;
    const learn::GamesSummary s = learn::RunGames(o.c, Control(o, signals.stop()));
    if (s.mpi_worker) return;
    Print(s, o, false);
  });
}

}  // namespace ksobi::app
