// A minimal PNG writer for kgp-gui's --screenshot: 8-bit RGBA, zlib "stored" blocks (no
// compression library needed; screenshots are for tests and reports, not for size).
#ifndef KGP_NATIVE_GUI_PNG_H
#define KGP_NATIVE_GUI_PNG_H

#include <cstdint>
#include <string>
#include <vector>

namespace kgp::shell {

/// Encodes `rgba` (width × height × 4 bytes, top row first) as a PNG file's bytes.
std::string EncodePng(const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace kgp::shell

#endif
