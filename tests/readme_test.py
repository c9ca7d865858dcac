#!/usr/bin/env python3
"""Keeps the README's example comments true: runs the cheap `build/ksobi ...` commands of its
```sh blocks, in order, and compares the figures in their `# ...` comments with what the
commands print, within the precision the comment gives (2.23 is 2.225 .. 2.235).

usage: readme_test.py KSOBI_BINARY REPO_ROOT

A cheap command (its verb in CHEAP) whose comment holds a figure needs a rule in RULES; a
command that needs a server or minutes (serve, transfer, optimize, ...) is not run.
"""
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# verbs cheap enough to run here (each takes a few seconds on the 2-core machine); a command
# with a server (--sim simspark://, $port) is not run
CHEAP = {("skill", "run"), ("skill", "mirror"), ("observe",), ("reduce",), ("evaluate",),
         ("rules", "charging")}

NUM = r"(-?\d+(?:\.\d+)?)"

# (verb, the comment's figures, the same figures in the command's output); the groups pair up
# in order
RULES = [
    (("skill", "run"),
     r"(stayed up|fell); ball at \(" + NUM + ", " + NUM + r"\)",
     r"(stayed up|fell)\b.*?ball at \(" + NUM + ", " + NUM + r"\)"),
    (("reduce",),
     NUM + " angles -> " + NUM + " parameters \\+ " + NUM,
     r"^angles: .* = " + NUM + r"$.*^  angle parameters: " + NUM + "$.*^  start pose parameters: " +
     NUM + "$"),
    (("rules", "charging"),
     r"(charged|not charged) after " + NUM + r" s \(contact at " + NUM + " s, " + NUM +
     r" m/s\), walker at \(" + NUM + ", " + NUM + r"\)",
     r"(charged|not charged) after " + NUM + r" s \(contact at " + NUM + " s, " + NUM +
     r" m/s\), walker at \(" + NUM + ", " + NUM + r"\)"),
    (("observe",),
     r"sample every " + NUM + " cycles",
     r"sampled every " + NUM + ":"),
]


def commands(readme):
    """(line number, command text, comment or '') of every command in the ```sh blocks."""
    out, block, pending, first = [], False, "", 0
    for n, line in enumerate(open(readme, encoding="utf-8"), 1):
        line = line.rstrip("\n")
        if line.startswith("```"):
            block = line.strip() == "```sh" and not block
            continue
        if not block:
            continue
        if not pending:
            first = n
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        text = pending + line
        pending = ""
        code, _, comment = text.partition("  #")
        out.append((first, code.strip(), comment.strip()))
    return out


def verb(words):
    for v in sorted(CHEAP, key=len, reverse=True):
        if tuple(words[1:1 + len(v)]) == v:
            return v
    return None


def same(shown, got):
    """`got` (printed) equals the figure `shown` within `shown`'s precision."""
    if not re.fullmatch(NUM, shown):
        return shown == got
    decimals = len(shown.split(".")[1]) if "." in shown else 0
    return abs(float(got) - float(shown)) <= 0.5 * 10 ** -decimals + 1e-9


def main():
    ksobi, root = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="readme_test.")
    failures, checked, t0 = [], 0, time.time()
    for n, code, comment in commands(f"{root}/README.md"):
        words = shlex.split(code) if code else []
        if not words or words[0] != "build/ksobi":
            continue
        v = verb(words)
        if v is None or any("simspark://" in w or "$" in w for w in words):
            continue
        args = [ksobi] + [w.replace("/tmp/", tmp + "/") for w in words[1:]]
        r = subprocess.run(args, cwd=root, capture_output=True, text=True)
        where = f"README.md:{n}: {code}"
        if r.returncode != 0:
            failures.append(f"{where}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
            continue
        rules = [(c, o) for rv, c, o in RULES if rv == v and re.search(c, comment)]
        if not rules:
            if re.search(r"\d", comment):
                failures.append(f"{where}: the comment '{comment}' has figures no rule checks")
            continue
        for c, o in rules:
            want = re.search(c, comment).groups()
            m = re.search(o, r.stdout + r.stderr, re.S | re.M)
            if not m:
                failures.append(f"{where}: the output has no '{o}':\n{r.stdout[-500:]}")
                continue
            got = m.groups()
            checked += 1
            if not all(same(w, g) for w, g in zip(want, got)):
                failures.append(f"{where}: the comment says {want}, the command prints {got}")
    shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print(f"readme_test: {checked} comment(s) checked, {len(failures)} failure(s), "
          f"{time.time() - t0:.0f} s")
    sys.exit(1 if failures or checked == 0 else 0)


if __name__ == "__main__":
    main()
