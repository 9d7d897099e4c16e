#!/usr/bin/env python3
"""Generated blocks of the documentation: every measured number of README.md, docs/*.md and
fmus/*/README.md that a run produces lives between two markers,

    <!-- BEGIN generated: NAME -->
    ...
    <!-- END generated: NAME -->

and is written by the command that docs/generated.toml gives for NAME, run from the repository
root on the packaged FMUs (target/fmu) and the release harness (target/release/hydroarm).

  scripts/docs.py                 regenerate every block checked in CI (check = "ci")
  scripts/docs.py NAME...         regenerate these blocks (also the "manual" ones)
  scripts/docs.py --all           regenerate every block, the slow manual ones too
  scripts/docs.py --check         rerun every CI block and fail (exit 1, with a diff) if a
                                  file differs; for a manual block, fail if the files it was
                                  generated from (its `inputs`) changed since it was written
  scripts/docs.py --list          the blocks, where they are, how they are checked
  scripts/docs.py --stamp NAME    record the current inputs' hash in manual block NAME without
                                  rerunning it (only after checking by hand that its text is
                                  what its command gives for these inputs)

A block with check = "ci" is deterministic and cheap enough to rerun in CI: `--check` compares
its text byte for byte. A block with check = "manual" (a 500-draw sweep, say) is too slow for
CI; its BEGIN marker records a hash of its `inputs` (scenario files, the sources it depends
on), so that CI flags it as stale when one of them changes. `scripts/docs.sh` builds what the
commands need first. Only the standard library is needed (commands may use the test venv).
"""
import difflib
import hashlib
import pathlib
import re
import subprocess
import sys
import tempfile
import tomllib

import os

# HYDROARM_DOCS_ROOT: another tree to work on (the tests of this script use a temporary one).
ROOT = pathlib.Path(os.environ.get("HYDROARM_DOCS_ROOT") or pathlib.Path(__file__).resolve().parents[1])
REGISTRY = ROOT / "docs" / "generated.toml"
ENV = dict(os.environ)
BEGIN = re.compile(r"^<!-- BEGIN generated: ([\w.\-]+)(?: inputs=([0-9a-f]+))? -->$", re.M)


