#include "native/cli/progress.h"

#include <cstdio>

#include "native/cli/cli_common.h"

namespace kgp::cli {

Progress::Progress(int total, bool quiet)
    : total_(total > 0 ? total : 1), quiet_(quiet), terminal_(StderrIsTerminal()), start_(WallSeconds()) {}

std::string FormatDuration(double seconds) {
  long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

void Progress::Update(int done, const std::string& detail) {
  if (quiet_) return;
  double now = WallSeconds();
  double elapsed = now - start_;
  double eta = done > 0 ? elapsed / done * (total_ - done) : 0;
  if (terminal_) {
    const int width = 24;
    int filled = done * width / total_;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%d/%d [%s] %s  ETA %s   ", done, total_, bar.c_str(), detail.c_str(),
                 FormatDuration(eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  if (now - lastPrint_ < 5.0 && done < total_) return;
  lastPrint_ = now;
  std::fprintf(stderr, "%d/%d %s  elapsed %s  ETA %s\n", done, total_, detail.c_str(),
               FormatDuration(elapsed).c_str(), FormatDuration(eta).c_str());
}

void Progress::Finish() {
  if (!quiet_ && terminal_ && drawn_) std::fputc('\n', stderr);
}

}  // namespace kgp::cli
