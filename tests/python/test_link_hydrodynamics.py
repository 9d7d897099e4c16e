"""LinkHydrodynamics and the README's example of external hydrodynamics
(examples/python/external_drag.py), through fmpy: the plant with its own drag and skin
friction off, coupled at 1 ms to LinkHydrodynamics or to a plain Python function, against the
plant with its own drag (the FMUs' default experiment, the Table 2 plant with the hybrid
controller); the difference halves with the step. The harness runs the same on the Table 2
scenario (crates/harness/tests/external_drag.rs)."""
import importlib.util

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ROOT, packaged

spec = importlib.util.spec_from_file_location("external_drag", ROOT / "examples" / "python" / "external_drag.py")
example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(example)


@pytest.fixture(scope="module")
def fmu_dir():
    for m in ("DualArmDynamics", "HybridImpedanceController", "LinkHydrodynamics"):
        packaged(m)
    return packaged("LinkHydrodynamics").parent


@pytest.fixture(scope="module")
def runs(fmu_dir):
    return {(hydro, h): example.run(fmu_dir, hydro, h=h)
            for hydro, h in [(None, 1e-3), ("python", 1e-3), ("fmu", 1e-3), ("off", 1e-3), (None, 5e-4), ("fmu", 5e-4)]}


def test_external_drag_reproduces_the_internal_drag_and_halves_with_the_step(runs):
    p1, f1 = example.differences(runs[(None, 1e-3)], runs[("fmu", 1e-3)])
    p2, f2 = example.differences(runs[(None, 5e-4)], runs[("fmu", 5e-4)])
    print(f"1 ms: {p1:.3e} m, {f1:.3e} N; 0.5 ms: {p2:.3e} m, {f2:.3e} N; ratios {p1 / p2:.2f}, {f1 / f2:.2f}")
    # measured at 1 ms: 4.1e-6 m, 1.0e-3 N
    assert p1 < 2e-5 and f1 < 5e-3
    assert 1.6 < p1 / p2 < 2.5 and 1.6 < f1 / f2 < 2.5
    # the comparison is not vacuous: contact happens, and without any drag the run differs
    # by far more than the coupling error (measured 3.3e-3 m, 0.34 N)
    p0, f0 = example.differences(runs[(None, 1e-3)], runs[("off", 1e-3)])
    print(f"no drag at all: {p0:.3e} m, {f0:.3e} N")
    assert runs[(None, 1e-3)]["arm_left.tip.F_n"].max() > 5.0
    assert p0 > 100 * p1 and f0 > 100 * f1


def test_a_python_function_replaces_link_hydrodynamics(runs):
    """The example's numpy drag law (written from the formula, not from the crate) gives the
    run of LinkHydrodynamics.fmu."""
    p, f = example.differences(runs[("python", 1e-3)], runs[("fmu", 1e-3)])
    print(f"python function vs LinkHydrodynamics: tip paths {p:.3e} m, contact forces {f:.3e} N")
    # measured 3.0e-15 m, 4.1e-12 N (rounding)
    assert p < 3e-14 and f < 3e-11


def test_drag_wrench_against_link_hydrodynamics_on_random_kinematics(fmu_dir):
    """LinkHydrodynamics' wrench against the example's independent numpy law, for random link
    kinematics and currents (no gust: the sample at t = 0)."""
    path = str(fmu_dir / "LinkHydrodynamics.fmu")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="LinkHydrodynamics", instanceName="law")
    rng = np.random.default_rng(7)
    worst = 0.0
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["gust.speed"]], [0.0])
    fmu.exitInitializationMode()
    link = "arm_right.link[1]"
    for trial in range(20):
        kin = rng.uniform(-1.0, 1.0, 6) * [0.5, 0.5, 3.0, 0.6, 0.6, 2.0]
        u = rng.uniform(-0.4, 0.4, 2)
        fmu.setReal([vr[f"{link}.{k}"] for k in example.KINEMATICS], list(kin))
        fmu.setReal([vr["water.current.v_y"], vr["water.current.v_z"]], list(u))
        fmu.doStep(trial * 1e-3, 1e-3)
        got = np.array(fmu.getReal([vr[f"{link}.{w}"] for w in example.WRENCH]))
        want = np.array(example.drag_wrench(*kin, *u))
        worst = max(worst, float(np.abs(got - want).max() / np.abs(want).max()))
    fmu.terminate()
    fmu.freeInstance()
    print(f"largest relative difference over 20 random links: {worst:.2e}")
    # measured 1.2e-15
    assert worst < 1e-14
