"""step() keeps no reference and allocates nothing that stays, over 10^5 calls."""
import sys
import tracemalloc

import numpy as np

import afmpc
from conftest import scenario_path


def test_no_reference_or_memory_leak_over_100k_steps():
    scenario = afmpc.load_scenario(scenario_path("e3_disturbance.yaml"))
    controller = afmpc.Controller(scenario, "do-afmpc")
    x = np.array([0.05, 0.0, -0.02, 0.0, 0.01, 0.0])
    preview = scenario.reference_preview(0.0, controller.preview_length)
    for _ in range(1000):  # warm-up: the preview buffer and any lazily created object
        controller.step(x, preview)
    refs = (sys.getrefcount(x), sys.getrefcount(preview), sys.getrefcount(controller))
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    for _ in range(100_000):
        u, diagnostics = controller.step(x, preview)
    grown = tracemalloc.get_traced_memory()[0] - before
    tracemalloc.stop()
    assert (sys.getrefcount(x), sys.getrefcount(preview), sys.getrefcount(controller)) == refs
    assert sys.getrefcount(u) == 2 and sys.getrefcount(diagnostics) == 2  # only ours (+ the call's)
    assert grown < 16 * 1024, grown  # one leaked 32-byte object per call would be 3.2 MB
    assert diagnostics.qp_status == "optimal" and np.all(np.isfinite(u))
