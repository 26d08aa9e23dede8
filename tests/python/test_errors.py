"""Bad input raises afmpc.ConfigError / afmpc.ParameterError (ValueError) with the CLI's message."""
import numpy as np
import pytest

import afmpc
from conftest import scenario_path

E2 = scenario_path("e2_tracking.yaml")


def cli_message(cli, *args):
    """What the CLI prints for the error: stderr 'afmpc: <message>', exit 2."""
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith("afmpc: ") and p.stderr.count("\n") == 1, p.stderr
    return p.stderr[len("afmpc: "):-1]


@pytest.mark.parametrize("overrides,cli_sets", [
    ({"duration_s": 2}, ["duration_s=2"]),  # a value that breaks another key's range (file:line:col)
    ({"controllers[1].mpc.horizn": 3}, ["controllers[1].mpc.horizn=3"]),  # a misspelt key
    ({"mpc.horizon.initial": "[1, 2"}, ["mpc.horizon.initial=[1, 2"]),  # not YAML
    ({"controllers[9].label": "x"}, ["controllers[9].label=x"]),  # an index past the end
    ({"pid.closed_loop_pole": 1.5}, ["pid.closed_loop_pole=1.5"]),  # out of range
])
def test_load_scenario_errors_carry_the_cli_message(cli, overrides, cli_sets):
    args = [a for s in cli_sets for a in ("--set", s)]
    expected = cli_message(cli, "run", E2, "--no-plot", "--out", "o", *args)
    with pytest.raises(afmpc.ConfigError) as error:
        afmpc.load_scenario(E2, overrides=overrides)
    assert str(error.value) == expected
    assert isinstance(error.value, ValueError)


def test_a_bad_file_names_file_line_and_key(cli, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\nduration_s: 4\nsample_tme_s: 0.2\ncontrollers: [pid]\n")
    expected = cli_message(cli, "run", path, "--no-plot", "--out", "o")
    with pytest.raises(afmpc.ConfigError) as error:
        afmpc.load_scenario(str(path))
    assert str(error.value) == expected
    assert str(error.value).startswith(f"{path}:3:") and "sample_tme_s" in str(error.value)


def test_a_missing_file(cli, tmp_path):
    path = tmp_path / "absent.yaml"
    expected = cli_message(cli, "run", path, "--no-plot", "--out", "o")
    with pytest.raises(afmpc.ConfigError, match="absent.yaml") as error:
        afmpc.load_scenario(path)
    assert str(error.value) == expected


def test_an_unknown_controller_label(cli):
    expected = cli_message(cli, "run", E2, "--no-plot", "--out", "o", "--set", "duration_s=4", "--controller", "nope")
    scenario = afmpc.load_scenario(E2, overrides={"duration_s": 4})
    for call in (lambda: afmpc.run(scenario, controller="nope"), lambda: afmpc.Controller(scenario, "nope")):
        with pytest.raises(afmpc.ParameterError) as error:
            call()
        assert str(error.value) == expected


def test_a_bad_config_dict_names_its_key():
    scenario = afmpc.load_scenario(E2, overrides={"duration_s": 4})
    with pytest.raises(afmpc.ConfigError, match=r"controllers\[0\]\.mpc\.horizn: unknown key 'horizn'"):
        afmpc.make_controller(scenario, {"type": "mpc", "mpc": {"horizn": 3}})


def test_bad_shapes_are_value_errors():
    scenario = afmpc.load_scenario(E2, overrides={"duration_s": 4})
    controller = afmpc.Controller(scenario, "pid")
    with pytest.raises(ValueError, match="x: expected a 1-D array of 6 values"):
        controller.step(np.zeros(5), np.zeros((1, 3)))
    with pytest.raises(ValueError, match="reference_preview: expected a"):
        controller.step(np.zeros(6), np.zeros((2, 2)))
    u, diagnostics = controller.step(np.full(6, np.nan), np.zeros(3))  # NaN: the fallback, flagged
    assert np.all(np.isfinite(u)) and diagnostics.flags & 1


def test_certify_refuses_a_pid_and_bad_options(cli):
    expected = cli_message(cli, "certify", E2, "--controller", "pid")
    scenario = afmpc.load_scenario(E2)
    with pytest.raises(afmpc.ConfigError) as error:
        afmpc.certify(scenario, "pid")
    assert str(error.value) == expected
    expected = cli_message(cli, "certify", E2, "--controller", "mpc", "--q-weight", "-1")
    with pytest.raises(afmpc.ConfigError) as error:
        afmpc.certify(scenario, "mpc", q_weight=-1.0)
    assert str(error.value) == expected
