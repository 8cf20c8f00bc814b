#include "robot_driver/nmea/line_assembler.h"

#include "robot_driver/nmea/sentence.h"

namespace robot_driver {
namespace nmea {

const char* lineErrorName(LineError error) {
  switch (error) {
    case LineError::kTooLong:
      return "sentence too long";
    case LineError::kNonAscii:
      return "non-ASCII byte";
    case LineError::kTruncated:
      return "truncated sentence";
  }
  return "unknown line error";
}

LineAssembler::LineAssembler(LineHandler on_line, ErrorHandler on_error)
    : on_line_(std::move(on_line)), on_error_(std::move(on_error)) {
  line_.reserve(kMaxSentenceLength);
}

void LineAssembler::fail(LineError error) {
  on_error_(error);
  line_.clear();
  state_ = State::kSkipping;
}

void LineAssembler::feed(const uint8_t* data, std::size_t size, double stamp) {
  for (std::size_t i = 0; i < size; ++i) {
    const uint8_t b = data[i];
    if (b == '$') {
      if (state_ == State::kInSentence) on_error_(LineError::kTruncated);
      line_.assign(1, '$');
      start_stamp_ = stamp;
      state_ = State::kInSentence;
      continue;
    }
    if (state_ != State::kInSentence) {
      if (b != '\r' && b != '\n') ++discarded_bytes_;
      if (state_ == State::kSkipping && (b == '\r' || b == '\n')) state_ = State::kIdle;
      continue;
    }
    if (b == '\r' || b == '\n') {
      state_ = State::kIdle;
      on_line_(line_, start_stamp_);
      line_.clear();
      continue;
    }
    if (b < 0x20 || b > 0x7E) {
      fail(LineError::kNonAscii);
      continue;
    }
    // Two characters of the 82 are the <CR><LF>.
    if (line_.size() + 1 > kMaxSentenceLength - 2) {
      fail(LineError::kTooLong);
      continue;
    }
    line_.push_back(static_cast<char>(b));
  }
}

}  // namespace nmea
}  // namespace robot_driver
