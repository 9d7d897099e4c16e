"""The plant and the controller FMU coupled by name in fmpy: the Table 2 closed loop.

    python examples/python/closed_loop.py [FMU_DIR] [--mode conventional|hybrid] [--ssp FILE]

FMU_DIR holds DualArmDynamics.fmu and HybridImpedanceController.fmu (default target/fmu, or
$HYDROARM_FMU_DIR). Every plant output feeds the controller input of the same name
(A.q[i], A.qd[i], A.sensor.F_n, A.sensor.F_t for A = arm_left, arm_right) and every
controller output of a plant input's name feeds it (A.tau[i]). Master: Gauss-Seidel at the
FMUs' default step (1 ms): at t_k the controller gets the plant's outputs at t_k and steps
(it samples and holds its torque), then the plant gets the torques and steps. Before the
first step the outputs after initialization are exchanged once, so that the controller's
first sample sees the plant's true posture (it latches its approach from that sample).

Without --ssp the FMUs' default values run (F_d = 10 N per arm, a current gust from 3 s).
With --ssp FILE (from `hydroarm export-ssp`) the archive's parameter values are read from
its .ssv with fmpy's read_ssv and set by name (`<component>.<variable>`), as
`fmpy.ssp.simulate_ssp(..., parameter_set=...)` would.
"""
import argparse
import os
import pathlib
import zipfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ARMS = ("arm_left", "arm_right")


class Component:
    """One FMU instance with its variables by name."""

    def __init__(self, path, name):
        self.name = name
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.vars = {v.name: v for v in self.md.modelVariables}
        de = self.md.defaultExperiment
        self.step = float(de.stepSize) if de is not None and de.stepSize else None

    def set(self, name, value):
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            text = str(value).strip().lower()
            self.fmu.setBoolean([v.valueReference], [text in ("true", "1")])
        else:
            self.fmu.setString([v.valueReference], [str(value)])

    def reals(self, names):
        return self.fmu.getReal([self.vars[n].valueReference for n in names])


def by_name(src, dst):
    """The outputs of `src` that are inputs of `dst` with the same name."""
    return [n for n, v in src.vars.items() if v.causality == "output"
            and n in dst.vars and dst.vars[n].causality == "input"]


def ssv_parameters(ssp):
    """(component, variable) -> value text from the archive's .ssv (fmpy's read_ssv)."""
    from fmpy.ssp.ssd import read_ssv
    with zipfile.ZipFile(ssp) as z:
        ssv = [n for n in z.namelist() if n.endswith(".ssv")]
    if len(ssv) != 1:
        raise SystemExit(f"{ssp}: expected one .ssv file in the archive, found {ssv}")
    ps = read_ssv(str(ssp), resource=ssv[0])
    out = {}
    for p in ps.parameters:
        comp, name = p.name.split(".", 1)
        out[(comp, name)] = p.value
    return out


def run(fmu_dir, mode=None, stop=5.0, parameters=None):
    """Runs the closed loop; returns {"time": [...], "<arm>.F_n": [...], "<arm>.tau[i]": [...]}
    (F_n: the plant's true normal force `A.tip.F_n`)."""
    fmu_dir = pathlib.Path(fmu_dir)
    plant = Component(fmu_dir / "DualArmDynamics.fmu", "plant")
    ctrl = Component(fmu_dir / "HybridImpedanceController.fmu", "controller")
    h = ctrl.step or 1e-3
    meas, cmd = by_name(plant, ctrl), by_name(ctrl, plant)
    for c in (plant, ctrl):
        c.fmu.instantiate()
        c.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        c.fmu.enterInitializationMode()
        for (comp, name), value in (parameters or {}).items():
            if comp == c.name:
                c.set(name, value)
    if mode is not None:
        ctrl.set("mode", {"conventional": 1, "hybrid": 2}[mode])
    for c in (plant, ctrl):
        c.fmu.exitInitializationMode()
    forces = [f"{a}.tip.F_n" for a in ARMS]
    out = {"time": [0.0], **{f"{a}.F_n": [] for a in ARMS}, **{n: [] for n in cmd}}

    def record():
        for a, f in zip(ARMS, plant.reals(forces)):
            out[f"{a}.F_n"].append(f)

    record()
    # Initial exchange: the plant's outputs after initialization into the controller.
    for n, x in zip(meas, plant.reals(meas)):
        ctrl.set(n, x)
    tau = ctrl.reals(cmd)
    for n, x in zip(cmd, tau):
        out[n].append(x)
    steps = int(round(stop / h))
    for k in range(steps):
        t = k * h
        for n, x in zip(meas, plant.reals(meas)):
            ctrl.set(n, x)
        ctrl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        tau = ctrl.reals(cmd)
        for n, x in zip(cmd, tau):
            plant.set(n, x)
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out["time"].append((k + 1) * h)
        record()
        for n, x in zip(cmd, tau):
            out[n].append(x)
    for c in (plant, ctrl):
        c.fmu.terminate()
        c.fmu.freeInstance()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("fmu_dir", nargs="?", default=os.environ.get("HYDROARM_FMU_DIR", "target/fmu"))
    ap.add_argument("--mode", choices=("conventional", "hybrid"))
    ap.add_argument("--ssp", help="take the parameter values from this archive's .ssv")
    ap.add_argument("--stop", type=float, default=5.0)
    a = ap.parse_args()
    params = ssv_parameters(a.ssp) if a.ssp else None
    r = run(a.fmu_dir, a.mode, a.stop, params)
    t = r["time"]
    for arm in ARMS:
        f = r[f"{arm}.F_n"]
        window = [x for s, x in zip(t, f) if 2.5 <= s < 3.0]
        print(f"{arm}: F_n at {t[-1]:.3f} s = {f[-1]:.4f} N, mean over [2.5, 3.0) s = {sum(window) / max(len(window), 1):.4f} N")


if __name__ == "__main__":
    main()
