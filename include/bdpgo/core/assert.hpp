// Assertions for programmer errors (broken invariants, misuse of an API). Bad input from files,
// options or other robots never goes through these: it comes back as a Status.
#pragma once

#include <string_view>

#ifndef BDPGO_ASSERTION_LEVEL
#define BDPGO_ASSERTION_LEVEL 1
#endif

namespace bdpgo::detail {
[[noreturn]] void AssertionFailed(const char* expression,
                                  const char* file,
                                  int line,
                                  std::string_view message);
}  // namespace bdpgo::detail

// Cheap checks, on in every build unless BDPGO_ASSERTION_LEVEL is 0.
#if BDPGO_ASSERTION_LEVEL >= 1
#define BDPGO_ASSERT(cond, msg)                                                      \
  do {                                                                               \
    if (!(cond)) ::bdpgo::detail::AssertionFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (false)
#else
#define BDPGO_ASSERT(cond, msg) \
  do {                          \
  } while (false && (cond))
#endif

// Expensive checks (a recomputation from scratch), on in the debug and asan presets.
#if BDPGO_ASSERTION_LEVEL >= 2
#define BDPGO_HEAVY_ASSERT(cond, msg) BDPGO_ASSERT(cond, msg)
#else
#define BDPGO_HEAVY_ASSERT(cond, msg) \
  do {                                \
  } while (false && (cond))
#endif
