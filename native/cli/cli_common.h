// Shared plumbing of the kgp subcommands: argument reading, file I/O, exit codes, output.
#ifndef KGP_CLI_CLI_COMMON_H
#define KGP_CLI_CLI_COMMON_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/sim/world_def.h"

namespace kgp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< a run-time failure (I/O error, ...)
inline constexpr int kExitBadInput = 2;  ///< bad arguments or input files; message on stderr

/// Walks a subcommand's arguments:
///   ArgReader args(argc, argv);
///   while (args.Next()) {
///     if (args.Flag("--json")) json = true;
///     else if (args.Value("--steps", &steps)) {}
///     else return args.Unknown();
///   }
///   if (args.Failed()) return kExitBadInput;
class ArgReader {
 public:
  ArgReader(std::string command, std::vector<std::string> args);
  /// Advances to the next argument; false at the end or after an error.
  bool Next();
  /// The current argument.
  const std::string& Current() const { return args_[index_]; }
  /// True (and consumes it) if the current argument is `name`.
  bool Flag(std::string_view name);
  /// If the current argument is --help or -h: prints `text` to stdout and returns true.
  bool Help(const char* text);
  /// `name VALUE` or `name=VALUE`; converts the value; an unparsable value is an error.
  bool Value(std::string_view name, std::string* out);
  bool Value(std::string_view name, long long* out, long long min, long long max);
  bool Value(std::string_view name, std::uint64_t* out);
  bool Value(std::string_view name, int* out, int min, int max);
  bool Value(std::string_view name, double* out);
  /// `--set key.path=value`, checked (exp::CheckSetting) and appended to *out; a malformed
  /// one is an error ("--set name=caf\xE9: a byte that is not UTF-8 (0xE9) at column 9").
  bool Setting(std::vector<std::string>* out);
  /// A positional argument (one not starting with '-').
  bool Positional(std::string* out);
  /// Reports the current argument as unknown; returns kExitBadInput.
  int Unknown();
  /// Reports a usage error; returns kExitBadInput.
  int Error(const std::string& message);
  bool Failed() const { return failed_; }

 private:
  bool TakeValue(std::string_view name, std::string* out);

  std::string command_;
  std::vector<std::string> args_;
  std::size_t index_ = 0;
  bool started_ = false;
  bool failed_ = false;
};

/// Reads a whole file; false with `error` set on failure.
bool ReadFile(const std::string& path, std::string* contents, std::string* error);
/// ReadFile that reports a failure as "kgp COMMAND: ..." on stderr.
bool ReadInput(std::string_view command, const std::string& path, std::string* contents);
/// Creates a folder and its parents; false with `error` set on failure.
bool MakeDirectories(const std::string& path, std::string* error);
/// True if `path` exists (file or folder).
bool PathExists(const std::string& path);
/// The names (not paths) of the entries of a folder, sorted; empty if it cannot be read.
std::vector<std::string> ListDirectory(const std::string& path);
/// Removes a folder and everything in it (best effort).
void RemoveTree(const std::string& path);
/// The FileReader the core's experiment loader uses: reads files from disk.
bool ReadFileForCore(const std::string& path, std::string* text, std::string* error);
/// Prints diagnostics about `file` to stderr (with source excerpts when `source` is given).
void PrintDiagnostics(std::string_view file, const base::Diagnostics& ds, std::string_view source = {});
/// Prints "kgp COMMAND: message" to stderr.
void PrintError(std::string_view command, std::string_view message);
/// Reads and validates a world/1 file, printing located diagnostics on failure.
bool LoadWorldFile(const std::string& path, sim::WorldDef* out);
/// Finds a file shipped in the repository's assets/ (e.g. "worlds/default.json"): relative to
/// the current folder, then to the kgp executable's checkout; returns "" if not found.
std::string FindAsset(const std::string& relative);

/// True when stderr is a terminal (progress bars); false when piped or in CI.
bool StderrIsTerminal();
/// Seconds since an arbitrary start (benchmarks and progress only; never affects results).
double WallSeconds();

}  // namespace kgp::cli

#endif
