#include "core/base/assert.h"

#include <cstdio>
#include <cstdlib>

namespace kgp::base {
namespace {

void DefaultHandler(const char* expression, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expression);
  std::abort();
}

AssertHandler g_handler = DefaultHandler;

}  // namespace

AssertHandler SetAssertHandler(AssertHandler handler) {
  AssertHandler previous = g_handler;
  g_handler = handler ? handler : DefaultHandler;
  return previous;
}

void AssertFailed(const char* expression, const char* file, int line) {
  g_handler(expression, file, line);
}

}  // namespace kgp::base
