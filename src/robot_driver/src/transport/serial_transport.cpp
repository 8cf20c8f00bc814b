#include "robot_driver/transport/serial_transport.h"

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <future>

namespace robot_driver {
namespace transport {

namespace asio = boost::asio;

bool parseFraming(const std::string& framing, SerialSettings* settings) {
  if (framing.size() != 3) return false;
  const char bits = framing[0], parity = framing[1], stop = framing[2];
  if (bits < '5' || bits > '8') return false;
  if (parity != 'N' && parity != 'E' && parity != 'O') return false;
  if (stop != '1' && stop != '2') return false;
  settings->char_size = static_cast<unsigned>(bits - '0');
  settings->parity = parity;
  settings->stop_bits = static_cast<unsigned>(stop - '0');
  return true;
}

SerialTransport::SerialTransport(asio::io_context& io, SerialSettings settings, Clock clock,
                                 DataHandler on_data)
    : io_(io),
      settings_(std::move(settings)),
      clock_(std::move(clock)),
      on_data_(std::move(on_data)),
      port_(io),
      retry_(io),
      settle_(io) {}

SerialTransport::~SerialTransport() { stop(); }

void SerialTransport::start() {
  stopped_ = false;
  ++pending_;
  asio::post(io_, [this] {
    open();
    --pending_;
  });
}

void SerialTransport::stop() {
  if (stopped_.exchange(true)) return;
  if (io_.stopped()) {  // nothing runs any more: close here
    boost::system::error_code ec;
    port_.close(ec);
    return;
  }
  ++pending_;
  asio::post(io_, [this] {
    boost::system::error_code ec;
    retry_.cancel();
    settle_.cancel();
    port_.close(ec);
    --pending_;
  });
  // The cancelled handlers still run (and return on stopped_); wait for them, so that none
  // touches this object after it is destroyed.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (pending_ > 0 && !io_.stopped() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void SerialTransport::open() {
  if (stopped_) return;
  boost::system::error_code ec;
  port_.open(settings_.device, ec);
  if (!ec) {
    using P = asio::serial_port_base;
    const auto parity = settings_.parity == 'E'   ? P::parity::even
                        : settings_.parity == 'O' ? P::parity::odd
                                                  : P::parity::none;
    port_.set_option(P::baud_rate(settings_.baud), ec);
    if (!ec) port_.set_option(P::character_size(settings_.char_size), ec);
    if (!ec) port_.set_option(P::parity(parity), ec);
    if (!ec) {
      port_.set_option(
          P::stop_bits(settings_.stop_bits == 2 ? P::stop_bits::two : P::stop_bits::one), ec);
    }
    if (!ec) {
      port_.set_option(P::flow_control(settings_.hardware_flow_control ? P::flow_control::hardware
                                                                       : P::flow_control::none),
                       ec);
    }
  }
  if (ec) {
    fail("open " + settings_.device, ec);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    stats_.connected = true;
    ++stats_.connections;
    stats_.last_error.clear();
  }
  opened_at_ = std::chrono::steady_clock::now();
  readSome();
  ++pending_;
  settle_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(settings_.discard_after_open)));
  settle_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec && !stopped_ && port_.is_open() && on_connected_) on_connected_();
    --pending_;  // last access to this object
  });
}

void SerialTransport::fail(const std::string& what, const boost::system::error_code& ec) {
  boost::system::error_code ignored;
  port_.close(ignored);
  writing_ = false;
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    stats_.connected = false;
    stats_.last_error = what + ": " + ec.message();
    for (const auto& w : queue_) stats_.bytes_dropped += w.size();
  }
  queue_.clear();
  scheduleReopen();
}

void SerialTransport::scheduleReopen() {
  if (stopped_) return;
  retry_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(settings_.reconnect_period)));
  ++pending_;
  retry_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec && !stopped_) open();
    --pending_;  // last access to this object
  });
}

void SerialTransport::readSome() {
  ++pending_;
  port_.async_read_some(
      asio::buffer(buffer_), [this](const boost::system::error_code& ec, std::size_t n) {
        if (!stopped_ && ec != asio::error::operation_aborted) {
          if (ec) {
            fail("read " + settings_.device, ec);
          } else {
            const double stamp = clock_();
            const bool stale = std::chrono::steady_clock::now() - opened_at_ <
                               std::chrono::duration<double>(settings_.discard_after_open);
            {
              std::lock_guard<std::mutex> lock(stats_mutex_);
              stats_.bytes_read += n;
              if (stale) stats_.stale_bytes += n;
            }
            if (!stale) on_data_(buffer_.data(), n, stamp);
            readSome();
          }
        }
        --pending_;  // last access to this object
      });
}

void SerialTransport::write(std::vector<uint8_t> bytes) {
  if (stopped_) return;
  ++pending_;
  asio::post(io_, [this, bytes = std::move(bytes)]() mutable {
    if (!stopped_) {
      if (!port_.is_open()) {
        std::lock_guard<std::mutex> lock(stats_mutex_);
        stats_.bytes_dropped += bytes.size();
      } else {
        queue_.push_back(std::move(bytes));
        if (!writing_) writeNext();
      }
    }
    --pending_;  // last access to this object
  });
}

void SerialTransport::writeNext() {
  if (queue_.empty()) {
    writing_ = false;
    return;
  }
  writing_ = true;
  ++pending_;
  asio::async_write(port_, asio::buffer(queue_.front()),
                    [this](const boost::system::error_code& ec, std::size_t n) {
                      if (!stopped_ && ec != asio::error::operation_aborted) {
                        if (ec) {
                          fail("write " + settings_.device, ec);
                        } else {
                          {
                            std::lock_guard<std::mutex> lock(stats_mutex_);
                            stats_.bytes_written += n;
                          }
                          queue_.pop_front();
                          writeNext();
                        }
                      }
                      --pending_;  // last access to this object
                    });
}

TransportStats SerialTransport::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

IoThread::IoThread() : work_(asio::make_work_guard(io_)), thread_([this] { io_.run(); }) {}

IoThread::~IoThread() { stop(); }

void IoThread::stop() {
  work_.reset();
  io_.stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace transport
}  // namespace robot_driver
