"""examples/python/closed_loop.py (plant and controller coupled by name in fmpy) and the SSP
archive's .ssv parameter file (`hydroarm export-ssp`) read with fmpy's read_ssv.

Regulation criterion: the mean true normal force A.tip.F_n over [2.5, 3.0) s (after the
contact transient, before the 3 s gust) within 2 % of F_d = 10 N for both arms.
"""
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT, packaged

sys.path.insert(0, str(ROOT / "examples" / "python"))
import closed_loop  # noqa: E402

F_D = 10.0
TOL = 0.02


def _window_mean(r, arm, a=2.5, b=3.0):
    t = np.asarray(r["time"])
    f = np.asarray(r[f"{arm}.F_n"])
    m = (t >= a) & (t < b)
    return f[m].mean()


@pytest.mark.parametrize("mode", ["conventional", "hybrid"])
def test_the_closed_loop_example_regulates_both_arms_to_f_d(mode):
    packaged("DualArmDynamics"), packaged("HybridImpedanceController")
    r = closed_loop.run(FMU_DIR, mode)
    assert len(r["time"]) == 5001
    for arm in closed_loop.ARMS:
        f = _window_mean(r, arm)
        print(f"{mode} {arm}: mean F_n on [2.5, 3.0) s = {f:.5f} N")
        assert abs(f - F_D) <= TOL * F_D, f"{mode} {arm}: {f:.4f} N is not within 2 % of {F_D} N"
        assert np.all(np.isfinite(r[f"{arm}.F_n"]))


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    packaged("DualArmDynamics"), packaged("HybridImpedanceController")
    out = tmp_path_factory.mktemp("ssp") / "table2.ssp"
    cmd = ["cargo", "run", "--release", "-q", "-p", "hydroarm", "--", "export-ssp", "--fmu-dir", str(FMU_DIR), "--out", str(out)]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        pytest.fail(f"`{' '.join(cmd)}` failed (exit {p.returncode}):\n{p.stderr[-3000:]}")
    return out


def _ssv_name(ssp):
    with zipfile.ZipFile(ssp) as z:
        names = [n for n in z.namelist() if n.endswith(".ssv")]
    assert len(names) == 1, names
    return names[0]


def test_the_ssv_holds_the_archive_values_and_passes_fmpys_schema(ssp):
    from fmpy.ssp.ssd import read_ssd, read_ssv
    ps = read_ssv(str(ssp), resource=_ssv_name(ssp), validate=True)
    ssv = {p.name: (p.type, p.value) for p in ps.parameters}
    ssd = read_ssd(str(ssp))
    inline = {}
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for s in b.parameterValues:
                for p in s.parameters:
                    inline[f"{c.name}.{p.name}"] = (p.type, p.value)
    print(f"{len(inline)} inline values, {len(ssv)} in {_ssv_name(ssp)}")
    left_out = set(inline) - set(ssv)
    # only Booleans equal to the FMU's start value are left out (fmpy would set them true)
    assert all(inline[n][0] == "Boolean" for n in left_out), left_out
    assert set(ssv) <= set(inline)
    for n, v in ssv.items():
        assert v == inline[n], f"{n}: .ssv {v}, inline {inline[n]}"
    assert ssv["controller.mode"] == ("Integer", "1"), "the default export: the conventional controller's mode"


def test_the_ssv_parameters_regulate_both_arms_in_a_by_name_loop(ssp):
    params = closed_loop.ssv_parameters(ssp)
    r = closed_loop.run(FMU_DIR, None, 5.0, params)
    for arm in closed_loop.ARMS:
        f = _window_mean(r, arm)
        print(f"ssv {arm}: mean F_n on [2.5, 3.0) s = {f:.5f} N")
        assert abs(f - F_D) <= TOL * F_D


def _simulate_ssp(ssp):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    return simulate_ssp(str(ssp), stop_time=5.0, step_size=1e-3, parameter_set=read_ssv(str(ssp), resource=_ssv_name(ssp)))


def test_simulate_ssp_applies_the_ssv(ssp):
    """fmpy's own runner sets the .ssv's values: the plant starts in the archive's posture
    (q_start), which the FMU default does not give."""
    params = closed_loop.ssv_parameters(ssp)
    r = _simulate_ssp(ssp)
    for arm in closed_loop.ARMS:
        for i in (1, 2):
            q0 = float(params[("plant", f"{arm}.q_start[{i}]")])
            q = r[f"plant.{arm}.q[{i}]"][0]
            print(f"{arm} q[{i}] after the first step {q:.7f}, q_start {q0:.7f}")
            assert abs(q - q0) < 1e-5, "the posture of the .ssv is in effect (1 ms of motion: about 1e-6 rad)"


def test_simulate_ssp_with_the_ssv_regulates_both_arms_to_f_d(ssp):
    """fmpy's own SSP runner, the documented one-liner. It starts every connection at 0.0,
    so the controller's first sample sees q = 0; the controller latches its approach from
    the start values of A.q[i] at the end of initialization (the archive's posture) and
    recovers from that one sample."""
    r = _simulate_ssp(ssp)
    t = r["time"]
    for arm in closed_loop.ARMS:
        f = r[f"plant.{arm}.sensor.F_n"][(t >= 2.5) & (t < 3.0)].mean()
        print(f"simulate_ssp {arm}: mean measured F_n on [2.5, 3.0) s = {f:.4f} N")
        assert abs(f - F_D) <= TOL * F_D
