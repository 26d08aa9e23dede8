#pragma once
/// Reader and writer of the `qpset v1` QP dump format (docs/qp-format.md).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/qp/problem.hpp"

namespace afmpc::io {

/// A malformed or unreadable QP file. what() is "<source>: record <k>: <reason>" (k 1-based)
/// for a bad record, or "<source>: <reason>" for a file that cannot be opened.
class QpFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parse every record of a qpset file. Throws QpFormatError naming the file and record for:
/// a token other than `qp` where a record starts, a non-integer n or m, n < 1, m < 0, a wrong
/// count of numbers, a non-number token, NaN, lb > ub or lA > uA.
std::vector<qp::Problem> read_qp_file(const std::filesystem::path& path);
/// Same as read_qp_file on a stream; `source` names it in error messages.
std::vector<qp::Problem> read_qp_stream(std::istream& in, std::string_view source);
/// Same as read_qp_file on in-memory text.
std::vector<qp::Problem> read_qp_string(std::string_view text, std::string_view source = "<string>");

/// Write one record (`qp n m` then H, f, A, lA, uA, lb, ub, one block per line, %.17g,
/// inf/-inf). Blocks of zero numbers (A, lA, uA when m = 0) are omitted.
void write_qp_record(std::ostream& out, const qp::Problem& problem);
/// Write `# qpset v1: <description>` and all records. Throws std::runtime_error on I/O failure.
void write_qp_file(const std::filesystem::path& path, const std::vector<qp::Problem>& problems,
                   std::string_view description);

/// Incremental writer for a closed-loop run: opens (truncates) the file, writes the header,
/// then appends one record per write() and flushes it, so a crashed run keeps its QPs.
class QpDumpWriter {
 public:
  /// Throws std::runtime_error if the file cannot be opened.
  QpDumpWriter(const std::filesystem::path& path, std::string_view description);
  /// Append a record. Throws std::runtime_error on I/O failure.
  void write(const qp::Problem& problem);
  [[nodiscard]] std::size_t records_written() const noexcept { return records_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t records_ = 0;
};

}  // namespace afmpc::io
