"""scripts/docs.py, the generated blocks of the documentation, on a temporary tree: a fresh block
passes --check, an edited number fails it with a diff, a manual block fails when one of its inputs
changes, and an unknown or missing block is an error."""
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = ROOT / "scripts" / "docs.py"


def run(tree, *args):
    env = dict(os.environ, HYDROARM_DOCS_ROOT=str(tree))
    return subprocess.run([sys.executable, str(DOCS), *args], env=env, capture_output=True, text=True)


def make_tree(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "scenario.toml").write_text("x = 1\n")
    (tmp_path / "docs" / "generated.toml").write_text(
        '[blocks.answer]\ncommand = "python3 -c \'print(6 * 7)\'"\ncheck = "ci"\n\n'
        '[blocks.slow]\ncommand = "echo slow"\ncheck = "manual"\ninputs = ["scenario.toml"]\n')
    (tmp_path / "README.md").write_text(
        "# t\n\n<!-- BEGIN generated: answer -->\n<!-- END generated: answer -->\n\n"
        "<!-- BEGIN generated: slow -->\n<!-- END generated: slow -->\n")
    return tmp_path


def test_blocks_are_written_checked_and_stale_ones_fail(tmp_path):
    tree = make_tree(tmp_path)
    assert run(tree).returncode == 0
    assert run(tree, "slow").returncode == 0
    text = (tree / "README.md").read_text()
    assert "<!-- BEGIN generated: answer -->\n42\n<!-- END generated: answer -->" in text
    assert "inputs=" in text and "\nslow\n" in text
    ok = run(tree, "--check")
    assert ok.returncode == 0, ok.stderr
    # a hand-edited number is stale
    (tree / "README.md").write_text(text.replace("\n42\n", "\n43\n"))
    bad = run(tree, "--check")
    assert bad.returncode == 1 and "-43" in bad.stderr and "+42" in bad.stderr, bad.stderr
    assert (tree / "README.md").read_text().count("\n43\n") == 1, "--check must not write"
    # a manual block whose input changed is stale, though its text is not rerun
    (tree / "README.md").write_text(text)
    (tree / "scenario.toml").write_text("x = 2\n")
    stale = run(tree, "--check")
    assert stale.returncode == 1 and "block slow was generated from other inputs" in stale.stderr, stale.stderr


def test_unknown_and_orphan_blocks_are_errors(tmp_path):
    tree = make_tree(tmp_path)
    readme = tree / "README.md"
    readme.write_text(readme.read_text() + "<!-- BEGIN generated: nosuch -->\n<!-- END generated: nosuch -->\n")
    r = run(tree, "--check")
    assert r.returncode != 0 and "'nosuch' is not in docs/generated.toml" in r.stderr
    readme.write_text("# t\n<!-- BEGIN generated: answer -->\n<!-- END generated: answer -->\n")
    r = run(tree, "--check")
    assert r.returncode != 0 and "'slow' appears in no documentation file" in r.stderr
    readme.write_text("# t\n<!-- BEGIN generated: answer -->\nno end marker\n")
    r = run(tree, "--check")
    assert r.returncode != 0 and "no '<!-- END generated: answer -->'" in r.stderr


def test_a_failing_block_keeps_its_text_and_the_others_are_still_written(tmp_path):
    tree = make_tree(tmp_path)
    assert run(tree, "--all").returncode == 0
    reg = tree / "docs" / "generated.toml"
    # `slow` now fails; `answer` changes: the run exits 1 naming `slow`, writes `answer`'s
    # new text and leaves `slow`'s old text and marker as they were.
    reg.write_text(reg.read_text().replace("print(6 * 7)", "print(6 * 8)").replace('command = "echo slow"', 'command = "exit 3"'))
    before = (tree / "README.md").read_text()
    r = run(tree, "--all")
    assert r.returncode == 1 and "block slow: `exit 3` exited with 3" in r.stderr and "1 block(s) failed" in r.stderr, r.stderr
    after = (tree / "README.md").read_text()
    assert "<!-- BEGIN generated: answer -->\n48\n" in after, after
    slow = lambda t: t[t.index("<!-- BEGIN generated: slow"):]
    assert slow(after) == slow(before)
