// The subcommands of atmosphere-render, one file each.
#pragma once

#include "cli_common.h"

namespace atmosphere_render {

Command add_render_command(CLI::App& parent);   // render_command.cpp
Command add_probe_command(CLI::App& parent);    // probe_command.cpp
Command add_bench_command(CLI::App& parent);    // bench_command.cpp
Command add_compare_command(CLI::App& parent);  // compare_command.cpp
Command add_sweep_command(CLI::App& parent);    // sweep_command.cpp

}  // namespace atmosphere_render
