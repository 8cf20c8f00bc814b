// Runs the driver's NMEA parser on sentences, one per input line, and prints one result
// line each: for looking at a compass log, and for the differential test against pynmea2
// (test/nmea_differential_test.py).
//   nmea_parse [--hex] [--no-checksum] < sentences
// Output, tab-separated:
//   ok  TALKER  FORMATTER  heading|-  deviation|-  variation|-   (heading sentences: numbers)
//   ok  TALKER  FORMATTER  -  -  -                              (any other valid sentence)
//   sentence_error  REASON            the sentence itself is malformed (checksum, address, ...)
//   heading_error   REASON            a heading sentence with bad fields
// With --hex each input line is the sentence's bytes in hexadecimal (any byte can be tested).
#include <cstdio>
#include <iostream>
#include <string>

#include "robot_driver/nmea/heading_sentence.h"
#include "robot_driver/nmea/sentence.h"

namespace {

std::string fromHex(const std::string& hex) {
  std::string out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    out.push_back(static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

std::string number(const std::optional<double>& v) {
  if (!v) return "-";
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", *v);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  namespace nmea = robot_driver::nmea;
  bool hex = false, require_checksum = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--hex") {
      hex = true;
    } else if (a == "--no-checksum") {
      require_checksum = false;
    } else {
      std::fprintf(stderr, "usage: nmea_parse [--hex] [--no-checksum] < sentences\n");
      return 2;
    }
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    const std::string sentence = hex ? fromHex(line) : line;
    const nmea::SentenceResult s = nmea::parseSentence(sentence, require_checksum);
    if (!s.sentence) {
      std::cout << "sentence_error\t" << nmea::sentenceErrorName(s.error) << "\n";
      continue;
    }
    const nmea::Sentence& parsed = *s.sentence;
    const std::string talker = parsed.proprietary ? "P" : parsed.talker;
    if (parsed.proprietary || !nmea::headingKindFromFormatter(parsed.formatter)) {
      std::cout << "ok\t" << talker << "\t" << parsed.formatter << "\t-\t-\t-\n";
      continue;
    }
    const nmea::HeadingResult h = nmea::parseHeading(parsed);
    if (!h.heading) {
      std::cout << "heading_error\t" << nmea::headingErrorName(h.error) << "\n";
      continue;
    }
    std::cout << "ok\t" << talker << "\t" << parsed.formatter << "\t"
              << number(h.heading->heading_deg) << "\t" << number(h.heading->deviation_deg) << "\t"
              << number(h.heading->variation_deg) << "\n";
  }
  return 0;
}
