// Progress display for long commands: a redrawn bar on a terminal, a plain line every few
// seconds otherwise (logs, CI), nothing with --quiet.
#ifndef KGP_CLI_PROGRESS_H
#define KGP_CLI_PROGRESS_H

#include <string>

namespace kgp::cli {

class Progress {
 public:
  /// `total` units of work (generations, runs); `quiet` silences it.
  Progress(int total, bool quiet);
  /// `done` units finished; `detail` is shown after the bar (e.g. best fitness).
  void Update(int done, const std::string& detail);
  /// Ends the bar's line on a terminal.
  void Finish();

 private:
  int total_;
  bool quiet_;
  bool terminal_;
  double start_;
  double lastPrint_ = -1e9;
  bool drawn_ = false;
};

/// "1:05" / "1:02:03" for a number of seconds.
std::string FormatDuration(double seconds);

}  // namespace kgp::cli

#endif
