#include "native/cli/file_output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "native/cli/cli_common.h"

namespace kgp::cli {
namespace {

// Writes under way in any thread, and a signal waiting for them to finish (0: none). Both are
// lock-free atomics, so the signal handler may touch them.
std::atomic<int> gWritesUnderWay{0};
std::atomic<int> gPendingSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

// Ends the process the way `sig` would have.
void EndWithSignal(int sig) {
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void OnInterrupt(int sig) {
  gPendingSignal.store(sig);
  if (gWritesUnderWay.load() == 0) EndWithSignal(sig);  // nothing half-written: end now
}

// Counts one write as under way; the last one to finish ends the process if a signal came.
// A write that would start after the signal does not start (the handler set the signal
// before it looked at the count, so one of the two sees the other).
class WriteGuard {
 public:
  WriteGuard() {
    gWritesUnderWay.fetch_add(1);
    if (int sig = gPendingSignal.load()) Finish(sig);
  }
  ~WriteGuard() {
    if (int sig = gPendingSignal.load()) Finish(sig);
    gWritesUnderWay.fetch_sub(1);
  }
  WriteGuard(const WriteGuard&) = delete;
  WriteGuard& operator=(const WriteGuard&) = delete;

 private:
  static void Finish(int sig) {
    if (gWritesUnderWay.fetch_sub(1) == 1) EndWithSignal(sig);
    gWritesUnderWay.fetch_add(1);  // another write is still under way: it will end the process
  }
};

std::string Reason(int error) { return error ? std::string(": ") + std::strerror(error) : std::string(); }

// Writes all of `contents` to `path` (created or truncated); false with `error` set.
bool WriteWhole(const std::string& path, const std::string& shownPath, std::string_view contents,
                std::string* error) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    *error = "cannot write '" + shownPath + "'" + Reason(errno);
    return false;
  }
  bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
  int saved = errno;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) *error = "cannot write '" + shownPath + "'" + Reason(saved ? saved : errno);
  return ok;
}

std::string TemporaryFor(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + "." + name + ".tmp-" + std::to_string(::getpid());
}

bool AllDigits(const std::string& s, std::size_t from) {
  if (from >= s.size()) return false;
  for (std::size_t i = from; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

// Tests of interruptions set KGP_TEST_WRITE_PAUSE_MS to hold every write between its temporary
// and the rename, so that a signal can be sent while a temporary exists.
void PauseForTests() {
  static const long pauseMs = [] {
    const char* v = std::getenv("KGP_TEST_WRITE_PAUSE_MS");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  if (pauseMs > 0) ::usleep(static_cast<useconds_t>(pauseMs) * 1000);
}

}  // namespace

bool WriteFileAtomic(const std::string& path, std::string_view contents, std::string* error) {
  WriteGuard guard;
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return WriteWhole(path, path, contents, error);
  const std::string tmp = TemporaryFor(path);
  if (!WriteWhole(tmp, path, contents, error)) {
    std::remove(tmp.c_str());
    return false;
  }
  PauseForTests();
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot rename onto '" + path + "'" + Reason(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

bool IsTemporaryName(const std::string& name) {
  const std::size_t current = name.rfind(".tmp-");
  if (!name.empty() && name[0] == '.' && current != std::string::npos && AllDigits(name, current + 5)) return true;
  const std::size_t older = name.rfind(".tmp.");  // the "NAME.tmp.PID" of earlier versions
  return older != std::string::npos && older > 0 && AllDigits(name, older + 5);
}

void RemoveTemporaryFiles(const std::string& folder) {
  for (const std::string& name : ListDirectory(folder))
    if (IsTemporaryName(name)) std::remove((folder + "/" + name).c_str());
}

void InstallInterruptHandlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, OnInterrupt);
}

}  // namespace kgp::cli
