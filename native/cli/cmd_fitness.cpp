// kgp fitness check|eval|disasm: compile a fitness script and report on it.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/names.h"
#include "core/base/number_text.h"
#include "core/fitness/fitness.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp fitness check|eval|disasm FILE.fit [NAME=VALUE ...]\n\n"
    "Fitness scripts define a task's fitness (docs/fitness-language.md).\n\n"
    "  check    compile FILE; print 'ok: ...' or its errors (exit 2)\n"
    "  eval     evaluate FILE on the given inputs and print the value\n"
    "  disasm   print FILE's bytecode\n\n"
    "FILE '-' reads the script from standard input. kgp fitness SUBCOMMAND --help for details.\n";

const char kCheckHelp[] =
    "usage: kgp fitness check FILE.fit [PARAM=VALUE ...]\n\n"
    "Compiles FILE, with the given params overriding their defaults. Prints\n"
    "'ok: N params (...)' and exits 0, or prints each error as file:line:col: message\n"
    "with the source line and a caret, and exits 2. Warnings (an unused let or param)\n"
    "are printed but do not fail the check.\n";

const char kEvalHelp[] =
    "usage: kgp fitness eval FILE.fit [NAME=VALUE ...]\n\n"
    "Evaluates FILE once and prints the value (the shortest decimal that reads back\n"
    "exactly: 14, 0.1, 1e+300, nan, inf). NAME is an input or a param of FILE:\n"
    "  inputs   m1 m2 (motor commands), s0..s7 (proximity 0..1023), l0..l7 (light ~50..500),\n"
    "           collided (0/1), speed (mm/s), x y (mm), heading (degrees); unspecified ones are 0\n"
    "  params   FILE's 'param' declarations; unspecified ones keep their defaults\n"
    "example: kgp fitness eval assets/fitness/obstacle_avoidance.fit m1=5 m2=5 s2=300\n\n"
    "A NaN or infinite value is printed with a warning saying where it arose, and the\n"
    "exit code is 1 (evolution counts such a value as the worst fitness).\n";

const char kDisasmHelp[] =
    "usage: kgp fitness disasm FILE.fit [PARAM=VALUE ...]\n\n"
    "Compiles FILE and prints its bytecode: one instruction per line with its index, the\n"
    "source line:column it comes from, the mnemonic, its argument and what that names.\n";

struct Request {
  std::string file;
  std::vector<std::pair<std::string, std::string>> assignments;  // NAME=VALUE, in order
};

