// Compiler: syntax tree -> bytecode. Folds constant sub-expressions with the VM's own
// arithmetic (ops.h), so folding never changes a result; drops lets that cannot affect the
// result; compiles small ifs without a jump (kSelect); reports what only values reveal (a
// constant that is NaN or infinite, a constant index out of range, a param default that is
// not constant); allocates registers and sizes the VM frame.
#ifndef KGP_FITNESS_DETAIL_COMPILER_H
#define KGP_FITNESS_DETAIL_COMPILER_H

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/fitness/detail/bytecode.h"
#include "core/fitness/detail/parser.h"
#include "core/fitness/detail/reporter.h"

namespace kgp::fitness {

/// Optimisations; tests turn them off to check that they change no result.
struct CompileOptions {
  bool foldConstants = true;  ///< compute constant sub-expressions when compiling
  bool selects = true;        ///< compile small if-expressions without a jump (kSelect)
};

/// Compiles a parsed script into `chunk`, and the params' default values into `defaults`
/// (declaration order); false if an error was reported.
bool CompileScript(const Script& script, const CompileOptions& options, Reporter* reporter, detail::Chunk* chunk,
                   std::vector<double>* defaults);

/// The whole pipeline (limits, scan, parse, overrides, compile) behind fitness::Compile, with
/// options; diagnostics are appended sorted by position.
bool CompileSource(std::string_view source, const std::map<std::string, double>& overrides,
                   const CompileOptions& options, Program* out, base::Diagnostics* diags);

}  // namespace kgp::fitness

#endif
