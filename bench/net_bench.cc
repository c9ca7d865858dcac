// the agent protocol's per-cycle codec: parsing and formatting a typical full perceptor
// message (time, GS, GYR, ACC, 22 HJ, 2 FRP, See with 8 flags and the ball), and an
// effector message (22 hinge effectors + syn)
#include <benchmark/benchmark.h>

#include <string>

#include "ksobi/net/framing.h"
#include "ksobi/net/messages.h"

namespace {

using namespace ksobi::net;

PerceptorMessage TypicalPercept() {
  PerceptorMessage m;
  m.time = 1234.56;
  m.has_game_state = true;
  m.game_state.time = 42.12;
  m.game_state.play_mode = "PlayOn";
  m.game_state.score_left = 0;
  m.game_state.score_right = 0;
  m.gyro = GyroPerception{"torso", {0.12, -3.45, 0.67}};
  m.accelerometer = AccelerometerPerception{"torso", {0.05, -0.12, 9.79}};
  const char* joints[] = {"hj1",  "hj2",  "raj1", "raj2", "raj3", "raj4", "laj1", "laj2",
                          "laj3", "laj4", "rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6",
                          "llj1", "llj2", "llj3", "llj4", "llj5", "llj6"};
  double a = -45.67;
  for (const char* j : joints) m.joints.push_back({j, a += 7.31});
  m.force_resistance = {{"rf", {0.01, -0.02, -0.01}, {1.23, -0.45, 22.34}},
                        {"lf", {-0.01, 0.02, -0.01}, {-1.02, 0.33, 21.87}}};
  m.has_vision = true;
  double d = 3.1;
  for (const char* f : {"F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R"})
    m.vision.landmarks.push_back({f, {d += 2.37, -d * 1.7, -1.23}});
  m.vision.ball = Polar{2.34, -12.5, -8.76};
  return m;
}

std::string TypicalPerceptText() {
  std::string text;
  AppendPerceptorMessage(TypicalPercept(), &text);
  return text;
}

void BM_ParsePerceptor(benchmark::State& state) {
  const std::string text = TypicalPerceptText();
  SexpParser parser;
  PerceptorMessage m;
  for (auto _ : state) {
    const ParseStatus st = ParsePerceptorMessage(text, &parser, &m);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(m.joints.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_ParsePerceptor);

// the s-expression pass alone (no typed decoding)
void BM_ParseSexpOnly(benchmark::State& state) {
  const std::string text = TypicalPerceptText();
  SexpParser parser;
  for (auto _ : state) {
    const ParseStatus st = parser.Parse(text);
    benchmark::DoNotOptimize(st);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseSexpOnly);

void BM_FormatPerceptor(benchmark::State& state) {
  const PerceptorMessage m = TypicalPercept();
  std::string out;
  for (auto _ : state) {
    out.clear();
    const size_t begin = BeginFrame(&out);
    AppendPerceptorMessage(m, &out);
    EndFrame(&out, begin);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * out.size()));
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FormatPerceptor);

AgentMessage TypicalEffectors() {
  AgentMessage m;
  double v = -1.23;
  for (const char* n :
       {"he1",  "he2",  "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4", "lle1",
        "lle2", "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4", "rle5", "rle6"})
    m.hinges.push_back({n, v += 0.1234});
  m.syn = true;
  return m;
}

void BM_ParseEffectors(benchmark::State& state) {
  std::string text;
  AppendAgentMessage(TypicalEffectors(), &text);
  SexpParser parser;
  AgentMessage m;
  for (auto _ : state) {
    const ParseStatus st = ParseAgentMessage(text, &parser, &m);
    benchmark::DoNotOptimize(st);
  }
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseEffectors);

void BM_FormatEffectors(benchmark::State& state) {
  const AgentMessage m = TypicalEffectors();
  std::string out;
  for (auto _ : state) {
    out.clear();
    AppendAgentMessage(m, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["messages_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FormatEffectors);

}  // namespace
