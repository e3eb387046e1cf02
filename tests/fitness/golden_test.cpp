// Walks the golden cases in tests/fitness/cases/*.fit. The format (also described at the top of
// tests/fitness/cases/arithmetic.fit):
//
//   2 + 3 * 4          # expect: 14              a one-line case
//   let x = 2;                                    a case can span lines: they gather until a
//   x * x              # expect: 4                line that carries "# expect"
//   1 +                # expect error: 1:4 expected an expression, found the end of the script
//                      # expect error: ...        more expectations for the case just closed
//   # inputs: m1=3 s2=10 alpha=2                  inputs (and param overrides) for later cases
//
// Expectations: "expect: VALUE" (a number, nan, inf or -inf; compared exactly), "expect error:
// L:C MESSAGE" and "expect warning: L:C MESSAGE", where L:C count from the case's first line.
// Every diagnostic must be expected. Other comment lines between cases are ignored; inside a
// case they are part of its source, as are the "# expect" comments (the scanner skips them).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/number_text.h"
#include "core/fitness/detail/compiler.h"
#include "core/fitness/fitness.h"

namespace {

using kgp::base::Diagnostic;
using kgp::base::Diagnostics;
using kgp::base::Severity;

struct Expectation {
  bool isValue = false;
  double value = 0;
  Severity severity = Severity::kError;
  int line = 0, column = 0;
  std::string message;
};

struct Case {
  std::string file;
  int firstLine = 0;  // in the case file
  std::string source;
  std::vector<Expectation> expected;
  kgp::fitness::FitnessInputs inputs;
  std::map<std::string, double> overrides;
};

std::string Trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool ParseValue(const std::string& text, double* out) {
  std::string t = Trim(text);
  if (t == "nan") {
    *out = NAN;
    return true;
  }
  char* end = nullptr;
  *out = std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0';
}

// `text` is what follows "# expect" ("": VALUE", " error: L:C MESSAGE", ...).
bool ParseExpectation(const std::string& text, Expectation* out, std::string* error) {
  auto located = [&](const std::string& rest, Severity severity) {
    out->severity = severity;
    std::string t = Trim(rest);
    if (std::sscanf(t.c_str(), "%d:%d", &out->line, &out->column) != 2) {
      *error = "expected L:C MESSAGE";
      return false;
    }
    std::size_t space = t.find_first_of(" \t");
    out->message = space == std::string::npos ? std::string() : Trim(t.substr(space));
    return true;
  };
  if (text.rfind(": ", 0) == 0) {
    out->isValue = true;
    if (ParseValue(text.substr(2), &out->value)) return true;
    *error = "bad value '" + text.substr(2) + "'";
    return false;
  }
  if (text.rfind(" error:", 0) == 0) return located(text.substr(7), Severity::kError);
  if (text.rfind(" warning:", 0) == 0) return located(text.substr(9), Severity::kWarning);
  *error = "unknown expectation '# expect" + text + "'";
  return false;
}

// Sets inputs and overrides from "NAME=VALUE ...".
bool ParseInputs(const std::string& text, Case* defaults, std::string* error) {
  defaults->inputs = {};
  defaults->overrides.clear();
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    std::size_t eq = word.find('=');
    double v;
    if (eq == std::string::npos || !ParseValue(word.substr(eq + 1), &v)) {
      *error = "bad input '" + word + "'";
      return false;
    }
    std::string name = word.substr(0, eq);
    if (!kgp::fitness::SetInput(&defaults->inputs, name, v)) defaults->overrides[name] = v;
  }
  return true;
}

