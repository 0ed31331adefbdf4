#include "stdout_check.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <streambuf>

#include "cli_common.h"

namespace atmosphere_render {
namespace {

// The first errno of a failed write to stdout (0: none yet).
int g_first_error = 0;
// Whether a write to stdout failed, errno known or not.
bool g_failed = false;

void record_failure(int error) {
  if (!g_failed || g_first_error == 0) g_first_error = error;
  g_failed = true;
}

// std::cout's buffer: writes to file descriptor 1 with write(2), so that a
// failure's errno is seen where it happens. What cannot be written is dropped
// and the stream goes bad, so later output is not attempted.
class StdoutBuffer : public std::streambuf {
 public:
  explicit StdoutBuffer(bool line_buffered) : line_buffered_(line_buffered) {
    setp(buffer_, buffer_ + sizeof buffer_);
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  std::streamsize xsputn(const char* text, std::streamsize count) override {
    const std::streamsize put = std::streambuf::xsputn(text, count);
    if (line_buffered_ && count > 0 &&
        std::memchr(text, '\n', static_cast<size_t>(count)) != nullptr && !drain()) {
      return 0;
    }
    return put;
  }

  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* next = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    bool ok = true;
    while (left > 0) {
      const ssize_t n = ::write(STDOUT_FILENO, next, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        record_failure(errno);
        ok = false;
        break;
      }
      next += n;
      left -= static_cast<size_t>(n);
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return ok;
  }

  bool line_buffered_;
  char buffer_[1 << 16];
};

}  // namespace

void watch_stdout() {
  // Flushed by exit_checking_stdout; never destroyed, so that output written
  // while static objects are destroyed still has a buffer.
  static StdoutBuffer* buffer = new StdoutBuffer(::isatty(STDOUT_FILENO) == 1);
  std::cout.rdbuf(buffer);
}

void flush_c_stdout() {
  errno = 0;
  if (std::fflush(stdout) != 0) record_failure(errno);
}

int exit_checking_stdout(const std::string& tool, int exit_code) {
  std::cout.flush();
  flush_c_stdout();
  if (!std::cout || std::ferror(stdout) != 0) g_failed = true;
  if (!g_failed) return exit_code;
  std::cerr << tool << ": error: cannot write to stdout: "
            << (g_first_error != 0 ? std::strerror(g_first_error) : "a write failed")
            << " (the output is incomplete)\n";
  // Success and "the images differ" become a failure (the verdict's report is
  // lost, as diff(1) reports trouble over a difference); a usage error, a failure
  // and an interrupted sweep (130, 143) keep their own status.
  return exit_code == kExitOk || exit_code == kExitImagesDiffer ? kExitFailure : exit_code;
}

}  // namespace atmosphere_render
