#include <cstdio>
#include <cstdlib>

#include <bdpgo/core/assert.hpp>

namespace bdpgo::detail {

void AssertionFailed(const char* expression, const char* file, int line, std::string_view message) {
  std::fprintf(stderr,
               "bdpgo: assertion failed at %s:%d: %s (%.*s)\n",
               file,
               line,
               expression,
               static_cast<int>(message.size()),
               message.data());
  std::abort();
}

}  // namespace bdpgo::detail
