#include "ksobi/learn/games_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/record.h"
#include "ksobi/learn/world_config.h"
#include "ksobi/results/sample.h"
#include "ksobi/sim/worlds/worlds.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::learn {
namespace {

namespace fs = std::filesystem;

std::string LogPath(const std::string& dir, int game) {
  char name[32];
  std::snprintf(name, sizeof name, "game_%04d.log", game);
  return dir + "/logs/" + name;
}

// the two teams' assets and the scene, shared (immutable) by the workers of this process
struct Teams {
  std::unique_ptr<const behavior::TeamAssets> left, right;
  sim::SceneConfig scene;
};

Teams LoadTeams(const GamesConfig& c) {
  if (c.data_dir.empty()) throw InputError("games: no data directory");
  const std::string& data = c.data_dir;
  const behavior::TypeWorld one = [](int type) {
    return sim::MakeWorldFactory(sim::MakeScene(1, type))();
  };
  Teams t;
  const behavior::TeamConfig l = behavior::LoadTeamConfig(c.left);
  const behavior::TeamConfig r = behavior::LoadTeamConfig(c.right);
  t.left = behavior::LoadTeamAssets(l, data, one);
  t.right = behavior::LoadTeamAssets(r, data, one);
  t.scene = behavior::GameScene(l, r);
  if (const std::string e = sim::ApplyPhysicsSettings(&t.scene.physics, c.physics); !e.empty())
    throw InputError("games: " + e);
  return t;
}

// game `index` of a run: its world and its coin seeded with TrialSeed(seed, index)
behavior::GameResult Play(const Teams& teams, const GamesConfig& c, int index, std::string* log) {
  const uint64_t seed = task::TrialSeed(c.seed, index);
  const std::unique_ptr<sim::Simulator> world = sim::MakeWorldFactory(teams.scene, {}, seed)();
  behavior::GameConfig g = c.game;
  g.seed = seed;
  behavior::GameResult r = behavior::RunGame(*world, *teams.left, *teams.right, g, log);
  r.world_seed = seed;
  return r;
}

class GameWorker final : public eval::Worker {
 public:
  GameWorker(const Teams& teams, const GamesConfig& c) : teams_(teams), c_(c) {}
  eval::EvalResult Evaluate(const std::vector<double>& x, uint64_t) override {
    const int index = static_cast<int>(x.at(0));
    std::string log;
    const behavior::GameResult r = Play(teams_, c_, index, c_.logs ? &log : nullptr);
    if (c_.logs && !c_.out.empty()) WriteFileAtomic(LogPath(c_.out, index), log);
    eval::EvalResult e;
    e.fitness = r.score_left - r.score_right;
    nlohmann::json j = behavior::GameResultToJson(r);
    j["game"] = index;
    e.record = j.dump();
    if (r.fault) e.detail = r.fault_what;
    return e;
  }

 private:
  const Teams& teams_;
  const GamesConfig& c_;
};

// DIR/games.jsonl: the finished games by index; a torn last line is dropped (with `rewrite`,
// the file is written again without it)
std::map<int, behavior::GameResult> ReadFinished(
    const std::string& file, int games, const std::function<void(const std::string&)>& warn,
    bool rewrite) {
  std::map<int, behavior::GameResult> done;
  if (!fs::exists(file)) return done;
  std::istringstream in(ReadFile(file, "games file"));
  std::string line, kept;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      if (in.peek() == EOF) {
        warn("warning: " + file + ":" + std::to_string(n) +
             ": a torn last line (an interrupted write), dropped; that game is played again");
        break;
      }
      throw InputError(file, n, "not a JSON line");
    }
    if (!j.contains("game") || !j["game"].is_number_integer())
      throw InputError(file, n, "no integer 'game'");
    const int i = j["game"].get<int>();
    if (i < 0 || i >= games) throw InputError(file, n, "game index out of range");
    try {
      done[i] = behavior::GameResultFromJson(j);
    } catch (const InputError& e) {
      throw InputError(file, n, e.what());
    }
    kept += line + "\n";
  }
  if (rewrite) WriteFileAtomic(file, kept);
  return done;
}

