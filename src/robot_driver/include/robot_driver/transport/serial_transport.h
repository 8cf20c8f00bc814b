#pragma once
// A serial device (real port, USB adapter or pseudo-terminal) through Boost.Asio's
// serial_port: raw 8-bit I/O with the configured baud rate and framing, asynchronous reads
// delivered with their receive time, queued writes, and reopening after the device
// disappears (cable pulled, emulator restarted). All I/O runs on the io_context's thread;
// write() may be called from any thread.

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace robot_driver {
namespace transport {

struct SerialSettings {
  std::string device;
  unsigned baud = 115200;
  unsigned char_size = 8;
  char parity = 'N';       // N, E or O
  unsigned stop_bits = 1;  // 1 or 2
  bool hardware_flow_control = false;
  double reconnect_period = 1.0;  // s between attempts to (re)open the device
  // Bytes that arrive within this time (s) of opening were queued in the device before the
  // driver opened it: stale, and they would arrive as one burst, so they are discarded.
  double discard_after_open = 0.05;
};

// "8N1" -> char_size 8, parity N, stop bits 1; false (settings untouched) if malformed.
bool parseFraming(const std::string& framing, SerialSettings* settings);

struct TransportStats {
  bool connected = false;
  uint64_t bytes_read = 0;
  uint64_t bytes_written = 0;
  uint64_t bytes_dropped = 0;  // writes while disconnected
  uint64_t stale_bytes = 0;    // discarded because they arrived right after opening
  uint64_t connections = 0;
  std::string last_error;
};

class SerialTransport {
 public:
  using DataHandler = std::function<void(const uint8_t* data, std::size_t size, double stamp)>;
  using Clock = std::function<double()>;

  SerialTransport(boost::asio::io_context& io, SerialSettings settings, Clock clock,
                  DataHandler on_data);
  ~SerialTransport();
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  // Runs on the io thread each time the device was (re)opened, once the stale bytes are
  // discarded (so answers to what it sends are kept), e.g. to re-send a mode.
  void setConnectedHandler(std::function<void()> on_connected) {
    on_connected_ = std::move(on_connected);
  }
  void start();  // opens now or keeps retrying
  void stop();   // closes; blocks until no handler runs any more
  void write(std::vector<uint8_t> bytes);
  TransportStats stats() const;
  const SerialSettings& settings() const { return settings_; }

 private:
  void open();
  void scheduleReopen();
  void readSome();
  void writeNext();
  void fail(const std::string& what, const boost::system::error_code& ec);

  boost::asio::io_context& io_;
  SerialSettings settings_;
  Clock clock_;
  DataHandler on_data_;
  std::function<void()> on_connected_;
  boost::asio::serial_port port_;
  boost::asio::steady_timer retry_;
  boost::asio::steady_timer settle_;  // end of discard_after_open
  std::array<uint8_t, 512> buffer_{};
  std::deque<std::vector<uint8_t>> queue_;  // io thread only
  bool writing_ = false;
  std::chrono::steady_clock::time_point opened_at_;
  std::atomic<bool> stopped_{true};
  std::atomic<int> pending_{0};  // posted or started handlers that have not finished
  mutable std::mutex stats_mutex_;
  TransportStats stats_;
};

// Runs an io_context on its own thread until destroyed.
class IoThread {
 public:
  IoThread();
  ~IoThread();
  boost::asio::io_context& context() { return io_; }
  void stop();

 private:
  boost::asio::io_context io_;
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_;
  std::thread thread_;
};

}  // namespace transport
}  // namespace robot_driver