def doc_files():
    files = [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md")) + sorted((ROOT / "fmus").glob("*/README.md"))
    return [f for f in files if f.exists()]


def blocks_in(text):
    """(name, inputs hash, start of body, end of body) of every block in a file's text."""
    out = []
    for m in BEGIN.finditer(text):
        name = m.group(1)
        end = f"<!-- END generated: {name} -->"
        j = text.find(end, m.end())
        if j < 0:
            sys.exit(f"block {name}: no {end!r} after its BEGIN marker")
        out.append((name, m.group(2), m.start(), m.end() + 1, j))
    return out


def inputs_hash(spec):
    h = hashlib.sha256()
    for pattern in spec.get("inputs", []):
        paths = sorted(ROOT.glob(pattern))
        if not paths:
            sys.exit(f"inputs pattern {pattern!r} matches no file")
        for p in paths:
            h.update(str(p.relative_to(ROOT)).encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()[:16]


class BlockFailed(Exception):
    """A block's command failed: the block keeps its text, the others are still written."""


def render(name, spec):
    """The block's body: the command's standard output, fenced if the registry says so."""
    cmd = spec["command"]
    print(f"[docs] {name}: {cmd}", file=sys.stderr, flush=True)
    r = subprocess.run(["bash", "-c", cmd], cwd=ROOT, capture_output=True, text=True, env=ENV)
    if r.returncode != 0:
        raise BlockFailed(f"block {name}: `{cmd}` exited with {r.returncode}:\n{r.stderr[-4000:]}")
    body = r.stdout
    if not body.endswith("\n"):
        body += "\n"
    if spec.get("fence"):
        body = f"```{spec['fence']}\n{body}```\n"
    return body


def main(argv):
    with tempfile.TemporaryDirectory(prefix="hydroarm-docs-") as cache:
        # scripts/docs-blocks/runs.py keeps each `hydroarm compare` report here, so the blocks
        # of one invocation share the runs of a scenario (deterministic: no number changes)
        ENV["HYDROARM_DOCS_CACHE"] = cache
        return run(argv)


def run(argv):
    registry = tomllib.loads(REGISTRY.read_text())["blocks"]
    check = "--check" in argv
    names = [a for a in argv if not a.startswith("--")]
    for n in names:
        if n not in registry:
            sys.exit(f"no block {n!r} in docs/generated.toml (known: {', '.join(sorted(registry))})")
    files = {f: f.read_text() for f in doc_files()}
    where = {}
    for f, text in files.items():
        for name, *_ in blocks_in(text):
            if name not in registry:
                sys.exit(f"{f.relative_to(ROOT)}: block {name!r} is not in docs/generated.toml")
            where.setdefault(name, []).append(f)
    for name in registry:
        if name not in where:
            sys.exit(f"docs/generated.toml: block {name!r} appears in no documentation file")
    if "--list" in argv:
        for name, spec in registry.items():
            files_of = ", ".join(str(f.relative_to(ROOT)) for f in where[name])
            print(f"{name:32} {spec.get('check', 'ci'):6} {files_of}: {spec['command']}")
        return 0
    if "--stamp" in argv:
        todo = []
        stamp = set(names)
        for n in stamp:
            if registry[n].get("check") != "manual":
                sys.exit(f"--stamp is for manual blocks; {n} is checked in CI")
    elif names:
        todo = names
    elif "--all" in argv:
        todo = list(registry)
    else:
        todo = [n for n, s in registry.items() if s.get("check", "ci") == "ci"]
    bodies, failed = {}, []
    for n in todo:
        try:
            bodies[n] = render(n, registry[n])
        except BlockFailed as e:
            print(e, file=sys.stderr, flush=True)
            failed.append(str(e))
    stale = []
    for f, text in files.items():
        new, pos = [], 0
        for name, old_hash, start, body_start, body_end in blocks_in(text):
            spec = registry[name]
            new.append(text[pos:start])
            h = inputs_hash(spec) if spec.get("check", "ci") == "manual" else None
            marker = f"<!-- BEGIN generated: {name}" + (f" inputs={h}" if h else "") + " -->\n"
            if name in bodies:
                new.append(marker + bodies[name])
            elif name in todo:
                # Its command failed: the old text stays, with its old marker.
                new.append(text[start:body_start] + text[body_start:body_end])
            elif "--stamp" in argv and name in names:
                new.append(marker + text[body_start:body_end])
            else:
                if check and h and h != old_hash:
                    stale.append(f"{f.relative_to(ROOT)}: block {name} was generated from other inputs "
                                 f"({', '.join(spec['inputs'])} changed): rerun `scripts/docs.sh {name}`")
                new.append(text[start:body_start] + text[body_start:body_end])
            pos = body_end
        new.append(text[pos:])
        out = "".join(new)
        if out != text:
            if check:
                diff = "".join(difflib.unified_diff(text.splitlines(True), out.splitlines(True),
                                                    f"a/{f.relative_to(ROOT)}", f"b/{f.relative_to(ROOT)}", n=1))
                stale.append(f"{f.relative_to(ROOT)} is stale (rerun `scripts/docs.sh`):\n{diff}")
            else:
                f.write_text(out)
                print(f"[docs] wrote {f.relative_to(ROOT)}", file=sys.stderr)
    if stale or failed:
        print("\n".join(stale + failed), file=sys.stderr)
        if failed:
            print(f"docs: {len(failed)} block(s) failed and kept their old text; the other blocks were "
                  f"{'checked' if check else 'written'}", file=sys.stderr)
        return 1
    if check:
        print(f"docs: {len(bodies)} generated blocks rerun and equal; "
              f"{sum(1 for s in registry.values() if s.get('check') == 'manual')} manual blocks' inputs unchanged")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
