// kgp import-world: convert a classic Khepera Simulator 2.0 .world file to world/1 JSON.
#include <cstdio>

#include "core/sim/world_file.h"
#include "native/cli/cli_common.h"
#include "native/cli/file_output.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp import-world FILE.world -o W.json\n\n"
    "Converts a Khepera Simulator 2.0 world (1000 x 1000 mm, origin top-left, y down) to a\n"
    "world/1 JSON file: bricks (20 x 50 mm), lamps and corks (16 mm) keep their places with y\n"
    "flipped; the bitmap is ignored. A world without a robot gets one at (500, 500), 90 deg.\n";

}  // namespace

int RunImportWorld(const Args& argv) {
  ArgReader args("import-world", argv);
  std::string input, output;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Value("-o", &output) || args.Value("--output", &output)) {
    } else if (input.empty() && args.Positional(&input)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (input.empty() || output.empty()) return args.Error("expected FILE.world and -o W.json");
  std::string text, error;
  if (!ReadInput("import-world", input, &text)) return kExitBadInput;
  sim::WorldDef def;
  base::Diagnostics ds;
  if (!sim::ParseClassicWorld(text, &def, &ds)) {
    PrintDiagnostics(input, ds, text);
    return kExitBadInput;
  }
  if (!WriteFileAtomic(output, sim::SerializeWorld(def), &error)) {
    PrintError("import-world", error);
    return kExitFailure;
  }
  std::printf("%s: %zu objects, %zu robot(s) -> %s\n", input.c_str(), def.objects.size(), def.robots.size(),
              output.c_str());
  return kExitOk;
}

}  // namespace kgp::cli
