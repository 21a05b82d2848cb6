#include "progress.hpp"

#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

namespace bdpgo::cli {

Progress::Progress(std::size_t total) : total_(total), terminal_(isatty(fileno(stderr)) != 0) {}

Progress::~Progress() {
  if (terminal_) fmt::print(stderr, "\n");
}

void Progress::Step(const std::string& label) {
  ++done_;
  if (!terminal_) {
    fmt::print(stderr, "[{}/{}] {}\n", done_, total_, label);
    return;
  }
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total_ == 0 ? kWidth : kWidth * (done_ - 1) / total_;
  fmt::print(stderr,
             "\r[{}{}] {}/{} {:<40}",
             std::string(filled, '#'),
             std::string(kWidth - filled, '.'),
             done_,
             total_,
             label);
  std::fflush(stderr);
}

}  // namespace bdpgo::cli
