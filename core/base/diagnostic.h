// Errors as values with a position (no exceptions cross the core API).
//
// A Diagnostic points into a text source by line and column, into a JSON document by a JSON
// pointer path, or both. Front ends print them with FormatDiagnostic:
//   world.json: /objects/2/size: expected [width, height] with both > 0
//   task.fit:3:14: unknown name 'alpah' (did you mean 'alpha'?)
#ifndef KGP_BASE_DIAGNOSTIC_H
#define KGP_BASE_DIAGNOSTIC_H

#include <string>
#include <string_view>
#include <vector>

namespace kgp::base {

enum class Severity { kError, kWarning };

struct Diagnostic {
  int line = 0;          ///< 1-based line in the source; 0 when not known
  int column = 0;        ///< 1-based column (bytes); 0 when not known
  std::string path;      ///< JSON pointer of the offending value, e.g. "/objects/2/size"
  std::string message;   ///< what is wrong, in a sentence without a trailing period
  Severity severity = Severity::kError;
  std::string file;      ///< the file it is about, when not the one being read (a referenced world)
};

using Diagnostics = std::vector<Diagnostic>;

/// An error about the JSON value at `path`.
Diagnostic PathError(std::string path, std::string message);
/// An error at a line and column of a text source.
Diagnostic TextError(int line, int column, std::string message);

/// True if any diagnostic is an error (warnings do not count).
bool HasErrors(const Diagnostics& diagnostics);
/// True if any diagnostic from index `first` on is an error (what one step of a load added).
bool HasErrorsSince(const Diagnostics& diagnostics, std::size_t first);

/// One diagnostic as "file:line:col: message" or "file: /path: message". With `source` (the
/// text of `file`) given and a line known, the offending line and a caret under the column
/// follow; a diagnostic about another file (Diagnostic::file set) gets no excerpt.
std::string FormatDiagnostic(std::string_view file, const Diagnostic& d, std::string_view source = {});
/// All of them, one per line (each possibly followed by its source excerpt).
std::string FormatDiagnostics(std::string_view file, const Diagnostics& ds, std::string_view source = {});
/// Line `line` of `source` and a caret under `column`, as FormatDiagnostic shows them
/// ("\n  b = alpah\n      ^"); empty when `line` is 0 or `source` is empty.
std::string SourceExcerpt(std::string_view source, int line, int column);

/// Appends the diagnostics of a text held by the JSON string at `path` (a program text, an
/// inline fitness script) to *errors, re-addressed to that path with their line and column
/// moved into the message ("/task/source: line 2, column 5: ..."): the position is inside the
/// string, not the JSON file.
void AddressTextErrors(const Diagnostics& textErrors, const std::string& path, Diagnostics* errors);

/// Line and column (1-based) of byte `offset` in `text`.
void LineColumnAt(std::string_view text, std::size_t offset, int* line, int* column);

}  // namespace kgp::base

#endif
