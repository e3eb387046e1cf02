#include "core/base/json.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <vector>

#include "core/base/number_text.h"
#include "core/base/utf8.h"

namespace kgp::base {
namespace {

// Offset of the first bracket that opens level kMaxJsonDepth + 1, or npos.
std::size_t FindTooDeep(std::string_view text) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 1, column 5:
// syntax error while parsing value - invalid literal; last read: 'tru'"; keep what follows the
// position, since we print our own. A number too large for a double ("[json.exception.
// out_of_range.406] number overflow parsing '1e400'") gets a message of ours.
std::string CleanParseMessage(const std::string& what) {
  const std::string_view overflow = "number overflow parsing '";
  std::size_t colon = what.find(": "), tag = what.find("] "), number = what.find(overflow);
  if (number != std::string::npos) {
    std::string lexeme = what.substr(number + overflow.size());
    if (!lexeme.empty() && lexeme.back() == '\'') lexeme.pop_back();
    return "invalid JSON: number " + lexeme + " is too large (the largest magnitude is about 1.8e308)";
  }
  std::string msg = colon != std::string::npos ? what.substr(colon + 2)
                                               : (tag != std::string::npos ? what.substr(tag + 2) : what);
  const std::string_view prefix = "syntax error while parsing ";
  if (msg.rfind(prefix, 0) == 0) msg = "invalid JSON: expected " + msg.substr(prefix.size());
  return msg;
}

// The parser stops after the character that gave it away; for a bad literal ("tru", "1.2.3")
// that may be the whitespace after it. Point at the start of the offending token instead.
std::size_t TokenStart(std::string_view text, std::size_t offset) {
  auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  auto isWord = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
           c == '+';
  };
  if (offset >= text.size()) return offset;
  while (offset > 0 && isSpace(text[offset])) --offset;
  while (offset > 0 && isWord(text[offset]) && isWord(text[offset - 1])) --offset;
  return offset;
}

// An input iterator over the text that remembers the last byte the parser read: nlohmann's
// SAX callbacks get no position, and a repeated key must be located.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const char* at, const char** lastRead) : at_(at), lastRead_(lastRead) {}
  reference operator*() const {
    *lastRead_ = at_;
    return *at_;
  }
  TrackingIterator& operator++() {
    ++at_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator before = *this;
    ++at_;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const TrackingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char** lastRead_;
};

// Offset of the quote that opens the string whose closing quote is at `close`.
std::size_t OpeningQuote(std::string_view text, std::size_t close) {
  for (std::size_t i = close; i-- > 0;) {
    if (text[i] != '"') continue;
    std::size_t backslashes = 0;
    while (backslashes < i && text[i - 1 - backslashes] == '\\') ++backslashes;
    if (backslashes % 2 == 0) return i;
  }
  return 0;
}

// Builds the document with nlohmann's DOM builder, rejecting a key repeated in one object
// (nlohmann would keep the last silently).
class SaxBuilder {
 public:
  SaxBuilder(Json* root, std::string_view text) : dom_(*root, false), text_(text), lastRead_(text.data()) {}
  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(Json::number_integer_t v) { return dom_.number_integer(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return dom_.number_unsigned(v); }
  bool number_float(Json::number_float_t v, const Json::string_t& s) { return dom_.number_float(v, s); }
  bool string(Json::string_t& v) { return dom_.string(v); }
  bool binary(Json::binary_t& v) { return dom_.binary(v); }
  bool start_object(std::size_t n) {
    keys_.emplace_back();
    return dom_.start_object(n);
  }
  bool key(Json::string_t& v);
  bool end_object() {
    keys_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return dom_.start_array(n); }
  bool end_array() { return dom_.end_array(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    failed = true;
    errorOffset = TokenStart(text_, position > 0 ? position - 1 : 0);  // the last character read
    message = CleanParseMessage(ex.what());
    return false;
  }

  TrackingIterator Begin() { return TrackingIterator(text_.data(), &lastRead_); }
  TrackingIterator End() { return TrackingIterator(text_.data() + text_.size(), &lastRead_); }

  bool failed = false;
  std::size_t errorOffset = 0;
  std::string message;

 private:
  nlohmann::detail::json_sax_dom_parser<Json> dom_;
  std::string_view text_;
  const char* lastRead_;
  std::vector<std::map<std::string, std::size_t>> keys_;  // per open object: key -> offset
};

// Called just after the key's closing quote was read.
bool SaxBuilder::key(Json::string_t& v) {
  const std::size_t at = OpeningQuote(text_, static_cast<std::size_t>(lastRead_ - text_.data()));
  auto [first, fresh] = keys_.back().emplace(v, at);
  if (fresh) return dom_.key(v);
  int line = 0, column = 0;
  LineColumnAt(text_, first->second, &line, &column);
  failed = true;
  errorOffset = at;
  message = "key '" + v + "' appears twice in this object (first at line " + std::to_string(line) + ", column " +
            std::to_string(column) + ")";
  return false;
}

}  // namespace

bool ParseJson(std::string_view text, Json* out, Diagnostics* errors) {
  Diagnostic d;
  std::size_t deep = FindTooDeep(text), notUtf8 = FindNonUtf8(text);
  if (notUtf8 != std::string_view::npos) {
    LineColumnAt(text, notUtf8, &d.line, &d.column);
    d.message = "invalid JSON: " + NonUtf8Byte(static_cast<unsigned char>(text[notUtf8]));
    errors->push_back(d);
    return false;
  }
  if (deep != std::string_view::npos) {
    LineColumnAt(text, deep, &d.line, &d.column);
    d.message = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels";
    errors->push_back(d);
    return false;
  }
  Json result;
  SaxBuilder sax(&result, text);
  bool ok = Json::sax_parse(sax.Begin(), sax.End(), &sax, nlohmann::detail::input_format_t::json, true);
  if (!ok || sax.failed) {
    LineColumnAt(text, sax.errorOffset, &d.line, &d.column);
    d.message = sax.failed ? sax.message : "invalid JSON";
    errors->push_back(d);
    return false;
  }
  *out = std::move(result);
  return true;
}

std::string DumpJson(const Json& value) { return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

std::string DumpJsonLine(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string JoinPath(std::string_view parent, std::string_view key) {
  std::string out(parent);
  out += '/';
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string JoinPath(std::string_view parent, std::size_t index) {
  return std::string(parent) + '/' + std::to_string(index);
}

std::string_view JsonTypeName(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::binary: return "binary data";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

ObjectReader::ObjectReader(const Json& value, std::string path, Diagnostics* errors, UnknownKeys unknown)
    : value_(value), path_(std::move(path)), errors_(errors), unknown_(unknown) {
  if (!value_.is_object()) {
    Error("", "expected an object, found " + std::string(JsonTypeName(value_)));
    ok_ = false;
  }
}

ObjectReader::~ObjectReader() { Finish(); }

bool ObjectReader::Has(std::string_view key) const {
  return ok_ && value_.find(std::string(key)) != value_.end();
}

const Json* ObjectReader::Get(std::string_view key) {
  if (!ok_) return nullptr;
  seen_.emplace(key);
  auto it = value_.find(std::string(key));
  return it == value_.end() ? nullptr : &*it;
}

bool ObjectReader::Require(std::string_view key) {
  if (Has(key)) return true;
  if (ok_) Error("", "missing required key '" + std::string(key) + "'");
  return false;
}

void ObjectReader::Error(std::string_view key, std::string message) {
  Diagnostic d;
  d.path = key.empty() ? (path_.empty() ? "/" : path_) : PathOf(key);
  d.message = std::move(message);
  errors_->push_back(std::move(d));
}

namespace {

std::string Num(double v) { return FormatNumber(v); }

// "a string", or "an array of 2" for arrays (whose length is usually the point).
std::string Described(const Json& value) {
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  return std::string(JsonTypeName(value));
}

bool NumberItem(const Json& v, const std::string& path, double min, double max, double* out, Diagnostics* errors) {
  if (!v.is_number()) {
    errors->push_back(PathError(path, "expected a number, found " + std::string(JsonTypeName(v))));
    return false;
  }
  double x = v.get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    errors->push_back(PathError(path, "value " + Num(x) + " is out of range [" + Num(min) + ", " + Num(max) + "]"));
    return false;
  }
  *out = x;
  return true;
}

// Why `v`, which is not an integer in `range` ("[4, 100000]"), was rejected. `fits`: `v` is a
// whole number in the range written as a decimal (100.0 or 1e2).
std::string IntegerMismatch(const Json& v, std::string_view expected, const std::string& range, bool fits) {
  if (!v.is_number()) return "expected " + std::string(expected) + ", found " + std::string(JsonTypeName(v));
  const double x = v.get<double>();
  const bool whole = !v.is_number_float() || (std::isfinite(x) && x == std::floor(x));
  if (!whole) return "expected " + std::string(expected) + ", found a fraction";
  // Past 2^53 the shortest digits of a double ("18446744073709552000" for 2^64) would look
  // like another integer: such values are shown with an exponent (1.8446744073709552e+19).
  const std::string text = v.is_number_float() && std::fabs(x) < 0x1p53 ? Num(x) : DumpJsonLine(v);
  if (fits) return "expected " + std::string(expected) + ", found " + text + " written with a decimal point or exponent";
  return "value " + text + " is out of range " + range;
}

// A whole number written as a decimal that lies in [min, max].
bool WholeIn(const Json& v, std::int64_t min, std::int64_t max) {
  if (!v.is_number_float()) return false;
  const double x = v.get<double>();
  if (!(x >= -0x1p63 && x < 0x1p63) || x != std::floor(x)) return false;
  const auto i = static_cast<std::int64_t>(x);
  return i >= min && i <= max;
}

bool IntegerItem(const Json& v, const std::string& path, std::int64_t min, std::int64_t max, std::int64_t* out,
                 Diagnostics* errors) {
  if (IntegerIn(v, min, max, out)) return true;
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  errors->push_back(PathError(path, IntegerMismatch(v, "an integer", range, WholeIn(v, min, max))));
  return false;
}

// The array `value` of exactly `count` elements, each read by item(element, path, &slot)
// (which reports its own error); `out` changes only if every element was read.
template <typename T, typename ReadItem>
bool ReadFixedArray(const Json& value, const std::string& path, std::size_t count, std::string_view items,
                    ReadItem item, T* out, Diagnostics* errors) {
  if (!value.is_array() || value.size() != count) {
    errors->push_back(PathError(path, "expected an array of " + std::to_string(count) + " " + std::string(items) +
                                          ", found " + Described(value)));
    return false;
  }
  std::vector<T> read(count);
  for (std::size_t i = 0; i < count; ++i)
    if (!item(value[i], JoinPath(path, i), &read[i])) return false;
  std::copy(read.begin(), read.end(), out);
  return true;
}

}  // namespace

bool IntegerIn(const Json& value, std::int64_t min, std::int64_t max, std::int64_t* out) {
  std::int64_t v = 0;
  if (value.is_number_unsigned()) {
    std::uint64_t u = value.get<std::uint64_t>();
    if (max < 0 || u > static_cast<std::uint64_t>(max)) return false;
    v = static_cast<std::int64_t>(u);
  } else if (value.is_number_integer()) {
    v = value.get<std::int64_t>();
  } else {
    return false;
  }
  if (v < min || v > max) return false;
  *out = v;
  return true;
}

bool ReadNumbers(const Json& value, const std::string& path, std::size_t count, double* out, double min, double max,
                 Diagnostics* errors) {
  auto item = [&](const Json& v, const std::string& at, double* x) { return NumberItem(v, at, min, max, x, errors); };
  return ReadFixedArray(value, path, count, count == 1 ? "number" : "numbers", item, out, errors);
}

Json RngToJson(const Rng& rng) {
  Rng::State s = rng.GetState();
  return Json::array({ToHex64(s.state), ToHex64(s.increment)});
}

bool RngFromJson(const Json& value, const std::string& path, Rng* out, Diagnostics* errors) {
  std::uint64_t state = 0, increment = 0;
  bool pair = value.is_array() && value.size() == 2 && value[0].is_string() && value[1].is_string();
  if (pair && ParseHex64(value[0].get<std::string>(), &state) && ParseHex64(value[1].get<std::string>(), &increment) &&
      (increment & 1) != 0) {
    *out = Rng::FromState({state, increment});
    return true;
  }
  std::string found = pair ? "" : ", found " + Described(value);
  errors->push_back(PathError(path, "expected a generator state: [state, increment] as hex strings of 1 to 16 digits, "
                                    "the increment odd" + found));
  return false;
}

bool ObjectReader::Number(std::string_view key, double* out, double min, double max) {
  const Json* v = Get(key);
  return !v || NumberItem(*v, PathOf(key), min, max, out, errors_);
}

bool ObjectReader::Int(std::string_view key, int* out, int min, int max) {
  std::int64_t v = 0;
  const Json* j = Get(key);
  if (!j) return true;
  if (!IntegerItem(*j, PathOf(key), min, max, &v, errors_)) return false;
  *out = static_cast<int>(v);
  return true;
}

bool ObjectReader::Int64(std::string_view key, std::int64_t* out, std::int64_t min, std::int64_t max) {
  const Json* v = Get(key);
  return !v || IntegerItem(*v, PathOf(key), min, max, out, errors_);
}

bool ObjectReader::Numbers(std::string_view key, std::size_t count, double* out, double min, double max) {
  const Json* v = Get(key);
  return !v || ReadNumbers(*v, PathOf(key), count, out, min, max, errors_);
}

bool ObjectReader::Ints(std::string_view key, std::size_t count, int* out, int min, int max) {
  const Json* v = Get(key);
  if (!v) return true;
  auto item = [&](const Json& j, const std::string& at, int* x) {
    std::int64_t wide = 0;
    if (!IntegerItem(j, at, min, max, &wide, errors_)) return false;
    *x = static_cast<int>(wide);
    return true;
  };
  return ReadFixedArray(*v, PathOf(key), count, count == 1 ? "integer" : "integers", item, out, errors_);
}

bool ObjectReader::Generator(std::string_view key, Rng* out) {
  const Json* v = Get(key);
  return !v || RngFromJson(*v, PathOf(key), out, errors_);
}

bool ObjectReader::Array(std::string_view key, std::size_t count, std::string_view items, const Json** out) {
  const Json* v = Get(key);
  if (!v) return true;
  if (!v->is_array() || v->size() != count) {
    Error(key, "expected " + std::to_string(count) + " " + std::string(items) + ", found " + Described(*v));
    return false;
  }
  *out = v;
  return true;
}

bool ObjectReader::UInt64(std::string_view key, std::uint64_t* out) {
  const Json* v = Get(key);
  if (!v) return true;
  if (v->is_number_unsigned()) {
    *out = v->get<std::uint64_t>();
    return true;
  }
  const bool fits = v->is_number_float() && v->get<double>() >= 0 && v->get<double>() < 0x1p64 &&
                    v->get<double>() == std::floor(v->get<double>());
  Error(key, IntegerMismatch(*v, "a non-negative integer", "[0, 18446744073709551615]", fits));
  return false;
}

bool ObjectReader::Bool(std::string_view key, bool* out) {
  const Json* v = Get(key);
  if (!v) return true;
  if (!v->is_boolean()) {
    Error(key, "expected true or false, found " + std::string(JsonTypeName(*v)));
    return false;
  }
  *out = v->get<bool>();
  return true;
}

bool ObjectReader::String(std::string_view key, std::string* out) {
  const Json* v = Get(key);
  if (!v) return true;
  if (!v->is_string()) {
    Error(key, "expected a string, found " + std::string(JsonTypeName(*v)));
    return false;
  }
  *out = v->get<std::string>();
  return true;
}

bool ObjectReader::Pair(std::string_view key, double* x, double* y) {
  const Json* v = Get(key);
  if (!v) return true;
  if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number() ||
      !std::isfinite((*v)[0].get<double>()) || !std::isfinite((*v)[1].get<double>())) {
    Error(key, "expected an array of two numbers, found " + (v->is_array() ? DumpJsonLine(*v) : std::string(JsonTypeName(*v))));
    return false;
  }
  *x = (*v)[0].get<double>();
  *y = (*v)[1].get<double>();
  return true;
}

bool ObjectReader::Choice(std::string_view key, std::string* out, std::initializer_list<std::string_view> choices) {
  std::string s;
  const Json* v = Get(key);
  if (!v) return true;
  if (!String(key, &s)) return false;
  std::string list;
  for (std::string_view c : choices) {
    if (s == c) {
      *out = s;
      return true;
    }
    list += list.empty() ? "" : ", ";
    list += c;
  }
  Error(key, "unknown value '" + s + "' (expected one of: " + list + ")");
  return false;
}

void ObjectReader::Finish() {
  if (finished_ || !ok_) return;
  finished_ = true;
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (seen_.count(it.key())) continue;
    Diagnostic d;
    d.path = PathOf(it.key());
    d.message = "unknown key '" + it.key() + "'";
    d.severity = unknown_ == UnknownKeys::kError ? Severity::kError : Severity::kWarning;
    errors_->push_back(std::move(d));
  }
}

}  // namespace kgp::base
