#include "ksobi/behavior/kickoff_objective.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ksobi/common/atomic_file.h"
#include "ksobi/common/error.h"
#include "ksobi/common/format.h"
#include "ksobi/optimize/cmaes.h"
#include "ksobi/skill/formats/skill_io.h"

namespace ksobi::behavior {
namespace fs = std::filesystem;

namespace {

// the optimizer's units: deg for angles and yaw, cm for x/y, 10 ms for holds
double Scale(reduce::Parameter::Kind k) {
  switch (k) {
    case reduce::Parameter::Kind::kStartX:
    case reduce::Parameter::Kind::kStartY:
    case reduce::Parameter::Kind::kHold:
      return 0.01;
    default:
      return 1.0;
  }
}
constexpr double kDelayScale = 0.1;  // the delay in units of 0.1 s

const char* kCsvHeader =
    "generation,best,mean,median,best_so_far,sigma,condition,evaluations,failures,wall_s,evals_per_"
    "s\n";

std::string PoseText(const task::StartPose& p) {
  return ShortestDouble(p.dx) + "," + ShortestDouble(p.dy) + "," + ShortestDouble(p.yaw);
}

class KickoffWorker final : public eval::Worker {
 public:
  KickoffWorker(const KickoffObjective* o)
      : objective_(o), world_(o->model(), 1), task_(o->config().task) {}

  eval::EvalResult Evaluate(const std::vector<double>& x, uint64_t seed) override {
    eval::EvalResult out;
    const KickoffObjectiveConfig& c = objective_->config();
    KickoffCandidate cand;
    std::string error;
    if (!objective_->Decode(x, &cand, &error)) {
      out.status = eval::EvalStatus::kFailed;
      out.fitness = c.fitness.failure_value;
      out.penalty = -1e9;
      out.detail = error;
      return out;
    }
    const task::KickoffPlayers players = cand.players();
    double sum = 0, survived = 0;
    int failures = 0;
    for (int i = 0; i < c.trials; ++i) {
      const task::KickoffResult r =
          task_.RunTrial(world_, players, nullptr, task::TrialSeed(seed, i));
      if (r.failure == task::KickoffFailure::kWorldFault) {
        out.status = eval::EvalStatus::kRetry;
        out.detail = "world fault: " + r.detail;
        return out;
      }
      sum += task::KickoffFitness(c.fitness, r);
      if (r.failure != task::KickoffFailure::kNone) {
        ++failures;
        survived += r.duration;
        if (out.detail.empty())
          out.detail = std::string(task::KickoffFailureName(r.failure)) + ": " + r.detail;
      }
    }
    out.fitness = sum / c.trials;
    if (failures == c.trials) {
      out.status = eval::EvalStatus::kFailed;
      out.penalty = survived / c.trials;
    }
    return out;
  }

