#pragma once
// Cuts an NMEA 0183 byte stream into sentences. A sentence starts at '$' and ends at <CR>
// or <LF>; bytes outside sentences are skipped and counted. A sentence that grows past 82
// characters, contains a non-ASCII byte (wrong baud rate, line noise) or is cut short by
// the next '$' is reported and dropped, and the assembler resynchronises on the next '$'.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace robot_driver {
namespace nmea {

enum class LineError : uint8_t {
  kTooLong,    // more than kMaxSentenceLength characters before <CR><LF>
  kNonAscii,   // a byte outside printable ASCII inside a sentence
  kTruncated,  // a new '$' arrived before the end of the current sentence
};
const char* lineErrorName(LineError error);

class LineAssembler {
 public:
  // stamp: the receive time of the chunk that held the sentence's '$'.
  using LineHandler = std::function<void(const std::string& line, double stamp)>;
  using ErrorHandler = std::function<void(LineError)>;

  LineAssembler(LineHandler on_line, ErrorHandler on_error);

  void feed(const uint8_t* data, std::size_t size, double stamp);

  uint64_t discardedBytes() const { return discarded_bytes_; }

 private:
  enum class State { kIdle, kInSentence, kSkipping };
  void fail(LineError error);

  LineHandler on_line_;
  ErrorHandler on_error_;
  State state_ = State::kIdle;
  std::string line_;
  double start_stamp_ = 0.0;
  uint64_t discarded_bytes_ = 0;
};

}  // namespace nmea
}  // namespace robot_driver
