#!/usr/bin/env python3
"""Runs the code blocks of one markdown file, as a reader would type them, against a built tree.

    run_blocks.py FILE.md --seahop build/cli/seahop --pythonpath build/python [--python /usr/bin/python3]

Every fenced block needs a language. Blocks in sh, bash, console (`$ ` lines) and python run in order, in
one scratch folder per markdown file (so that a later block finds what an earlier one wrote), with
`seahop` (and `./build/cli/seahop`) the command of this build and the Python module of this build on
PYTHONPATH; each must exit 0. In a python block, a comment that names an expression such as
`# b["boundary"]["vertices"]: N x 2` is evaluated after the block, and the shape it states is checked; a
comment `# (40, 50) arrays` after an expression checks the shape of its arrays. A console block's expected
output lines `"key": value` must equal the command's JSON output.

An HTML comment on the line just before a block changes how it is run, and says so in the markdown:
  <!-- docs-test: not run (WHY) -->                     the block is not run (it installs, needs root, ...)
  <!-- docs-test: --OPT VALUE (WHY) -->                 --OPT (or -O) gets VALUE in every command that has it
  <!-- docs-test: seahop CMD: --OPT VALUE (WHY) -->     --OPT is set to VALUE on every `seahop CMD` line
  <!-- docs-test: KEY=VALUE (WHY) -->                   python: the keyword KEY= gets VALUE
A reduction that changes nothing fails, so that a marker cannot outlive its block.
"""
import argparse
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

RUN = {"sh", "bash", "console", "python"}
SHOWN = {"text", "yaml", "json", "keys", "cmake"}
FENCE = re.compile(r"^(\s*)(```+)(\S*)(?:\s+\S.*)?$")
MARKER = re.compile(r"^\s*<!--\s*docs-test:\s*(.*?)\s*-->\s*$")
TIMEOUT = 300  # seconds for one command; a hang fails the test instead of holding up the suite


class Block:
    def __init__(self, line, lang, text, marker):
        self.line, self.lang, self.text, self.marker = line, lang, text, marker


