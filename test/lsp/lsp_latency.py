"""Measures how long `sinew lsp` takes to publish diagnostics after a didChange (docs/lsp.md).
Not a test: timings depend on the machine. Usage:
  python3 test/lsp/lsp_latency.py build/release/bin/sinew [MODEL] [N]
MODEL defaults to studies/extensor/finger.sinew; N (default 50) changes are sent one after the
other, each waiting for its diagnostics. Prints the median, 90th percentile and maximum."""
import os
import pathlib
import statistics
import sys
import time

from lsp_client import Client


def cpu_seconds(pid):
    """User + system CPU time of a process (Linux /proc), seconds."""
    fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main():
    binary = sys.argv[1]
    root = pathlib.Path(__file__).resolve().parents[2]
    model = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else
                         root / "studies/extensor/finger.sinew").resolve()
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    text = model.read_text(encoding="utf-8")
    uri = model.as_uri()
    c = Client(binary)
    c.initialize()
    start = time.perf_counter()
    c.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "languageId": "sinew",
                                                       "version": 1, "text": text}})
    c.diagnostics(uri)
    opened = time.perf_counter() - start
    cpu_before = cpu_seconds(c.proc.pid)
    times = []
    for version in range(2, n + 2):
        edited = text + f"\n% edit {version}\n"  # a change the compiler must read again
        start = time.perf_counter()
        c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                            "contentChanges": [{"text": edited}]})
        d = c.wait(lambda m: m.get("method") == "textDocument/publishDiagnostics" and
                   m["params"]["uri"] == uri and m["params"].get("version") == version)
        times.append(time.perf_counter() - start)
    cpu = (cpu_seconds(c.proc.pid) - cpu_before) / n
    c.request("shutdown")
    c.notify("exit")
    c.proc.wait(timeout=30)
    ms = sorted(t * 1000 for t in times)
    print(f"{model.name}: {len(text.splitlines())} lines, {len(d['params']['diagnostics'])} "
          f"diagnostics; didOpen {opened * 1000:.1f} ms")
    print(f"didChange -> publishDiagnostics over {n} changes: median {statistics.median(ms):.1f} "
          f"ms, p90 {ms[int(0.9 * (len(ms) - 1))]:.1f} ms, max {ms[-1]:.1f} ms; server CPU "
          f"{cpu * 1000:.1f} ms per change")


if __name__ == "__main__":
    main()
