// KGP_ASSERT: checks for programmer errors (never for bad user input, which returns a
// Diagnostic). On unless NDEBUG is defined without KGP_ENABLE_ASSERTS; the handler can be
// replaced, e.g. by tests that want to observe a failure.
#ifndef KGP_BASE_ASSERT_H
#define KGP_BASE_ASSERT_H

namespace kgp::base {

using AssertHandler = void (*)(const char* expression, const char* file, int line);

/// Installs a handler called on a failed KGP_ASSERT; returns the previous one. The default
/// prints the failure to stderr and aborts.
AssertHandler SetAssertHandler(AssertHandler handler);
/// Called by KGP_ASSERT on failure.
void AssertFailed(const char* expression, const char* file, int line);

}  // namespace kgp::base

#if !defined(NDEBUG) || defined(KGP_ENABLE_ASSERTS)
#define KGP_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::kgp::base::AssertFailed(#cond, __FILE__, __LINE__))
#else
#define KGP_ASSERT(cond) static_cast<void>(0)
#endif

#endif