def blocks(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            if re.match(r"^ {4,}(\$ )?(seahop|mpirun|python3?) ", lines[i]) and (i == 0 or not lines[i - 1].strip()):
                out.append(Block(i + 1, "indented", lines[i].strip(), None))
            i += 1
            continue
        indent, ticks, lang = m.groups()
        start = i + 1
        j = start
        while j < len(lines) and not (lines[j].strip() == ticks and lines[j].startswith(indent)):
            j += 1
        if j == len(lines):
            raise SystemExit("%s:%d: code block without its closing fence" % (path, start))
        text = "\n".join(l[len(indent):] if l.startswith(indent) else l.lstrip() for l in lines[start:j])
        k = i - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        marker = MARKER.match(lines[k]).group(1) if k >= 0 and MARKER.match(lines[k]) else None
        out.append(Block(start, lang, text, marker))
        i = j + 1
    return out


def split_marker(marker):
    """'--grid 11x11 (why)' -> ('--grid 11x11', 'why')."""
    m = re.match(r"^(.*?)\s*\((.*)\)$", marker)
    if not m or not m.group(2).strip():
        raise ValueError("expected 'REDUCTION (WHY)', got %r" % marker)
    return m.group(1), m.group(2)


def set_option(words, opt, value, add):
    """The command's words with --opt's value replaced (or added when add); None if nothing changed."""
    for n, w in enumerate(words):
        if w == opt and n + 1 < len(words):
            return words[:n + 1] + [value] + words[n + 2:]
        if w.startswith(opt + "="):
            return words[:n] + [opt + "=" + value] + words[n + 1:]
    return words + [opt, value] if add else None


def reduce_shell(lines, reduction):
    """Applies one '[seahop CMD:] --OPT VALUE' to the command lines; fails if it changes none."""
    m = re.match(r"^(?:seahop ([\w -]+):\s*)?(--?[\w-]+)\s+(\S+)$", reduction)
    if not m:
        raise ValueError("expected '[seahop CMD:] --OPT VALUE', got %r" % reduction)
    cmd, opt, value = m.groups()
    changed, out = 0, []
    for line in lines:
        code, _, comment = line.partition(" #")
        words = shlex.split(code)
        at = words.index("seahop") if "seahop" in words else -1
        applies = at >= 0 and (cmd is None or " ".join(words[at + 1:]).startswith(cmd + " ") or
                               " ".join(words[at + 1:]) == cmd)
        new = set_option(words, opt, value, add=cmd is not None) if applies else None
        if new is None:
            out.append(line)
        else:
            changed += 1
            out.append(" ".join(shlex.quote(w) for w in new))
    if not changed:
        raise ValueError("the reduction %r changes no command of the block" % reduction)
    return out


def reduce_python(text, reduction):
    m = re.match(r"^(\w+)=(.+)$", reduction)
    if not m:
        raise ValueError("expected 'KEY=VALUE' in a python block, got %r" % reduction)
    key, value = m.groups()
    new, n = re.subn(r"\b%s=(\"[^\"]*\"|'[^']*'|[^,)\s]+)" % key, "%s=%s" % (key, value), text)
    if not n:
        raise ValueError("the reduction %r changes no call of the block" % reduction)
    return new


def shell_lines(text):
    """The commands of a sh block: comment lines dropped, backslash continuations joined."""
    out, cur = [], ""
    for raw in text.split("\n"):
        line = raw.rstrip()
        if cur:
            line = cur + " " + line.lstrip()
            cur = ""
        if line.endswith("\\"):
            cur = line[:-1]
            continue
        if line.strip() and not line.lstrip().startswith("#"):
            out.append(line.strip())
    return out


def console_steps(text):
    """A console block: [(command, expected output lines)]."""
    steps = []
    for line in text.split("\n"):
        if line.startswith("$ "):
            steps.append((line[2:], []))
        elif steps:
            steps[-1][1].append(line)
    return steps


def check_console_output(expected, stdout):
    """Each '"key": value' line shown must be what the command printed (a JSON object)."""
    shown = [l.strip().rstrip(",") for l in expected if re.match(r'^\s*"[^"]+":', l)]
    if not shown:
        return []
    try:
        got = json.loads(stdout)
    except ValueError:
        return ["the output is not the JSON object the block shows"]
    errors = []
    for item in shown:
        try:
            key, value = json.loads("{%s}" % item).popitem()
        except ValueError:
            errors.append("the shown line %r is not one JSON key and value" % item)
            continue
        if key not in got:
            errors.append("the block shows %r, which the command does not print" % key)
        elif got[key] != value:
            errors.append("the block shows %s, the command prints %s" % (item, json.dumps(got[key])))
    return errors


PY_NAMED = re.compile(r"\b([A-Za-z_]\w*(?:\[[^\]\n]+\])+(?:\.\w+)*)(?::\s*(\w+ x \w+(?: x \w+)*))?")
PY_SHAPE = re.compile(r"^\s*\((\d+(?:,\s*\d+)*)\)\s+arrays?\b")


def python_checks(text):
    """The checks the comments of a python block state: [(line offset, expression, shape or None)]."""
    checks = []
    for n, line in enumerate(text.split("\n")):
        code, hash_, comment = line.partition("#")
        if not hash_:
            continue
        m = PY_SHAPE.match(comment)
        if m:  # '# (40, 50) arrays' after an expression: the arrays it evaluates to have this shape
            shape = [int(d) for d in m.group(1).split(",")]
            checks.append((n, "__shape_of__:" + code.strip(), shape))
            continue
        for name, shape in PY_NAMED.findall(comment):
            checks.append((n, name, shape.split(" x ") if shape else None))
    return checks


HARNESS = r"""
import json, sys
import numpy as np
src, where, checks = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
ns = {"__name__": "__main__"}
exec(compile(open(src).read(), where, "exec"), ns)
bad = []
def shape_ok(a, want, dims):
    s = np.shape(a)
    if len(s) != len(want):
        return False
    for got, w in zip(s, want):
        if isinstance(w, int) or str(w).isdigit():
            if got != int(w): return False
        elif dims.setdefault(w, got) != got: return False
    return True
for line, expr, shape in checks:
    at = "%s:%d" % (where.split(":")[0], int(where.split(":")[1]) + line)
    values = None
    try:
        if expr.startswith("__shape_of__:"):
            v = eval(expr[len("__shape_of__:"):], ns)
            values = [x if isinstance(x, np.ndarray) else np.empty(x) for x in (v if isinstance(v, tuple) else (v,))
                      if isinstance(x, np.ndarray) or (isinstance(x, tuple) and all(isinstance(d, int) for d in x))]
            if not values: bad.append("%s: %s: no arrays or shapes to be %s" % (at, expr[13:], shape))
        else:
            values = [eval(expr, ns)]
    except Exception as e:
        bad.append("%s: the comment names %s: %s: %s" % (at, expr, type(e).__name__, e)); continue
    if shape is not None:
        for v in values:
            if not shape_ok(v, shape, {}):
                bad.append("%s: %s has shape %s, the comment says %s" % (at, expr.replace("__shape_of__:", ""),
                           np.shape(v), " x ".join(map(str, shape))))
for b in bad: print(b, file=sys.stderr)
sys.exit(1 if bad else 0)
"""


def run(cmd, cwd, env, shell=True):
    try:
        return subprocess.run(["bash", "-o", "pipefail", "-c", cmd] if shell else cmd, cwd=cwd, env=env,
                              capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(cmd, 124, "", "timed out after %d s" % TIMEOUT)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("markdown")
    ap.add_argument("--seahop", required=True)
    ap.add_argument("--pythonpath", required=True)
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder (printed)")
    a = ap.parse_args()
    md = os.path.abspath(a.markdown)
    root = os.path.dirname(md) if os.path.basename(os.path.dirname(md)) != "docs" else os.path.dirname(os.path.dirname(md))
    name = os.path.relpath(md, root)
    scratch = tempfile.mkdtemp(prefix="docs-test-")
    bindir = os.path.join(scratch, ".bin")
    os.mkdir(bindir)
    os.symlink(os.path.abspath(a.seahop), os.path.join(bindir, "seahop"))
    os.symlink(os.path.abspath(a.python), os.path.join(bindir, "python3"))
    for d in ("examples", "scripts", "tests"):  # inputs the docs name by their repository path (read only)
        os.symlink(os.path.join(root, d), os.path.join(scratch, d))
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"], PAGER="cat",
               PYTHONPATH=os.path.abspath(a.pythonpath), PYTHONDONTWRITEBYTECODE="1",
               # Open MPI in a container, as docs/sweep.md shows: root may start ranks, more ranks than cores
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    failures, ran = [], 0
    try:
        for b in blocks(md):
            where = "%s:%d" % (name, b.line)
            if b.lang == "indented":
                failures.append("%s: an indented command: a fenced ```sh block is run by this test" % where)
                continue
            if not b.lang:
                failures.append("%s: a code block without a language (sh, python, console, or text, yaml, ... "
                                "for one that is shown, not run)" % where)
                continue
            if b.lang not in RUN | SHOWN:
                failures.append("%s: unknown block language %r" % (where, b.lang))
                continue
            try:
                reduction, why = split_marker(b.marker) if b.marker else (None, None)
                if reduction == "not run":
                    print("%s: not run (%s)" % (where, why))
                    continue
                if b.lang in SHOWN:
                    if reduction:
                        failures.append("%s: a docs-test marker on a %s block, which is not run" % (where, b.lang))
                    continue
                ran += 1
                errors = run_block(b, reduction, scratch, env, a.python, where)
            except ValueError as e:
                errors = ["docs-test marker: %s" % e]
            failures += ["%s: %s" % (where, e) for e in errors]
            print("%s: %s %s%s" % (where, b.lang, "FAILED" if errors else "ok",
                                   " (reduced: %s)" % reduction if reduction else ""))
    finally:
        if a.keep:
            print("scratch folder:", scratch)
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    for f in failures:
        print(f, file=sys.stderr)
    print("%s: %d blocks run, %d failures" % (name, ran, len(failures)))
    return 1 if failures else 0


def run_block(b, reduction, scratch, env, python, where):
    if b.lang == "python":
        text = reduce_python(b.text, reduction) if reduction else b.text
        src = os.path.join(scratch, ".block_%d.py" % b.line)
        open(src, "w").write(text + "\n")
        r = run([python, "-c", HARNESS, src, where, json.dumps(python_checks(text))], scratch, env, shell=False)
        return [] if r.returncode == 0 else ["python exits %d:\n%s" % (r.returncode, r.stderr.strip()[-3000:])]
    if b.lang == "console":
        steps = console_steps(b.text)
    else:
        steps = [(l, []) for l in shell_lines(b.text)]
    cmds = [c.replace("./build/cli/seahop", "seahop") for c, _ in steps]
    if reduction:
        cmds = reduce_shell(cmds, reduction)
    errors = []
    for cmd, (_, expected) in zip(cmds, steps):
        start = time.monotonic()
        r = run(cmd, scratch, env)
        print("  %6.1f s  %s" % (time.monotonic() - start, cmd))
        if r.returncode != 0:
            errors.append("`%s` exits %d:\n%s" % (cmd, r.returncode, (r.stderr or r.stdout).strip()[-3000:]))
            break  # the next commands may need what this one writes
        errors += ["`%s`: %s" % (cmd, e) for e in check_console_output(expected, r.stdout)]
    return errors


if __name__ == "__main__":
    sys.exit(main())
