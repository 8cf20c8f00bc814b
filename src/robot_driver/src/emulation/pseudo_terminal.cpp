#include "robot_driver/emulation/pseudo_terminal.h"

#include <fcntl.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace robot_driver {
namespace emulation {

struct PseudoTerminal::Keeper {
  boost::asio::io_context io;
  boost::asio::serial_port port{io};
};

PseudoTerminal::PseudoTerminal(std::size_t max_pending) : max_pending_(max_pending) {
  int slave = -1;
  if (::openpty(&master_, &slave, nullptr, nullptr, nullptr) != 0) {
    throw std::system_error(errno, std::generic_category(), "openpty");
  }
  char name[128];
  if (::ptsname_r(master_, name, sizeof(name)) != 0) {
    const int error = errno;
    ::close(slave);
    ::close(master_);
    throw std::system_error(error, std::generic_category(), "ptsname_r");
  }
  slave_path_ = name;
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  // Boost.Asio opens the device in raw 8N1 mode; keep it open for the pty's lifetime.
  keeper_ = std::make_unique<Keeper>();
  boost::system::error_code ec;
  keeper_->port.open(slave_path_, ec);
  ::close(slave);
  if (ec) {
    ::close(master_);
    throw std::system_error(ec.value(), std::generic_category(), "open " + slave_path_);
  }
}

PseudoTerminal::~PseudoTerminal() {
  for (const auto& l : links_) {
    char target[256];
    const ssize_t n = ::readlink(l.c_str(), target, sizeof(target) - 1);
    if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == slave_path_) {
      ::unlink(l.c_str());
    }
  }
  boost::system::error_code ec;
  keeper_->port.close(ec);
  ::close(master_);
}

void PseudoTerminal::link(const std::string& link) {
  ::unlink(link.c_str());
  if (::symlink(slave_path_.c_str(), link.c_str()) != 0) {
    throw std::system_error(errno, std::generic_category(), "symlink " + link);
  }
  links_.push_back(link);
}

void PseudoTerminal::queue(const std::vector<uint8_t>& bytes) {
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  if (pending_.size() > max_pending_) {
    const std::size_t excess = pending_.size() - max_pending_;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(excess));
    bytes_dropped_ += excess;
  }
}

void PseudoTerminal::flush() {
  uint8_t chunk[1024];
  while (!pending_.empty()) {
    const std::size_t n = std::min(pending_.size(), sizeof(chunk));
    std::copy(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n), chunk);
    const ssize_t written = ::write(master_, chunk, n);
    if (written <= 0) return;  // EAGAIN: the driver is not reading fast enough; retry later
    pending_.erase(pending_.begin(), pending_.begin() + written);
    bytes_written_ += static_cast<uint64_t>(written);
  }
}

std::size_t PseudoTerminal::unread() const {
  // The kept-open slave shares the input queue the driver reads from, and never reads.
  int queued = 0;
  if (::ioctl(keeper_->port.native_handle(), FIONREAD, &queued) != 0) queued = 0;
  return pending_.size() + static_cast<std::size_t>(std::max(queued, 0));
}

std::vector<uint8_t> PseudoTerminal::readAvailable() {
  std::vector<uint8_t> out;
  uint8_t chunk[1024];
  while (true) {
    const ssize_t n = ::read(master_, chunk, sizeof(chunk));
    if (n <= 0) break;
    out.insert(out.end(), chunk, chunk + n);
  }
  return out;
}

}  // namespace emulation
}  // namespace robot_driver
