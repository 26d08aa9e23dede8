// The firmware test program (docs/embedded.md), run under QEMU's mps2-an386 (Cortex-M4F) by
// scripts/embedded-test.sh: builds DO-AFMPC (the paper's settings) and PX4's cascade, seals the
// heap, replays the recorded closed-loop runs of the host double build through them (measured
// states and references in, commands out), compares the commands within the float tolerance and
// exits 0 only when both match. Every step() runs between afmpc_count_begin() and
// afmpc_count_end(), whose entries scripts/count-instructions.py finds in QEMU's execution log.
#include "design.hpp"
#include "firmware.hpp"
#include "recordings.hpp"
#include "semihosting.hpp"

// Markers of the counted region: never inlined, never merged, nothing else in them.
extern "C" __attribute__((noinline, used)) void afmpc_count_begin() { asm volatile("" ::: "memory"); }
extern "C" __attribute__((noinline, used)) void afmpc_count_end() { asm volatile("nop" ::: "memory"); }

namespace {

using afmpc::firmware::write;
using afmpc::firmware::write_int;
using afmpc::firmware::write_sci;

bool check(const char* name, afmpc::Controller& controller, const afmpc::embedded::Recording& recording) {
  afmpc::firmware::paint_stack();
  const afmpc::embedded::ReplayResult result = afmpc::embedded::replay(
      controller, recording, [](int) { afmpc_count_begin(); }, [](int) { afmpc_count_end(); });
  const std::size_t depth = afmpc::firmware::stack_depth_since_paint();
  const bool ok = result.finite && result.steps == static_cast<int>(recording.samples.size()) &&
                  result.max_error <= afmpc::embedded::kCommandTolerance;
  write("replay ");
  write(name);
  write(": steps ");
  write_int(result.steps);
  write(", max |u - u_host| ");
  write_sci(result.max_error);
  write(" N m (step ");
  write_int(result.worst_step);
  write(", axis ");
  write_int(result.worst_axis);
  write("), tolerance ");
  write_sci(afmpc::embedded::kCommandTolerance);
  write(", stack ");
  write_int(static_cast<long long>(depth));
  write(ok ? " B: ok\n" : " B: MISMATCH\n");
  return ok;
}

}  // namespace

extern "C" int afmpc_firmware_main() {
  const afmpc::QuadrotorParams params = afmpc::QuadrotorParams::paper();
  const afmpc::embedded::Recording do_afmpc_run = afmpc::embedded::recorded::do_afmpc();
  const afmpc::embedded::Recording px4_run = afmpc::embedded::recorded::px4_cascade();

  const std::size_t before = afmpc::firmware::heap_live_bytes();
  // From the design data computed on the host (firmware/design.hpp).
  auto* do_afmpc =
      new afmpc::MpcController(afmpc::firmware::do_afmpc_design(), afmpc::firmware::do_afmpc_policy(),
                               afmpc::firmware::do_afmpc_observer(), "do-afmpc");
  const std::size_t do_afmpc_heap = afmpc::firmware::heap_live_bytes() - before;
  auto* px4 = new afmpc::Px4CascadeController(afmpc::Px4CascadeConfig{}, params,
                                              static_cast<afmpc::Real>(px4_run.sample_time_s));
  const std::size_t px4_heap = afmpc::firmware::heap_live_bytes() - before - do_afmpc_heap;
  afmpc::firmware::seal_heap();

  write("heap after construction: do-afmpc ");
  write_int(static_cast<long long>(do_afmpc_heap));
  write(" B (object ");
  write_int(static_cast<long long>(sizeof(afmpc::MpcController)));
  write(" B), px4-cascade ");
  write_int(static_cast<long long>(px4_heap));
  write(" B (object ");
  write_int(static_cast<long long>(sizeof(afmpc::Px4CascadeController)));
  write(" B), arena high-water ");
  write_int(static_cast<long long>(afmpc::firmware::heap_high_water_bytes()));
  write(" B\n");

  const bool ok_do_afmpc = check("do-afmpc", *do_afmpc, do_afmpc_run);
  const bool ok_px4 = check("px4-cascade", *px4, px4_run);
  write("stack: ");
  write_int(static_cast<long long>(afmpc::firmware::stack_size_bytes()));
  write(" B reserved\n");
  write(ok_do_afmpc && ok_px4 ? "firmware: PASS\n" : "firmware: FAIL\n");
  return ok_do_afmpc && ok_px4 ? 0 : 1;
}
