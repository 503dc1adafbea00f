// overtop: run, compare and check SPH presets.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"Overtop: SPH simulation of coastal free-surface flows"};
  app.require_subcommand(1);
  app.add_subcommand("run", "Run a preset into a run folder");
  CLI11_PARSE(app, argc, argv);
  return 0;
}
