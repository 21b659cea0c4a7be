#!/usr/bin/env python3
"""`sinew completion bash|zsh|fish|man`: each script parses in its shell (zsh and fish when
installed), names every command and every option of `sinew COMMAND --help`, and bash completes
as a user types; the man page renders without a groff warning and lists the same.

usage: completion_test.py SINEW WORK
"""
import re
import shutil
import subprocess
import sys

import harness

SINEW, WORK = harness.setup(sys.argv, ("SINEW", "WORK"))
failures, check = harness.failures, harness.check


def run(*args, **kw):
    return subprocess.run(list(map(str, args)), capture_output=True, text=True, **kw)


def commands_and_options():
    """From `sinew help` and `sinew help COMMAND`: what the scripts must name."""
    top = run(SINEW, "help").stdout
    names = re.findall(r"^  (\w+) ", top.split("Subcommands:")[-1], re.M)
    options = {}
    for n in names:
        text = run(SINEW, "help", n).stdout
        options[n] = set(re.findall(r"(?<![\w-])(--[a-z][\w-]*|-[A-Za-z])\b", text.split("Options:")[-1]))
    return names, options


def bash_complete(script, words):
    line = " ".join(words)
    prog = (f"source {script}; COMP_WORDS=({line}); COMP_CWORD={len(words) - 1}; _sinew; "
            'printf "%s\\n" "${COMPREPLY[@]}"')
    return run("bash", "-c", prog).stdout.split()


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    names, options = commands_and_options()
    check(len(names) >= 9 and "completion" in names, f"commands from `sinew help`: {names}")
    scripts = {}
    for shell in ["bash", "zsh", "fish", "man"]:
        p = run(SINEW, "completion", shell)
        check(p.returncode == 0 and p.stdout, f"sinew completion {shell}: exit {p.returncode}")
        scripts[shell] = WORK / f"sinew.{shell}"
        scripts[shell].write_text(p.stdout)
        for n in names:
            check(re.search(rf"\b{n}\b", p.stdout), f"{shell}: no command {n}")
            for o in options[n]:
                if shell == "fish":  # `-l resume`, `-s o`
                    o = ("-l " + o[2:]) if o.startswith("--") else ("-s " + o[1:])
                if shell == "man":
                    o = o.replace("-", "\\-")
                check(o in p.stdout, f"{shell}: {n} lacks {o}")
    check(run("bash", "-n", scripts["bash"]).returncode == 0, "bash -n fails")
    check(bash_complete(scripts["bash"], ["sinew", "ch"]) == ["check"], "sinew ch<TAB>")
    check("--resume" in bash_complete(scripts["bash"], ["sinew", "batch", "--res"]),
          "sinew batch --res<TAB>")
    check("--case" in bash_complete(scripts["bash"], ["sinew", "run", "--"]), "sinew run --<TAB>")
    for shell, syntax in [("zsh", ["zsh", "-n"]), ("fish", ["fish", "--no-execute"])]:
        if shutil.which(shell):
            p = run(*syntax, scripts[shell])
            check(p.returncode == 0, f"{shell} cannot parse its script: {p.stderr}")
        else:
            print(f"note: {shell} is not installed: its script's syntax is not checked")
    if shutil.which("groff"):
        p = run("groff", "-man", "-Tutf8", "-ww", "-z", scripts["man"])
        check(p.returncode == 0 and not p.stderr, f"groff warns: {p.stderr}")
    else:
        print("note: groff is not installed: the man page is not rendered")
    p = run(SINEW, "completion", "tcsh")
    check(p.returncode == 2, f"an unknown shell: exit {p.returncode}")
    out = WORK / "sinew.1"
    p = run(SINEW, "completion", "man", "-o", out)
    check(p.returncode == 0 and out.read_text() == scripts["man"].read_text(), "-o FILE")
    p = run(SINEW, "completion", "man", "-o", WORK / "no" / "such" / "dir" / "sinew.1")
    check(p.returncode == 2 and "E0006" in p.stderr, f"-o into a missing folder: {p.returncode}")
    return harness.report()


if __name__ == "__main__":
    sys.exit(main())
