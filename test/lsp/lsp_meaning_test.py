"""`sinew lsp` keeps a model's meaning and its documents straight:
- a rename is refused when it would capture a builtin (`pi`), capture uses of the new name
  that were undefined, trade one error for another, or make the name a function; a harmless
  one is accepted (its prose-mentioning warnings do not count as new);
- one file under two URIs (`/./`, `localhost`, %-escapes, a symlinked folder) is one
  document: its diagnostics go to each URI it is open under, and closing one URI keeps the
  other working;
- a malformed didChange after a valid one (read ahead together) still checks the valid one.
Usage: lsp_meaning_test.py SINEW WORKDIR"""
import json
import os
import shutil
import sys

from lsp_client import Client


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok  ", what)


def errors(published):
    return [d["message"] for d in published["diagnostics"] if d["severity"] == 1]


def published_to(c, uris):
    """The next diagnostics published to each of `uris`, in whatever order they come."""
    got = {}
    while len(got) < len(uris):
        m = c.wait(lambda m: m.get("method") == "textDocument/publishDiagnostics"
                   and m["params"]["uri"] in uris and m["params"]["uri"] not in got)
        got[m["params"]["uri"]] = m["params"]
    return [got[u] for u in uris]


def uri(path):
    return "file://" + str(path)


def opened(c, u, text, version=1):
    c.notify("textDocument/didOpen", {"textDocument": {"uri": u, "languageId": "sinew",
                                                       "version": version, "text": text}})
    return c.diagnostics(u)


def rename(c, u, line, character, name):
    return c.request("textDocument/rename", {"textDocument": {"uri": u},
                                             "position": {"line": line, "character": character},
                                             "newName": name})


def renames(binary, work):
    c = Client(binary)
    c.initialize()
    pi = work / "pi.sinew"
    text = ("let a = 2\nlet b = pi * a\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT (b * 10) 0 0 1\n"
            "T = TENDON A B 60 1e9 0.5\ncase c { load B (1, 0, 0) N }\n")
    opened(c, uri(pi), text)
    for name in ("pi", "true", "mm", "sqrt", "hill", "JOINT"):
        check("error" in rename(c, uri(pi), 0, 4, name), f"rename `a` -> `{name}` refused")
    r = rename(c, uri(pi), 0, 4, "q")  # the model has W1016 "... is a mechanism ...": not new
    check("result" in r and len(r["result"]["changes"][uri(pi)]) == 2, f"a -> q accepted: {r}")
    cap = work / "cap.sinew"
    text = ("A = JOINT 0 0 0 1 /GROUNDED\nC = JOINT 10 0 0 1\nT1 = TENDON A C 9 1e9 0.5\n"
            "T2 = TENDON C Q 9 1e9 0.5\ncase c { load C (1, 0, 0) N }\n")
    opened(c, uri(cap), text)
    r = rename(c, uri(cap), 1, 0, "Q")  # E0205 (T2 joins Q to itself) for the old E0301
    check("error" in r and "E0205" in r["error"]["message"], f"C -> Q trading errors: {r}")
    text = ("A = JOINT 0 0 0 1 /GROUNDED\nC = JOINT 10 0 0 1\nT1 = TENDON A C 9 1e9 0.5\n"
            "T2 = TENDON A Q 9 1e9 0.5\ncase c { load C (1, 0, 0) N }\n")
    c.notify("textDocument/didChange", {"textDocument": {"uri": uri(cap), "version": 2},
                                        "contentChanges": [{"text": text}]})
    c.diagnostics(uri(cap))
    r = rename(c, uri(cap), 1, 0, "Q")  # same error count: the undefined Q would be captured
    check("error" in r, f"C -> Q capturing the undefined uses of Q: {r}")
    check("result" in rename(c, uri(cap), 1, 0, "D"), "C -> D accepted")
    check(c.request("shutdown")["result"] is None, "shutdown")
    c.notify("exit")


def two_uris(binary, work):
    real = work / "real"
    real.mkdir()
    os.symlink(real, work / "link")
    model = real / "m.sinew"
    bad = "A = JOINT 0 0 0 1 /GROUNDED\nT = TENDON A Q 9 1e9 0.5\n"
    good = "A = JOINT 0 0 0 1 /GROUNDED\nQ = JOINT 10 0 0 1\nT = TENDON A Q 9 1e9 0.5\n"
    model.write_text(bad)
    for other in (f"file://{real}/./m.sinew", f"file://localhost{real}/m.sinew",
                  uri(real) + "/%6D.sinew", f"file://{work}/link/m.sinew"):
        c = Client(binary)
        c.initialize()
        u1 = uri(model)
        check(errors(opened(c, u1, bad)), f"{other}: the bad text has an error")
        c.notify("textDocument/didOpen", {"textDocument": {"uri": other, "version": 2,
                                                           "text": good}})
        d1, d2 = published_to(c, [u1, other])
        check(errors(d2) == [] and d2["version"] == 2, f"{other}: opened, no error")
        check(errors(d1) == [], f"{other}: the first URI gets the same diagnostics")
        c.notify("textDocument/didChange", {"textDocument": {"uri": u1, "version": 5},
                                            "contentChanges": [{"text": bad}]})
        msgs = published_to(c, [u1, other])
        check(all(errors(m) and m["version"] == 5 for m in msgs),
              f"{other}: a change under one URI is published to both")
        c.notify("textDocument/didClose", {"textDocument": {"uri": other}})
        check(c.diagnostics(other)["diagnostics"] == [], f"{other}: closing it clears it")
        c.notify("textDocument/didChange", {"textDocument": {"uri": u1, "version": 6},
                                            "contentChanges": [{"text": good}]})
        d1 = c.diagnostics(u1)
        check(errors(d1) == [] and d1["version"] == 6,
              f"{other}: after closing it, changes under the first URI are still checked")
        sym = c.request("textDocument/documentSymbol", {"textDocument": {"uri": u1}})
        check(len(sym["result"]) == 3, f"{other}: the first URI still answers requests")
        check(c.request("shutdown")["result"] is None, "shutdown")
        c.notify("exit")


def malformed_later_change(binary, work):
    c = Client(binary)
    c.initialize()
    model = work / "m8.sinew"
    u = uri(model)
    opened(c, u, "A = JOINT 0 0 0 1 /GROUNDED\nT = TENDON A Q 9 1e9 0.5\n")
    frame = lambda o: b"Content-Length: %d\r\n\r\n" % len(json.dumps(o)) + json.dumps(o).encode()
    good = {"jsonrpc": "2.0", "method": "textDocument/didChange",
            "params": {"textDocument": {"uri": u, "version": 2},
                       "contentChanges": [{"text": "A = JOINT 0 0 0 1 /GROUNDED\n"
                                                   "T = TENDON A ZZ 9 1e9 0.5\n"}]}}
    bad = {"jsonrpc": "2.0", "method": "textDocument/didChange",
           "params": {"textDocument": {"uri": u, "version": 3}, "contentChanges": [{"txt": "x"}]}}
    c.send_raw(frame(good) + frame(bad))  # one write: the server reads both ahead
    d = c.diagnostics(u)
    check(d["version"] == 2 and "ZZ" in d["diagnostics"][0]["message"],
          f"the valid change before a malformed one is checked: {d}")
    check(c.request("shutdown")["result"] is None, "shutdown")
    c.notify("exit")


def main():
    binary, work = sys.argv[1], sys.argv[2]
    import pathlib
    work = pathlib.Path(work).resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    for test in (renames, two_uris, malformed_later_change):
        test(binary, work)
        print(f"{test.__name__}: ok")


if __name__ == "__main__":
    main()
