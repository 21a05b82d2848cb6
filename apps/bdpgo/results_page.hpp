// docs/results.md as `bdpgo bench paper` writes it: the machine, then each stage's tables (our
// numbers beside the paper's) under a fixed account of its protocol, then the plots.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <bdpgo/core/status.hpp>

#include "paper_stages.hpp"

namespace bdpgo::cli {

struct FinishedStage {
  PaperStage stage;
  StageRecord record;
};

struct ResultsPage {
  std::string command;  // the bench paper command line
  std::vector<FinishedStage> stages;
  std::vector<std::string> skipped;  // stage names without their dataset
};

// Writes out_dir/results.md.
Status WriteResultsPage(const ResultsPage& page, const std::filesystem::path& out_dir);

}  // namespace bdpgo::cli
