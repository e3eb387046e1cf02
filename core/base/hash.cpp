#include "core/base/hash.h"

#include <cstring>

#include "core/base/rng.h"

namespace kgp::base {

std::uint64_t HashString(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void Hasher::Add(std::uint64_t v) { state_ = Mix64(state_ ^ v) + 0x9e3779b97f4a7c15ULL; }

void Hasher::Add(double v) {
  if (v == 0.0) v = 0.0;  // +0 and -0 compare equal; hash them alike
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  Add(bits);
}

void Hasher::Add(std::string_view text) {
  Add(static_cast<std::uint64_t>(text.size()));
  Add(HashString(text));
}

std::uint64_t Hasher::Digest() const { return Mix64(state_); }

std::string Hasher::HexDigest() const { return ToHex64(Digest()); }

}  // namespace kgp::base
