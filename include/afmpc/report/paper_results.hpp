#pragma once
/// The figures the paper reports (§5), for the report's side-by-side tables.
#include <array>
#include <optional>
#include <string_view>

namespace afmpc {

/// RMSE [rad] of (phi, theta, psi) for one controller in one of the paper's tables.
struct PaperRmseRow {
  std::string_view controller;  ///< our controller type name: pid, mpc, afmpc, do-afmpc
  std::array<double, 3> rmse;
};

/// Paper §5.2 (E2), §5.3 (E3), §5.4 (E4): RMSE tables.
inline constexpr std::array<PaperRmseRow, 4> kPaperE2 = {{{"pid", {0.0599, 0.0657, 0.0775}},
                                                          {"mpc", {0.0465, 0.0413, 0.0463}},
                                                          {"afmpc", {0.0322, 0.0375, 0.0391}},
                                                          {"do-afmpc", {0.0251, 0.0242, 0.0332}}}};
inline constexpr std::array<PaperRmseRow, 4> kPaperE3 = {{{"pid", {0.0821, 0.0889, 0.0952}},
                                                          {"mpc", {0.0613, 0.0582, 0.0641}},
                                                          {"afmpc", {0.0445, 0.0476, 0.0503}},
                                                          {"do-afmpc", {0.0286, 0.0267, 0.0314}}}};
inline constexpr std::array<PaperRmseRow, 4> kPaperE4 = {{{"pid", {0.0723, 0.0795, 0.0881}},
                                                          {"mpc", {0.0521, 0.0494, 0.0550}},
                                                          {"afmpc", {0.0388, 0.0412, 0.0437}},
                                                          {"do-afmpc", {0.0263, 0.0259, 0.0287}}}};

/// Paper §5.1 (E1): roll settling time [s] for a fixed Np.
struct PaperSettlingRow {
  int horizon;
  double settling_time_s;
};
inline constexpr std::array<PaperSettlingRow, 3> kPaperE1 = {{{6, 5.0}, {10, 3.0}, {20, 2.0}}};

/// Paper §5.3 (E3): DO-AFMPC's roll RMSE is 36 % below AFMPC's and 54 % below MPC's.
inline constexpr double kPaperE3RollBelowAfmpc = 0.36;
inline constexpr double kPaperE3RollBelowMpc = 0.54;

/// The paper's RMSE row of `controller` in the table of experiment `experiment` ("E2".."E4");
/// nullopt for another experiment or a label that is not one of the paper's comparators.
std::optional<PaperRmseRow> paper_rmse(std::string_view experiment, std::string_view controller);

}  // namespace afmpc
