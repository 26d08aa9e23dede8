// qpset v1 reader/writer: exact error messages and bitwise round trip.
#include "afmpc/io/qp_format.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "random_qp.hpp"

namespace afmpc::io {
namespace {

// A valid 1-variable, 1-row record: H = 2, f = -1, A = 1, lA = -1, uA = 1, lb = -inf, ub = 3.
constexpr const char* kGood = "qp 1 1\n2\n-1\n1\n-1\n1\n-inf\n3\n";

std::string error_of(const std::string& text) {
  try {
    read_qp_string(text, "t.qps");
  } catch (const QpFormatError& e) {
    return e.what();
  }
  return "no error";
}

TEST(QpFormatReader, ReadsAValidRecordWithCommentsAndInfinities) {
  const auto problems = read_qp_string(std::string("# qpset v1: test\n") + kGood + "# trailing\n" +
                                       "qp 2 0 # two variables\n 1 0 0 1  0 0  -1 -1 1e20 inf\n");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].hessian(0, 0), 2.0);
  EXPECT_EQ(problems[0].constraint_upper[0], 1.0);
  EXPECT_TRUE(std::isinf(problems[0].variable_lower[0]) && problems[0].variable_lower[0] < 0);
  EXPECT_EQ(problems[1].num_constraints(), 0);
  EXPECT_EQ(problems[1].variable_upper[0], 1e20);
}

TEST(QpFormatReader, ReadsRowMajorMatrices) {
  const auto p = read_qp_string("qp 2 1\n1 2 2 5\n0 0\n3 4\n0\n1\n-1 -1\n1 1\n")[0];
  EXPECT_EQ(p.hessian(0, 1), 2.0);
  EXPECT_EQ(p.hessian(1, 1), 5.0);
  EXPECT_EQ(p.constraint_matrix(0, 0), 3.0);
  EXPECT_EQ(p.constraint_matrix(0, 1), 4.0);
}

TEST(QpFormatReader, RejectsMalformedRecordsWithIndexAndReason) {
  const std::string good = kGood;
  EXPECT_EQ(error_of(good + "qp 1 1\n2\n-1\n1\n-1\n1\n-inf\n"),
            "t.qps: record 2: wrong count of numbers: expected 7, found 6");
  EXPECT_EQ(error_of(good + good + "qp 1 0 1 2 3 4 5\n"),
            "t.qps: record 3: wrong count of numbers: expected 4, found 5");
  EXPECT_EQ(error_of("qp 0 0\n"), "t.qps: record 1: n = 0 must be >= 1");
  EXPECT_EQ(error_of("qp 1 -1\n1 1 0 0\n"), "t.qps: record 1: m = -1 must be >= 0");
  EXPECT_EQ(error_of(good + "qp 1 1\n2\nx1\n1\n-1\n1\n-inf\n3\n"),
            "t.qps: record 2: non-number token 'x1' in f");
  EXPECT_EQ(error_of("qp 1 1\n2\n-1\n1e\n-1\n1\n-inf\n3\n"), "t.qps: record 1: non-number token '1e' in A");
  EXPECT_EQ(error_of("qp 1 1\nnan\n-1\n1\n-1\n1\n-inf\n3\n"), "t.qps: record 1: NaN in H");
  EXPECT_EQ(error_of("qp 1 1\n2\n-1\n1\n-1\n1\n-inf\nNAN\n"), "t.qps: record 1: NaN in ub");
  EXPECT_EQ(error_of("qp 1 1\n2\n-1\n1\n-1\n1\n4\n3\n"), "t.qps: record 1: lb > ub for variable 1");
  EXPECT_EQ(error_of(good + "qp 1 2\n2\n-1\n1 1\n-1 2\n1 1\n-inf\n3\n"),
            "t.qps: record 2: lA > uA for constraint 2");
  EXPECT_EQ(error_of("qpx 1 1\n"), "t.qps: record 1: expected 'qp' but found 'qpx'");
  EXPECT_EQ(error_of("qp 1.5 0\n1 1 0 0\n"), "t.qps: record 1: n is not an integer: '1.5'");
  EXPECT_EQ(error_of("qp 1\n"), "t.qps: record 1: missing n or m after 'qp'");
}

TEST(QpFormatReader, MissingFileNamesTheFile) {
  try {
    read_qp_file("/nonexistent/dir/x.qps");
    FAIL() << "expected QpFormatError";
  } catch (const QpFormatError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/x.qps: cannot open file");
  }
}

bool bitwise_equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  // An empty matrix has data() == nullptr, which memcmp must not receive even for 0 bytes.
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

TEST(QpFormatWriter, RoundTripIsBitwiseExactOnRandomDataWithInfinities) {
  // GIVEN random problems with values over many magnitudes, -0, denormals and +-inf bounds
  std::vector<qp::Problem> problems;
  for (int trial = 0; trial < 200; ++trial) {
    test::Rng rng(test::trial_seed(77, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(1, 12);
    const int m = rng.integer(0, 3 * n);
    auto qp = test::random_qp(rng, n, m).problem;
    const auto wild = [&](double& v) {
      const double r = rng.uniform();
      if (r < 0.1) {
        v = std::ldexp(rng.uniform(-1.0, 1.0), rng.integer(-1070, 1020));
      } else if (r < 0.12) {
        v = -0.0;
      }
    };
    for (int i = 0; i < qp.hessian.size(); ++i) wild(qp.hessian.data()[i]);
    for (int i = 0; i < qp.constraint_matrix.size(); ++i) wild(qp.constraint_matrix.data()[i]);
    for (int i = 0; i < n; ++i) wild(qp.gradient[i]);
    problems.push_back(qp);
  }
  const auto path = std::filesystem::temp_directory_path() / "afmpc_qp_roundtrip_test.qps";
  write_qp_file(path, problems, "round trip test");
  const auto back = read_qp_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), problems.size());
  for (std::size_t k = 0; k < problems.size(); ++k) {
    EXPECT_TRUE(bitwise_equal(back[k].hessian, problems[k].hessian)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].gradient, problems[k].gradient)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].constraint_matrix, problems[k].constraint_matrix)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].constraint_lower, problems[k].constraint_lower)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].constraint_upper, problems[k].constraint_upper)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].variable_lower, problems[k].variable_lower)) << k;
    EXPECT_TRUE(bitwise_equal(back[k].variable_upper, problems[k].variable_upper)) << k;
  }
}

TEST(QpFormatWriter, DumpWriterAppendsRecordsReadableAfterEachWrite) {
  const auto path = std::filesystem::temp_directory_path() / "afmpc_qp_dump_writer_test.qps";
  {
    QpDumpWriter writer(path, "closed loop");
    const auto p = read_qp_string(kGood)[0];
    writer.write(p);
    EXPECT_EQ(read_qp_file(path).size(), 1u);  // flushed: readable while the run goes on
    writer.write(p);
    EXPECT_EQ(writer.records_written(), 2u);
  }
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "# qpset v1: closed loop");
  EXPECT_EQ(read_qp_file(path).size(), 2u);
  std::filesystem::remove(path);
}

TEST(QpFormatWriter, RecordLayoutIsOneBlockPerLine) {
  std::ostringstream out;
  write_qp_record(out, read_qp_string(kGood)[0]);
  EXPECT_EQ(out.str(), "qp 1 1\n2\n-1\n1\n-1\n1\n-inf\n3\n");
}

}  // namespace
}  // namespace afmpc::io
