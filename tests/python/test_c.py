"""The C interface: generated headers against the official FMI 2.0 headers, and the C example
linked (not dlopened) against the library."""
import pathlib
import subprocess

import fmpy
import pytest

from conftest import ROOT, fmu_paths

OFFICIAL = pathlib.Path(fmpy.__file__).parent / "c-code"


@pytest.mark.parametrize("model", [p.stem for p in fmu_paths()])
def test_header_matches_the_official_fmi2_headers(model):
    """A signature differing from the standard is a compile error here."""
    cmd = ["cc", "-std=c11", "-Wall", "-Werror", "-fsyntax-only", f"-I{OFFICIAL}", f"-I{ROOT / 'include'}",
           f'-DHYDROARM_FMU_HEADER="{model}.h"', f"-DPREFIX={model}", str(ROOT / "tests/c/check_signatures.c")]
    subprocess.run(cmd, check=True)


def test_header_compiles_on_its_own_in_c_and_cpp(tmp_path):
    for model in [p.stem for p in fmu_paths()]:
        src = tmp_path / f"{model}.c"
        src.write_text(f'#include "{model}.h"\nint main(void) {{ return {model}_fmi2GetVersion()[0] == 50 ? 0 : 1; }}\n')
        subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-fsyntax-only", f"-I{ROOT / 'include'}", str(src)], check=True)
        subprocess.run(["c++", "-x", "c++", "-Wall", "-Werror", "-fsyntax-only", f"-I{ROOT / 'include'}", str(src)], check=True)


def test_all_headers_together_with_both_prefixes(tmp_path):
    """One translation unit may include every hydroarm header."""
    includes = "".join(f'#include "{p.stem}.h"\n' for p in fmu_paths())
    src = tmp_path / "all.c"
    src.write_text(includes + "int main(void) { return 0; }\n")
    subprocess.run(["cc", "-std=c11", "-Wall", "-Werror", "-fsyntax-only", f"-I{ROOT / 'include'}", str(src)], check=True)


def test_c_example_links_the_library_and_runs(tmp_path):
    release = ROOT / "target" / "release"
    exe = tmp_path / "passive_foundation"
    subprocess.run(["cc", "-std=c11", "-Wall", "-Werror", f"-I{ROOT / 'include'}", str(ROOT / "examples/c/passive_foundation.c"),
                    f"-L{release}", "-lPassiveFoundation", f"-Wl,-rpath,{release}", "-o", str(exe)], check=True)
    needed = subprocess.run(["readelf", "-d", str(exe)], check=True, capture_output=True, text=True).stdout
    assert "libPassiveFoundation.so" in needed, "the example must link the library, not dlopen it"
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    # "contact at 0.492 s, e_env = 23.076937 N, energy residual = ... J"
    words = out.split()
    contact, force, residual = float(words[2]), float(words[6]), float(words[11])
    assert 0.45 < contact < 0.55
    assert force > 5.0
    assert abs(residual) < 1e-6
