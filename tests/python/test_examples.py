"""The scripts of examples/python run (shortened) and produce what they say."""
import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def example(tmp_path, script, *args):
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / script), *args],
                       cwd=tmp_path, capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_compare_controllers_writes_a_png(tmp_path):
    out = example(tmp_path, "compare_controllers.py", "--duration", "6", "--out", "c.png")
    assert (tmp_path / "c.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [line.split()[0] for line in out.splitlines()[1:5]] == ["pid", "mpc", "afmpc", "do-afmpc"]


def test_python_plant_with_a_gust(tmp_path):
    out = example(tmp_path, "python_plant_gust.py", "--duration", "5")
    worst = {m[0]: float(m[1]) for m in re.findall(r"^(\S+)\s+worst \|phi - r_phi\| = (\S+) rad", out, re.M)}
    assert set(worst) == {"pid", "do-afmpc"} and all(0.0 < w < 0.5 for w in worst.values())
    peak = float(re.search(r"d_hat1 = (\S+) N m", out)[1])
    assert 0.04 < peak < 0.12  # the observer sees a gust of peak 0.08 N m


def test_sweep_prints_one_rmse_per_value(tmp_path):
    out = example(tmp_path, "sweep.py", "--duration", "6", "--poles", "0.2", "0.8")
    values = re.findall(r"observer lambda = (\S+): RMSE phi = (\S+) rad", out)
    assert [v[0] for v in values] == ["0.20", "0.80"] and all(float(v[1]) > 0 for v in values)


def test_observer_noise_falls_with_the_flight_time_constant(tmp_path):
    out = example(tmp_path, "observer_noise.py", str(SOURCE_DIR / "scenarios" / "flight" / "f1_steps.yaml"))
    rows = re.findall(r"^(\S+)\s+(u[123])\s+(\S+)\s+(\S+)%$", out, re.M)
    noise = {(label, axis): float(value) for label, axis, value, _ in rows}
    assert len(noise) == 6, out
    for axis in ("u1", "u2", "u3"):
        # lambda = 0.5 per sample passes half of each sample's noise on; exp(-ts / 0.2 s) about 2 %.
        assert 0.0 < noise[("do-afmpc-flight", axis)] < noise[("do-afmpc", axis)] / 5, out
