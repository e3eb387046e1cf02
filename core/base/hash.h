// Stable 64-bit hashing (identical on every platform, unlike std::hash), used for golden
// determinism tests, stream keys and content fingerprints.
#ifndef KGP_BASE_HASH_H
#define KGP_BASE_HASH_H

#include <cstdint>
#include <string>
#include <string_view>

namespace kgp::base {

/// FNV-1a 64 of the bytes of `text`.
std::uint64_t HashString(std::string_view text);

/// Incremental hasher over typed values; doubles are hashed by their bit patterns, so two
/// results hash equal exactly when they are bit-identical.
class Hasher {
 public:
  void Add(std::uint64_t v);
  void Add(std::int64_t v) { Add(static_cast<std::uint64_t>(v)); }
  void Add(std::int32_t v) { Add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void Add(double v);
  void Add(std::string_view text);
  std::uint64_t Digest() const;
  /// Digest() as 16 hex digits.
  std::string HexDigest() const;

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace kgp::base

#endif
