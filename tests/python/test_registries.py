"""What a scenario may name, listed from Python: controller types, horizon rules, observer laws
(docs/extending.md), checked against what the scenario reader accepts."""
import pytest

import afmpc
from conftest import scenario_path

E2 = scenario_path("e2_tracking.yaml")


def test_controller_types_list_the_built_ins_first_with_their_blocks():
    types = afmpc.controller_types()
    assert [t["name"] for t in types[:6]] == ["pid", "mpc", "fuzzy-mpc", "afmpc", "do-afmpc", "px4-cascade"]
    blocks = {t["name"]: t["block"] for t in types}
    assert blocks["pid"] == "pid" and blocks["px4-cascade"] == "px4"
    assert all(blocks[n] == "mpc" for n in ("mpc", "fuzzy-mpc", "afmpc", "do-afmpc"))
    assert all(t["settings"] == [] for t in types[:6])  # the built-in blocks have no own settings


def test_horizon_rules_give_their_own_settings_with_ranges():
    rules = {r["name"]: r for r in afmpc.horizon_rules()}
    assert list(rules)[:3] == ["fixed", "adaptive", "adaptive_unbounded"]
    count = {s["key"]: s for s in rules["predicted_cost"]["settings"]}["candidate_count"]
    assert (count["default"], count["lowest"], count["highest"], count["integer"]) == (3, 2, 16, True)


@pytest.mark.parametrize("rule", [r["name"] for r in afmpc.horizon_rules()])
def test_every_listed_rule_is_accepted_by_the_scenario_reader(rule):
    # Bounds [3, 10] with Np(0) = 3 fit every built-in rule's defaults but `scheduled`'s calm
    # horizon of 20, which is set within them; the unbounded rule ignores the maximum.
    extra = ", calm_horizon: 10" if rule == "scheduled" else ""
    entry = f"{{type: do-afmpc, label: x, mpc: {{horizon: {{rule: {rule}, initial: 3, minimum: 3, maximum: 10{extra}}}}}}}"
    s = afmpc.load_scenario(E2, overrides={"controllers[3]": entry, "duration_s": 4})
    horizon = afmpc.run(s, "x").metrics["horizon"]
    assert horizon["min"] >= 1
    assert rule == "adaptive_unbounded" or 3 <= horizon["min"] <= horizon["max"] <= 10


def test_observer_laws_include_the_papers_and_their_settings():
    laws = {law["name"]: law for law in afmpc.observer_laws()}
    assert list(laws)[0] == "paper" and "low_pass" in laws
    assert [s["key"] for s in laws["low_pass"]["settings"]] == ["filter_time_constant_s"]
