"""Each packaged FMU's documentation/index.html explains its wiring: which outputs feed which
inputs, the recommended step, how to start, and what the defaults mean standalone."""
import re
import zipfile

from fmpy import read_model_description

from conftest import EXPECTED, packaged


def _page(model):
    with zipfile.ZipFile(packaged(model)) as z:
        return z.read("documentation/index.html").decode()


def test_every_fmu_page_has_the_wiring_start_and_standalone_sections():
    for model in EXPECTED:
        page = _page(model)
        for heading in ("<h2>Wiring</h2>", "<h2>How to start</h2>", "<h2>The defaults in a standalone run</h2>", "<h2>Variables</h2>"):
            assert heading in page, f"{model}: no {heading}"
        md = read_model_description(str(packaged(model)))
        step = md.defaultExperiment.stepSize if md.defaultExperiment else None
        if step:
            assert f"Recommended communication step: {float(step)} s" in page, model
        # every input and output is named on the page
        for v in md.modelVariables:
            if v.causality in ("input", "output"):
                assert f"<code>{v.name}</code>" in page, f"{model}: {v.name} missing"


def _listed(page, label):
    m = re.search(label + r": (.*?)</li>", page)
    assert m, label
    return re.findall(r"<code>(.*?)</code>", m.group(1))


def test_plant_and_controller_pages_wire_the_same_names():
    for plant, ctrl in (("DualArmDynamics", "HybridImpedanceController"), ("DualArmDynamics3", "HybridImpedanceController3")):
        p, c = _page(plant), _page(ctrl)
        meas = _listed(p, "outputs that feed the other FMU's inputs")
        tau = _listed(p, "inputs fed by the other FMU's outputs")
        assert meas == _listed(c, "inputs fed by the other FMU's outputs"), (plant, ctrl)
        assert tau == _listed(c, "outputs that feed the other FMU's inputs"), (plant, ctrl)
        assert all(".tau[" in n for n in tau) and any(n.endswith("sensor.F_n") for n in meas)
        assert "arms fold" in p and "saturation limit" in c
