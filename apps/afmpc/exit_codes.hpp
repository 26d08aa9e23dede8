#pragma once
// Exit codes of the afmpc CLI.
namespace afmpc::cli {
inline constexpr int kOk = 0;
inline constexpr int kInternalError = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kNotCertified = 3;
inline constexpr int kCertifiedVacuous = 4;  // certify: every claim holds, but an ultimate bound is >= pi/2
// 128 + signal (130 SIGINT, 143 SIGTERM): interrupted; no partial result file is left (main.cpp).
}  // namespace afmpc::cli
