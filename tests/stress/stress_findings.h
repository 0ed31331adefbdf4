// A tally of a stress test's checks: millions of them run, so a failure is
// counted and only the first few are kept, each with the corner and the values
// that broke it; the test then asserts that none failed and prints the rest.
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace atmosphere::stress {

class Findings {
 public:
  // Counts a check; `describe` (called only on failure) says where and what.
  template <class Describe>
  void check(bool ok, const Describe& describe) {
    ++checks_;
    if (ok) return;
    ++failures_;
    if (first_.size() < kKept) first_.push_back(describe());
  }
  std::uint64_t checks() const { return checks_; }
  std::uint64_t failures() const { return failures_; }
  std::string report() const {
    std::ostringstream out;
    out << failures_ << " of " << checks_ << " checks failed";
    for (const std::string& s : first_) out << "\n  " << s;
    return out.str();
  }

 private:
  static constexpr std::size_t kKept = 12;
  std::uint64_t checks_ = 0;
  std::uint64_t failures_ = 0;
  std::vector<std::string> first_;
};

inline bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }
inline bool unit_interval(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

}  // namespace atmosphere::stress
