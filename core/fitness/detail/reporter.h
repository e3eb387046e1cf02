// Collects the diagnostics of one compilation, shared by the scanner, parser and compiler.
// After kMaxErrors errors it notes that it stopped and drops the rest, so a long garbage
// input costs a bounded amount of output and work.
#ifndef KGP_FITNESS_DETAIL_REPORTER_H
#define KGP_FITNESS_DETAIL_REPORTER_H

#include <string>
#include <utility>

#include "core/base/diagnostic.h"
#include "core/fitness/fitness.h"

namespace kgp::fitness {

class Reporter {
 public:
  /// Appends to `out`, which must outlive the reporter.
  explicit Reporter(base::Diagnostics* out) : out_(out) {}

  /// An error at line:column (1-based; 0 when it has no position).
  void Error(int line, int column, std::string message) {
    if (Full()) return;
    if (++errors_ > kMaxErrors) {  // the note has no position, so it sorts last
      line = column = 0;
      message = "too many errors; stopped after " + std::to_string(kMaxErrors);
    }
    Add(line, column, std::move(message), base::Severity::kError);
  }
  /// A warning (does not fail the compilation; not counted against kMaxErrors).
  void Warning(int line, int column, std::string message) {
    Add(line, column, std::move(message), base::Severity::kWarning);
  }
  /// True once the error limit is reached: further work only wastes time.
  bool Full() const { return errors_ > kMaxErrors; }
  int ErrorCount() const { return errors_; }

 private:
  void Add(int line, int column, std::string message, base::Severity severity) {
    base::Diagnostic d;
    d.line = line;
    d.column = column;
    d.message = std::move(message);
    d.severity = severity;
    out_->push_back(std::move(d));
  }

  base::Diagnostics* out_;
  int errors_ = 0;
};

}  // namespace kgp::fitness

#endif
