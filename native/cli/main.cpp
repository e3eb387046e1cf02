// kgp: KheperaGP's command-line tool. Dispatches to one subcommand per file (cmd_*.cpp).
#include <cstdio>
#include <cstring>
#include <string>

#include "native/cli/cli_common.h"
#include "native/cli/commands.h"
#include "native/cli/file_output.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const kgp::cli::Args&);
  const char* summary;
};

// ORDER: the order `kgp --help` lists them.
const Command kCommands[] = {
    {"sim", kgp::cli::RunSim, "simulate a world headless and print a summary"},
    {"sensors", kgp::cli::RunSensors, "print a robot's 16 sensor values at a pose"},
    {"import-world", kgp::cli::RunImportWorld, "convert a Khepera Simulator 2.0 .world file to world/1 JSON"},
    {"run", kgp::cli::RunRun, "evolve a controller from an experiment file"},
    {"eval", kgp::cli::RunEval, "run a controller in a world and measure what it does"},
    {"batch", kgp::cli::RunBatch, "run methods x tasks x seeds on all cores or as a Slurm array"},
    {"report", kgp::cli::RunReport, "turn batch or run folders into an HTML report and summaries"},
    {"fitness", kgp::cli::RunFitness, "check, evaluate or disassemble a fitness script (.fit)"},
    {"bench", kgp::cli::RunBench, "measure speed: simulator, fitness language, GP, a whole study"},
};

void PrintUsage(std::FILE* out) {
  std::fprintf(out,
               "kgp - KheperaGP: evolve Khepera robot controllers with genetic programming\n\n"
               "usage: kgp COMMAND [ARGS...]    (kgp COMMAND --help for a command's options)\n\n"
               "commands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-14s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\nexit codes: 0 success, 1 run-time failure, 2 bad input (message on stderr)\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage(stderr);
    return kgp::cli::kExitBadInput;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(stdout);
    return kgp::cli::kExitOk;
  }
  if (name == "--version") {
    std::printf("kgp %s\n", kgp::cli::kKgpVersion);
    return kgp::cli::kExitOk;
  }
  kgp::cli::InstallInterruptHandlers();  // an interruption never leaves a half-written file
  kgp::cli::Args args(argv + 2, argv + argc);
  for (const Command& c : kCommands)
    if (name == c.name) return c.run(args);
  std::fprintf(stderr, "kgp: unknown command '%s'\n\n", name.c_str());
  PrintUsage(stderr);
  return kgp::cli::kExitBadInput;
}
