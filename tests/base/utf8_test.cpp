#include <catch2/catch.hpp>

#include <string>

#include "core/base/utf8.h"

using namespace kgp::base;

TEST_CASE("FindNonUtf8 finds the first byte that is not well-formed UTF-8", "[base][utf8]") {
  constexpr std::size_t kNone = std::string::npos;
  CHECK(FindNonUtf8("") == kNone);
  CHECK(FindNonUtf8("plain ASCII\n\t") == kNone);
  CHECK(FindNonUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF") == kNone);  // é € 😀 U+10FFFF
  CHECK(FindNonUtf8("caf\xE9") == 3);                 // Latin-1
  CHECK(FindNonUtf8("ab\xFF") == 2);
  CHECK(FindNonUtf8("\x80") == 0);                    // a continuation on its own
  CHECK(FindNonUtf8("x\xC0\x80") == 1);               // overlong NUL
  CHECK(FindNonUtf8("\xE0\x80\xAF") == 0);            // overlong '/'
  CHECK(FindNonUtf8("\xED\xA0\x80") == 0);            // a surrogate
  CHECK(FindNonUtf8("\xF4\x90\x80\x80") == 0);        // past U+10FFFF
  CHECK(FindNonUtf8("ok \xE2\x82") == 3);             // cut off
  CHECK(FindNonUtf8("\xC3\xA9\xC3") == 2);
}

TEST_CASE("EscapeNonUtf8 writes bad bytes as \\xHH and keeps UTF-8 as it is", "[base][utf8]") {
  CHECK(EscapeNonUtf8("caf\xC3\xA9") == "caf\xC3\xA9");
  CHECK(EscapeNonUtf8("caf\xE9/run") == "caf\\xE9/run");
  CHECK(EscapeNonUtf8("\xE2\x82 \xFF") == "\\xE2\\x82 \\xFF");
  CHECK(NonUtf8Byte(0xE9) == "a byte that is not UTF-8 (0xE9)");
}
