// atmosphere-render: renders and probes the atmosphere model from the command
// line. Exit codes: 0 success, 1 failure at run time (an output, stdout included,
// that cannot be written), 2 usage or parameter error, 3 images that differ.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.h"
#include "stdout_check.h"

namespace {

int run(int argc, char** argv) {
  using namespace atmosphere_render;
  CLI::App app{
      "atmosphere-render: physically based sky images, single-ray probes, the "
      "run-time-versus-error benchmark, image comparison and parameter sweeps"};
  app.require_subcommand(1);
  const Command render = add_render_command(app);
  const Command probe = add_probe_command(app);
  const Command bench = add_bench_command(app);
  const Command compare = add_compare_command(app);
  const Command sweep = add_sweep_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "atmosphere-render: error: " << e.what() << "\n"
              << "Run 'atmosphere-render COMMAND --help' for a command's options.\n";
    return kExitUsage;
  }

  try {
    if (render.app->parsed()) return render.run();
    if (probe.app->parsed()) return probe.run();
    if (bench.app->parsed()) return bench.run();
    if (compare.app->parsed()) return compare.run();
    if (sweep.app->parsed()) return sweep.run();
  } catch (const std::exception& e) {
    std::cerr << "atmosphere-render: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  atmosphere_render::watch_stdout();
  return atmosphere_render::exit_checking_stdout("atmosphere-render", run(argc, argv));
}
