// The kgp subcommands. Each takes its own arguments (after the subcommand name) and returns
// the process exit code (0 ok, 1 run-time failure, 2 bad input).
#ifndef KGP_CLI_COMMANDS_H
#define KGP_CLI_COMMANDS_H

#include <string>
#include <vector>

namespace kgp::cli {

using Args = std::vector<std::string>;

/// What `kgp --version` prints and reports record: project(KheperaGP VERSION ...) in CMakeLists.txt.
inline constexpr const char* kKgpVersion = KGP_VERSION;

int RunSim(const Args& args);          // kgp sim
int RunSensors(const Args& args);      // kgp sensors
int RunImportWorld(const Args& args);  // kgp import-world
int RunFitness(const Args& args);      // kgp fitness check|eval|disasm
int RunRun(const Args& args);          // kgp run
int RunEval(const Args& args);         // kgp eval
int RunBatch(const Args& args);        // kgp batch
int RunReport(const Args& args);       // kgp report
int RunBench(const Args& args);        // kgp bench sim|fitness|gp|study|all

// Benchmarks, called by RunBench; `repeats` runs each, reporting min and median.
int BenchSim(int repeats);
int BenchFitness(int repeats);
int BenchGp(int repeats);
/// The paper's study (assets/studies/paper.json) at `seeds` seeds and `generations` generations.
int BenchStudy(int seeds, int generations);

}  // namespace kgp::cli

#endif