 private:
  const KickoffObjective* objective_;
  sim::MujocoWorld world_;
  task::KickoffTask task_;
};

}  // namespace

double SkillKickoffDelay(const skill::Skill& kicker) {
  auto it = kicker.metadata.find(kMetaKickoffDelay);
  if (it == kicker.metadata.end()) return 0.0;
  char* end = nullptr;
  const double d = std::strtod(it->second.c_str(), &end);
  return end != it->second.c_str() && std::isfinite(d) && d >= 0 ? d : 0.0;
}

std::string KickoffObjectiveConfig::Validate() const {
  if (const std::string e = task.Validate(); !e.empty()) return e;
  if (trials < 1) return "trials must be >= 1";
  if (!(delay_min >= 0 && delay_min <= delay0 && delay0 <= delay_max)) {
    return "the kicker delay must satisfy 0 <= delay_min <= delay0 <= delay_max";
  }
  return "";
}

task::KickoffPlayers KickoffCandidate::players() const {
  task::KickoffPlayers p;
  p.toucher = &toucher;
  p.toucher_start = toucher_start;
  p.kicker = &kicker;
  p.kicker_start = kicker_start;
  p.kicker_delay = kicker_delay;
  return p;
}

KickoffObjective::KickoffObjective(std::shared_ptr<const sim::WorldModel> model,
                                   std::shared_ptr<const reduce::Parametrization> toucher,
                                   std::shared_ptr<const reduce::Parametrization> kicker,
                                   KickoffObjectiveConfig config)
    : model_(std::move(model)),
      toucher_(std::move(toucher)),
      kicker_(std::move(kicker)),
      config_(std::move(config)) {
  if (const std::string e = config_.Validate(); !e.empty())
    throw InputError("kickoff config", 0, e);
  if (model_->num_robots() != 2)
    throw InputError("kickoff objective", 0, "the world must hold exactly the two players");
}

int KickoffObjective::size() const { return toucher_->size() + kicker_->size() + 1; }

std::vector<double> KickoffObjective::initial() const {
  std::vector<double> x = toucher_->initial();
  const auto k = kicker_->initial();
  x.insert(x.end(), k.begin(), k.end());
  x.push_back(config_.delay0);
  return x;
}
std::vector<double> KickoffObjective::lower() const {
  std::vector<double> x = toucher_->lower();
  const auto k = kicker_->lower();
  x.insert(x.end(), k.begin(), k.end());
  x.push_back(config_.delay_min);
  return x;
}
std::vector<double> KickoffObjective::upper() const {
  std::vector<double> x = toucher_->upper();
  const auto k = kicker_->upper();
  x.insert(x.end(), k.begin(), k.end());
  x.push_back(config_.delay_max);
  return x;
}
std::vector<double> KickoffObjective::scale() const {
  std::vector<double> s;
  for (const auto* p : {toucher_.get(), kicker_.get()}) {
    for (const auto& q : p->parameters()) s.push_back(Scale(q.kind));
  }
  s.push_back(kDelayScale);
  return s;
}

bool KickoffObjective::Decode(const std::vector<double>& x, KickoffCandidate* out,
                              std::string* error) const {
  if (static_cast<int>(x.size()) != size()) {
    if (error)
      *error =
          "expected " + std::to_string(size()) + " parameters, got " + std::to_string(x.size());
    return false;
  }
  const int nt = toucher_->size();
  const std::vector<double> xt(x.begin(), x.begin() + nt), xk(x.begin() + nt, x.end() - 1);
  double st[3], sk[3];
  KickoffCandidate c;
  if (!toucher_->Decode(xt, &c.toucher, st, error)) return false;
  if (!kicker_->Decode(xk, &c.kicker, sk, error)) return false;
  const double d = x.back();
  if (!std::isfinite(d)) {
    if (error) *error = "the kicker delay is not a number";
    return false;
  }
  c.toucher_start = {st[0], st[1], st[2]};
  c.kicker_start = {sk[0], sk[1], sk[2]};
  c.kicker_delay = std::clamp(d, config_.delay_min, config_.delay_max);
  *out = std::move(c);
  return true;
}

eval::WorkerFactory KickoffObjective::Factory() const {
  return [this] { return std::make_unique<KickoffWorker>(this); };
}

void SaveCandidate(const KickoffCandidate& c, const std::string& toucher_path,
                   const std::string& kicker_path, double fitness, const std::string& note) {
  skill::Skill t = c.toucher, k = c.kicker;
  t.metadata[skill::kMetaStartPose] = PoseText(c.toucher_start);
  k.metadata[skill::kMetaStartPose] = PoseText(c.kicker_start);
  k.metadata[kMetaKickoffDelay] = ShortestDouble(c.kicker_delay);
  for (skill::Skill* s : {&t, &k}) {
    s->metadata["optimized_fitness"] = ShortestDouble(fitness);
    s->metadata["optimized_fitness_function"] = "kickoff";
    if (!note.empty()) s->metadata["optimized_note"] = note;
  }
  skill::SaveSkills(toucher_path, {t});
  skill::SaveSkills(kicker_path, {k});
}

struct KickoffRun::Impl {
  const KickoffObjective& objective;
  eval::Backend& backend;
  eval::OptimizeConfig config;
  std::string dir;
  std::vector<double> scale;
  std::unique_ptr<optimize::Cmaes> es;
  bool has_best = false;
  double best_fitness = -std::numeric_limits<double>::infinity();

  Impl(const KickoffObjective& o, eval::Backend& b, eval::OptimizeConfig c, std::string d)
      : objective(o), backend(b), config(std::move(c)), dir(std::move(d)), scale(o.scale()) {}

