#include "native/cli/cli_common.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/base/utf8.h"
#include "core/exp/experiment.h"
#include "core/sim/world_file.h"

namespace kgp::cli {

ArgReader::ArgReader(std::string command, std::vector<std::string> args)
    : command_(std::move(command)), args_(std::move(args)) {}

bool ArgReader::Next() {
  if (failed_) return false;
  if (started_) ++index_;
  started_ = true;
  return index_ < args_.size();
}

bool ArgReader::Flag(std::string_view name) { return Current() == name; }

bool ArgReader::Help(const char* text) {
  if (Current() != "--help" && Current() != "-h") return false;
  std::fputs(text, stdout);
  return true;
}

bool ArgReader::TakeValue(std::string_view name, std::string* out) {
  const std::string& a = Current();
  if (a == name) {
    if (index_ + 1 >= args_.size()) {
      Error("option " + std::string(name) + " needs a value");
      return false;
    }
    *out = args_[++index_];
    return true;
  }
  if (a.size() > name.size() && a.compare(0, name.size(), name) == 0 && a[name.size()] == '=') {
    *out = a.substr(name.size() + 1);
    return true;
  }
  return false;
}

bool ArgReader::Value(std::string_view name, std::string* out) {
  if (!TakeValue(name, out)) return false;
  return true;
}

bool ArgReader::Value(std::string_view name, long long* out, long long min, long long max) {
  std::string text;
  if (!TakeValue(name, &text)) return false;
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
    Error("option " + std::string(name) + ": '" + text + "' is not an integer in [" + std::to_string(min) +
          ", " + std::to_string(max) + "]");
    return true;
  }
  *out = v;
  return true;
}

bool ArgReader::Value(std::string_view name, int* out, int min, int max) {
  long long v = *out;
  if (!Value(name, &v, min, max)) return false;
  *out = static_cast<int>(v);
  return true;
}

bool ArgReader::Value(std::string_view name, std::uint64_t* out) {
  std::string text;
  if (!TakeValue(name, &text)) return false;
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
    Error("option " + std::string(name) + ": '" + text + "' is not a non-negative integer");
    return true;
  }
  *out = v;
  return true;
}

bool ArgReader::Value(std::string_view name, double* out) {
  std::string text;
  if (!TakeValue(name, &text)) return false;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || v != v) {
    Error("option " + std::string(name) + ": '" + text + "' is not a number");
    return true;
  }
  *out = v;
  return true;
}

bool ArgReader::Setting(std::vector<std::string>* out) {
  std::string text, problem;
  if (!TakeValue("--set", &text)) return false;
  if (!exp::CheckSetting(text, &problem)) Error("--set " + base::EscapeNonUtf8(text) + ": " + problem);
  else out->push_back(text);
  return true;
}

bool ArgReader::Positional(std::string* out) {
  const std::string& a = Current();
  if (!a.empty() && a[0] == '-' && a != "-") return false;
  *out = a;
  return true;
}

int ArgReader::Unknown() {
  return Error("unknown argument '" + Current() + "' (see kgp " + command_ + " --help)");
}

int ArgReader::Error(const std::string& message) {
  failed_ = true;
  PrintError(command_, message);
  return kExitBadInput;
}

bool ReadFile(const std::string& path, std::string* contents, std::string* error) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    *error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::string text;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  const int failure = std::ferror(f) ? (errno != 0 ? errno : EIO) : 0;  // a folder reads as EISDIR
  std::fclose(f);
  if (failure != 0) {
    *error = "cannot read '" + path + "': " + std::strerror(failure);
    return false;
  }
  *contents = std::move(text);
  return true;
}

bool ReadInput(std::string_view command, const std::string& path, std::string* contents) {
  std::string error;
  if (ReadFile(path, contents, &error)) return true;
  PrintError(command, error);
  return false;
}

bool MakeDirectories(const std::string& path, std::string* error) {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i < path.size() && path[i] != '/') continue;
    partial = path.substr(0, i);
    if (partial.empty() || PathExists(partial)) continue;
    if (::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
      *error = "cannot create folder '" + partial + "': " + std::strerror(errno);
      return false;
    }
  }
  return true;
}

bool PathExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::vector<std::string> ListDirectory(const std::string& path) {
  std::vector<std::string> names;
  DIR* dir = ::opendir(path.c_str());
  if (!dir) return names;
  while (const dirent* e = ::readdir(dir)) {
    std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  std::sort(names.begin(), names.end());
  return names;
}

void RemoveTree(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    for (const std::string& name : ListDirectory(path)) RemoveTree(path + "/" + name);
    ::rmdir(path.c_str());
  } else {
    ::unlink(path.c_str());
  }
}

bool ReadFileForCore(const std::string& path, std::string* text, std::string* error) {
  return ReadFile(path, text, error);
}

void PrintDiagnostics(std::string_view file, const base::Diagnostics& ds, std::string_view source) {
  std::fputs(base::FormatDiagnostics(file, ds, source).c_str(), stderr);
}

void PrintError(std::string_view command, std::string_view message) {
  std::fprintf(stderr, "kgp %.*s: %.*s\n", static_cast<int>(command.size()), command.data(),
               static_cast<int>(message.size()), message.data());
}

bool LoadWorldFile(const std::string& path, sim::WorldDef* out) {
  std::string text, error;
  if (!ReadFile(path, &text, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
  }
  base::Diagnostics ds;
  if (!sim::ParseWorld(text, out, &ds)) {
    PrintDiagnostics(path, ds, text);
    return false;
  }
  if (!ds.empty()) PrintDiagnostics(path, ds, text);  // warnings
  return true;
}

static bool FileExists(const std::string& path) {
  std::ifstream f(path);
  return f.good();
}

std::string FindAsset(const std::string& relative) {
  std::string local = "assets/" + relative;
  if (FileExists(local)) return local;
  char exe[4096];
  ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    for (int up = 0; up < 3; ++up) {
      dir = dir.substr(0, dir.find_last_of('/'));
      std::string candidate = dir + "/assets/" + relative;
      if (FileExists(candidate)) return candidate;
    }
  }
  return "";
}

bool StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

double WallSeconds() {
  using Clock = std::chrono::steady_clock;
  static const Clock::time_point start = Clock::now();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace kgp::cli