// Reads "FILE [NAME=VALUE ...]"; returns -1 to go on, else an exit code.
int ReadRequest(const std::string& command, const Args& argv, const char* help, Request* out) {
  ArgReader args(command, argv);
  std::string word;
  while (args.Next()) {
    if (args.Flag("--help") || args.Flag("-h")) {
      std::fputs(help, stdout);
      return kExitOk;
    }
    if (!args.Positional(&word)) return args.Unknown();
    std::size_t eq = word.find('=');
    if (out->file.empty() && eq == std::string::npos) {
      out->file = word;
    } else if (eq == std::string::npos || eq == 0) {
      return args.Error("expected NAME=VALUE, found '" + word + "'");
    } else {
      out->assignments.emplace_back(word.substr(0, eq), word.substr(eq + 1));
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (out->file.empty()) return args.Error("missing FILE.fit (see kgp " + command + " --help)");
  return -1;
}

bool ParseNumber(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

bool ReadSource(const std::string& file, std::string* source, std::string* error) {
  struct stat info;
  if (file != "-" && ::stat(file.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    *error = "'" + file + "' is a folder, not a fitness script";
    return false;
  }
  if (file != "-") return ReadFile(file, source, error);
  std::ostringstream ss;
  ss << std::cin.rdbuf();
  *source = ss.str();
  return true;
}

std::vector<std::string> ParamNames(const fitness::Program& program) {
  std::vector<std::string> names;
  for (const fitness::ParamInfo& p : program.Params()) names.push_back(p.name);
  return names;
}

// Applies NAME=VALUE assignments: params always, inputs too when `inputs` is given.
bool Assign(const std::string& command, const Request& request, fitness::Program* program, fitness::FitnessInputs* inputs) {
  for (const auto& [name, text] : request.assignments) {
    double value;
    if (!ParseNumber(text, &value)) {
      PrintError(command, "'" + name + "=" + text + "': '" + text + "' is not a number");
      return false;
    }
    if (inputs && fitness::SetInput(inputs, name, value)) continue;
    std::vector<std::string> known = ParamNames(*program);
    if (std::find(known.begin(), known.end(), name) != known.end()) {
      if (program->SetParam(name, value)) continue;
      PrintError(command, "param '" + name + "' needs a finite value, not '" + text + "'");
      return false;
    }
    if (inputs) known.insert(known.end(), fitness::InputNames().begin(), fitness::InputNames().end());
    std::string guess = base::ClosestName(name, known);
    PrintError(command, "'" + name + "' is not " + (inputs ? "an input or " : "") + "a param of " + request.file +
                            (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
    return false;
  }
  return true;
}

// Reads and compiles the request's script into `program` (its text into `source`), printing
// diagnostics; -1 to go on, else an exit code.
int Load(const std::string& command, const Request& request, fitness::Program* program, fitness::FitnessInputs* inputs,
         std::string* source) {
  std::string error;
  if (!ReadSource(request.file, source, &error)) {
    PrintError(command, error);
    return kExitBadInput;
  }
  base::Diagnostics diags;
  bool ok = fitness::Compile(*source, program, &diags);
  PrintDiagnostics(request.file, diags, *source);
  if (!ok) return kExitBadInput;
  return Assign(command, request, program, inputs) ? -1 : kExitBadInput;
}

std::string DescribeParams(const fitness::Program& program) {
  const std::vector<fitness::ParamInfo>& params = program.Params();
  std::string text = std::to_string(params.size()) + (params.size() == 1 ? " param" : " params");
  for (std::size_t i = 0; i < params.size(); ++i)
    text += (i == 0 ? " (" : ", ") + params[i].name + " = " + base::FormatNumber(params[i].value);
  return params.empty() ? text : text + ")";
}

int Check(const Request& request, const std::string& command) {
  fitness::Program program;
  std::string source;
  int rc = Load(command, request, &program, nullptr, &source);
  if (rc >= 0) return rc;
  std::printf("ok: %s\n", DescribeParams(program).c_str());
  return kExitOk;
}

int Eval(const Request& request, const std::string& command) {
  fitness::Program program;
  fitness::FitnessInputs inputs;
  std::string source;
  int rc = Load(command, request, &program, &inputs, &source);
  if (rc >= 0) return rc;
  double value = program.Evaluate(inputs);
  std::printf("%s\n", base::FormatNumber(value).c_str());
  if (std::isfinite(value)) return kExitOk;
  base::Diagnostic d = program.ExplainNonFinite(inputs);
  d.message += "; evolution counts it as the worst fitness";
  PrintDiagnostics(request.file, {d}, source);
  return kExitFailure;
}

int Disasm(const Request& request, const std::string& command) {
  fitness::Program program;
  std::string source;
  int rc = Load(command, request, &program, nullptr, &source);
  if (rc >= 0) return rc;
  std::fputs(program.Disassemble().c_str(), stdout);
  return kExitOk;
}

struct Subcommand {
  const char* name;
  const char* help;
  int (*run)(const Request&, const std::string&);
};

const Subcommand kSubcommands[] = {
    {"check", kCheckHelp, Check},
    {"eval", kEvalHelp, Eval},
    {"disasm", kDisasmHelp, Disasm},
};

}  // namespace

int RunFitness(const Args& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    std::fputs(kHelp, argv.empty() ? stderr : stdout);
    return argv.empty() ? kExitBadInput : kExitOk;
  }
  for (const Subcommand& sub : kSubcommands) {
    if (argv[0] != sub.name) continue;
    std::string command = std::string("fitness ") + sub.name;
    Request request;
    int rc = ReadRequest(command, Args(argv.begin() + 1, argv.end()), sub.help, &request);
    return rc >= 0 ? rc : sub.run(request, command);
  }
  PrintError("fitness", "unknown subcommand '" + argv[0] + "' (expected check, eval or disasm)");
  return kExitBadInput;
}

}  // namespace kgp::cli
