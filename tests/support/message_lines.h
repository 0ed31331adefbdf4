// Checks on multi-line error messages (one problem per line), shared by the
// parameter tests.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace atmosphere::testing {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// Success when one line of `message` holds every one of `parts`.
inline ::testing::AssertionResult has_line_with_all(const std::string& message,
                                                    const std::vector<std::string>& parts) {
  for (const auto& line : lines_of(message)) {
    bool all = true;
    for (const auto& part : parts) all = all && line.find(part) != std::string::npos;
    if (all) return ::testing::AssertionSuccess();
  }
  std::string wanted;
  for (const auto& part : parts) wanted += "[" + part + "] ";
  return ::testing::AssertionFailure() << "no line holds " << wanted << "in:\n" << message;
}

// Success when one line of `message` is exactly `line`.
inline ::testing::AssertionResult has_line(const std::string& message, const std::string& line) {
  for (const auto& l : lines_of(message)) {
    if (l == line) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no line is\n  " << line << "\nin:\n" << message;
}

}  // namespace atmosphere::testing
