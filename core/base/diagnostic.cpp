#include "core/base/diagnostic.h"

namespace kgp::base {
namespace {

std::string_view SourceLine(std::string_view source, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    std::size_t nl = source.find('\n', start);
    if (nl == std::string_view::npos) return {};
    start = nl + 1;
  }
  std::size_t end = source.find('\n', start);
  if (end == std::string_view::npos) end = source.size();
  std::string_view text = source.substr(start, end - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

}  // namespace

Diagnostic PathError(std::string path, std::string message) {
  Diagnostic d;
  d.path = std::move(path);
  d.message = std::move(message);
  return d;
}

Diagnostic TextError(int line, int column, std::string message) {
  Diagnostic d;
  d.line = line;
  d.column = column;
  d.message = std::move(message);
  return d;
}

bool HasErrors(const Diagnostics& diagnostics) { return HasErrorsSince(diagnostics, 0); }

bool HasErrorsSince(const Diagnostics& diagnostics, std::size_t first) {
  for (std::size_t i = first; i < diagnostics.size(); ++i)
    if (diagnostics[i].severity == Severity::kError) return true;
  return false;
}

std::string SourceExcerpt(std::string_view source, int line, int column) {
  if (line <= 0 || source.empty()) return "";
  std::string_view text = SourceLine(source, line);
  std::string out = "\n  ";
  out += text;
  out += "\n  ";
  for (int c = 1; c < column && c <= static_cast<int>(text.size()); ++c) out += text[c - 1] == '\t' ? '\t' : ' ';
  out += '^';
  return out;
}

std::string FormatDiagnostic(std::string_view file, const Diagnostic& d, std::string_view source) {
  std::string out(d.file.empty() ? file : std::string_view(d.file));
  if (d.line > 0) {
    out += ':' + std::to_string(d.line);
    if (d.column > 0) out += ':' + std::to_string(d.column);
  }
  out += ": ";
  if (d.severity == Severity::kWarning) out += "warning: ";
  if (!d.path.empty()) out += d.path + ": ";
  out += d.message;
  if (d.file.empty()) out += SourceExcerpt(source, d.line, d.column);
  return out;
}

std::string FormatDiagnostics(std::string_view file, const Diagnostics& ds, std::string_view source) {
  std::string out;
  for (const Diagnostic& d : ds) {
    out += FormatDiagnostic(file, d, source);
    out += '\n';
  }
  return out;
}

void AddressTextErrors(const Diagnostics& textErrors, const std::string& path, Diagnostics* errors) {
  for (Diagnostic d : textErrors) {
    if (d.line > 0)
      d.message = "line " + std::to_string(d.line) + ", column " + std::to_string(d.column) + ": " + d.message;
    d.line = d.column = 0;
    d.path = path;
    errors->push_back(std::move(d));
  }
}

void LineColumnAt(std::string_view text, std::size_t offset, int* line, int* column) {
  int l = 1, c = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++l;
      c = 1;
    } else {
      ++c;
    }
  }
  *line = l;
  *column = c;
}

}  // namespace kgp::base
