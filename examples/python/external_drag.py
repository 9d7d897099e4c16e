"""Coupling your own hydrodynamics to DualArmDynamics with fmpy: a plain Python function
computes the links' Morison drag and skin friction from the plant's link outputs and feeds
them back through the plant's link wrench inputs, in place of LinkHydrodynamics.fmu.

    target/venv/bin/python examples/python/external_drag.py [FMU_DIR]

runs the FMUs' default experiment (the Table 2 plant and the hybrid controller, 5 s at 1 ms)
three times: with the plant's own drag, with `drag_wrench` below, and with
LinkHydrodynamics.fmu, and prints how far the tip paths and contact forces of the last two
are from the first. Gauss-Seidel at each t_k: read the plant's outputs, compute the wrenches
(held over the step), step the controller, set torques and wrenches, step the plant.
"""
import pathlib
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ARMS = ("arm_left", "arm_right")
LINKS = (1, 2)
KINEMATICS = ("y", "z", "phi", "v_y", "v_z", "omega")
WRENCH = ("wrench.F_y", "wrench.F_z", "wrench.M_x")

# The plant's defaults (DualArmDynamics README): sea water, 0.40 m x 0.08 m links.
RHO, LENGTH, DIAMETER, C_D, C_F = 1025.0, 0.40, 0.08, 0.816, 0.005


def normal_drag_integrals(a, b, half):
    """I0 = int g(a + b s) ds and I1 = int s g(a + b s) ds over s in [-half, half], with
    g(x) = |x| x, exactly: g is sigma x^2 where a + b s keeps its sign sigma, so split at the
    root s* = -a/b and integrate the polynomials (a + b s)^2 and s (a + b s)^2."""
    p0 = lambda s: a * a * s + a * b * s * s + b * b * s ** 3 / 3.0
    p1 = lambda s: a * a * s * s / 2.0 + 2.0 * a * b * s ** 3 / 3.0 + b * b * s ** 4 / 4.0
    pieces = [-half, half]
    if b != 0.0 and -half < -a / b < half:
        pieces = [-half, -a / b, half]
    i0 = i1 = 0.0
    for lo, hi in zip(pieces, pieces[1:]):
        sigma = np.sign(a + b * 0.5 * (lo + hi))
        i0 += sigma * (p0(hi) - p0(lo))
        i1 += sigma * (p1(hi) - p1(lo))
    return i0, i1


def drag_wrench(y, z, phi, v_y, v_z, omega, u_y, u_z):
    """Morison normal drag and skin friction on one link (DNV-RP-C205 Sec. 6.2), per unit
    length -1/2 rho C_d D |v_rn| v_rn n - 1/2 rho C_f pi D |v_rt| v_rt a, integrated exactly
    along the link in uniform water, as the wrench at mid-length the plant takes:
    (F_y, F_z, M_x), M_x about world +X. The link points along a = (sin phi, cos phi), its
    normal is n = (cos phi, -sin phi); a point at offset s along the link from the mid-length
    point moves at v + omega s n, so v_rn(s) = v_rn(0) + omega s and v_rt is constant; the
    moment of the normal load about mid-length is int s f_n(s) ds (phi sense). (u_y, u_z) is
    the water velocity at mid-length (the plant's output; the same along the link for a
    uniform current and gust)."""
    a = np.array([np.sin(phi), np.cos(phi)])
    n = np.array([np.cos(phi), -np.sin(phi)])
    v_r = np.array([v_y - u_y, v_z - u_z])
    vn0, vt = float(n @ v_r), float(a @ v_r)
    i0, i1 = normal_drag_integrals(vn0, omega, 0.5 * LENGTH)
    c_n, c_t = 0.5 * RHO * C_D * DIAMETER, 0.5 * RHO * C_F * np.pi * DIAMETER
    f = -c_n * i0 * n - c_t * abs(vt) * vt * LENGTH * a
    m_phi = -c_n * i1
    return float(f[0]), float(f[1]), float(-m_phi)


