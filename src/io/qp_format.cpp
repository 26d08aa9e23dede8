#include "afmpc/io/qp_format.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <iterator>
#include <ostream>

namespace afmpc::io {

namespace {

/// Whitespace-separated tokens with `#` comments removed.
std::vector<std::string_view> tokenize(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  const std::size_t size = text.size();
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  };
  while (i < size) {
    const char c = text[i];
    if (c == '#') {
      while (i < size && text[i] != '\n') ++i;
    } else if (is_space(c)) {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < size && !is_space(text[i]) && text[i] != '#') ++i;
      tokens.push_back(text.substr(start, i - start));
    }
  }
  return tokens;
}

[[noreturn]] void fail(std::string_view source, std::size_t record, const std::string& reason) {
  throw QpFormatError(std::string(source) + ": record " + std::to_string(record) + ": " + reason);
}

bool parse_int(std::string_view token, long& value) {
  const std::string s(token);
  char* end = nullptr;
  errno = 0;
  value = std::strtol(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size() && !s.empty();
}

bool parse_double(std::string_view token, double& value) {
  const std::string s(token);
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

void write_block(std::ostream& out, const double* data, std::ptrdiff_t count) {
  if (count == 0) return;
  char buffer[40];
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double v = data[i];
    if (std::isinf(v)) {
      out << (v > 0 ? "inf" : "-inf");
    } else {
      std::snprintf(buffer, sizeof buffer, "%.17g", v);
      out << buffer;
    }
    out << (i + 1 < count ? ' ' : '\n');
  }
}

}  // namespace

std::vector<qp::Problem> read_qp_string(std::string_view text, std::string_view source) {
  const std::vector<std::string_view> tokens = tokenize(text);
  std::vector<qp::Problem> problems;
  std::size_t i = 0;
  std::size_t record = 0;
  while (i < tokens.size()) {
    ++record;
    if (tokens[i] != "qp") fail(source, record, "expected 'qp' but found '" + std::string(tokens[i]) + "'");
    ++i;
    // The record's tokens run up to the next `qp` or the end of the input.
    std::size_t end = i;
    while (end < tokens.size() && tokens[end] != "qp") ++end;
    if (end - i < 2) fail(source, record, "missing n or m after 'qp'");
    long n = 0;
    long m = 0;
    if (!parse_int(tokens[i], n))
      fail(source, record, "n is not an integer: '" + std::string(tokens[i]) + "'");
    if (!parse_int(tokens[i + 1], m)) {
      fail(source, record, "m is not an integer: '" + std::string(tokens[i + 1]) + "'");
    }
    if (n < 1) fail(source, record, "n = " + std::to_string(n) + " must be >= 1");
    if (m < 0) fail(source, record, "m = " + std::to_string(m) + " must be >= 0");
    i += 2;
    const std::size_t found = end - i;
    // A record holds at least n^2 >= n and 2 m numbers, so n, m > found cannot match; checking
    // first keeps n * n below overflow (n = 3037000500 made it signed-overflow UB).
    if (static_cast<std::size_t>(n) > found || static_cast<std::size_t>(m) > found) {
      fail(source, record,
           "wrong count of numbers: n = " + std::to_string(n) + ", m = " + std::to_string(m) +
               " need more than the " + std::to_string(found) + " found");
    }
    const std::size_t expected = static_cast<std::size_t>(n * n + n + m * n + 2 * m + 2 * n);
    if (found != expected) {
      fail(source, record,
           "wrong count of numbers: expected " + std::to_string(expected) + ", found " +
               std::to_string(found));
    }
    qp::Problem p = qp::Problem::sized(static_cast<int>(n), static_cast<int>(m));
    const auto read_block = [&](const char* name, double* out, long count, bool row_major_rows, long cols) {
      for (long k = 0; k < count; ++k) {
        double v = 0.0;
        if (!parse_double(tokens[i], v)) {
          fail(source, record, std::string("non-number token '") + std::string(tokens[i]) + "' in " + name);
        }
        if (std::isnan(v)) fail(source, record, std::string("NaN in ") + name);
        if (row_major_rows) {
          // Row-major text into a column-major matrix with `count / cols` rows.
          const long rows = count / cols;
          out[(k % cols) * rows + k / cols] = v;
        } else {
          out[k] = v;
        }
        ++i;
      }
    };
    read_block("H", p.hessian.data(), n * n, true, n);
    read_block("f", p.gradient.data(), n, false, 1);
    read_block("A", p.constraint_matrix.data(), m * n, true, n);
    read_block("lA", p.constraint_lower.data(), m, false, 1);
    read_block("uA", p.constraint_upper.data(), m, false, 1);
    read_block("lb", p.variable_lower.data(), n, false, 1);
    read_block("ub", p.variable_upper.data(), n, false, 1);
    for (long k = 0; k < n; ++k) {
      if (p.variable_lower[k] > p.variable_upper[k]) {
        fail(source, record, "lb > ub for variable " + std::to_string(k + 1));
      }
    }
    for (long k = 0; k < m; ++k) {
      if (p.constraint_lower[k] > p.constraint_upper[k]) {
        fail(source, record, "lA > uA for constraint " + std::to_string(k + 1));
      }
    }
    problems.push_back(std::move(p));
  }
  return problems;
}

std::vector<qp::Problem> read_qp_stream(std::istream& in, std::string_view source) {
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw QpFormatError(std::string(source) + ": read error");
  return read_qp_string(text, source);
}

std::vector<qp::Problem> read_qp_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw QpFormatError(path.string() + ": cannot open file");
  return read_qp_stream(in, path.string());
}

void write_qp_record(std::ostream& out, const qp::Problem& problem) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  out << "qp " << n << ' ' << m << '\n';
  // Row-major blocks: H and A are written through their transposes' column-major storage.
  const Eigen::MatrixXd ht = problem.hessian.transpose();
  write_block(out, ht.data(), ht.size());
  write_block(out, problem.gradient.data(), n);
  if (m > 0) {
    const Eigen::MatrixXd at = problem.constraint_matrix.transpose();
    write_block(out, at.data(), at.size());
    write_block(out, problem.constraint_lower.data(), m);
    write_block(out, problem.constraint_upper.data(), m);
  }
  write_block(out, problem.variable_lower.data(), n);
  write_block(out, problem.variable_upper.data(), n);
}

void write_qp_file(const std::filesystem::path& path, const std::vector<qp::Problem>& problems,
                   std::string_view description) {
  QpDumpWriter writer(path, description);
  for (const auto& p : problems) writer.write(p);
}

QpDumpWriter::QpDumpWriter(const std::filesystem::path& path, std::string_view description)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path.string() + ": cannot open file for writing");
  out_ << "# qpset v1: " << description << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(path.string() + ": write failed");
}

void QpDumpWriter::write(const qp::Problem& problem) {
  write_qp_record(out_, problem);
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": write failed");
  ++records_;
}

}  // namespace afmpc::io
