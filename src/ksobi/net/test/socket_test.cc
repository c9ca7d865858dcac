#include "ksobi/net/socket.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/net/messages.h"

namespace ksobi::net {
namespace {

// generous bounds so that a loaded machine does not fail the test; nothing asserts timing
constexpr int kTimeoutMs = 10000;

// accepts one connection, waiting with the poller
Socket AcceptOne(TcpListener* listener) {
  Poller poller;
  Socket s;
  for (int attempt = 0; attempt < 100 && !s.valid(); ++attempt) {
    poller.Clear();
    poller.Add(listener->fd());
    const IoResult w = poller.Wait(kTimeoutMs);
    if (!w.ok()) break;
    const IoResult a = listener->Accept(&s);
    EXPECT_TRUE(a.ok() || a.status == IoStatus::kWouldBlock) << a.Message();
  }
  return s;
}

TEST(Socket, LoopbackExchangeOfFramedMessages) {
  TcpListener listener;
  const IoResult l = listener.Listen("127.0.0.1", 0);
  ASSERT_TRUE(l.ok()) << l.Message();
  ASSERT_GT(listener.port(), 0);

  // nothing pending yet: accept does not block
  Socket none;
  EXPECT_EQ(listener.Accept(&none).status, IoStatus::kWouldBlock);
  EXPECT_FALSE(none.valid());

  Socket client;
  const IoResult c = Connect("127.0.0.1", listener.port(), kTimeoutMs, &client);
  ASSERT_TRUE(c.ok()) << c.Message();
  Socket server = AcceptOne(&listener);
  ASSERT_TRUE(server.valid());

  // client -> server: the first agent message
  std::string scratch;
  ASSERT_TRUE(
      SendFrame(client, "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)", kTimeoutMs, &scratch).ok());
  FrameDecoder server_dec;
  std::string_view payload;
  IoResult r = ReceiveFrame(server, &server_dec, kTimeoutMs, &payload);
  ASSERT_TRUE(r.ok()) << r.Message();
  SexpParser parser;
  AgentMessage effectors;
  ASSERT_TRUE(ParseAgentMessage(payload, &parser, &effectors).ok());
  ASSERT_TRUE(effectors.scene);
  EXPECT_EQ(effectors.scene->robot_type, 0);
  EXPECT_TRUE(effectors.syn);

  // server -> client: many frames in one send, received across partial reads
  std::string stream;
  for (int i = 0; i < 100; ++i) {
    std::string msg = "(time (now ";
    msg += std::to_string(i);
    msg += ".00))";
    msg.append(i * 37, ' ');
    AppendFrame(&stream, msg);
  }
  ASSERT_TRUE(SendAll(server, stream, kTimeoutMs).ok());
  FrameDecoder client_dec;
  for (int i = 0; i < 100; ++i) {
    r = ReceiveFrame(client, &client_dec, kTimeoutMs, &payload);
    ASSERT_TRUE(r.ok()) << i << ": " << r.Message();
    PerceptorMessage percept;
    ASSERT_TRUE(ParsePerceptorMessage(payload, &parser, &percept).ok());
    ASSERT_TRUE(percept.time);
    EXPECT_EQ(*percept.time, i);
  }

  // the peer closes: the reader sees kClosed, not an error or a hang
  server.Close();
  r = ReceiveFrame(client, &client_dec, kTimeoutMs, &payload);
  EXPECT_EQ(r.status, IoStatus::kClosed) << r.Message();
}

TEST(Socket, LargeSendDrainsWhileThePeerReads) {
  TcpListener listener;
  ASSERT_TRUE(listener.Listen("localhost", 0).ok());
  Socket client;
  ASSERT_TRUE(Connect("localhost", listener.port(), kTimeoutMs, &client).ok());
  Socket server = AcceptOne(&listener);
  ASSERT_TRUE(server.valid());

  // 8 MiB is more than the socket buffers: SendAll must wait for the reader
  const std::string big(8 << 20, 'x');
  std::string received;
  std::thread reader([&] {
    while (received.size() < big.size()) {
      if (!WaitReadable(server, kTimeoutMs).ok()) break;
      const IoResult r = Receive(server, &received);
      if (r.status == IoStatus::kClosed || r.status == IoStatus::kError) break;
    }
  });
  const IoResult s = SendAll(client, big, -1);
  reader.join();
  EXPECT_TRUE(s.ok()) << s.Message();
  EXPECT_EQ(s.bytes, big.size());
  EXPECT_EQ(received.size(), big.size());
  EXPECT_EQ(received, big);
}

TEST(Socket, OverlongFrameFromThePeerIsReported) {
  TcpListener listener;
  ASSERT_TRUE(listener.Listen("127.0.0.1", 0).ok());
  Socket client;
  ASSERT_TRUE(Connect("127.0.0.1", listener.port(), kTimeoutMs, &client).ok());
  Socket server = AcceptOne(&listener);
  ASSERT_TRUE(server.valid());
  ASSERT_TRUE(SendAll(client, std::string("\x7f\0\0\0", 4), kTimeoutMs).ok());
  FrameDecoder dec;
  std::string_view payload;
  const IoResult r = ReceiveFrame(server, &dec, kTimeoutMs, &payload);
  EXPECT_EQ(r.status, IoStatus::kBadFrame);
  EXPECT_TRUE(dec.failed());
}

TEST(Socket, ReceiveWithoutDataWouldBlockAndPollTimesOut) {
  TcpListener listener;
  ASSERT_TRUE(listener.Listen().ok());  // 127.0.0.1, a free port
  Socket client;
  ASSERT_TRUE(Connect(Endpoint{"127.0.0.1", listener.port()}, kTimeoutMs, &client).ok());
  Socket server = AcceptOne(&listener);
  ASSERT_TRUE(server.valid());
  std::string buf;
  EXPECT_EQ(Receive(server, &buf).status, IoStatus::kWouldBlock);
  EXPECT_TRUE(buf.empty());
  EXPECT_EQ(WaitReadable(server, 0).status, IoStatus::kTimeout);
  Poller poller;
  const int i = poller.Add(server.fd());
  EXPECT_EQ(poller.Wait(0).status, IoStatus::kTimeout);
  EXPECT_FALSE(poller.readable(i));
  ASSERT_TRUE(SendAll(client, "abc", kTimeoutMs).ok());
  const IoResult w = poller.Wait(kTimeoutMs);
  ASSERT_TRUE(w.ok()) << w.Message();
  EXPECT_EQ(w.bytes, 1u);
  EXPECT_TRUE(poller.readable(i));
  EXPECT_TRUE(SetNoDelay(server, true));
  EXPECT_TRUE(SetQuickAck(server, true));
}

TEST(Socket, ErrorsAreValuesAndBadConfigurationThrows) {
  // a port nobody listens on: find one by binding and closing
  int port = 0;
  {
    TcpListener probe;
    ASSERT_TRUE(probe.Listen("127.0.0.1", 0).ok());
    port = probe.port();
  }
  Socket s;
  const IoResult r = Connect("127.0.0.1", port, kTimeoutMs, &s);
  EXPECT_EQ(r.status, IoStatus::kError);
  EXPECT_FALSE(s.valid());
  EXPECT_NE(r.Message().find("connect"), std::string::npos) << r.Message();

  // the same port twice
  TcpListener a, b;
  ASSERT_TRUE(a.Listen("127.0.0.1", 0).ok());
  const IoResult twice = b.Listen("127.0.0.1", a.port());
  EXPECT_EQ(twice.status, IoStatus::kError);
  EXPECT_FALSE(b.listening());

  EXPECT_THROW(a.Listen("not an address!", 0), InputError);
  EXPECT_THROW(a.Listen("127.0.0.1", 70000), InputError);
  EXPECT_THROW(Connect("127.0.0.1", 0, 10, &s), InputError);
  EXPECT_THROW(Connect("", 3100, 10, &s), InputError);
}

TEST(Endpoint, Parse) {
  const Endpoint e = ParseEndpoint("10.0.0.2:3200");
  EXPECT_EQ(e.host, "10.0.0.2");
  EXPECT_EQ(e.port, 3200);
  const Endpoint p = ParseEndpoint("3100");
  EXPECT_EQ(p.host, "127.0.0.1");
  EXPECT_EQ(p.port, 3100);
  EXPECT_THROW(ParseEndpoint(""), InputError);
  EXPECT_THROW(ParseEndpoint("host:"), InputError);
  EXPECT_THROW(ParseEndpoint(":3100"), InputError);
  EXPECT_THROW(ParseEndpoint("host:31x"), InputError);
  EXPECT_THROW(ParseEndpoint("host:-1"), InputError);
  EXPECT_THROW(ParseEndpoint("host:65536"), InputError);
}

TEST(Socket, MoveTransfersOwnership) {
  TcpListener listener;
  ASSERT_TRUE(listener.Listen("127.0.0.1", 0).ok());
  Socket a;
  ASSERT_TRUE(Connect("127.0.0.1", listener.port(), kTimeoutMs, &a).ok());
  const int fd = a.fd();
  Socket b = std::move(a);
  EXPECT_FALSE(a.valid());
  EXPECT_EQ(b.fd(), fd);
  Socket c;
  c = std::move(b);
  EXPECT_EQ(c.fd(), fd);
  EXPECT_FALSE(b.valid());
}

}  // namespace
}  // namespace ksobi::net
