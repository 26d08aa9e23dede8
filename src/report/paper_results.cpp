#include "afmpc/report/paper_results.hpp"

namespace afmpc {

std::optional<PaperRmseRow> paper_rmse(std::string_view experiment, std::string_view controller) {
  const std::array<PaperRmseRow, 4>* table = experiment == "E2"   ? &kPaperE2
                                             : experiment == "E3" ? &kPaperE3
                                             : experiment == "E4" ? &kPaperE4
                                                                  : nullptr;
  if (table == nullptr) return std::nullopt;
  for (const PaperRmseRow& row : *table) {
    if (row.controller == controller) return row;
  }
  return std::nullopt;
}

}  // namespace afmpc
