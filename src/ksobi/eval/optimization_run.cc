#include "ksobi/eval/optimization_run.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ksobi/common/error.h"
#include "ksobi/common/file_io.h"
#include "ksobi/common/format.h"
#include "ksobi/optimize/cmaes.h"
#include "ksobi/skill/formats/skill_io.h"
#include "ksobi/task/kick_task.h"

namespace ksobi::eval {

namespace fs = std::filesystem;

std::string OptimizeConfig::Validate() const {
  if (population < 0 || population == 1) return "population must be 0 (default) or >= 2";
  if (generations < 1) return "generations must be >= 1";
  if (!(sigma0 > 0)) return "sigma0 must be > 0";
  if (restarts != "none" && restarts != "ipop" && restarts != "bipop")
    return "restarts must be none, ipop or bipop";
  return "";
}

uint64_t OptimizationRun::CandidateSeed(uint64_t seed, int64_t generation, int k) {
  return task::TrialSeed(task::TrialSeed(seed, static_cast<int>(generation)), k);
}

struct OptimizationRun::Impl {
  const RunProblem& problem;
  Backend& backend;
  OptimizeConfig config;
  std::string dir;
  std::vector<double> scale;
  std::unique_ptr<optimize::Cmaes> es;
  double best_so_far = -std::numeric_limits<double>::infinity();
  // the best successful candidate, tracked here so its files can name its trial seed
  bool has_best = false;
  BestCandidate best;

  Impl(const RunProblem& p, Backend& b, OptimizeConfig c, std::string d)
      : problem(p), backend(b), config(std::move(c)), dir(std::move(d)), scale(p.Units()) {
    best.fitness = -std::numeric_limits<double>::infinity();
    best.run_seed = config.seed;
  }

  optimize::Options Options() const {
    const int n = static_cast<int>(scale.size());
    optimize::Options o;
    o.n = n;
    o.lambda = config.population;
    o.sigma0 = config.sigma0;
    o.seed = config.seed;
    o.maximize = true;
    o.max_generations = 0;  // the run loop counts generations, so a resumed run can be extended
    o.x0.resize(n);
    o.lower.resize(n);
    o.upper.resize(n);
    const auto x0 = problem.Initial(), lo = problem.Lower(), hi = problem.Upper();
    if (static_cast<int>(x0.size()) != n || static_cast<int>(lo.size()) != n ||
        static_cast<int>(hi.size()) != n) {
      throw InputError("optimize problem", 0, "initial, bounds and units differ in size");
    }
    for (int i = 0; i < n; ++i) {
      o.x0[i] = x0[i] / scale[i];
      o.lower[i] = lo[i] / scale[i];
      o.upper[i] = hi[i] / scale[i];
    }
    o.restarts = config.restarts == "ipop"    ? optimize::RestartStrategy::kIpop
                 : config.restarts == "bipop" ? optimize::RestartStrategy::kBipop
                                              : optimize::RestartStrategy::kNone;
    return o;
  }

