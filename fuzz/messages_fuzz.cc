// libFuzzer target: framing and every typed codec of the net layer on arbitrary bytes.
//  - the input is fed to a FrameDecoder in chunks whose sizes come from the input itself;
//    the frames must come out in order whatever the split;
//  - the input is parsed as an agent message, a perceptor message, trainer commands and two
//    monitor messages (split at a byte chosen by the input); whatever parses is formatted
//    again, and the formatted text must parse to the same shape.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "ksobi/net/framing.h"
#include "ksobi/net/messages.h"
#include "ksobi/net/monitor.h"

namespace {

using namespace ksobi::net;

void Require(bool cond, const char* what) {
  if (!cond) {
    std::fprintf(stderr, "messages_fuzz: invariant failed: %s\n", what);
    std::abort();
  }
}

void FuzzFraming(std::string_view data) {
  // the frames the whole input holds, fed at once
  FrameDecoder whole(512);
  whole.Feed(data);
  std::vector<std::string> frames;
  std::string_view p;
  FrameDecoder::Status last;
  while ((last = whole.Next(&p)) == FrameDecoder::Status::kFrame) frames.emplace_back(p);
  // the same input in chunks of 1..16 bytes chosen by the input's own bytes
  FrameDecoder chunked(512);
  std::vector<std::string> got;
  FrameDecoder::Status chunked_last = FrameDecoder::Status::kNeedMore;
  size_t at = 0, k = 0;
  while (at < data.size()) {
    const size_t n = std::min<size_t>(1 + static_cast<unsigned char>(data[k++ % data.size()]) % 16,
                                      data.size() - at);
    chunked.Feed(data.substr(at, n));
    at += n;
    while ((chunked_last = chunked.Next(&p)) == FrameDecoder::Status::kFrame) got.emplace_back(p);
  }
  Require(got == frames, "chunked framing gives the same frames");
  Require((last == FrameDecoder::Status::kError) == chunked.failed(), "same error state");
  if (!data.empty()) Require(chunked_last == last, "same final status");
  // the frames written again give the same stream prefix
  std::string again;
  for (const std::string& f : frames) AppendFrame(&again, f);
  Require(data.substr(0, again.size()) == again, "re-framed frames reproduce the stream");
}

void FuzzAgent(std::string_view text, SexpParser* parser) {
  AgentMessage m;
  if (!ParseAgentMessage(text, parser, &m).ok()) return;
  std::string out;
  AppendAgentMessage(m, &out, 6);
  AgentMessage back;
  const ParseStatus st = ParseAgentMessage(out, parser, &back);
  Require(st.ok(), "formatted agent message parses");
  Require(back.hinges.size() == m.hinges.size() && back.scene.has_value() == m.scene.has_value() &&
              back.init == m.init && back.say == m.say && back.syn == m.syn &&
              back.pass == m.pass && back.beam.has_value() == m.beam.has_value() &&
              back.unknown == 0,
          "agent message shape survives formatting");
}

void FuzzPercept(std::string_view text, SexpParser* parser) {
  PerceptorMessage m;
  if (!ParsePerceptorMessage(text, parser, &m).ok()) return;
  std::string out;
  AppendPerceptorMessage(m, &out);
  PerceptorMessage back;
  const ParseStatus st = ParsePerceptorMessage(out, parser, &back);
  Require(st.ok(), "formatted perceptor message parses");
  Require(back.joints.size() == m.joints.size() &&
              back.force_resistance.size() == m.force_resistance.size() &&
              back.hear.size() == m.hear.size() && back.has_vision == m.has_vision &&
              back.has_game_state == m.has_game_state && back.unknown == 0,
          "perceptor message shape survives formatting");
  if (m.has_vision)
    Require(back.vision.landmarks.size() == m.vision.landmarks.size() &&
                back.vision.players.size() == m.vision.players.size() &&
                back.vision.lines.size() == m.vision.lines.size() &&
                back.vision.ball.has_value() == m.vision.ball.has_value(),
            "vision shape survives formatting");
  if (m.has_game_state)
    Require(back.game_state.play_mode == m.game_state.play_mode &&
                back.game_state.unum == m.game_state.unum &&
                back.game_state.team == m.game_state.team &&
                back.game_state.score_left == m.game_state.score_left,
            "game state survives formatting");
}

void FuzzTrainer(std::string_view text, SexpParser* parser) {
  std::vector<TrainerCommand> cmds;
  if (!ParseTrainerCommands(text, parser, &cmds).ok()) return;
  std::string out;
  for (const TrainerCommand& c : cmds) AppendTrainerCommand(c, &out, 6);
  std::vector<TrainerCommand> back;
  int unknown = -1;
  Require(ParseTrainerCommands(out, parser, &back, &unknown).ok(), "formatted commands parse");
  Require(unknown == 0 && back.size() == cmds.size(), "command count survives formatting");
  for (size_t i = 0; i < cmds.size(); ++i)
    Require(back[i].index() == cmds[i].index(), "command kinds survive formatting");
}

void FuzzMonitor(std::string_view text, size_t cut) {
  MonitorDecoder dec;
  (void)dec.Parse(text.substr(0, cut));
  (void)dec.Parse(text.substr(cut));
  (void)dec.play_mode_name();
  if (!dec.has_full_state()) return;
  // composed transforms may overflow to inf / nan, which the stream cannot carry back
  bool finite = std::isfinite(dec.state().ball[0]) && std::isfinite(dec.state().ball[1]) &&
                std::isfinite(dec.state().ball[2]);
  for (const MonitorRobot& r : dec.state().robots)
    for (double v : r.torso) finite = finite && std::isfinite(v);
  if (!finite) return;
  // what the decoder holds, written again by the encoder, reads back the same
  MonitorEncoder enc(dec.environment());
  std::string out;
  enc.AppendFullState(dec.state(), &out);
  MonitorDecoder again;
  const ParseStatus st = again.Parse(out);
  Require(st.ok(), "encoded full state parses");
  const MonitorState& a = dec.state();
  const MonitorState& b = again.state();
  Require(a.play_mode == b.play_mode && a.score_left == b.score_left &&
              a.score_right == b.score_right && a.half == b.half && a.team_left == b.team_left &&
              a.team_right == b.team_right && a.robots.size() == b.robots.size(),
          "monitor state survives encoding");
  for (size_t i = 0; i < a.robots.size(); ++i)
    Require(a.robots[i].team == b.robots[i].team && a.robots[i].unum == b.robots[i].unum,
            "robot identity survives encoding");
  Require(again.environment().play_modes == dec.environment().play_modes, "play_modes survive");
  // and a delta of the same state against it parses too
  out.clear();
  Require(!enc.AppendUpdate(dec.state(), &out), "same robots: a delta");
  Require(again.Parse(out).ok(), "encoded delta parses");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static SexpParser parser;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  FuzzFraming(text);
  FuzzAgent(text, &parser);
  FuzzPercept(text, &parser);
  FuzzTrainer(text, &parser);
  const size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  FuzzMonitor(text, cut);
  FuzzMonitor(text, size);
  return 0;
}
