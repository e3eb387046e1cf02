// A structure-aware mutator for the targets over JSON formats (world/1, experiment/1,
// controller/1, study/1, report/1). libFuzzer's byte mutations seldom keep a document valid
// JSON, so most of their inputs stop at the parser; this one parses the input
// (base::ParseJson), changes one to three values by type and writes the document back. Inputs
// that do not parse, and a quarter of the others, get libFuzzer's byte mutator instead.
//
// The changes: a value replaced by one of another type or by a copy of another subtree;
// numbers set to extremes (0, -1, 2^31, 2^53 + 1, 2^63, ±1e308, 0.5, 1e-320, and texts no double
// holds such as 1e999) or moved by one; strings made long, empty, invalid UTF-8, a name the
// formats use, or their bytes mutated; object keys deleted, written twice, or added with a
// name found elsewhere in the document; arrays truncated, extended, emptied, or with an element
// duplicated, removed or swapped.
//
// Including this header defines LLVMFuzzerCustomMutator: include it from one source file of a
// target. It never throws (nlohmann's dump would on invalid UTF-8: such strings are spliced
// into the text after dumping instead).
#ifndef KGP_TESTS_FUZZ_JSON_MUTATOR_H
#define KGP_TESTS_FUZZ_JSON_MUTATOR_H

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/base/rng.h"

