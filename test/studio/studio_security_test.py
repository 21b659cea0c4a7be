#!/usr/bin/env python3
"""`sinew studio` refuses what it must (docs/studio.md, "Security"): a foreign Host (DNS
rebinding), a foreign Origin, a missing or wrong token, a path outside the given files and
their imports; a second studio on the same port says so (E0040); SIGINT stops it cleanly.

usage: studio_security_test.py SINEW SOURCE_ROOT WORKDIR
"""
import http.client
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import threading

SINEW, ROOT, WORK = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
FAILURES = []


def expect(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok or not detail else f" ({detail})"))
    if not ok:
        FAILURES.append(what)


def start(model, port="0", more=()):
    proc = subprocess.Popen([SINEW, "studio", str(model), *map(str, more), "--port", port,
                             "--no-open"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    m = re.search(r"http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+)", line)
    if not m:
        proc.kill()
        raise SystemExit(f"no URL printed: {line!r} {proc.stderr.read()}")
    return proc, int(m.group(1)), m.group(2)


def request(port, method, path, headers=None, body=None):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
    headers = dict(headers or {})
    headers.setdefault("Host", f"127.0.0.1:{port}")
    if body is not None:
        body = body if isinstance(body, bytes) else json.dumps(body).encode()
        headers["Content-Type"] = "application/json"
        headers["Content-Length"] = str(len(body))
    for k, v in headers.items():
        conn.putheader(k, v)
    conn.endheaders(body)
    res = conn.getresponse()
    data = res.read().decode(errors="replace")
    conn.close()
    return res.status, res.getheader("Set-Cookie") or "", data


def reference_tables():
    """The compare view's reference table is a given `.csv` FILE, read through /api/file like
    a model: that one is readable, a table beside it that was not given is refused."""
    model = WORK / "finger.sinew"
    table = WORK / "paper_table.csv"
    shutil.copy(ROOT / "studies/extensor/paper_table.csv", table)
    stray = WORK / "stray.csv"
    stray.write_text("case,inputs,element,model1_N,model2_N,pct_change\n")
    proc, port, token = start(model, more=[table])
    tok = {"X-Sinew-Token": token}
    try:
        status, _, body = request(port, "GET", "/api/files", tok)
        listed = [f["path"] for f in json.loads(body)["files"]] if status == 200 else []
        expect("a given reference table is listed with the model",
               [os.path.basename(p) for p in listed] == ["finger.sinew", "paper_table.csv"])
        status, _, body = request(port, "GET", f"/api/file?path={table}", tok)
        expect("read of the given reference table: 200, its text",
               status == 200 and json.loads(body)["text"] == table.read_text())
        expect("read of a reference table not given: 403",
               request(port, "GET", f"/api/file?path={stray}", tok)[0] == 403)
        expect("the reference table without the token: 403",
               request(port, "GET", f"/api/file?path={table}")[0] == 403)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=20)


def hostile():
    """Bodies and paths a token holder may send: JSON nested 100 000 deep (a stack overflow
    once), an import of a non-model file or of one the text alone names, concurrent saves, a
    symlink planted at a save's temporary name, a position past any literal's range."""
    d = WORK / "hostile"
    d.mkdir()
    model = d / "m.sinew"
    model.write_text('import "lib.sinew"\nimport "data.txt"\nA = JOINT 0 0 0 1\n')
    (d / "lib.sinew").write_text("% a library\n")
    (d / "data.txt").write_text("not a model\n")
    (d / "secret.sinew").write_text("% named by a request's text only\n")
    victim = d / "victim.txt"
    victim.write_text("precious\n")
    proc, port, token = start(model)
    tok = {"X-Sinew-Token": token}
    try:
        n = 100000
        for endpoint, field in [("/api/solve", "variants"), ("/api/solve", "sets"),
                                ("/api/check", "junk"), ("/api/move", "position_mm")]:
            body = (b'{"path":"' + str(model).encode() + b'","text":"","' + field.encode() +
                    b'":{"x":' + b"[" * n + b"]" * n + b"}}")
            status, _, text = request(port, "POST", endpoint, tok, body)
            expect(f"{endpoint} with {field} nested {n} deep: 400", status == 400
                   and "levels deep" in text, f"{status} {text[:80]}")
        expect("... and the studio is still up", request(port, "GET", "/api/files", tok)[0] == 200)
        status, _, _ = request(port, "GET", f"/api/file?path={d / 'lib.sinew'}", tok)
        expect("read of a .sinew import of the given file on disk: 200", status == 200)
        status, _, _ = request(port, "GET", f"/api/file?path={d / 'data.txt'}", tok)
        expect("read of an import that is not a .sinew file: 403", status == 403)
        for path in ["/etc/passwd", str(d / "secret.sinew")]:
            request(port, "POST", "/api/check", tok,
                    {"path": str(model), "text": f'import "{path}"\n'})
            status, _, _ = request(port, "GET", f"/api/file?path={path}", tok)
            expect(f"read of {path} after a check whose text imports it: 403", status == 403)
        for x in (1e300, float("inf")):
            status, _, _ = request(port, "POST", "/api/move", tok,
                                   json.dumps({"path": str(model), "text": model.read_text(),
                                               "node": "A", "position_mm": [x, 0, 0]}).encode())
            expect(f"move to x = {x} mm: 400", status == 400)
        os.symlink(victim, f"{model}.tmp-{proc.pid}")  # the name saves used to write through
        texts = [f"% writer {i}\n" + f"% pad {i}\n" * 20000 for i in range(4)]
        statuses, whole = [], []
        def save(i):
            statuses.append(request(port, "POST", "/api/save", tok,
                                    {"path": str(model), "text": texts[i]})[0])
        for _ in range(5):
            threads = [threading.Thread(target=save, args=(i,)) for i in range(4)]
            [t.start() for t in threads]
            [t.join() for t in threads]
            whole.append(model.read_text() in texts)
        expect("20 concurrent saves of one file: all 200", statuses == [200] * 20, str(statuses))
        expect("... and the file holds one whole text after each round", all(whole))
        expect("a symlink planted at the old temporary name is not written through",
               victim.read_text() == "precious\n")
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=20)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    model = WORK / "finger.sinew"
    shutil.copy(ROOT / "studies/extensor/finger.sinew", model)
    other = WORK / "other.sinew"
    other.write_text("% not given to the studio\n")
    proc, port, token = start(model)
    tok = {"X-Sinew-Token": token}
    try:
        status, cookie, _ = request(port, "GET", f"/?token={token}")
        expect("the printed URL loads the page (200) and sets the cookie",
               status == 200 and f"sinew_studio_{port}={token}" in cookie)
        status, _, _ = request(port, "GET", "/api/files",
                               {"Cookie": f"sinew_studio_{port}={token}"})
        expect("the cookie lets the API in", status == 200)
        expect("no token: 403", request(port, "GET", "/api/files")[0] == 403)
        expect("no token for the page: 403", request(port, "GET", "/")[0] == 403)
        expect("a wrong token: 403",
               request(port, "GET", "/api/files", {"X-Sinew-Token": "0" * 32})[0] == 403)
        expect("a foreign Host (DNS rebinding): 403",
               request(port, "GET", f"/?token={token}", {"Host": f"evil.example:{port}"})[0] == 403)
        expect("a foreign Host with the token header: 403",
               request(port, "GET", "/api/files", {**tok, "Host": "evil.example"})[0] == 403)
        expect("a foreign Origin: 403",
               request(port, "POST", "/api/check", {**tok, "Origin": "http://evil.example"},
                       {"path": str(model), "text": ""})[0] == 403)
        expect("the studio's own Origin: 200",
               request(port, "POST", "/api/check", {**tok, "Origin": f"http://127.0.0.1:{port}"},
                       {"path": str(model), "text": model.read_text()})[0] == 200)
        for bad in ["/etc/passwd", str(other), str(WORK / ".." / "x.sinew"), ""]:
            expect(f"read of {bad!r}: 403",
                   request(port, "GET", f"/api/file?path={bad}", tok)[0] == 403)
        expect("read of the given file by another spelling: 200",
               request(port, "GET", f"/api/file?path={WORK}/../{WORK.name}/finger.sinew", tok)[0] == 200)
        expect("save to a file not given: 403",
               request(port, "POST", "/api/save", tok, {"path": str(other), "text": "x"})[0] == 403)
        expect("check of a file not given: 403",
               request(port, "POST", "/api/check", tok, {"path": str(other), "text": "x"})[0] == 403)
        expect("solve of a file not given: 403",
               request(port, "POST", "/api/solve", tok, {"path": "/etc/passwd", "text": "x"})[0] == 403)
        expect("move in a file not given: 403",
               request(port, "POST", "/api/move", tok,
                       {"path": str(other), "text": "x", "node": "A", "position_mm": [0, 0, 0]})[0] == 403)
        status, _, body = request(port, "POST", "/api/move", tok,
                               {"path": str(model), "text": model.read_text(), "node": "MC0",
                                "position_mm": [1, 2, 3]})
        expect("move of a computed node: 200, refused with the reason, no edits",
               status == 200 and "cannot be moved" in json.loads(body)["refusal"]
               and json.loads(body)["edits"] == [])
        expect("a page file outside web/: 404",
               request(port, "GET", "/..%2F..%2Fetc%2Fpasswd", tok)[0] in (400, 404))
        expect("other.sinew is untouched", other.read_text() == "% not given to the studio\n")
        second = subprocess.run([SINEW, "studio", str(model), "--port", str(port), "--no-open"],
                                capture_output=True, text=True, timeout=30)
        expect("a second studio on the same port: exit 2 with E0040",
               second.returncode == 2 and "E0040" in second.stderr)
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            code = proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            code = None
    err = proc.stderr.read()
    expect("SIGINT stops it cleanly (exit 0, `stopped`)", code == 0 and "stopped" in err,
           f"exit {code}, stderr {err!r}")
    missing = subprocess.run([SINEW, "studio", str(WORK / "nope.sinew"), "--no-open"],
                             capture_output=True, text=True, timeout=30)
    expect("a missing file: exit 2, E0001", missing.returncode == 2 and "E0001" in missing.stderr)
    reference_tables()
    hostile()
    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
