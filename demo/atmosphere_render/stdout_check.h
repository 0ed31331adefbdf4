// Writing to stdout is part of a tool's work: output that cannot be written (a
// full disk, /dev/full, a closed pipe whose SIGPIPE is ignored) is a failure at
// run time, not a success with the output lost. Every tool's main goes through
// these, so one place decides it for every subcommand, --help included:
//
//   int main(int argc, char** argv) {
//     atmosphere_render::watch_stdout();
//     return atmosphere_render::exit_checking_stdout("atmosphere-render", run(argc, argv));
//   }
#pragma once

#include <string>

namespace atmosphere_render {

// Makes std::cout write through a buffer that remembers the first write error
// (its errno, which the stream itself forgets): line by line when stdout is a
// terminal, in 64 KiB blocks otherwise. Call once, first thing in main.
void watch_stdout();

// Flushes C's stdout (for a tool that prints with printf), remembering a failure
// as watch_stdout's buffer does.
void flush_c_stdout();

// Flushes std::cout and C's stdout. Where any write to either failed, prints
// "<tool>: error: cannot write to stdout: <reason>" to stderr and turns
// kExitOk and kExitImagesDiffer into kExitFailure; any other status (a usage
// error's kExitUsage: the first thing to fix; a failure; an interrupted sweep's
// 130 or 143) stays. Returns `exit_code` where stdout was written whole.
int exit_checking_stdout(const std::string& tool, int exit_code);

}  // namespace atmosphere_render
