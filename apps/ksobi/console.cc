// what the run verbs print while a run goes: its news and a line per generation

#include <chrono>
#include <cmath>
#include <cstdio>

#include "verbs.h"

namespace ksobi::app {

learn::RunControl ConsoleControl(const std::string& verb, bool quiet, const std::atomic<bool>* stop,
                                 int every, const Clock::time_point* since) {
  learn::RunControl c;
  c.stop = stop;
  if (quiet) return c;
  // "ksobi VERB: " before a news line, or the seconds since `since` before every line
  const auto lead = [verb, since](bool news) {
    if (since)
      std::fprintf(stderr, "[%6.1fs] ",
                   std::chrono::duration<double>(Clock::now() - *since).count());
    else if (news)
      std::fprintf(stderr, "ksobi %s: ", verb.c_str());
  };
  c.log = [lead](const std::string& line) {
    lead(true);
    std::fprintf(stderr, "%s\n", line.c_str());
  };
  c.progress = [every, lead](const learn::Progress& p) {
    const auto& st = p.stats;
    if (every > 1 && st.generation % every != 0 && st.generation != p.total_generations) return;
    lead(false);
    std::fprintf(stderr,
                 "%s gen %4lld/%d  best %8.3f  so far %8.3f  mean %8.3f  fail %3lld  sigma %6.3f  "
                 "%6.1f evals/s  ETA %s\n",
                 p.step.c_str(), static_cast<long long>(st.generation), p.total_generations,
                 st.best, std::isfinite(st.best_so_far) ? st.best_so_far : -1.0, st.mean,
                 static_cast<long long>(st.failures), st.sigma, st.evals_per_s,
                 learn::Duration(p.eta_s).c_str());
  };
  return c;
}

learn::ResumeOptions ResumeOptionsOf(const CLI::App& cmd, int generations,
                                     const std::vector<std::string>& sims) {
  learn::ResumeOptions ro;  // --resume alone finishes the run as configured
  if (cmd.count("--generations") > 0) ro.generations = generations;
  if (cmd.count("--sim") > 0) ro.sims = sims;
  return ro;
}

void EndRun(const eval::RunSummary& summary, int signal) {
  if (summary.interrupted) throw ExitStatus{InterruptedStatus(signal), ""};
  if (summary.AllWorldFaults())
    throw WorldFaultRun("every evaluation of the run hit a world fault (is the --sim server up?)");
}

}  // namespace ksobi::app
