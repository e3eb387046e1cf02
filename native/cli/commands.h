// The kgp subcommands. Each takes its own arguments (after the subcommand name) and returns
// the process exit code (0 ok, 1 run-time failure, 2 bad input).
#ifndef KGP_CLI_COMMANDS_H
#define KGP_CLI_COMMANDS_H

#include <string>
#include <vector>

namespace kgp::cli {

using Args = std::vector<std::string>;

int RunSim(const Args& args);          // kgp sim
int RunSensors(const Args& args);      // kgp sensors
int RunImportWorld(const Args& args);  // kgp import-world
int RunFitness(const Args& args);      // kgp fitness check|eval|disasm
int RunRun(const Args& args);          // kgp run
int RunEval(const Args& args);         // kgp eval
int RunBench(const Args& args);        // kgp bench sim|fitness|gp|all

// Benchmarks, called by RunBench; `repeats` runs each, reporting min and median.
int BenchSim(int repeats);
int BenchFitness(int repeats);
int BenchGp(int repeats);

}  // namespace kgp::cli

#endif
