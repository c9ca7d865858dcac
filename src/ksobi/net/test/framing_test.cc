#include "ksobi/net/framing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "ksobi/common/rng.h"

namespace ksobi::net {
namespace {

std::vector<std::string> Drain(FrameDecoder* dec) {
  std::vector<std::string> out;
  std::string_view payload;
  while (dec->Next(&payload) == FrameDecoder::Status::kFrame) out.emplace_back(payload);
  return out;
}

TEST(Framing, HeaderIsBigEndianLength) {
  std::string out;
  AppendFrame(&out, "(syn)");
  ASSERT_EQ(out.size(), 9u);
  EXPECT_EQ(out.substr(0, 4), std::string("\0\0\0\x05", 4));
  EXPECT_EQ(out.substr(4), "(syn)");

  std::string big;
  AppendFrame(&big, std::string(0x010203, 'x'));
  EXPECT_EQ(big.substr(0, 4), std::string("\0\x01\x02\x03", 4));

  std::string manual = "xx";
  const size_t begin = BeginFrame(&manual);
  manual += "(he1 0.5)";
  EndFrame(&manual, begin);
  EXPECT_EQ(manual, std::string("xx\0\0\0\x09(he1 0.5)", 15));
}

TEST(Framing, SeveralFramesInOneChunkAndEmptyPayloads) {
  std::string stream;
  AppendFrame(&stream, "(a)");
  AppendFrame(&stream, "");
  AppendFrame(&stream, "(b)(c)");
  FrameDecoder dec;
  dec.Feed(stream);
  EXPECT_EQ(Drain(&dec), (std::vector<std::string>{"(a)", "", "(b)(c)"}));
  EXPECT_EQ(dec.buffered(), 0u);
  std::string_view p;
  EXPECT_EQ(dec.Next(&p), FrameDecoder::Status::kNeedMore);
}

TEST(Framing, EverySplitOfTheStreamGivesTheSameFrames) {
  const std::vector<std::string> frames = {"(time (now 1.00))", "(x)", "", std::string(300, 'y')};
  std::string stream;
  for (const auto& f : frames) AppendFrame(&stream, f);
  // one split point anywhere, and byte by byte
  for (size_t cut = 0; cut <= stream.size(); ++cut) {
    FrameDecoder dec;
    dec.Feed(std::string_view(stream).substr(0, cut));
    std::vector<std::string> got = Drain(&dec);
    dec.Feed(std::string_view(stream).substr(cut));
    for (auto& f : Drain(&dec)) got.push_back(f);
    ASSERT_EQ(got, frames) << "cut at " << cut;
  }
  FrameDecoder dec;
  std::vector<std::string> got;
  for (char ch : stream) {
    dec.Feed(std::string_view(&ch, 1));
    for (auto& f : Drain(&dec)) got.push_back(f);
  }
  EXPECT_EQ(got, frames);
}

TEST(Framing, RandomChunksKeepTheirOrder) {
  Rng rng(7);
  std::vector<std::string> frames;
  std::string stream;
  for (int i = 0; i < 500; ++i) {
    frames.push_back(std::string(rng() % 200, static_cast<char>('a' + i % 26)));
    AppendFrame(&stream, frames.back());
  }
  FrameDecoder dec(256);
  std::vector<std::string> got;
  for (size_t at = 0; at < stream.size();) {
    const size_t n = std::min<size_t>(1 + rng() % 700, stream.size() - at);
    if (rng() % 2) {
      dec.Feed(std::string_view(stream).substr(at, n));
    } else {  // the zero-copy path
      const auto dst = dec.PrepareWrite(n);
      ASSERT_GE(dst.size(), n);
      std::copy_n(stream.data() + at, n, dst.data());
      dec.Commit(n);
    }
    at += n;
    for (auto& f : Drain(&dec)) got.push_back(f);
  }
  EXPECT_FALSE(dec.failed());
  EXPECT_EQ(got, frames);
}

TEST(Framing, OverlongFrameIsAPermanentError) {
  FrameDecoder dec(100);
  std::string stream;
  AppendFrame(&stream, std::string(100, 'a'));  // exactly the limit: fine
  AppendFrame(&stream, std::string(101, 'b'));
  AppendFrame(&stream, "(c)");
  dec.Feed(stream);
  std::string_view p;
  ASSERT_EQ(dec.Next(&p), FrameDecoder::Status::kFrame);
  EXPECT_EQ(p.size(), 100u);
  EXPECT_EQ(dec.Next(&p), FrameDecoder::Status::kError);
  EXPECT_TRUE(dec.failed());
  EXPECT_NE(dec.error().find("101"), std::string::npos) << dec.error();
  // fed more, it stays failed and yields nothing
  dec.Feed(stream);
  EXPECT_EQ(dec.Next(&p), FrameDecoder::Status::kError);
  EXPECT_EQ(dec.buffered(), 0u);
  dec.Reset();
  EXPECT_FALSE(dec.failed());
  dec.Feed(std::string("\0\0\0\x03(d)", 7));
  ASSERT_EQ(dec.Next(&p), FrameDecoder::Status::kFrame);
  EXPECT_EQ(p, "(d)");
}

TEST(Framing, HugeLengthIsDetectedFromTheHeaderAlone) {
  FrameDecoder dec;  // 1 MiB
  dec.Feed(std::string("\xff\xff", 2));
  std::string_view p;
  EXPECT_EQ(dec.Next(&p), FrameDecoder::Status::kNeedMore);
  dec.Feed(std::string("\xff\xff", 2));
  EXPECT_EQ(dec.Next(&p), FrameDecoder::Status::kError);
  FrameDecoder dec2;
  dec2.Feed(std::string("\0\x10\0\x01", 4));  // 1 MiB + 1
  EXPECT_EQ(dec2.Next(&p), FrameDecoder::Status::kError);
}

}  // namespace
}  // namespace ksobi::net
