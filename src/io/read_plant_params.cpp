// The `nominal` and `plant` parameter maps: what the controllers believe and the "true" plant,
// which copies the nominal values it does not set.
#include "block_readers.hpp"

namespace afmpc::io::detail {
namespace {

void read_params(const Field& f, QuadrotorParams& p) {
  if (!f.defined()) return;
  f.expect_map({"mass_kg", "arm_length_m", "thrust_coefficient", "drag_coefficient", "inertia_xx",
                "inertia_yy", "inertia_zz", "omega_min", "omega_max", "gravity"});
  f.read_number("mass_kg", p.mass_kg);
  f.read_number("arm_length_m", p.arm_length_m);
  f.read_number("thrust_coefficient", p.thrust_coefficient);
  f.read_number("drag_coefficient", p.drag_coefficient);
  f.read_number("inertia_xx", p.inertia_xx);
  f.read_number("inertia_yy", p.inertia_yy);
  f.read_number("inertia_zz", p.inertia_zz);
  f.read_number("omega_min", p.omega_min);
  f.read_number("omega_max", p.omega_max);
  f.read_number("gravity", p.gravity);
}

}  // namespace

void read_plant_params(const Field& root, ScenarioDraft& draft) {
  Scenario& s = draft.scenario;
  read_params(root.child("nominal"), s.nominal);
  s.plant = s.nominal;  // the true plant defaults to the nominal parameters
  read_params(root.child("plant"), s.plant);
}

}  // namespace afmpc::io::detail
