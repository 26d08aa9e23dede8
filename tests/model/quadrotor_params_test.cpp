#include "afmpc/model/quadrotor_params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

namespace afmpc {
namespace {

/// The ParameterError validate() throws for `params` (fails the test when it does not throw).
ParameterError error_of(const QuadrotorParams& params) {
  try {
    params.validate();
  } catch (const ParameterError& e) {
    return e;
  }
  ADD_FAILURE() << "validate() did not throw";
  return ParameterError("", "", "");
}

TEST(QuadrotorParams, PaperTableIsValidAndIsTheDefault) {
  EXPECT_NO_THROW(QuadrotorParams::paper().validate());
  const QuadrotorParams p = QuadrotorParams::paper();
  EXPECT_EQ(p.mass_kg, 1.545);
  EXPECT_EQ(p.arm_length_m, 0.255);
  EXPECT_EQ(p.thrust_coefficient, 5.84e-6);
  EXPECT_EQ(p.drag_coefficient, 1.168e-7);
  EXPECT_EQ(p.inertia_xx, 0.029);
  EXPECT_EQ(p.inertia_yy, 0.029);
  EXPECT_EQ(p.inertia_zz, 0.055);
  EXPECT_EQ(p.omega_min, 805.0);
  EXPECT_EQ(p.omega_max, 1100.0);
}

struct PositiveField {
  const char* name;
  double QuadrotorParams::*member;
};

constexpr PositiveField kPositiveFields[] = {
    {"mass_kg", &QuadrotorParams::mass_kg},
    {"arm_length_m", &QuadrotorParams::arm_length_m},
    {"thrust_coefficient", &QuadrotorParams::thrust_coefficient},
    {"drag_coefficient", &QuadrotorParams::drag_coefficient},
    {"inertia_xx", &QuadrotorParams::inertia_xx},
    {"inertia_yy", &QuadrotorParams::inertia_yy},
    {"inertia_zz", &QuadrotorParams::inertia_zz},
    {"gravity", &QuadrotorParams::gravity},
    {"omega_min", &QuadrotorParams::omega_min},
};

TEST(QuadrotorParams, EachNonPositiveOrNonFiniteFieldIsNamedWithItsRange) {
  const struct {
    double value;
    const char* printed;
  } bad_values[] = {{0.0, "0"},
                    {-1.5, "-1.5"},
                    {std::numeric_limits<double>::quiet_NaN(), "nan"},
                    {std::numeric_limits<double>::infinity(), "inf"}};
  for (const PositiveField& field : kPositiveFields) {
    for (const auto& bad : bad_values) {
      QuadrotorParams p;
      p.*field.member = bad.value;
      const ParameterError e = error_of(p);
      EXPECT_EQ(e.field(), field.name);
      EXPECT_EQ(e.allowed(), "> 0 and finite");
      EXPECT_EQ(std::string(e.what()),
                std::string(field.name) + ": got " + bad.printed + " (allowed: > 0 and finite)");
    }
  }
}

TEST(QuadrotorParams, OmegaMaxMustExceedOmegaMin) {
  QuadrotorParams p;
  p.omega_max = 805.0;
  ParameterError e = error_of(p);
  EXPECT_EQ(e.field(), "omega_max");
  EXPECT_EQ(std::string(e.what()), "omega_max: got 805 (allowed: > omega_min (805) and finite)");

  p.omega_max = std::numeric_limits<double>::infinity();
  e = error_of(p);
  EXPECT_EQ(std::string(e.what()), "omega_max: got inf (allowed: > omega_min (805) and finite)");

  p.omega_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(p).field(), "omega_max");
}

TEST(QuadrotorParams, InertiasOutsideTheRigidBodyTriangleAreAccepted) {
  // docs/experiments.md's E4 corner (Jxx x1.1, Jyy x0.9, Jzz x1.1) has Jzz > Jxx + Jyy: no rigid body has
  // these inertias, yet the experiment is defined with them and the equations are well posed, so
  // validation must not reject it (docs/paper-notes.md, "E4 corner").
  QuadrotorParams p;
  p.inertia_xx = 1.1 * 0.029;
  p.inertia_yy = 0.9 * 0.029;
  p.inertia_zz = 1.1 * 0.055;
  ASSERT_GT(p.inertia_zz, p.inertia_xx + p.inertia_yy);
  EXPECT_NO_THROW(p.validate());
}

TEST(QuadrotorParams, NestedErrorPrefixesTheFieldPath) {
  QuadrotorParams p;
  p.mass_kg = 0.0;
  const ParameterError e = error_of(p).nested_in("true_params");
  EXPECT_EQ(e.field(), "true_params.mass_kg");
  EXPECT_EQ(std::string(e.what()), "true_params.mass_kg: got 0 (allowed: > 0 and finite)");
}

}  // namespace
}  // namespace afmpc