void AppendLine(const std::string& file, const std::string& line) {
  std::ofstream out(file, std::ios::app | std::ios::binary);
  out << line << '\n';
  out.flush();
  if (!out) throw std::runtime_error("cannot append to " + file);
}

}  // namespace

GamesRun LoadGamesRun(const std::string& dir, const std::function<void(const std::string&)>& warn) {
  GamesRun run;
  run.dir = dir;
  const std::string config = dir + "/config.json";
  if (!fs::exists(config)) throw InputError(config + ": no such file (not a games run directory)");
  try {
    run.config = nlohmann::json::parse(ReadFile(config, "games run record"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(config + ": " + e.what());
  }
  if (!run.config.is_object() || run.config.value("kind", std::string()) != "games")
    throw InputError(config + ": not the record of a games run (kind is not \"games\")");
  const nlohmann::json& g = run.config.contains("games") ? run.config["games"] : nlohmann::json();
  const int games = g.is_number_integer() ? g.get<int>() : 0;
  if (games < 1) throw InputError(config + ": games is missing or < 1");
  const auto to_stderr = [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); };
  for (const auto& [i, r] : ReadFinished(dir + "/games.jsonl", std::numeric_limits<int>::max(),
                                         warn ? warn : to_stderr, false))
    run.games.push_back(r);
  return run;
}

behavior::GameResult PlayGame(const GamesConfig& c, int index, std::string* log) {
  const Teams teams = LoadTeams(c);
  return Play(teams, c, index, log);
}

GamesSummary Summarize(const std::vector<behavior::GameResult>& results) {
  GamesSummary s;
  s.per_game = results;
  s.games = static_cast<int>(results.size());
  std::vector<double> diff;
  for (const behavior::GameResult& r : results) {
    const int d = r.score_left - r.score_right;
    diff.push_back(d);
    s.wins += d > 0;
    s.losses += d < 0;
    s.ties += d == 0;
    s.goals_left += r.score_left;
    s.goals_right += r.score_right;
    s.possession_left += r.possession_left;
    s.falls_left += r.falls_left;
    s.falls_right += r.falls_right;
    s.faults += r.fault;
  }
  if (s.games > 0) {
    const double n = s.games;
    s.mean_goal_difference = results::Mean(diff);
    s.stderr_goal_difference = results::StandardError(diff);
    s.goals_left /= n;
    s.goals_right /= n;
    s.possession_left /= n;
    s.falls_left /= n;
    s.falls_right /= n;
  }
  return s;
}

nlohmann::json GamesSummaryToJson(const GamesSummary& s, bool per_game) {
  nlohmann::json j = {{"games", s.games},
                      {"wins", s.wins},
                      {"losses", s.losses},
                      {"ties", s.ties},
                      {"mean_goal_difference", s.mean_goal_difference},
                      {"stderr", s.stderr_goal_difference},
                      {"goals_left", s.goals_left},
                      {"goals_right", s.goals_right},
                      {"possession_left", s.possession_left},
                      {"falls_left", s.falls_left},
                      {"falls_right", s.falls_right},
                      {"faults", s.faults},
                      {"wall_s", s.wall_s},
                      {"backend", s.backend},
                      {"workers", s.workers}};
  nlohmann::json games = nlohmann::json::array();
  if (per_game) {
    for (const behavior::GameResult& r : s.per_game) games.push_back(behavior::GameResultToJson(r));
  }
  j["per_game"] = games;
  return j;
}

GamesSummary RunGames(const GamesConfig& c, const RunControl& control) {
  if (c.games < 1) throw InputError("games must be >= 1");
  if (const std::string e = c.game.Validate(); !e.empty()) throw InputError(e);
  const auto t0 = std::chrono::steady_clock::now();
  const Teams teams = LoadTeams(c);
  const GamesConfig& cc = c;
  const eval::WorkerFactory factory = [&teams, &cc]() -> std::unique_ptr<eval::Worker> {
    return std::make_unique<GameWorker>(teams, cc);
  };
  GamesSummary out;
  std::unique_ptr<eval::MpiSession> mpi;
  const double timeout = c.job_timeout_s > 0 ? c.job_timeout_s : 120 + 4 * 2 * c.game.half_time_s;
  std::unique_ptr<eval::Backend> backend = MakeRunBackend(
      c.backend, factory, ResolveThreads(c.threads), timeout, &mpi, &out.mpi_worker, control);
  if (out.mpi_worker) return out;
  out.backend = backend->name();
  out.workers = backend->workers();

  std::map<int, behavior::GameResult> done;
  std::string jsonl;
  if (!c.out.empty()) {
    const nlohmann::json given = ToRecord(c);
    jsonl = c.out + "/games.jsonl";
    if (fs::exists(c.out + "/config.json")) {
      const nlohmann::json recorded = nlohmann::json::parse(ReadFile(c.out + "/config.json"));
      RequireSameConfiguration(c.out, recorded, given,
                               {"record", "kind", "ksobi_version", "mujoco_version", "games"});
      done = ReadFinished(
          jsonl, c.games, [&control](const std::string& m) { control.Log(m); }, true);
      // the record says how many games the run now plays (the one thing a resume may change)
      if (recorded.value("games", 0) != c.games) WriteRunRecord(c.out, "games", given);
      control.Log("resuming " + c.out + ": " + std::to_string(done.size()) + " of " +
                  std::to_string(c.games) + " games already played");
    } else {
      RefuseExistingRun(c.out);
      WriteRunRecord(c.out, "games", given);
    }
    if (c.logs) fs::create_directories(c.out + "/logs");
  }
  std::vector<int> todo;
  for (int i = 0; i < c.games; ++i)
    if (!done.count(i)) todo.push_back(i);
  const int batch = std::max(1, out.workers);
  int played = 0;
  for (size_t k = 0; k < todo.size(); k += batch) {
    if (control.stop && control.stop->load()) break;
    std::vector<eval::Job> jobs;
    for (size_t b = k; b < std::min(todo.size(), k + batch); ++b)
      jobs.push_back({{static_cast<double>(todo[b])}, task::TrialSeed(c.seed, todo[b])});
    const std::vector<eval::EvalResult> res = backend->EvaluateBatch(jobs);
    for (size_t b = 0; b < res.size(); ++b) {
      const int i = static_cast<int>(jobs[b].x[0]);
      behavior::GameResult r;
      if (res[b].record.empty()) {  // the game threw (a bug or bad input): recorded as a fault
        r.fault = true;
        r.fault_what = res[b].detail.empty() ? "no result" : res[b].detail;
        r.seed = r.world_seed = jobs[b].seed;
      } else {
        r = behavior::GameResultFromJson(nlohmann::json::parse(res[b].record));
      }
      done[i] = r;
      if (!jsonl.empty()) {
        nlohmann::json j = behavior::GameResultToJson(r);
        j["game"] = i;
        AppendLine(jsonl, j.dump());
      }
      ++played;
    }
    // progress: games, the score so far, pace, ETA
    std::vector<behavior::GameResult> sofar;
    for (const auto& [i, r] : done) sofar.push_back(r);
    const GamesSummary s = Summarize(sofar);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = played / std::max(el, 1e-9);
    const double eta = (c.games - static_cast<double>(done.size())) / std::max(rate, 1e-9);
    char line[256];
    std::snprintf(line, sizeof line,
                  "games %d/%d  W-L-T %d-%d-%d  goal difference %+.3f +/- %.3f  %.3f games/s  "
                  "ETA %.0f s",
                  s.games, c.games, s.wins, s.losses, s.ties, s.mean_goal_difference,
                  s.stderr_goal_difference, rate, eta);
    control.Log(line);
  }
  std::vector<behavior::GameResult> all;
  for (const auto& [i, r] : done) all.push_back(r);
  GamesSummary s = Summarize(all);
  s.backend = out.backend;
  s.workers = out.workers;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace ksobi::learn
