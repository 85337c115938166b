#!/usr/bin/python3
"""The bad-input catalogue: every entry of tests/bad_input.toml run against the real swerve binary.

    tests/bad_input.py SWERVE            check: exit code and stderr of every entry are exactly the
                                         catalogue's, nothing is left in the entry's directory but its
                                         inputs, and docs/bad-input.md is the rendering of the catalogue
    tests/bad_input.py SWERVE --update   run every entry and write what it did into the catalogue
                                         (exit, message) and docs/bad-input.md; review the diff

Each entry runs in a fresh directory holding only the fixtures it names (relative paths in the
command line, so messages name files as a user typed them). Fixtures are text, a copy of a file
of the source tree, the output of a swerve command (a real dataset, shard or rulebase), or the
first bytes of another fixture (a damaged file). ctest runs the check (label unit).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CATALOGUE = ROOT / "tests" / "bad_input.toml"
TABLE = ROOT / "docs" / "bad-input.md"

HEADER = """\
# The bad-input catalogue: each entry is a swerve command line run on bad input, with the
# exit code and the exact stderr it must give. tests/bad_input.py checks every entry against
# the real binary (ctest: bad_input_catalogue) and renders docs/bad-input.md from this file;
# `tests/bad_input.py build/cli/swerve --update` rewrites `exit` and `message` from real runs.
#
# [fixtures.NAME]: text = "..." | copy = "path in the source tree"
#                | swerve = [args] (run in the fixture directory, must exit 0; `output` names
#                  the file it leaves, default NAME) | truncate = [FIXTURE, bytes]
#                | flip = [FIXTURE, offset] (one byte XORed with 0x10)
# [[entry]]: command (the section of the table), input (what is wrong), args, files
#            (fixtures copied in), stdin (optional), exit, message (stderr; DIR stands for
#            the entry's directory).
"""


def toml_str(s):
    if "\n" in s and "'''" not in s and all(c >= " " or c in "\n\t" for c in s):
        return "'''\n" + s + "'''"
    return json.dumps(s, ensure_ascii=False)


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return toml_str(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(v)


def emit(cat):
    out = [HEADER]
    for name, fx in cat["fixtures"].items():
        out.append(f"\n[fixtures.{json.dumps(name)}]\n")
        for k, v in fx.items():
            out.append(f"{k} = {toml_value(v)}\n")
    for e in cat["entry"]:
        out.append("\n[[entry]]\n")
        for k in ("command", "input", "args", "files", "stdin", "exit", "message"):
            if k in e:
                out.append(f"{k} = {toml_value(e[k])}\n")
    return "".join(out)


def build_fixtures(cat, swerve, base):
    """Creates every fixture in `base` (in catalogue order: later ones may use earlier ones)."""
    env = dict(os.environ, SOURCE_DATE_EPOCH="946684800")
    for name, fx in cat["fixtures"].items():
        target = base / name
        if "text" in fx:
            target.write_text(fx["text"])
        elif "copy" in fx:
            shutil.copyfile(ROOT / fx["copy"], target)
        elif "swerve" in fx:
            r = subprocess.run([swerve, *fx["swerve"]], cwd=base, env=env, capture_output=True, text=True)
            produced = base / fx.get("output", name)
            if r.returncode != 0 or not produced.exists():
                sys.exit(f"bad_input: fixture {name}: swerve {' '.join(fx['swerve'])} exited {r.returncode}: {r.stderr}")
            if produced != target:
                shutil.move(produced, target)
        elif "truncate" in fx:
            src, size = fx["truncate"]
            target.write_bytes((base / src).read_bytes()[:size])
        elif "flip" in fx:
            src, offset = fx["flip"]
            data = bytearray((base / src).read_bytes())
            data[offset] ^= 0x10
            target.write_bytes(bytes(data))
        else:
            sys.exit(f"bad_input: fixture {name}: no text, copy, swerve, truncate or flip")


def listing(d):
    return sorted(str(p.relative_to(d)) for p in d.rglob("*"))


def run_entry(e, swerve, base, work):
    d = Path(tempfile.mkdtemp(dir=work))
    for f in e.get("files", []):
        shutil.copyfile(base / f, d / f)
    before = listing(d)
    r = subprocess.run([swerve, *e["args"]], cwd=d, input=e.get("stdin", ""), capture_output=True, text=True,
                       errors="backslashreplace", timeout=120)
    message = r.stderr.replace(str(d), "DIR")
    if message.endswith("\n"):
        message = message[:-1]
    left = [p for p in listing(d) if p not in before]
    shutil.rmtree(d)
    return r.returncode, message, left


def cell(s):
    return s.replace("|", "\\|").replace("\n", "<br>")


def render(cat):
    out = ["# Bad input: what each command says and its exit code\n\n",
           "Generated from [`tests/bad_input.toml`](../tests/bad_input.toml) by `tests/bad_input.py`; the unit\n",
           "test `bad_input_catalogue` runs every row against the real `swerve` binary and fails if a message,\n",
           "an exit code or this file differs, or if a run leaves any file behind. Every row leaves nothing.\n",
           "Paths in the command lines are relative to the directory the command runs in; `DIR` in a message\n",
           "stands for that directory.\n\n",
           "Exit codes: 2 for bad input (files, values, flags); 1 for an internal error. Command-line syntax\n",
           "errors (unknown option, missing value, a value that is not a number) are bad input too: exit 2,\n",
           "one line, the same as every other.\n"]
    commands = []
    for e in cat["entry"]:
        if e["command"] not in commands:
            commands.append(e["command"])
    for c in commands:
        out.append(f"\n## {c}\n\n| bad input | command line | exit | message (stderr) |\n|---|---|---|---|\n")
        for e in cat["entry"]:
            if e["command"] != c:
                continue
            line = "swerve " + " ".join(a if a and " " not in a else repr(a) for a in e["args"])
            if "stdin" in e:
                line = f"echo {e['stdin'].strip()!r} \\| {line}"
            out.append(f"| {cell(e['input'])} | `{cell(line)}` | {e['exit']} | `{cell(e['message'])}` |\n")
    return "".join(out)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tests/bad_input.py SWERVE [--update]")
    swerve = str(Path(sys.argv[1]).resolve())
    update = "--update" in sys.argv[2:]
    with open(CATALOGUE, "rb") as f:
        cat = tomllib.load(f)
    failures = []
    with tempfile.TemporaryDirectory(prefix="swerve_bad_input_") as work:
        work = Path(work)
        base = work / "fixtures"
        base.mkdir()
        build_fixtures(cat, swerve, base)
        for e in cat["entry"]:
            code, message, left = run_entry(e, swerve, base, work)
            where = f"{e['command']}: {e['input']} ({' '.join(e['args'])})"
            if left:
                failures.append(f"{where}: left {left}")
            if message.count("\n") != 0 or not message:
                failures.append(f"{where}: not one line:\n{message}")
            if code != 2:
                failures.append(f"{where}: exit {code}, expected 2 for bad input")
            if update:
                e["exit"], e["message"] = code, message
            else:
                if code != e.get("exit"):
                    failures.append(f"{where}: exit {code}, catalogue says {e.get('exit')}")
                if message != e.get("message"):
                    failures.append(f"{where}:\n  got      {message!r}\n  expected {e.get('message')!r}")
    if update:
        CATALOGUE.write_text(emit(cat))
        TABLE.write_text(render(cat))
        print(f"bad_input: {len(cat['entry'])} entries written to {CATALOGUE} and {TABLE}")
    elif TABLE.read_text() != render(cat):
        failures.append(f"{TABLE} is not the rendering of {CATALOGUE}: run tests/bad_input.py SWERVE --update")
    for f in failures:
        print("FAIL", f)
    if not update:
        print(f"bad_input: {len(cat['entry'])} entries, {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
