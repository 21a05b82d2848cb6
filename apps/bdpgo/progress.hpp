// Progress of a long benchmark on stderr: a bar redrawn in place on a terminal, one line per step
// otherwise (CI logs).
#pragma once

#include <cstddef>
#include <string>

namespace bdpgo::cli {

class Progress {
 public:
  explicit Progress(std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Announces the step about to run.
  void Step(const std::string& label);

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  bool terminal_;
};

}  // namespace bdpgo::cli
