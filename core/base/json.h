// JSON input and output shared by every file format (world/1, experiment/1, controller/1).
//
// Parsing never throws: errors come back as Diagnostics with line and column. Nesting deeper
// than kMaxJsonDepth and bytes that are not UTF-8 are rejected before nlohmann's parser sees
// the text (its dump, copy and == recurse and would overflow the stack on very deep
// documents), and so is a key repeated in one object (nlohmann would keep the last silently).
// Serialising never throws either: a string that is not UTF-8 (built in code, never read from
// a file) is written with U+FFFD in place of its bad bytes. ObjectReader reads one object's
// fields with range checks, reports each problem with its JSON path, and flags unknown keys
// (errors for files, warnings for share links), so typos never pass silently. Nothing here
// throws: every typed read checks the JSON type and range first, and integers never wrap.
#ifndef KGP_BASE_JSON_H
#define KGP_BASE_JSON_H

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/base/diagnostic.h"
#include "core/base/rng.h"

namespace kgp::base {

using Json = nlohmann::json;

inline constexpr int kMaxJsonDepth = 64;
/// The largest integer every reader of our JSON holds exactly (a JavaScript number: 2^53); the
/// counters saved in snapshots are read back in [0, kMaxExactInteger].
inline constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;

/// Parses `text`; on failure returns false and appends one located error to `errors` (a
/// repeated key: at its second occurrence).
bool ParseJson(std::string_view text, Json* out, Diagnostics* errors);

/// Serialises with 2-space indentation and a final newline (the files' canonical layout).
std::string DumpJson(const Json& value);
/// Serialises on one line without spaces (what --json options print).
std::string DumpJsonLine(const Json& value);

/// "/a/b" + "c" -> "/a/b/c" (JSON pointer escaping of ~ and /).
std::string JoinPath(std::string_view parent, std::string_view key);
std::string JoinPath(std::string_view parent, std::size_t index);

enum class UnknownKeys { kError, kWarning };

/// Reads the fields of one JSON object. Every accessor is optional-field style: a missing key
/// leaves the output untouched (the default stays) and returns true; a present but invalid
/// value appends an error naming the path and returns false.
class ObjectReader {
 public:
  ObjectReader(const Json& value, std::string path, Diagnostics* errors,
               UnknownKeys unknown = UnknownKeys::kError);
  /// Reports unknown keys (those no accessor asked for) unless Finish() was called.
  ~ObjectReader();
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;

  /// False (with an error already recorded) if the value is not an object.
  bool Ok() const { return ok_; }
  bool Has(std::string_view key) const;
  /// The raw value of `key` (marked as known), or nullptr if missing.
  const Json* Get(std::string_view key);
  /// Records "missing required key" if absent; returns presence.
  bool Require(std::string_view key);

  bool Number(std::string_view key, double* out, double min = -std::numeric_limits<double>::max(),
              double max = std::numeric_limits<double>::max());
  bool Int(std::string_view key, int* out, int min = std::numeric_limits<int>::min(),
           int max = std::numeric_limits<int>::max());
  bool Int64(std::string_view key, std::int64_t* out, std::int64_t min = std::numeric_limits<std::int64_t>::min(),
             std::int64_t max = std::numeric_limits<std::int64_t>::max());
  bool UInt64(std::string_view key, std::uint64_t* out);
  bool Bool(std::string_view key, bool* out);
  bool String(std::string_view key, std::string* out);
  /// A [x, y] pair of finite numbers.
  bool Pair(std::string_view key, double* x, double* y);
  /// One of `choices` (a string).
  bool Choice(std::string_view key, std::string* out, std::initializer_list<std::string_view> choices);
  /// An array of exactly `count` finite numbers in [min, max], into out[0 .. count).
  bool Numbers(std::string_view key, std::size_t count, double* out,
               double min = -std::numeric_limits<double>::max(), double max = std::numeric_limits<double>::max());
  /// An array of exactly `count` integers in [min, max], into out[0 .. count).
  bool Ints(std::string_view key, std::size_t count, int* out, int min = std::numeric_limits<int>::min(),
            int max = std::numeric_limits<int>::max());
  /// A generator state written by RngToJson.
  bool Generator(std::string_view key, Rng* out);
  /// An array of exactly `count` elements, described as `items` in the error otherwise
  /// ("expected 100 program texts, found an array of 50"); *out points at it.
  bool Array(std::string_view key, std::size_t count, std::string_view items, const Json** out);

  /// Records an error about `key` (or about this object when key is empty).
  void Error(std::string_view key, std::string message);
  std::string PathOf(std::string_view key) const { return JoinPath(path_, key); }
  const std::string& Path() const { return path_; }
  /// Where this reader records problems, and its unknown-key policy (for nested readers).
  Diagnostics* Errors() const { return errors_; }
  UnknownKeys Unknown() const { return unknown_; }
  /// Reports unknown keys now.
  void Finish();

 private:
  const Json& value_;
  std::string path_;
  Diagnostics* errors_;
  UnknownKeys unknown_;
  std::set<std::string, std::less<>> seen_;
  bool ok_ = true;
  bool finished_ = false;
};

/// Describes the JSON type of a value for messages ("a string", "an array", ...).
std::string_view JsonTypeName(const Json& value);

/// `value` as an integer in [min, max]; false, with *out unchanged, for anything else
/// (another type, a fraction, an integer out of range: nothing wraps).
bool IntegerIn(const Json& value, std::int64_t min, std::int64_t max, std::int64_t* out);

/// The array `value` (at JSON path `path`) of exactly `count` finite numbers in [min, max],
/// into out[0 .. count); false with located errors, and `out` unchanged, otherwise.
bool ReadNumbers(const Json& value, const std::string& path, std::size_t count, double* out, double min, double max,
                 Diagnostics* errors);

/// A generator's state for snapshots: [state, increment] as 16-digit hex strings (JSON numbers
/// cannot hold 64-bit integers exactly).
Json RngToJson(const Rng& rng);
/// Reads RngToJson output (the value at JSON path `path`); false with a located error, and
/// *out unchanged, if it is anything else.
bool RngFromJson(const Json& value, const std::string& path, Rng* out, Diagnostics* errors);

}  // namespace kgp::base

#endif