  std::vector<double> Physical(const Eigen::Ref<const Eigen::VectorXd>& g) const {
    std::vector<double> x(g.size());
    for (int i = 0; i < g.size(); ++i) x[i] = g[i] * scale[i];
    return x;
  }
};

OptimizationRun::OptimizationRun(const RunProblem& problem, Backend& backend, OptimizeConfig config,
                                 std::string run_dir)
    : impl_(std::make_unique<Impl>(problem, backend, std::move(config), std::move(run_dir))) {}

std::unique_ptr<OptimizationRun> OptimizationRun::Start(const RunProblem& problem, Backend& backend,
                                                        OptimizeConfig config,
                                                        std::string run_dir) {
  std::unique_ptr<OptimizationRun> r(
      new OptimizationRun(problem, backend, std::move(config), std::move(run_dir)));
  Impl& m = *r->impl_;
  if (const auto e = m.config.Validate(); !e.empty()) throw InputError("optimize config", 0, e);
  fs::create_directories(m.dir);
  if (fs::exists(m.dir + "/checkpoint.json"))
    throw InputError(m.dir, 0, "holds a checkpoint already: use --resume, or another --out");
  WriteFileAtomic(m.dir + "/stats.csv", results::StatsCsvHeader());
  m.es = std::make_unique<optimize::Cmaes>(m.Options());
  return r;
}

std::unique_ptr<OptimizationRun> OptimizationRun::Resume(const RunProblem& problem,
                                                         Backend& backend, OptimizeConfig config,
                                                         std::string run_dir) {
  std::unique_ptr<OptimizationRun> r(
      new OptimizationRun(problem, backend, std::move(config), run_dir));
  const std::string ck = run_dir + "/checkpoint.json";
  if (!fs::exists(ck)) throw InputError(run_dir, 0, "no checkpoint.json to resume from");
  r->impl_->es = std::make_unique<optimize::Cmaes>(optimize::Cmaes::Load(ck));
  const size_t n = r->impl_->scale.size();
  if (static_cast<size_t>(r->impl_->es->options().n) != n) {
    throw InputError(
        ck, 0,
        "the checkpoint is for " + std::to_string(r->impl_->es->options().n) +
            " parameters, the problem has " + std::to_string(n) +
            " (did a seed skill or reduction named in config.json change since the run began?)");
  }
  // drop statistics rows written after the checkpoint (a kill between the two writes)
  const int64_t g = r->impl_->es->generation();
  const std::string stats = run_dir + "/stats.csv";
  const std::string kept =
      results::StatsCsvUpTo(fs::exists(stats) ? ReadFile(stats, "the statistics") : "", g);
  WriteFileAtomic(run_dir + "/stats.csv", kept);
  const auto& s = r->impl_->es->state();
  if (s.has_best) r->impl_->best_so_far = -s.best_f;
  // the best candidate so far, from its files
  BestCandidate b;
  if (problem.LoadBest(run_dir, &b)) {
    r->impl_->has_best = true;
    r->impl_->best = b;
  }
  return r;
}

OptimizationRun::~OptimizationRun() = default;

RunSummary OptimizationRun::Run(const ProgressFn& progress, const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  RunSummary sum;
  sum.run_dir = m.dir;
  const std::string stats = m.dir + "/stats.csv";
  std::ofstream csv(stats, std::ios::app);
  if (!csv)
    throw InputError(stats, 0,
                     std::string("cannot append to the statistics: ") + std::strerror(errno));
  while (!m.es->Done() && m.es->generation() < m.config.generations) {
    if (stop && stop->load()) {
      sum.interrupted = true;
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int64_t gen = m.es->generation();
    const Eigen::MatrixXd& X = m.es->Ask();
    const int lambda = static_cast<int>(X.cols());
    std::vector<Job> jobs(lambda);
    for (int k = 0; k < lambda; ++k)
      jobs[k] = {m.Physical(X.col(k)), CandidateSeed(m.config.seed, gen, k)};
    std::vector<double> values(lambda, 0.0), fitness(lambda, 0.0);
    std::vector<EvalStatus> status(lambda, EvalStatus::kOk);
    std::vector<int> todo(lambda);
    for (int k = 0; k < lambda; ++k) todo[k] = k;
    int64_t evals = 0;
    int failures = 0;
    while (true) {
      std::vector<Job> batch;
      for (int k : todo) batch.push_back(jobs[k]);
      const std::vector<EvalResult> res = m.backend.EvaluateBatch(batch);
      evals += static_cast<int64_t>(res.size());
      sum.evaluations_this_call += static_cast<int64_t>(res.size());
      for (const EvalResult& r : res) sum.judged_evaluations += r.status != EvalStatus::kRetry;
      for (size_t i = 0; i < todo.size(); ++i) {
        const int k = todo[i];
        const EvalResult& r = res[i];
        fitness[k] = r.fitness;
        status[k] = r.status;
        values[k] = r.status == EvalStatus::kOk       ? r.fitness
                    : r.status == EvalStatus::kFailed ? r.penalty
                                                      : std::nan("");
      }
      const optimize::TellResult tr = m.es->Tell(values, status);
      if (tr.completed) break;
      todo = tr.retry;
    }
    int best_k = -1;
    for (int k = 0; k < lambda; ++k) {
      failures += status[k] != EvalStatus::kOk;
      if (status[k] == EvalStatus::kOk && std::isfinite(fitness[k]) &&
          (!m.has_best || fitness[k] > m.best.fitness) &&
          (best_k < 0 || fitness[k] > fitness[best_k])) {
        best_k = k;
      }
    }
    if (best_k >= 0) {
      m.has_best = true;
      m.best.fitness = fitness[best_k];
      m.best.trial_seed = jobs[best_k].seed;
      m.best.generation = gen + 1;
      m.problem.SaveBest(m.dir, jobs[best_k].x, m.best);
    }
    // statistics of this generation (failures at their fitness value, -1)
    std::vector<double> f = fitness;
    std::sort(f.begin(), f.end());
    GenerationStats st;
    st.generation = m.es->generation();
    st.best = f.back();
    double sumf = 0;
    for (double v : f) sumf += v;
    st.mean = sumf / lambda;
    st.median = lambda % 2 ? f[lambda / 2] : 0.5 * (f[lambda / 2 - 1] + f[lambda / 2]);
    const auto summary = m.es->GetSummary();
    if (m.has_best) m.best_so_far = m.best.fitness;
    st.best_so_far = m.best_so_far;
    st.sigma = m.es->sigma();
    st.condition = summary.axis_ratio * summary.axis_ratio;
    st.evaluations = m.es->evaluations();
    st.failures = failures;
    st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.evals_per_s = evals / std::max(1e-9, st.wall_s);
    csv << results::FormatStatsRow(st);
    csv.flush();
    if (!csv)
      throw InputError(stats, 0,
                       std::string("cannot append to the statistics: ") + std::strerror(errno));
    m.es->Save(m.dir + "/checkpoint.json");
    if (progress) progress(st, m.config.generations);
  }
  sum.generations = m.es->generation();
  sum.evaluations = m.es->evaluations();
  sum.best_fitness = m.has_best ? m.best.fitness : std::nan("");
  sum.mean_x = m.Physical(m.es->Mean());
  if (sum.interrupted)
    sum.reason = "interrupted (resume with --resume " + m.dir + ")";
  else if (m.es->Done())
    sum.reason = m.es->GetSummary().reason_text;
  else
    sum.reason = "generations done";
  return sum;
}

}  // namespace ksobi::eval
