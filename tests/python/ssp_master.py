"""A small co-simulation master over fmpy's FMU2Slave driven by an SSP 1.0 archive, the
OSP libcosim run of the same archive, and the Table 2 metrics of a recorded run.

Nothing here imports hydroarm code: the SSP file is read with ElementTree, the FMUs are run
by fmpy or libcosim, and the metrics follow their written definitions:

* first contact `t_c`: first sample with `plant.A.tip.F_n > 0`;
* settling time: smallest `t_s - t_c` with `|F_n - F_d| <= 5 % F_d` on `[t_s, t_dist)`
  (None, "never settles", when the last sample before `t_dist` is outside the band);
* overshoot: `100 (max F_n on [t_c, t_dist) - F_d) / F_d`, 0 if never above;
* force-tracking error: RMS of `F_n - F_d` on `[t_c + 0.5 s, t_dist)`;
* trajectory-tracking error: RMS of the controller's tangential error
  `controller.A.error.s` on `[t_c, T]`;
* maximum disturbance response: `max |F_n - F_d|` on `[t_dist, t_dist + 1 s]` over `F_d`.
"""
import math
import pathlib
import tempfile
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
ARMS = ("arm_left", "arm_right")
METRICS = ("settling_time", "overshoot", "force_error", "trajectory_error", "disturbance_response")


