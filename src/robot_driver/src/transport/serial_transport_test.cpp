#include "robot_driver/transport/serial_transport.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "robot_driver/emulation/pseudo_terminal.h"

namespace robot_driver {
namespace transport {
namespace {

using emulation::PseudoTerminal;

struct Received {
  std::mutex mutex;
  std::vector<uint8_t> bytes;
  std::vector<double> stamps;
  void add(const uint8_t* d, std::size_t n, double t) {
    std::lock_guard<std::mutex> lock(mutex);
    bytes.insert(bytes.end(), d, d + n);
    stamps.push_back(t);
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return bytes.size();
  }
};

bool waitFor(const std::function<bool()>& done, int ms = 3000) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return done();
}

TEST(ParseFraming, AcceptsStandardFramings) {
  SerialSettings s;
  ASSERT_TRUE(parseFraming("7E2", &s));
  EXPECT_EQ(s.char_size, 7u);
  EXPECT_EQ(s.parity, 'E');
  EXPECT_EQ(s.stop_bits, 2u);
  EXPECT_FALSE(parseFraming("8X1", &s));
  EXPECT_FALSE(parseFraming("9N1", &s));
  EXPECT_FALSE(parseFraming("8N", &s));
}

TEST(SerialTransport, ReadsAndWritesAPseudoTerminalAtNmeaSettings) {
  PseudoTerminal pty;
  IoThread io;
  Received rx;
  // Bytes already waiting in the device when it is opened are stale and dropped.
  pty.queue({'x', 'y'});
  pty.flush();
  SerialSettings s;
  s.device = pty.slavePath();
  s.baud = 4800;
  SerialTransport t(
      io.context(), s, [] { return 42.0; },
      [&](const uint8_t* d, std::size_t n, double stamp) { rx.add(d, n, stamp); });
  t.start();
  ASSERT_TRUE(waitFor([&] { return t.stats().connected; }));
  ASSERT_TRUE(waitFor([&] { return t.stats().stale_bytes == 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));  // past discard_after_open
  const std::string sentence = "$HCHDM,45.8,M*10\r\n";
  pty.queue(std::vector<uint8_t>(sentence.begin(), sentence.end()));
  pty.flush();
  ASSERT_TRUE(waitFor([&] { return rx.size() == sentence.size(); }));
  EXPECT_EQ(std::string(rx.bytes.begin(), rx.bytes.end()), sentence);  // no CR/LF translation
  EXPECT_EQ(rx.stamps.front(), 42.0);

  // Binary bytes, including the ones a cooked tty would interpret (XON/XOFF, ^C, CR).
  const std::vector<uint8_t> binary = {0xA5, 0x5A, 0x11, 0x13, 0x03, 0x0D, 0x00, 0xFF};
  t.write(binary);
  std::vector<uint8_t> got;
  ASSERT_TRUE(waitFor([&] {
    const auto more = pty.readAvailable();
    got.insert(got.end(), more.begin(), more.end());
    return got.size() >= binary.size();
  }));
  EXPECT_EQ(got, binary);
  EXPECT_EQ(t.stats().bytes_written, binary.size());
  t.stop();
}

TEST(SerialTransport, ReconnectsWhenTheDeviceComesBack) {
  const std::string link = "/tmp/robot_driver_transport_test_" + std::to_string(::getpid());
  IoThread io;
  Received rx;
  SerialSettings s;
  s.device = link;
  s.reconnect_period = 0.05;
  SerialTransport t(
      io.context(), s, [] { return 0.0; },
      [&](const uint8_t* d, std::size_t n, double stamp) { rx.add(d, n, stamp); });
  t.start();  // the device does not exist yet
  ASSERT_TRUE(waitFor([&] { return !t.stats().last_error.empty(); }));
  EXPECT_FALSE(t.stats().connected);
  t.write({1, 2, 3});  // dropped, counted
  ASSERT_TRUE(waitFor([&] { return t.stats().bytes_dropped == 3; }));
  {
    PseudoTerminal first;
    first.link(link);
    ASSERT_TRUE(waitFor([&] { return t.stats().connected; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    first.queue({7});
    first.flush();
    ASSERT_TRUE(waitFor([&] { return rx.size() == 1; }));
  }  // the first device disappears
  ASSERT_TRUE(waitFor([&] { return !t.stats().connected; }));
  PseudoTerminal second;
  second.link(link);
  ASSERT_TRUE(waitFor([&] { return t.stats().connected; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  second.queue({8, 9});
  second.flush();
  ASSERT_TRUE(waitFor([&] { return rx.size() == 3; }));
  EXPECT_EQ(t.stats().connections, 2u);
  t.stop();
}

}  // namespace
}  // namespace transport
}  // namespace robot_driver
