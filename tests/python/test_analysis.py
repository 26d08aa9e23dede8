"""afmpc.montecarlo and afmpc.certify against the CLI, and with threads."""
import json
import threading
import time

import numpy as np

import afmpc
from conftest import scenario_path

MC = scenario_path("e4_uncertainty_montecarlo.yaml")
SETS = {"duration_s": 6, "controllers": ["pid", "do-afmpc"]}


def test_montecarlo_equals_the_cli_and_any_jobs(cli):
    cli("montecarlo", MC, "--draws", 6, "--jobs", 1, "--out", "mc", "--no-plot",
        "--set", "duration_s=6", "--set", "controllers=[pid, do-afmpc]")
    theirs = json.loads((cli.folder / "mc" / "montecarlo.json").read_text())
    scenario = afmpc.load_scenario(MC, overrides=SETS)
    one, two = (afmpc.montecarlo(scenario, draws=6, jobs=j) for j in (1, 2))
    per_draw = one.pop("per_draw_rmse")
    two_per_draw = two.pop("per_draw_rmse")
    assert one == theirs and two == theirs
    assert list(per_draw) == ["pid", "do-afmpc"] and per_draw["pid"].shape == (6, 3)
    assert all(np.array_equal(per_draw[k], two_per_draw[k]) for k in per_draw)
    for c in theirs["controllers"]:
        assert np.max(per_draw[c["label"]][:, 0]) == c["rmse_rad"]["phi"]["max"]


def test_certify_equals_the_cli_and_is_thread_safe(cli):
    path = scenario_path("e2_tracking.yaml")
    cli("certify", path, "--controller", "fuzzy-mpc-Np10", "--json", "c.json")
    theirs = json.loads((cli.folder / "c.json").read_text())["certificates"][0]
    scenario = afmpc.load_scenario(path)
    ours = afmpc.certify(scenario, "fuzzy-mpc-Np10")  # a T-S model: SDPA solves LMIs
    for key in ("certified", "vacuous", "headline", "ultimate_bound", "prediction_horizons", "not_covered"):
        assert ours[key] == theirs[key], key
    assert [(c["claim"], c["holds"], c["detail"]) for c in ours["claims"]] == \
           [(c["claim"], c["holds"], c["detail"]) for c in theirs["claims"]]
    results = [None] * 4

    def work(i):
        results[i] = afmpc.certify(scenario, "fuzzy-mpc-Np10")

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r == ours for r in results)


def test_certify_of_a_flight_scenario_equals_the_cli_with_its_motor_lag_and_sensor_notes(cli):
    path = scenario_path("flight/f2_tracking.yaml")
    pin = "controllers[5].mpc.timing.horizon_min_s"  # Np = 20 only: 18 lag loops, not 198
    cli("certify", path, "--controller", "do-afmpc-flight", "--set", f"{pin}=0.8", "--json", "c.json")
    theirs = json.loads((cli.folder / "c.json").read_text())["certificates"][0]
    ours = afmpc.certify(afmpc.load_scenario(path, overrides={pin: 0.8}), "do-afmpc-flight")
    for key in ("certified", "headline", "prediction_horizons", "not_covered"):
        assert ours[key] == theirs[key], key
    assert [(c["claim"], c["holds"]) for c in ours["claims"]] == [(c["claim"], c["holds"]) for c in theirs["claims"]]
    assert any("motor lag" in c["claim"] for c in ours["claims"])
    assert any(s.startswith("the sensor chain") for s in ours["not_covered"])


def longest_stall(call, attempts=3):
    """The longest time this thread ran no Python while another thread was inside call(), as a
    share of the call (the least of `attempts` tries). A call that holds the GIL stops this thread
    for all of it (about 1); a call that releases it leaves only the scheduler's pauses (on a
    loaded machine a pause can be long once, hence the tries)."""
    least = 1.0
    for _ in range(attempts):
        inside = []

        def work():
            start = time.perf_counter()
            call()
            inside.extend([start, time.perf_counter()])

        t = threading.Thread(target=work)
        stamps = []
        t.start()
        while t.is_alive():
            stamps.append(time.perf_counter())
        t.join()
        start, end = inside
        within = [start] + [s for s in stamps if start < s < end] + [end]
        least = min(least, float(np.max(np.diff(within))) / (end - start))
        if least < 0.5:
            break
    return least


def test_long_calls_release_the_gil():
    scenario = afmpc.load_scenario(MC, overrides=SETS)
    e2 = afmpc.load_scenario(scenario_path("e2_tracking.yaml"))
    assert longest_stall(lambda: afmpc.montecarlo(scenario, draws=40, jobs=1)) < 0.5
    assert longest_stall(lambda: afmpc.run(e2)) < 0.5  # every controller of E2, 40 s each
    assert longest_stall(lambda: afmpc.certify(e2, "fuzzy-mpc-Np10"), attempts=1) < 0.5


def test_the_stall_measure_sees_a_call_that_holds_the_gil():
    # sum() over a range runs in C without releasing the GIL: this thread stops for the whole call.
    assert longest_stall(lambda: sum(range(3 * 10**7)), attempts=1) > 0.75
