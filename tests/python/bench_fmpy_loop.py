"""Wall time of the Table 2 closed loop driven by fmpy's FMU2Slave, for the ratio against the
Rust harness (`cargo bench -p hydroarm`). Not a test: it asserts nothing about time.

    target/release/hydroarm run -p hybrid --starts-json target/hydroarm/starts.json --csv target/hydroarm/run.csv
    target/venv/bin/python tests/python/bench_fmpy_loop.py target/hydroarm/starts.json
    target/venv/bin/python tests/python/bench_fmpy_loop.py target/hydroarm/starts.json --like target/hydroarm/run.csv

Same loop as the harness: Gauss-Seidel, controller first, every output the controller reads
from the plant and every torque, the same start values (postures, scenario, preset). By
default it does only the couplings; with `--like CSV` (a `hydroarm run --csv` file) it also
does the rest of the harness's work per step: it reads every signal of the CSV's header from
its FMU and keeps the rows, and saves both FMU states (into the same fmi2FMUstate each step,
as the harness does).
"""
import json
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description
from ctypes import byref

from fmpy.fmi2 import FMU2Slave, fmi2FMUstate

FMU_DIR = Path(__file__).resolve().parents[2] / "target" / "fmu"


def slave(path, name):
    md = read_model_description(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return md, fmu, {v.name: v for v in md.modelVariables}


def main(starts_path, like=None):
    doc = json.loads(Path(starts_path).read_text())
    comps = {"plant": slave(FMU_DIR / "DualArmDynamics.fmu", "plant"), "controller": slave(FMU_DIR / "HybridImpedanceController.fmu", "controller")}
    for name, (md, f, vs) in comps.items():
        f.instantiate()
        f.setupExperiment(startTime=doc["start"], stopTime=doc["stop"])
        f.enterInitializationMode()
    for s in doc["values"]:
        md, f, vs = comps[s["component"]]
        v = vs[s["name"]]
        if v.type == "Real":
            f.setReal([v.valueReference], [float(s["value"])])
        elif v.type == "Boolean":
            f.setBoolean([v.valueReference], [bool(s["value"])])
        else:
            f.setInteger([v.valueReference], [int(s["value"])])
    for md, f, vs in comps.values():
        f.exitInitializationMode()
    _, pf, pv = comps["plant"]
    _, cf, cv = comps["controller"]
    meas = [n for n, v in cv.items() if v.causality == "input" and n in pv and pv[n].causality == "output"]
    cmd = [n for n, v in cv.items() if v.causality == "output" and n in pv and pv[n].causality == "input"]
    p_out, c_in = [pv[n].valueReference for n in meas], [cv[n].valueReference for n in meas]
    c_out, p_in = [cv[n].valueReference for n in cmd], [pv[n].valueReference for n in cmd]
    h, n = doc["step"], int(round((doc["stop"] - doc["start"]) / doc["step"]))
    record, rows, states = [], [], []
    if like:
        header = Path(like).read_text().splitlines()[0].split(",")[1:]
        for comp in ("plant", "controller"):
            _, f, vs = comps[comp]
            names = [c.split(".", 1)[1] for c in header if c.split(".", 1)[0] == comp]
            kinds = {"Real": f.getReal, "Integer": f.getInteger, "Enumeration": f.getInteger, "Boolean": f.getBoolean}
            for kind, get in kinds.items():
                vrs = [vs[m].valueReference for m in names if vs[m].type == kind]
                if vrs:
                    record.append((get, vrs))
            states.append((f, fmi2FMUstate()))
    wall = time.perf_counter()
    for k in range(n):
        t = doc["start"] + k * h
        for f, state in states:
            f.fmi2GetFMUstate(f.component, byref(state))
        cf.setReal(c_in, pf.getReal(p_out))
        cf.doStep(t, h)
        pf.setReal(p_in, cf.getReal(c_out))
        pf.doStep(t, h)
        if record:
            rows.append([x for get, vrs in record for x in get(vrs)])
    wall = time.perf_counter() - wall
    f_n = pf.getReal([pv["arm_left.tip.F_n"].valueReference])[0]
    what = f"like the harness: {sum(len(v) for _, v in record)} signals recorded, both states saved every step" if like else "couplings only"
    print(f"fmpy FMU2Slave closed loop ({what}): {n} coupled steps in {wall:.3f} s ({1e6 * wall / n:.1f} us per step); final left F_n {f_n:.4f} N")
    for f, state in states:
        f.fmi2FreeFMUstate(f.component, byref(state))
    for _, f, _ in comps.values():
        f.terminate()
        f.freeInstance()


if __name__ == "__main__":
    like = sys.argv[sys.argv.index("--like") + 1] if "--like" in sys.argv else None
    main(sys.argv[1], like)
