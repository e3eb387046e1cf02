// UTF-8 checks for text on its way into JSON files and messages. nlohmann's serialiser cannot
// write a string that is not UTF-8, so text is checked where it enters (fitness scripts,
// --set values; JSON files are checked by the parser) and escaped where it is only shown
// (paths in reports and summaries).
#ifndef KGP_BASE_UTF8_H
#define KGP_BASE_UTF8_H

#include <string>
#include <string_view>

namespace kgp::base {

/// Offset of the first byte of `text` that is not part of a well-formed UTF-8 sequence (an
/// overlong form, a surrogate, a code point past U+10FFFF and a cut-off sequence all count
/// as not UTF-8; the offset is then that of the sequence's first byte), or npos.
std::size_t FindNonUtf8(std::string_view text);

/// `text` with every byte that is not UTF-8 written as \xHH ("caf\xE9"); UTF-8 text is
/// returned unchanged.
std::string EscapeNonUtf8(std::string_view text);

/// How messages name such a byte: "a byte that is not UTF-8 (0xE9)".
std::string NonUtf8Byte(unsigned char byte);

}  // namespace kgp::base

#endif