class Slave:
    def __init__(self, path, name, **starts):
        md = read_model_description(str(path))
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for n, x in starts.get("bools", {}).items():
            self.fmu.setBoolean(self.vr([n]), [x])
        self.fmu.exitInitializationMode()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def run(fmu_dir, hydro=None, h=1e-3, t_end=5.0):
    """One closed-loop run. hydro: None (the plant's own drag), "python" (drag_wrench),
    "fmu" (LinkHydrodynamics.fmu) or "off" (no drag at all). Returns {name: samples} of the
    tip paths and forces."""
    fmu_dir = pathlib.Path(fmu_dir)
    external = hydro is not None
    off = {"water.drag.enabled": False, "water.skin_friction.enabled": False} if external else {}
    plant = Slave(fmu_dir / "DualArmDynamics.fmu", "plant", bools=off)
    ctrl = Slave(fmu_dir / "HybridImpedanceController.fmu", "controller")
    unit = Slave(fmu_dir / "LinkHydrodynamics.fmu", "hydro") if hydro == "fmu" else None
    meas = [n for n, v in ctrl.vars.items() if v.causality == "input" and plant.vars.get(n) is not None
            and plant.vars[n].causality == "output"]
    cmd = [f"{a}.tau[{i}]" for a in ARMS for i in LINKS]
    links = [f"{a}.link[{i}]" for a in ARMS for i in LINKS]
    kin = [f"{l}.{k}" for l in links for k in KINEMATICS + ("water.v_y", "water.v_z")]
    wrench = [f"{l}.{w}" for l in links for w in WRENCH]
    logged = [f"{a}.tip.{s}" for a in ARMS for s in ("y", "z", "F_n")]
    p_out = plant.vr(meas + kin + logged)
    nm, nk = len(meas), len(kin)
    n = int(round(t_end / h))
    log = np.empty((n + 1, len(logged)))
    for k in range(n):
        t = k * h
        y = plant.fmu.getReal(p_out)
        log[k] = y[nm + nk:]
        if hydro == "python":
            q = np.reshape(y[nm:nm + nk], (len(links), 8))
            plant.fmu.setReal(plant.vr(wrench), [x for row in q for x in drag_wrench(*row)])
        elif hydro == "fmu":
            q = np.reshape(y[nm:nm + nk], (len(links), 8))[:, :6].ravel()
            unit.fmu.setReal(unit.vr([f"{l}.{k}" for l in links for k in KINEMATICS]), list(q))
            unit.fmu.doStep(t, h)
            plant.fmu.setReal(plant.vr(wrench), unit.fmu.getReal(unit.vr(wrench)))
        ctrl.fmu.setReal(ctrl.vr(meas), y[:nm])
        ctrl.fmu.doStep(t, h)
        plant.fmu.setReal(plant.vr(cmd), ctrl.fmu.getReal(ctrl.vr(cmd)))
        plant.fmu.doStep(t, h)
    log[n] = plant.fmu.getReal(p_out)[nm + nk:]
    for s in (plant, ctrl, unit):
        if s is not None:
            s.close()
    return {name: log[:, i] for i, name in enumerate(logged)}


def differences(a, b):
    """Largest differences of the tip paths (m) and of the normal contact forces (N)."""
    path = max(np.abs(a[f"{arm}.tip.{c}"] - b[f"{arm}.tip.{c}"]).max() for arm in ARMS for c in ("y", "z"))
    force = max(np.abs(a[f"{arm}.tip.F_n"] - b[f"{arm}.tip.F_n"]).max() for arm in ARMS)
    return float(path), float(force)


if __name__ == "__main__":
    fmus = sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2] / "target" / "fmu"
    internal = run(fmus)
    for hydro in ("python", "fmu"):
        path, force = differences(internal, run(fmus, hydro))
        print(f"{hydro:6s} drag vs the plant's own: tip paths within {path:.2e} m, contact forces within {force:.2e} N")