// Splits a case file into cases; problems with the file itself go to `errors`.
std::vector<Case> ReadCases(const std::string& path, std::vector<std::string>* errors) {
  std::ifstream in(path);
  std::string name = std::filesystem::path(path).filename().string();
  std::vector<Case> cases;
  Case defaults, pending;
  bool open = false, justClosed = false;
  std::string line;
  auto fail = [&](int at, const std::string& what) {
    errors->push_back(name + ":" + std::to_string(at) + ": " + what);
  };
  for (int number = 1; std::getline(in, line); ++number) {
    std::string t = Trim(line);
    bool commentOnly = !t.empty() && t[0] == '#';
    // A comment line is an expectation only if it starts with one.
    std::size_t expect = line.find("# expect");
    if (commentOnly && t.rfind("# expect", 0) != 0) expect = std::string::npos;
    if (t.empty() || (commentOnly && expect == std::string::npos)) {
      if (open) pending.source += line + "\n";
      if (commentOnly && t.rfind("# inputs:", 0) == 0) {
        std::string error;
        if (open || !ParseInputs(t.substr(9), &defaults, &error)) fail(number, open ? "inputs inside a case" : error);
      }
      justClosed = false;
      continue;
    }
    Expectation e;
    std::string error;
    if (expect != std::string::npos && !ParseExpectation(line.substr(expect + 8), &e, &error)) fail(number, error);
    if (commentOnly && !open) {  // another expectation for the case just closed
      if (!justClosed)
        fail(number, "an expectation without a case");
      else
        cases.back().expected.push_back(e);
      continue;
    }
    if (!open) {
      pending = defaults;
      pending.file = name;
      pending.firstLine = number;
      pending.source.clear();
      open = true;
    }
    if (!commentOnly) pending.source += line + "\n";
    if (expect == std::string::npos) continue;
    pending.expected.push_back(e);
    cases.push_back(pending);
    pending.expected.clear();
    open = false;
    justClosed = true;
  }
  if (open) fail(pending.firstLine, "a case without an expectation");
  return cases;
}

bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

std::string Describe(Severity severity, int line, int column, const std::string& message) {
  return std::string(severity == Severity::kError ? "error " : "warning ") + std::to_string(line) + ":" +
         std::to_string(column) + " " + message;
}

// Empty if the case behaves as expected, else what went wrong.
std::string Run(const Case& c) {
  kgp::fitness::Program program;
  Diagnostics diags;
  bool ok = kgp::fitness::Compile(c.source, c.overrides, &program, &diags);
  std::vector<std::string> got, want;
  for (const Diagnostic& d : diags) got.push_back(Describe(d.severity, d.line, d.column, d.message));
  const Expectation* value = nullptr;
  for (const Expectation& e : c.expected) {
    if (e.isValue)
      value = &e;
    else
      want.push_back(Describe(e.severity, e.line, e.column, e.message));
  }
  std::string report;
  if (got != want) {
    report += "diagnostics differ\n  got:\n";
    for (const std::string& g : got) report += "    " + g + "\n";
    report += "  expected:\n";
    for (const std::string& w : want) report += "    " + w + "\n";
  }
  if (value && !ok)
    return report + "  expected value " + kgp::base::FormatNumber(value->value) + " but it did not compile\n";
  if (!value && ok) return report + "  expected errors but it compiled\n";
  if (!value) return report;
  double result = program.Evaluate(c.inputs);
  if (!Same(result, value->value))
    report +=
        "  value " + kgp::base::FormatNumber(result) + ", expected " + kgp::base::FormatNumber(value->value) + "\n";
  // The same value without the optimisations (they must not change results).
  kgp::fitness::Program plain;
  Diagnostics ignored;
  kgp::fitness::CompileOptions none;
  none.foldConstants = none.selects = false;
  if (!kgp::fitness::CompileSource(c.source, c.overrides, none, &plain, &ignored) ||
      !Same(plain.Evaluate(c.inputs), result))
    report += "  the unoptimised program differs\n";
  bool finite = std::isfinite(result);
  if (finite != (program.ExplainNonFinite(c.inputs).line == 0)) report += "  the non-finite explanation disagrees\n";
  return report;
}

}  // namespace

TEST_CASE("fitness: golden fitness-language cases", "[fitness][golden]") {
  std::string dir = std::string(KGP_SOURCE_DIR) + "/tests/fitness/cases";
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".fit") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 8);
  int count = 0;
  std::vector<std::string> fileErrors;
  for (const std::string& path : files) {
    for (const Case& c : ReadCases(path, &fileErrors)) {
      ++count;
      std::string problem = Run(c);
      if (!problem.empty()) FAIL_CHECK(c.file << ":" << c.firstLine << ": case\n" << c.source << problem);
    }
  }
  for (const std::string& e : fileErrors) FAIL_CHECK("malformed case file: " << e);
  CHECK(count >= 300);
}