  optimize::Options Options() const {
    const int n = objective.size();
    optimize::Options o;
    o.n = n;
    o.lambda = config.population;
    o.sigma0 = config.sigma0;
    o.seed = config.seed;
    o.maximize = true;
    o.max_generations = 0;
    o.x0.resize(n);
    o.lower.resize(n);
    o.upper.resize(n);
    const auto x0 = objective.initial(), lo = objective.lower(), hi = objective.upper();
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

  void SaveBest(const std::vector<double>& x, uint64_t seed, int64_t generation) const {
    KickoffCandidate c;
    std::string error;
    if (!objective.Decode(x, &c, &error)) return;
    SaveCandidate(c, dir + "/best_toucher.json", dir + "/best_kicker.json", best_fitness,
                  "generation " + std::to_string(generation) + ", trial seed " +
                      std::to_string(seed) + ", " + std::to_string(objective.config().trials) +
                      " trial(s), run seed " + std::to_string(config.seed));
  }
};

KickoffRun::KickoffRun(const KickoffObjective& o, eval::Backend& b, eval::OptimizeConfig c,
                       std::string d, NoFiles)
    : impl_(std::make_unique<Impl>(o, b, std::move(c), std::move(d))) {}

KickoffRun::KickoffRun(const KickoffObjective& o, eval::Backend& b, eval::OptimizeConfig c,
                       std::string d, const std::string& resolved)
    : KickoffRun(o, b, std::move(c), std::move(d), NoFiles{}) {
  if (const auto e = impl_->config.Validate(); !e.empty())
    throw InputError("kickoff optimize config", 0, e);
  fs::create_directories(impl_->dir);
  if (fs::exists(impl_->dir + "/checkpoint.json")) {
    throw InputError(impl_->dir, 0, "holds a checkpoint already: use --resume, or another -o");
  }
  WriteFileAtomic(impl_->dir + "/config.json", resolved);
  WriteFileAtomic(impl_->dir + "/stats.csv", kCsvHeader);
  impl_->es = std::make_unique<optimize::Cmaes>(impl_->Options());
}

std::unique_ptr<KickoffRun> KickoffRun::Resume(const KickoffObjective& o, eval::Backend& b,
                                               eval::OptimizeConfig c, std::string dir) {
  std::unique_ptr<KickoffRun> r(new KickoffRun(o, b, std::move(c), dir, NoFiles{}));
  const std::string ck = dir + "/checkpoint.json";
  if (!fs::exists(ck)) throw InputError(dir, 0, "no checkpoint.json to resume from");
  r->impl_->es = std::make_unique<optimize::Cmaes>(optimize::Cmaes::Load(ck));
  if (r->impl_->es->options().n != o.size()) {
    throw InputError(ck, 0,
                     "the checkpoint is for " + std::to_string(r->impl_->es->options().n) +
                         " parameters, the objective has " + std::to_string(o.size()));
  }
  const int64_t g = r->impl_->es->generation();
  std::ifstream in(dir + "/stats.csv");
  std::string line, kept = kCsvHeader;
  std::getline(in, line);
  double best = -std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    if (line.empty() || std::atoll(line.c_str()) > g) continue;
    kept += line + "\n";
    // best_so_far is the fifth column
    size_t p = 0;
    for (int k = 0; k < 4 && p != std::string::npos; ++k) p = line.find(',', p + 1);
    if (p != std::string::npos) best = std::max(best, std::strtod(line.c_str() + p + 1, nullptr));
  }
  WriteFileAtomic(dir + "/stats.csv", kept);
  if (std::isfinite(best)) {
    r->impl_->has_best = true;
    r->impl_->best_fitness = best;
  }
  return r;
}

KickoffRun::~KickoffRun() = default;

eval::RunSummary KickoffRun::Run(const eval::ProgressFn& progress, const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  eval::RunSummary sum;
  sum.run_dir = m.dir;
  std::ofstream csv(m.dir + "/stats.csv", std::ios::app);
  while (!m.es->Done() && m.es->generation() < m.config.generations) {
    if (stop && stop->load()) {
      sum.interrupted = true;
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int64_t gen = m.es->generation();
    const Eigen::MatrixXd& X = m.es->Ask();
    const int lambda = static_cast<int>(X.cols());
    std::vector<eval::Job> jobs(lambda);
    for (int k = 0; k < lambda; ++k) {
      jobs[k] = {m.Physical(X.col(k)), eval::OptimizationRun::CandidateSeed(m.config.seed, gen, k)};
    }
    std::vector<double> values(lambda, 0.0), fitness(lambda, 0.0);
    std::vector<optimize::EvalStatus> status(lambda, optimize::EvalStatus::kOk);
    std::vector<int> todo(lambda);
    for (int k = 0; k < lambda; ++k) todo[k] = k;
    int64_t evals = 0;
    while (true) {
      std::vector<eval::Job> batch;
      for (int k : todo) batch.push_back(jobs[k]);
      const std::vector<eval::EvalResult> res = m.backend.EvaluateBatch(batch);
      evals += static_cast<int64_t>(res.size());
      for (size_t i = 0; i < todo.size(); ++i) {
        const int k = todo[i];
        fitness[k] = res[i].fitness;
        switch (res[i].status) {
          case eval::EvalStatus::kOk:
            status[k] = optimize::EvalStatus::kOk;
            values[k] = res[i].fitness;
            break;
          case eval::EvalStatus::kFailed:
            status[k] = optimize::EvalStatus::kFailed;
            values[k] = res[i].penalty;
            break;
          case eval::EvalStatus::kRetry:
            status[k] = optimize::EvalStatus::kRetry;
            values[k] = std::nan("");
            break;
        }
      }
      const optimize::TellResult tr = m.es->Tell(values, status);
      if (tr.completed) break;
      todo = tr.retry;
    }
    int failures = 0, best_k = -1;
    for (int k = 0; k < lambda; ++k) {
      failures += status[k] != optimize::EvalStatus::kOk;
      if (status[k] == optimize::EvalStatus::kOk && std::isfinite(fitness[k]) &&
          (!m.has_best || fitness[k] > m.best_fitness) &&
          (best_k < 0 || fitness[k] > fitness[best_k])) {
        best_k = k;
      }
    }
    if (best_k >= 0) {
      m.has_best = true;
      m.best_fitness = fitness[best_k];
      m.SaveBest(jobs[best_k].x, jobs[best_k].seed, gen + 1);
    }
    std::vector<double> f = fitness;
    std::sort(f.begin(), f.end());
    eval::GenerationStats st;
    st.generation = m.es->generation();
    st.best = f.back();
    double sf = 0;
    for (double v : f) sf += v;
    st.mean = sf / lambda;
    st.median = lambda % 2 ? f[lambda / 2] : 0.5 * (f[lambda / 2 - 1] + f[lambda / 2]);
    const auto summary = m.es->GetSummary();
    st.best_so_far = m.has_best ? m.best_fitness : -std::numeric_limits<double>::infinity();
    st.sigma = m.es->sigma();
    st.condition = summary.axis_ratio * summary.axis_ratio;
    st.evaluations = m.es->evaluations();
    st.failures = failures;
    st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.evals_per_s = evals / std::max(1e-9, st.wall_s);
    char row[512];
    std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%d,%.4f,%.2f\n",
                  static_cast<long long>(st.generation), st.best, st.mean, st.median,
                  st.best_so_far, st.sigma, st.condition, static_cast<long long>(st.evaluations),
                  st.failures, st.wall_s, st.evals_per_s);
    csv << row;
    csv.flush();
    m.es->Save(m.dir + "/checkpoint.json");
    if (progress) progress(st, m.config.generations);
  }
  sum.generations = m.es->generation();
  sum.evaluations = m.es->evaluations();
  sum.best_fitness = m.has_best ? m.best_fitness : std::nan("");
  sum.mean_x = m.Physical(m.es->Mean());
  if (sum.interrupted)
    sum.reason = "interrupted (resume with --resume " + m.dir + ")";
  else if (m.es->Done())
    sum.reason = m.es->GetSummary().reason_text;
  else
    sum.reason = "generations done";
  return sum;
}

}  // namespace ksobi::behavior
