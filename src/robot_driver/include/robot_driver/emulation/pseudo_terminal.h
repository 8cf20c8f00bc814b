#pragma once
// One pseudo-terminal pair standing in for a board's serial cable. The emulator owns the
// master side; the driver opens the slave's path like any serial device. The slave is kept
// open here too (in raw mode, set by Boost.Asio's serial_port) so that the line discipline
// never echoes or translates bytes and the master never sees a hang-up while the driver
// reconnects.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace robot_driver {
namespace emulation {

class PseudoTerminal {
 public:
  // max_pending: bytes held for a driver that does not read; older bytes are dropped beyond.
  explicit PseudoTerminal(std::size_t max_pending = 64 * 1024);
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slavePath() const { return slave_path_; }

  // Makes `link` a symbolic link to the slave (replacing an existing link); removed again
  // by the destructor if it still points to this pty.
  void link(const std::string& link);

  // Queues bytes; flush() writes what the pty accepts without blocking.
  void queue(const std::vector<uint8_t>& bytes);
  void flush();
  // Reads whatever the driver wrote, without blocking.
  std::vector<uint8_t> readAvailable();

  uint64_t bytesWritten() const { return bytes_written_; }
  uint64_t bytesDropped() const { return bytes_dropped_; }
  std::size_t pending() const { return pending_.size(); }
  // Bytes the driver has not read yet: still queued here or in the pty's input buffer.
  std::size_t unread() const;

 private:
  struct Keeper;
  int master_ = -1;
  std::string slave_path_;
  std::unique_ptr<Keeper> keeper_;
  std::vector<std::string> links_;
  std::deque<uint8_t> pending_;
  std::size_t max_pending_;
  uint64_t bytes_written_ = 0;
  uint64_t bytes_dropped_ = 0;
};

}  // namespace emulation
}  // namespace robot_driver
