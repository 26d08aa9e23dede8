// The certificate's headline says what is certified and flags a vacuous ultimate bound; values
// judged against 1 print with enough digits to tell them from 1.
#include <gtest/gtest.h>

#include <string>

#include "afmpc/analysis/certificate.hpp"

namespace afmpc {
namespace {

/// A certificate whose claims all hold and whose one certified vertex has this ultimate bound.
StabilityCertificate with_bound(double bound, bool observer = false) {
  StabilityCertificate c;
  c.label = "test";
  c.has_observer = observer;
  c.disturbance_bound = 0.1732;
  c.disturbance_rate = 6.92e-3;
  c.claims.push_back({"a claim", true, ""});
  VertexCertificate v;
  v.certified = true;
  v.ultimate_bound = bound;
  c.nominal.vertices.push_back(v);
  return c;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CertificateHeadline, SaysWhatIsCertifiedAndFlagsAVacuousBound) {
  const std::string vacuous = certificate_headline(with_bound(78.18));
  EXPECT_TRUE(
      contains(vacuous, "CERTIFIED: input-to-state stable, ultimate bound ||x|| <= 78.18 (rad, rad/s)"))
      << vacuous;
  EXPECT_TRUE(contains(vacuous, "for ||d|| <= 0.1732 N m")) << vacuous;
  EXPECT_TRUE(contains(vacuous, "VACUOUS: larger than the attitude range pi/2 rad")) << vacuous;
  EXPECT_TRUE(with_bound(78.18).vacuous());

  const std::string useful = certificate_headline(with_bound(0.05, true));
  EXPECT_TRUE(contains(useful, "ultimate bound ||x|| <= 0.05 (rad, rad/s) for d_rate <= 0.00692 N m/sample"))
      << useful;
  EXPECT_FALSE(contains(useful, "VACUOUS"));

  EXPECT_TRUE(contains(certificate_headline(with_bound(0.0)), "CERTIFIED: asymptotically stable"));
  StabilityCertificate failing = with_bound(0.01);
  failing.claims.push_back({"another", false, ""});
  EXPECT_EQ(certificate_headline(failing).rfind("NOT CERTIFIED", 0), 0u);
  EXPECT_FALSE(failing.vacuous());  // a failed certificate is not "vacuous": it certifies nothing
}

TEST(CertificateHeadline, TheVacuousThresholdIsTheEulerSingularity) {
  EXPECT_DOUBLE_EQ(kVacuousBound, 1.5707963267948966);
  EXPECT_TRUE(with_bound(kVacuousBound).vacuous());
  EXPECT_FALSE(with_bound(std::nextafter(kVacuousBound, 0.0)).vacuous());
  // The largest bound over every loop counts, the true plant's too.
  StabilityCertificate c = with_bound(0.3);
  VertexCertificate v;
  v.certified = true;
  v.ultimate_bound = 7.92;
  c.true_plant.vertices.push_back(v);
  EXPECT_EQ(c.ultimate_bound(), 7.92);
  EXPECT_TRUE(c.vacuous());
}

TEST(FormatNearOne, ShowsTheDistanceToOne) {
  EXPECT_EQ(format_near_one(0.99999634), "0.99999634");
  EXPECT_EQ(format_near_one(0.9999963412027), "0.99999634");
  EXPECT_EQ(format_near_one(0.999912178488235), "0.9999122");
  EXPECT_EQ(format_near_one(0.9405), "0.9405");
  EXPECT_EQ(format_near_one(0.3251992998074621), "0.3252");
  EXPECT_EQ(format_near_one(1.0000012), "1.0000012");
  EXPECT_EQ(format_near_one(1.0), "1");
  EXPECT_NE(format_near_one(1.0 - 1e-15), "1");
  EXPECT_EQ(format_near_one(2.5), "2.5");
}

}  // namespace
}  // namespace afmpc