/// libFuzzer's byte mutator (the replay binary has a simple one of its own).
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace kgp::fuzz::json_mutator {

using base::Json;
using base::Rng;

/// Text spliced into the dumped document where a placeholder string stands: what a Json value
/// cannot hold (invalid UTF-8, numbers beyond a double, one key twice).
class Splices {
 public:
  /// A string to put in the document; Apply replaces it (quotes included) by `raw`.
  std::string Placeholder(std::string raw) {
    raw_.push_back(std::move(raw));
    return Marker(raw_.size() - 1);
  }
  /// `text` (a dump of the document) with every placeholder replaced.
  std::string Apply(std::string text) const {
    for (std::size_t i = 0; i < raw_.size(); ++i) {
      const std::string quoted = Json(Marker(i)).dump();
      for (std::size_t at = text.find(quoted); at != std::string::npos; at = text.find(quoted, at + raw_[i].size()))
        text.replace(at, quoted.size(), raw_[i]);
    }
    return text;
  }

 private:
  static std::string Marker(std::size_t i) { return "\x01kgp-splice-" + std::to_string(i) + "\x01"; }
  std::vector<std::string> raw_;
};

/// Every value of the document, depth first (pointers stay valid until the next change).
inline void Collect(Json& value, std::vector<Json*>* out) {
  out->push_back(&value);
  if (value.is_structured())
    for (Json& child : value) Collect(child, out);
}

/// Every object key of the document.
inline void CollectKeys(const Json& value, std::vector<std::string>* out) {
  if (value.is_object())
    for (auto it = value.begin(); it != value.end(); ++it) out->push_back(it.key());
  if (value.is_structured())
    for (const Json& child : value) CollectKeys(child, out);
}

template <class T, std::size_t N>
const T& Pick(Rng& rng, const T (&items)[N]) {
  return items[base::UniformInt(rng, static_cast<std::uint32_t>(N))];
}

template <class T>
T& Pick(Rng& rng, std::vector<T>& items) {
  return items[base::UniformInt(rng, static_cast<std::uint32_t>(items.size()))];
}

inline Json ExtremeNumber(Rng& rng) {
  const Json extremes[] = {0,
                           -1,
                           1,
                           std::int64_t{1} << 31,
                           -(std::int64_t{1} << 31) - 1,
                           std::int64_t{1} << 32,
                           (std::int64_t{1} << 53) + 1,
                           std::numeric_limits<std::int64_t>::max(),
                           std::numeric_limits<std::int64_t>::min(),
                           std::uint64_t{1} << 63,
                           std::numeric_limits<std::uint64_t>::max(),
                           1e308,
                           -1e308,
                           0.5,
                           -0.5,
                           1e-320,
                           100000,
                           100001,
                           64,
                           65};
  return Pick(rng, extremes);
}

// A number moved by one (or halved, negated): the edges of every range check.
inline Json NudgedNumber(Rng& rng, const Json& value) {
  if (value.is_number_float()) {
    const double v = value.get<double>();
    const double moved[] = {v + 1, v - 1, v * 2, v / 2, -v, v + 1e-9};
    return Pick(rng, moved);
  }
  if (value.is_number_unsigned()) {
    const std::uint64_t v = value.get<std::uint64_t>();
    return v == std::numeric_limits<std::uint64_t>::max() ? v - 1 : v + 1;
  }
  const std::int64_t v = value.get<std::int64_t>();
  if (v == std::numeric_limits<std::int64_t>::max() || v == std::numeric_limits<std::int64_t>::min()) return 0;
  return base::Bernoulli(rng, 0.5) ? v + 1 : v - 1;
}

// Number texts no Json value holds.
inline Json RawNumber(Rng& rng, Splices* splices) {
  const char* const texts[] = {"1e999", "-1e999", "-0", "18446744073709551616", "1e-400", "-9223372036854775809",
                               "123456789012345678901234567890", "0.30000000000000004"};
  return splices->Placeholder(Pick(rng, texts));
}

inline Json MutatedNumber(Rng& rng, const Json& value, Splices* splices) {
  switch (base::UniformInt(rng, 3)) {
    case 0: return ExtremeNumber(rng);
    case 1: return NudgedNumber(rng, value);
    default: return RawNumber(rng, splices);
  }
}

// The string's bytes through libFuzzer's mutator; spliced raw when no longer valid UTF-8.
inline Json ByteMutatedString(const std::string& text, Splices* splices) {
  if (text.empty()) return "-";
  std::string bytes = text;
  bytes.resize(text.size() * 2 + 16);
  bytes.resize(LLVMFuzzerMutate(reinterpret_cast<std::uint8_t*>(bytes.data()), text.size(), bytes.size()));
  Json value = bytes;
  std::string dumped = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (dumped == value.dump(-1, ' ', false, Json::error_handler_t::ignore)) return value;
  // Invalid UTF-8: the bytes go into the text as they are (control characters escaped).
  std::string raw = "\"";
  for (char c : bytes) {
    if (c == '"' || c == '\\') raw += '\\';
    if (static_cast<unsigned char>(c) < 0x20) raw += "\\u00" + std::string(1, "0123456789abcdef"[c >> 4]) +
                                                 "0123456789abcdef"[c & 15];
    else raw += c;
  }
  return splices->Placeholder(raw + "\"");
}

inline Json MutatedString(Rng& rng, const std::string& value, Splices* splices) {
  const char* const names[] = {"tree",       "linear",  "adf",    "ma",      "arl",       "world/1",
                               "experiment/1", "controller/1", "study/1", "report/1", "batch/1", "snapshot/1",
                               "brick",      "cork",    "box",    "lamp",    "lightbox",  "obstacle",
                               "wall",       "light",   "none",   "measured", "braitenberg", "still",
                               "nan",        "inf",     "..",     "/",       "a/../../b", "-1"};
  switch (base::UniformInt(rng, 6)) {
    case 0: return "";
    case 1: return std::string(1 + base::UniformInt(rng, 8192), 'x');
    case 2: return splices->Placeholder(base::Bernoulli(rng, 0.5) ? "\"\xff\xfe\"" : "\"a\xc0\x80\xed\xa0\x80z\"");
    case 3: return Pick(rng, names);
    case 4: return value + value;
    default: return ByteMutatedString(value, splices);
  }
}

inline Json OtherType(Rng& rng, const std::vector<Json*>& nodes) {
  switch (base::UniformInt(rng, 7)) {
    case 0: return nullptr;
    case 1: return base::Bernoulli(rng, 0.5);
    case 2: return ExtremeNumber(rng);
    case 3: return "";
    case 4: return Json::array();
    case 5: return Json::object();
    default: return *nodes[base::UniformInt(rng, static_cast<std::uint32_t>(nodes.size()))];
  }
}

inline void MutateObject(Rng& rng, Json* object, const Json& root, const std::vector<Json*>& nodes, Splices* splices) {
  std::vector<std::string> keys;
  for (auto it = object->begin(); it != object->end(); ++it) keys.push_back(it.key());
  const std::uint32_t what = keys.empty() ? 2 : base::UniformInt(rng, 3);
  if (what == 0) {
    object->erase(Pick(rng, keys));
  } else if (what == 1) {  // the same key twice in the text, the second value possibly another
    const std::string& key = Pick(rng, keys);
    Json second = base::Bernoulli(rng, 0.5) ? (*object)[key] : OtherType(rng, nodes);
    (*object)[splices->Placeholder(Json(key).dump())] = std::move(second);
  } else {  // a key used elsewhere in the document, with any value of it
    std::vector<std::string> known;
    CollectKeys(root, &known);
    known.push_back("kgp");
    (*object)[Pick(rng, known)] = OtherType(rng, nodes);
  }
}

inline void MutateArray(Rng& rng, Json* array) {
  const std::size_t n = array->size();
  const std::uint32_t what = n == 0 ? 1 : base::UniformInt(rng, 6);
  if (what == 0) {
    Json kept = Json::array();
    for (std::size_t i = 0, keep = base::UniformInt(rng, static_cast<std::uint32_t>(n)); i < keep; ++i)
      kept.push_back((*array)[i]);
    *array = std::move(kept);
  } else if (what == 1) {  // extended: copies of its elements (a lot of them at times), or nulls
    const std::uint32_t more = base::Bernoulli(rng, 0.2) ? 1 + base::UniformInt(rng, 256) : 1 + base::UniformInt(rng, 4);
    for (std::uint32_t i = 0; i < more; ++i) {
      Json copy = n == 0 ? Json() : (*array)[base::UniformInt(rng, static_cast<std::uint32_t>(n))];
      array->push_back(std::move(copy));
    }
  } else if (what == 2) {
    *array = Json::array();
  } else if (what == 3) {
    const std::size_t i = base::UniformInt(rng, static_cast<std::uint32_t>(n));
    Json copy = (*array)[i];
    array->insert(array->begin() + static_cast<std::ptrdiff_t>(i), std::move(copy));
  } else if (what == 4) {
    array->erase(base::UniformInt(rng, static_cast<std::uint32_t>(n)));
  } else {
    std::swap((*array)[base::UniformInt(rng, static_cast<std::uint32_t>(n))],
              (*array)[base::UniformInt(rng, static_cast<std::uint32_t>(n))]);
  }
}

/// One change somewhere in `root`.
inline void MutateOnce(Rng& rng, Json* root, Splices* splices) {
  std::vector<Json*> nodes;
  Collect(*root, &nodes);
  Json* node = Pick(rng, nodes);
  if (base::Bernoulli(rng, 0.2)) {
    *node = OtherType(rng, nodes);
  } else if (node->is_object()) {
    MutateObject(rng, node, *root, nodes, splices);
  } else if (node->is_array()) {
    MutateArray(rng, node);
  } else if (node->is_number()) {
    *node = MutatedNumber(rng, *node, splices);
  } else if (node->is_string()) {
    *node = MutatedString(rng, node->get<std::string>(), splices);
  } else {
    *node = OtherType(rng, nodes);
  }
}

/// The mutated text of a parsed document, or "" when it does not fit in `maxSize` bytes.
inline std::string Mutate(Rng& rng, Json root, std::size_t maxSize) {
  Splices splices;
  for (std::uint32_t i = 0, n = 1 + base::UniformInt(rng, 3); i < n; ++i) MutateOnce(rng, &root, &splices);
  const int indent = base::Bernoulli(rng, 0.7) ? -1 : 2;
  std::string text = splices.Apply(root.dump(indent, ' ', false, Json::error_handler_t::replace));
  return text.size() <= maxSize ? text : std::string();
}

}  // namespace kgp::fuzz::json_mutator

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed) {
  namespace m = kgp::fuzz::json_mutator;
  kgp::base::Rng rng(seed);
  kgp::base::Json root;
  kgp::base::Diagnostics ignored;
  if (kgp::base::UniformInt(rng, 4) == 0 ||
      !kgp::base::ParseJson({reinterpret_cast<const char*>(data), size}, &root, &ignored))
    return LLVMFuzzerMutate(data, size, maxSize);
  std::string text = m::Mutate(rng, std::move(root), maxSize);
  if (text.empty()) return LLVMFuzzerMutate(data, size, maxSize);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

#endif