def read_ssp(path):
    """The system of an .ssp archive: components (FMU path, connectors, parameters),
    connections, start/stop time and the communication step of the OSP annotation."""
    root_dir = pathlib.Path(tempfile.mkdtemp(prefix="hydroarm-ssp-"))
    with zipfile.ZipFile(path) as z:
        for name in z.namelist():
            assert not name.startswith("/") and ".." not in pathlib.PurePosixPath(name).parts, name
        z.extractall(root_dir)
    ssd = ET.parse(root_dir / "SystemStructure.ssd").getroot()
    assert ssd.tag == f"{{{NS['ssd']}}}SystemStructureDescription", ssd.tag
    assert ssd.get("version") == "1.0"
    system = ssd.find("ssd:System", NS)
    comps = {}
    for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
        connectors = {}
        for k in c.findall("ssd:Connectors/ssd:Connector", NS):
            (ty,) = list(k)
            connectors[k.get("name")] = (k.get("kind"), ty.tag.split("}")[1])
        params = []
        for p in c.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            (v,) = list(p)
            ty = v.tag.split("}")[1]
            raw = v.get("value")
            value = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true", "String": str}[ty](raw)
            params.append((p.get("name"), ty, value))
        comps[c.get("name")] = {"fmu": root_dir / c.get("source"), "connectors": connectors, "parameters": params}
    conns = [(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
             for k in system.findall("ssd:Connections/ssd:Connection", NS)]
    de = ssd.find("ssd:DefaultExperiment", NS)
    step = None
    for a in de.findall("ssd:Annotations/ssc:Annotation", NS):
        if a.get("type") == "com.opensimulationplatform":
            step = float(a.find("osp:Algorithm/osp:FixedStepAlgorithm", NS).get("baseStepSize"))
    return {"name": ssd.get("name"), "dir": root_dir, "components": comps, "connections": conns,
            "start": float(de.get("startTime")), "stop": float(de.get("stopTime")), "step": step}


def start_value(system, comp, name):
    """The value a parameter has in the run: the SSP's, else the FMU's start value."""
    for n, _, v in system["components"][comp]["parameters"]:
        if n == name:
            return v
    return fmu_start(system, comp, name)


def fmu_start(system, comp, name):
    """The start value in the component's modelDescription.xml, and the variable's type."""
    md = read_model_description(str(system["components"][comp]["fmu"]))
    (var,) = [v for v in md.modelVariables if v.name == name]
    return var.start


def fmu_type(system, comp, name):
    md = read_model_description(str(system["components"][comp]["fmu"]))
    (var,) = [v for v in md.modelVariables if v.name == name]
    return var.type


def scenario(system):
    """F_d, disturbance onset and duration of the system (SSP values, else FMU defaults)."""
    f_d = {a: float(start_value(system, "controller", f"{a}.reference.F_d")) for a in ARMS}
    return f_d, float(start_value(system, "plant", "gust.onset")), float(start_value(system, "plant", "gust.duration"))


LOGGED = [f"plant.{a}.tip.F_n" for a in ARMS] + [f"controller.{a}.error.s" for a in ARMS]


class _Slave:
    def __init__(self, name, fmu):
        self.md = read_model_description(str(fmu))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(fmu)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def kind(self, name):
        t = self.vars[name].type
        return "Integer" if t == "Enumeration" else t


def run_fmpy(system, order=("controller", "plant"), overrides=None, record=()):
    """Gauss-Seidel at the SSP's step in `order`: each component in turn gets its inputs from
    the latest outputs, then steps over [t_k, t_k + h]. With the controller first, it samples
    the plant at t_k and its held torque drives the plant over the step (the hydroarm
    harness's documented order). `overrides` = {(component, variable): value} replaces or
    adds parameter values. Returns {"time": ..., "<comp>.<var>": array} with every
    connection source, LOGGED and `record` (any outputs, Integer and Boolean as float)
    sampled at every communication point, t = start included."""
    h, t0, t1 = system["step"], system["start"], system["stop"]
    slaves = {n: _Slave(n, c["fmu"]) for n, c in system["components"].items()}
    for n, s in slaves.items():
        f = s.fmu
        f.instantiate()
        f.setupExperiment(startTime=t0, stopTime=t1)
        f.enterInitializationMode()
        params = {p: (ty, v) for p, ty, v in system["components"][n]["parameters"]}
        for (c, p), v in (overrides or {}).items():
            if c == n:
                params[p] = (s.kind(p), v)
        for p, (ty, v) in params.items():
            getattr(f, f"set{ty}")(s.vr([p]), [v])
        f.exitInitializationMode()
    # per destination component: [(type, source comp, source vr list, dest vr list)]
    feeds = {n: {} for n in slaves}
    for fc, fv, tc, tv in system["connections"]:
        ty = slaves[fc].kind(fv)
        key = (ty, fc)
        src, dst = feeds[tc].setdefault(key, ([], []))
        src.append(slaves[fc].vars[fv].valueReference)
        dst.append(slaves[tc].vars[tv].valueReference)
    logged = sorted({f"{fc}.{fv}" for fc, fv, _, _ in system["connections"]} | set(LOGGED) | set(record))
    by_comp = {}
    for j, n in enumerate(logged):
        c, v = n.split(".", 1)
        cols, vrs = by_comp.setdefault((c, slaves[c].kind(v)), ([], []))
        cols.append(j)
        vrs.append(slaves[c].vars[v].valueReference)
    n_steps = int(round((t1 - t0) / h))
    rec = np.empty((n_steps + 1, len(logged)))

    def sample(k):
        for (c, ty), (cols, vrs) in by_comp.items():
            rec[k, cols] = np.asarray(getattr(slaves[c].fmu, f"get{ty}")(vrs), dtype=float)

    for k in range(n_steps):
        t = t0 + k * h
        sample(k)
        for n in order:
            for (ty, fc), (src, dst) in feeds[n].items():
                get, put = getattr(slaves[fc].fmu, f"get{ty}"), getattr(slaves[n].fmu, f"set{ty}")
                put(dst, get(src))
            slaves[n].fmu.doStep(t, h)
    sample(n_steps)
    for s in slaves.values():
        s.fmu.terminate()
        s.fmu.freeInstance()
    out = {"time": t0 + np.arange(n_steps + 1) * h}
    for j, n in enumerate(logged):
        out[n] = rec[:, j]
    return out


def run_libcosim(ssp_path, names):
    """OSP libcosim's own SSP loader and fixed-step (Jacobi) algorithm: every slave steps
    over [t_k, t_k + h] with the inputs transferred after the previous step, so the plant
    is driven by the torque the controller computed from the samples at t_{k-1} (one step
    later than Gauss-Seidel). Returns (trace of `names` after each step, the controller's
    libcosim variable names)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(ssp_path))
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    variables = {c: {v.name.decode(): v for v in ex.slave_variables(i)} for c, i in idx.items()}
    system = read_ssp(ssp_path)
    n_steps = int(round((system["stop"] - system["start"]) / system["step"]))
    refs = [(idx[n.split(".", 1)[0]], variables[n.split(".", 1)[0]][n.split(".", 1)[1]].reference) for n in names]
    rec = np.empty((n_steps, len(names)))
    for k in range(n_steps):
        assert ex.step(1), f"libcosim step {k} failed"
        for j, (i, r) in enumerate(refs):
            rec[k, j] = obs.last_real_values(i, [r])[0]
    status = ex.status()
    out = {"time": system["start"] + (np.arange(n_steps) + 1) * system["step"], "final_time_ns": status.current_time}
    for j, n in enumerate(names):
        out[n] = rec[:, j]
    return out, variables["controller"], obs, idx


def metrics(r, f_d, t_dist):
    """The module docstring's metrics per arm and as the mean of the arms; a metric that
    cannot be computed is None with a reason."""
    t = r["time"]
    per = {}
    for a in ARMS:
        f, fd = r[f"plant.{a}.tip.F_n"], f_d[a]
        m = {}
        touching = np.nonzero(f > 0.0)[0]
        if not touching.size:
            per[a] = {k: (None, "no contact") for k in METRICS}
            continue
        t_c = t[touching[0]]
        pre = (t >= t_c) & (t < t_dist)
        bad = np.nonzero(pre & (np.abs(f - fd) > 0.05 * fd))[0]
        last_pre = np.nonzero(pre)[0][-1]
        if not bad.size:
            m["settling_time"] = (0.0, None)
        elif bad[-1] == last_pre:
            m["settling_time"] = (None, "never settles before the disturbance")
        else:
            m["settling_time"] = (float(t[bad[-1] + 1] - t_c), None)
        m["overshoot"] = (max(0.0, 100.0 * (f[pre].max() - fd) / fd), None)
        win = (t >= t_c + 0.5) & (t < t_dist)
        m["force_error"] = (float(np.sqrt(np.mean((f[win] - fd) ** 2))), None) if win.any() else (None, "no samples in [t_c + 0.5 s, t_dist)")
        s = r[f"controller.{a}.error.s"][t >= t_c]
        m["trajectory_error"] = (float(np.sqrt(np.mean(s ** 2))), None)
        dist = (t >= t_dist) & (t <= t_dist + 1.0)
        m["disturbance_response"] = (float(np.abs(f[dist] - fd).max() / fd), None) if dist.any() else (None, "run ends before the disturbance")
        m["t_c"] = (float(t_c), None)
        per[a] = m
    mean = {}
    for k in METRICS:
        vals = [per[a][k][0] for a in ARMS]
        mean[k] = (float(np.mean(vals)), None) if all(v is not None for v in vals) else (None, "not computed for every arm")
    per["mean"] = mean
    return per


def _norm(s):
    return "".join(ch for ch in s.lower() if ch.isalnum())


_ALIASES = {"settling_time": ("settl",), "overshoot": ("overshoot",), "force_error": ("forcetrack", "forceerror", "forcerms"),
            "trajectory_error": ("traj",), "disturbance_response": ("disturb",)}


def _value(node):
    if isinstance(node, dict):
        for k in ("value", "ours", "hydroarm"):
            if k in node:
                return node[k] if not isinstance(node[k], dict) else _value(node[k])
        return None
    return node


def report_metrics(report, controller):
    """The Rust harness's metrics of `controller` from its report JSON: the first object
    (depth first, in file order) holding the controller with per-arm objects, each metric
    found by name (settling, overshoot, force tracking, trajectory, disturbance), a value
    either a number or an object with "value"; None = not computed. Returns
    (path, {arm: {metric: value}}) or None when the report holds no such object."""
    def walk(node, path):
        if isinstance(node, dict):
            c = node.get(controller)
            if isinstance(c, dict) and all(a in c for a in ARMS):
                return path + [controller], c
            for k, v in node.items():
                got = walk(v, path + [k])
                if got:
                    return got
        elif isinstance(node, list):
            for i, v in enumerate(node):
                got = walk(v, path + [i])
                if got:
                    return got
        return None

    found = walk(report, [])
    if not found:
        return None
    path, c = found
    out = {}
    for arm in ARMS + ("mean",):
        if arm not in c:
            continue
        got = {}
        for k, aliases in _ALIASES.items():
            keys = [key for key in c[arm] if any(al in _norm(key) for al in aliases) and "itae" not in _norm(key)]
            # the paper's metric by its exact name first: the report also holds the fixed
            # definitions beside it (reference_settling_time, overshoot_after_reference, ...)
            keys.sort(key=lambda key: _norm(key) != _norm(k))
            if keys:
                got[k] = _value(c[arm][keys[0]])
        out[arm] = got
    return path, out


def rel(a, b):
    if a is None or b is None:
        return 0.0 if a is b else math.inf
    return abs(a - b) / max(abs(b), 1e-12)
