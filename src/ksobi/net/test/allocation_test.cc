// The per-cycle codec does not allocate once warmed up (style: hot loops do not allocate):
// operator new is replaced for this test binary and counts inside the measured window only.
// Not available under AddressSanitizer, which owns the allocator.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "ksobi/net/framing.h"
#include "ksobi/net/messages.h"

#if defined(__SANITIZE_ADDRESS__)
#define KSOBI_COUNT_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KSOBI_COUNT_NEW 0
#endif
#endif
#ifndef KSOBI_COUNT_NEW
#define KSOBI_COUNT_NEW 1
#endif

#if KSOBI_COUNT_NEW
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};
}  // namespace

// operator new and delete are malloc and free here, so they match
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace ksobi::net {
namespace {

#if KSOBI_COUNT_NEW
class CountNews {
 public:
  CountNews() {
    g_news = 0;
    g_counting = true;
  }
  ~CountNews() { g_counting = false; }
  long count() const { return g_news.load(); }
};

PerceptorMessage TypicalPercept() {
  PerceptorMessage m;
  m.time = 123.45;
  m.has_game_state = true;
  m.game_state = {42.0, "PlayOn", std::nullopt, Side::kNone, 0, 0};
  m.gyro = GyroPerception{"torso", {0.1, -0.2, 0.3}};
  m.accelerometer = AccelerometerPerception{"torso", {0.0, 0.1, 9.81}};
  const char* joints[] = {"hj1",  "hj2",  "raj1", "raj2", "raj3", "raj4", "laj1", "laj2",
                          "laj3", "laj4", "rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6",
                          "llj1", "llj2", "llj3", "llj4", "llj5", "llj6"};
  for (const char* j : joints) m.joints.push_back({j, 12.5});
  m.force_resistance = {{"rf", {0, 0.01, -0.02}, {0.1, 0.2, 22.5}},
                        {"lf", {0, 0.01, -0.02}, {0.1, 0.2, 22.5}}};
  m.has_vision = true;
  for (const char* f : {"F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R"})
    m.vision.landmarks.push_back({f, {10, 20, -3}});
  m.vision.ball = Polar{3, 4, -10};
  m.vision.players = {{"Opp", 3, {{"head", {5, 6, 1}}, {"rfoot", {5, 7, -4}}}}};
  m.vision.lines = {{{1, 2, 3}, {4, 5, 6}}};
  return m;
}

TEST(Allocation, PerceptorCodecDoesNotAllocateOnceWarm) {
  const PerceptorMessage m = TypicalPercept();
  PerceptorMessage without_vision = m;
  without_vision.has_vision = false;
  std::string with_text, without_text;
  AppendPerceptorMessage(m, &with_text);
  AppendPerceptorMessage(without_vision, &without_text);

  SexpParser parser;
  PerceptorMessage parsed;
  std::string out;
  // warm up: buffers reach their sizes
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(ParsePerceptorMessage(with_text, &parser, &parsed).ok());
    out.clear();
    AppendPerceptorMessage(parsed, &out);
  }
  long news = 0;
  {
    CountNews count;
    for (int i = 0; i < 100; ++i) {
      // vision every third cycle, as the server sends it
      const std::string& text = i % 3 == 0 ? with_text : without_text;
      if (!ParsePerceptorMessage(text, &parser, &parsed).ok()) break;
      out.clear();
      AppendPerceptorMessage(parsed, &out);
    }
    news = count.count();
  }
  EXPECT_EQ(news, 0);
  EXPECT_EQ(parsed, m);  // the last cycle (99) had vision
}

TEST(Allocation, EffectorCodecAndFramingDoNotAllocateOnceWarm) {
  AgentMessage m;
  for (const char* n :
       {"he1",  "he2",  "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4", "lle1",
        "lle2", "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4", "rle5", "rle6"})
    m.hinges.push_back({n, 0.25});
  m.syn = true;
  std::string text;
  AppendAgentMessage(m, &text);
  std::string framed;
  AppendFrame(&framed, text);

  SexpParser parser;
  AgentMessage parsed;
  FrameDecoder dec;
  std::string out;
  std::string_view payload;
  for (int i = 0; i < 3; ++i) {
    dec.Feed(framed);
    ASSERT_EQ(dec.Next(&payload), FrameDecoder::Status::kFrame);
    ASSERT_TRUE(ParseAgentMessage(payload, &parser, &parsed).ok());
    out.clear();
    const size_t begin = BeginFrame(&out);
    AppendAgentMessage(parsed, &out);
    EndFrame(&out, begin);
  }
  long news = 0;
  {
    CountNews count;
    for (int i = 0; i < 100; ++i) {
      // split feeds: a partial header, then the rest
      dec.Feed(std::string_view(framed).substr(0, 3));
      dec.Feed(std::string_view(framed).substr(3));
      if (dec.Next(&payload) != FrameDecoder::Status::kFrame) break;
      if (!ParseAgentMessage(payload, &parser, &parsed).ok()) break;
      out.clear();
      const size_t begin = BeginFrame(&out);
      AppendAgentMessage(parsed, &out);
      EndFrame(&out, begin);
    }
    news = count.count();
  }
  EXPECT_EQ(news, 0);
  EXPECT_EQ(parsed, m);
  EXPECT_EQ(out, framed);
}
#endif

}  // namespace
}  // namespace ksobi::net
