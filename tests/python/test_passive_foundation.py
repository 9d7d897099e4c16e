"""PassiveFoundation through fmpy: an input signal, the physics, and the README snippet."""
import re

import fmpy
import numpy as np

from conftest import ROOT, packaged

FMU = str(packaged("PassiveFoundation"))

# Bounds, about 10x what the tests measure (printed with -s).
TOL_SETTLE = 1e-10  # 1.0e-11 m measured
TOL_RESIDUAL = 1e-11  # 1.4e-12 J
TOL_FORCE = 3e-8  # 3.3e-9 relative (still settling at 2.9 s)


def test_simulate_with_an_input_signal_shifts_the_base():
    """A constant push F on the free foundation (no actuator, no contact) settles at F/K_p."""
    signal = np.array([(0.0, 100.0), (3.0, 100.0)], dtype=[("time", np.float64), ("base.F_dist", np.float64)])
    params = {"impedance.K_d": 0.0, "impedance.B_d": 0.0, "reference.a": 0.0}
    r = fmpy.simulate_fmu(FMU, stop_time=3.0, step_size=1e-3, input=signal, start_values=params,
                          output=["base.z", "power.disturbance", "base.v", "energy.balance_residual"])
    settle = abs(r["base.z"][-1] - 100.0 / 2.0e4)
    residual = np.abs(r["energy.balance_residual"]).max()
    print(f"measured: base offset from F/K_p {settle:.2e} m, energy balance residual {residual:.2e} J")
    assert settle < TOL_SETTLE, settle
    np.testing.assert_allclose(r["power.disturbance"], 100.0 * r["base.v"], rtol=0, atol=1e-15)
    assert residual < TOL_RESIDUAL, residual


def test_contact_near_half_a_second_and_static_force():
    r = fmpy.simulate_fmu(FMU, stop_time=2.9, output=["environment.contact", "environment.e_env"])
    first = r["time"][np.argmax(r["environment.contact"])]
    # the reference reaches Z_w at asin(Z_w / a) / w = 0.494 s
    reference = np.arcsin(0.035 / 0.05) / (np.pi / 2)
    # springs in series: (a - Z_w) / (1/K_e + 1/K_d + 1/K_p) with the defaults
    expected = (0.05 - 0.035) / (1 / 1e4 + 1 / 2000 + 1 / 2e4)
    force = abs(r["environment.e_env"][-1] / expected - 1)
    print(f"measured: first contact sample {first} s (reference {reference:.4f} s), static force {force:.2e} relative")
    assert reference - 0.005 < first < reference + 0.001, first  # 1.6 ms early measured
    assert force < TOL_FORCE, force


def test_docs_fmpy_snippet_runs(monkeypatch):
    monkeypatch.chdir(ROOT)
    page = (ROOT / "docs" / "using-the-fmus.md").read_text()
    match = re.search(r"<!-- fmpy-snippet -->\s*```python\n(.*?)```", page, re.S)
    assert match, "docs/using-the-fmus.md must contain the fmpy snippet after <!-- fmpy-snippet -->"
    namespace = {}
    exec(compile(match.group(1), "docs/using-the-fmus.md", "exec"), namespace)
    assert namespace["result"]["environment.e_env"].max() > 0
