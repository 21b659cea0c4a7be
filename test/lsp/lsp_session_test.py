"""A whole LSP session against `sinew lsp`: initialize, diagnostics on open (two errors, one
after non-ASCII text on its line, one in an imported file), a change that fixes one, hover,
definition into an imported file, references, documentSymbol, completion, rename, shutdown,
exit. Usage: lsp_session_test.py SINEW WORKDIR"""
import json
import os
import subprocess
import pathlib
import sys

from lsp_client import Client

PARTS = """% parts imported by main.sinew
P = JOINT 10 10 0 1 /GROUNDED
let span = 20 mm
X = JOINT 0 0 0 1 oops=1
"""

MAIN = """import "parts.sinew"
% the LSP session's model
let L = 12 mm
param stiff = 1 GPa
A = JOINT 0 0 0 1 /GROUNDED
B = JOINT 10 0 0 1
T1 = TENDON A B L stiff 0.5
let s = "café ☃ 𝄞"; let bad = nope
T2 = TENDON B Q 10 1e9 0.5
T3 = TENDON B P span 1e9 0.5
case I {
  load B (0, -1, 0) N
}
"""


def utf16(text):
    return len(text.encode("utf-16-le")) // 2


def where(text, needle, nth=0):
    """(line, UTF-16 character) of the nth occurrence of needle."""
    at = -1
    for _ in range(nth + 1):
        at = text.index(needle, at + 1)
    line = text.count("\n", 0, at)
    start = text.rfind("\n", 0, at) + 1
    return line, utf16(text[start:at])


def rng(text, needle, nth=0):
    line, ch = where(text, needle, nth)
    return {"start": {"line": line, "character": ch},
            "end": {"line": line, "character": ch + utf16(needle)}}


def pos(text, needle, nth=0, into=0):
    line, ch = where(text, needle, nth)
    return {"line": line, "character": ch + into}


def index_of(text, position):
    """The str index of an LSP position (UTF-16 characters) in text."""
    starts = [0] + [i + 1 for i, ch in enumerate(text) if ch == "\n"]
    at = starts[min(position["line"], len(starts) - 1)]
    units = 0
    while units < position["character"] and at < len(text) and text[at] != "\n":
        units += utf16(text[at])
        at += 1
    return at


def apply_edits(text, edits):
    """The text with the (non-overlapping) LSP edits applied, last first."""
    spans = [(index_of(text, e["range"]["start"]), index_of(text, e["range"]["end"]),
              e["newText"]) for e in edits]
    for begin, end, new in sorted(spans, reverse=True):
        text = text[:begin] + new + text[end:]
    return text


def errors(params):
    return sorted((d["code"], d["range"]["start"]["line"], d["range"]["start"]["character"],
                   d["range"]["end"]["character"])
                  for d in params["diagnostics"] if d["severity"] == 1)


def check(condition, what):
    if not condition:
        raise AssertionError(what)


def main():
    binary, work = sys.argv[1], pathlib.Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    (work / "parts.sinew").write_text(PARTS, encoding="utf-8")
    (work / "main.sinew").write_text("% on disk: replaced by the editor's buffer\n")
    main_uri = (work / "main.sinew").resolve().as_uri()
    parts_uri = (work / "parts.sinew").resolve().as_uri()
    c = Client(binary, cwd=str(work))
    init = c.initialize(work.resolve().as_uri())["result"]
    caps = init["capabilities"]
    check(caps["textDocumentSync"]["change"] == 1, "full sync")
    for cap in ("hoverProvider", "definitionProvider", "referencesProvider",
                "documentSymbolProvider", "renameProvider", "completionProvider",
                "documentFormattingProvider", "codeActionProvider"):
        check(cap in caps, cap)

    # didOpen: the buffer (not the disk) is checked; E0302 after non-ASCII text, E0201 at `Q`.
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": main_uri, "languageId": "sinew", "version": 1, "text": MAIN}})
    first = {}
    for _ in range(2):
        d = c.wait(lambda m: m.get("method") == "textDocument/publishDiagnostics")["params"]
        first[d["uri"]] = d
    opened = first[main_uri]
    check(opened["version"] == 1, "the version is echoed")
    got = errors(opened)
    nope, q = rng(MAIN, "nope"), rng(MAIN, "Q")
    want = sorted([("E0302", nope["start"]["line"], nope["start"]["character"],
                    nope["end"]["character"]),
                   ("E0201", q["start"]["line"], q["start"]["character"], q["end"]["character"])])
    check(got == want, f"errors on open: {got} != {want}")
    byte_col = MAIN.splitlines()[7].encode("utf-8").index(b"nope")
    check(nope["start"]["character"] != byte_col, "the test line has multi-byte text")
    for d in opened["diagnostics"]:
        check(d["source"] == "sinew" and d["code"][0] in "EWS", f"code and source: {d}")
    # The imported file's mistake goes to its own URI, with the import line as related.
    parts = first[parts_uri]
    part_errors = [d for d in parts["diagnostics"] if d["severity"] == 1]
    check(len(part_errors) == 1 and part_errors[0]["range"] == rng(PARTS, "oops"),
          f"imported file: {parts}")
    related = part_errors[0].get("relatedInformation", [])
    check(any(r["location"]["uri"] == main_uri and r["location"]["range"]["start"]["line"] == 0
              for r in related), f"the import line is related: {related}")

    # didChange: `nope` -> `L` fixes one error; the other stays at its range.
    fixed = MAIN.replace("nope", "L")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 2},
                                        "contentChanges": [{"text": fixed}]})
    changed = c.diagnostics(main_uri)
    check(changed["version"] == 2, "version 2")
    q2 = rng(fixed, "Q")
    check(errors(changed) == [("E0201", q2["start"]["line"], q2["start"]["character"],
                               q2["end"]["character"])], f"after the fix: {errors(changed)}")
    # Fix the other (and the imported file's, in a buffer) so the model compiles: hover has IR.
    good = fixed.replace("B Q", "B A")
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": parts_uri, "languageId": "sinew", "version": 1,
        "text": PARTS.replace(" oops=1", "")}})
    # main.sinew imports the buffer just opened: it is checked again (its error there cleared).
    own = c.wait(lambda m: m.get("method") == "textDocument/publishDiagnostics" and
                 m["params"]["uri"] == parts_uri and m["params"].get("version") == 1)["params"]
    check(errors(own) == [], f"parts fixed in its buffer: {own}")
    again = c.diagnostics(main_uri)
    check(again["version"] == 2 and len(errors(again)) == 1, f"main re-checked: {again}")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 3},
                                        "contentChanges": [{"text": good}]})
    clean = c.diagnostics(main_uri)
    check(errors(clean) == [], f"clean: {clean}")

    doc = {"uri": main_uri}
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "A B L", 0, 0)})["result"]
    text = hover["contents"]["value"]
    check("node" in text and "grounded" in text and "A = JOINT" in text, f"hover A: {text}")
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "stiff 0.5", 0, 2)})["result"]
    check("param" in hover["contents"]["value"] and "1 GPa" in hover["contents"]["value"],
          f"hover stiff: {hover}")
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "T1 =", 0, 1)})["result"]
    check("tendon" in hover["contents"]["value"] and "rest length 12 mm" in
          hover["contents"]["value"], f"hover T1: {hover}")
    # a let's evaluated value: at a use, and one defined in the imported file
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "A B L", 0, 4)})["result"]
    check("**let** `L`" in hover["contents"]["value"] and "value 12 mm" in
          hover["contents"]["value"], f"hover L: {hover}")
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "span 1e9", 0, 1)})["result"]
    check("value 20 mm" in hover["contents"]["value"], f"hover span: {hover}")
    hover = c.request("textDocument/hover", {"textDocument": doc,
                                             "position": pos(good, "let s", 0, 4)})["result"]
    check('value "café ☃ 𝄞"' in hover["contents"]["value"], f"hover s: {hover}")

    # definition of P: in the imported file.
    defs = c.request("textDocument/definition", {"textDocument": doc,
                                                 "position": pos(good, "B P", 0, 2)})["result"]
    check(defs == [{"uri": parts_uri, "range": rng(PARTS, "P")}], f"definition: {defs}")
    defs = c.request("textDocument/definition", {"textDocument": doc,
                                                 "position": pos(good, "parts.sinew")})["result"]
    check([d["uri"] for d in defs] == [parts_uri], f"definition of an import: {defs}")
    defs = c.request("textDocument/definition", {"textDocument": doc,
                                                 "position": pos(good, "span 1e9")})["result"]
    check(defs and defs[0]["uri"] == parts_uri, f"definition of span: {defs}")

    # references of B: its definition and four uses.
    refs = c.request("textDocument/references", {
        "textDocument": doc, "position": pos(good, "B = JOINT"),
        "context": {"includeDeclaration": True}})["result"]
    check(len(refs) == 5 and all(r["uri"] == main_uri for r in refs), f"references: {refs}")
    refs = c.request("textDocument/references", {
        "textDocument": doc, "position": pos(good, "B = JOINT"),
        "context": {"includeDeclaration": False}})["result"]
    check(len(refs) == 4, f"references without the declaration: {refs}")

    symbols = c.request("textDocument/documentSymbol", {"textDocument": doc})["result"]
    names = [s["name"] for s in symbols]
    for n in ("L", "stiff", "A", "B", "T1", "T2", "T3", "I"):
        check(n in names, f"outline has {n}: {names}")
    check(next(s for s in symbols if s["name"] == "I")["range"]["end"]["line"] ==
          good.count("\n") - 1, "a case's range runs to its `}`")

    found = c.request("workspace/symbol", {"query": "sp"})["result"]
    check(sorted(s["name"] for s in found) == ["span"] and found[0]["location"]["uri"] ==
          parts_uri, f"workspace symbols: {found}")

    # completion: statement kinds, names, flags, stdlib modules.
    typing = good + "T4 = TEN"
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 4},
                                        "contentChanges": [{"text": typing}]})
    c.diagnostics(main_uri)
    end = {"line": typing.count("\n"), "character": len("T4 = TEN")}
    items = c.request("textDocument/completion", {"textDocument": doc, "position": end})["result"]
    labels = [i["label"] for i in items["items"]]
    check("TENDON" in labels and "JOINT" not in labels, f"completion TEN: {labels}")
    typing2 = good + "T4 = TENDON A "
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 5},
                                        "contentChanges": [{"text": typing2}]})
    c.diagnostics(main_uri)
    end = {"line": typing2.count("\n"), "character": len("T4 = TENDON A ")}
    labels = [i["label"] for i in c.request("textDocument/completion", {
        "textDocument": doc, "position": end})["result"]["items"]]
    for want in ("A", "B", "P", "L", "span", "mm", "toe_linear"):
        check(want in labels, f"completion has {want}: {labels}")
    typing3 = good + "C = JOINT 1 2 3 1 /GR\nimport "
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 6},
                                        "contentChanges": [{"text": typing3}]})
    c.diagnostics(main_uri)
    flag_at = {"line": typing3.count("\n") - 1, "character": len("C = JOINT 1 2 3 1 /GR")}
    labels = [i["label"] for i in c.request("textDocument/completion", {
        "textDocument": doc, "position": flag_at})["result"]["items"]]
    check(labels == ["GROUNDED", "GROUND"], f"flags: {labels}")
    labels = [i["label"] for i in c.request("textDocument/completion", {
        "textDocument": doc, "position": {"line": typing3.count("\n"),
                                          "character": len("import ")}})["result"]["items"]]
    check("materials" in labels, f"stdlib modules: {labels}")

    sub = good.replace("case I {", "submodel Band(X1, X2, width = 1 mm) {\n}\nb = Band A B \ncase I {")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 7},
                                        "contentChanges": [{"text": sub}]})
    c.diagnostics(main_uri)
    line, ch = where(sub, "b = Band A B ")
    labels = [i["label"] for i in c.request("textDocument/completion", {
        "textDocument": doc, "position": {"line": line, "character": ch + 13}})["result"]["items"]]
    check(labels[:3] == ["X1=", "X2=", "width="], f"submodel arguments first: {labels[:5]}")

    help = c.request("textDocument/signatureHelp", {
        "textDocument": doc, "position": {"line": line, "character": ch + 13}})["result"]
    check(help["signatures"][0]["label"] == "Band X1 X2 width=" and help["activeParameter"] == 2,
          f"signature of an instance: {help}")
    line, ch = where(sub, "T1 = TENDON A B L")
    help = c.request("textDocument/signatureHelp", {
        "textDocument": doc, "position": {"line": line, "character": ch + 16}})["result"]
    check(help["signatures"][0]["label"] == "TENDON Ja Jb L K R" and help["activeParameter"] == 2,
          f"signature of a link: {help}")

    # rename B -> Bee: every occurrence, one document.
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 8},
                                        "contentChanges": [{"text": good}]})
    c.diagnostics(main_uri)
    edit = c.request("textDocument/rename", {"textDocument": doc, "position": pos(good, "B = "),
                                             "newName": "Bee"})["result"]
    check(list(edit["changes"]) == [main_uri] and len(edit["changes"][main_uri]) == 5,
          f"rename: {edit}")
    bad = c.request("textDocument/rename", {"textDocument": doc, "position": pos(good, "B = "),
                                            "newName": "1x"})
    check(bad["error"]["code"] == -32602, f"rename to a non-name: {bad}")
    # A rename that would break the model is refused with the reason: a clash with the
    # grounded node A (a duplicate definition, E0202); a fresh name (Bee, above) is not.
    # (grammar::name_problem's words — keywords, units, kinds, `pi` — are refused before.)
    for clash in ("A",):
        refused = c.request("textDocument/rename", {
            "textDocument": doc, "position": pos(good, "B = "), "newName": clash})
        check(refused.get("error", {}).get("code") == -32602 and
              "would give the model a new error E0202" in refused["error"]["message"],
              f"rename B -> {clash} refused: {refused}")

    # formatting: the whole buffer as `sinew fmt` lays it out, once; nothing when laid out.
    messy = good.replace("B = ", "B  =  ", 1)
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 9},
                                        "contentChanges": [{"text": messy}]})
    c.diagnostics(main_uri)
    edits = c.request("textDocument/formatting", {"textDocument": doc, "options": {
        "tabSize": 2, "insertSpaces": True}})["result"]
    check(len(edits) == 1 and edits[0]["newText"].count("B = ") == good.count("B = ")
          and "B  =" not in edits[0]["newText"] and edits[0]["range"]["start"] == {
              "line": 0, "character": 0}, f"formatting: {edits}")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 10},
                                        "contentChanges": [{"text": edits[0]["newText"]}]})
    c.diagnostics(main_uri)
    again = c.request("textDocument/formatting", {"textDocument": doc, "options": {
        "tabSize": 2, "insertSpaces": True}})["result"]
    check(again == [], f"formatting a laid out buffer: {again}")

    # range formatting: only the lines asked for; the whole range is the whole layout.
    laid_out = edits[0]["newText"]
    two = laid_out.replace("B = ", "B  =  ", 1).replace("T1 = ", "T1  =  ", 1)
    b_line = where(two, "B  =  ")[0]
    two = two.replace("\n", "\n\n\n  \n", 1)  # a blank run after the first line
    b_line += 3 if where(two, "B  =  ")[0] != b_line else 0
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 10},
                                        "contentChanges": [{"text": two}]})
    c.diagnostics(main_uri)
    one = c.request("textDocument/rangeFormatting", {"textDocument": doc, "range": {
        "start": {"line": b_line, "character": 0}, "end": {"line": b_line, "character": 2}},
        "options": {"tabSize": 2, "insertSpaces": True}})["result"]
    got = apply_edits(two, one)
    check(len(one) == 1 and "B = " in got and "T1  =  " in got and "\n\n\n  \n" in got,
          f"range formatting of B's line only: {one}")
    whole = c.request("textDocument/rangeFormatting", {"textDocument": doc, "range": {
        "start": {"line": 0, "character": 0}, "end": {"line": two.count("\n") + 1,
                                                      "character": 0}},
        "options": {"tabSize": 2, "insertSpaces": True}})["result"]
    full = c.request("textDocument/formatting", {"textDocument": doc, "options": {
        "tabSize": 2, "insertSpaces": True}})["result"]
    check(len(full) == 1 and apply_edits(two, whole) == full[0]["newText"] and
          full[0]["newText"].startswith('import "parts.sinew"\n\n%'),
          f"range formatting of every line is the whole layout: {whole}")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 10},
                                        "contentChanges": [{"text": laid_out}]})
    c.diagnostics(main_uri)

    # a code action: the did-you-mean of a typo, as an edit of its range.
    typo = edits[0]["newText"].replace("T1 = TENDON A B L stiff", "T1 = TENDON A B L stif")
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 11},
                                        "contentChanges": [{"text": typo}]})
    c.diagnostics(main_uri)
    at = rng(typo, "stif 0.5")
    at["end"]["character"] = at["start"]["character"] + 4
    actions = c.request("textDocument/codeAction", {"textDocument": doc, "range": at,
                                                    "context": {"diagnostics": []}})["result"]
    want = {"changes": {main_uri: [{"range": at, "newText": "stiff"}]}}
    check(len(actions) == 1 and actions[0]["kind"] == "quickfix" and actions[0]["edit"] == want
          and "stiff" in actions[0]["title"], f"code action: {actions}")
    elsewhere = c.request("textDocument/codeAction", {"textDocument": doc, "range": {
        "start": {"line": 0, "character": 0}, "end": {"line": 0, "character": 1}},
        "context": {"diagnostics": []}})["result"]
    check(elsewhere == [], f"a code action away from the typo: {elsewhere}")

    # W0301's quick fix writes the unit a bare number is read in: `1e9 Pa`, not `1e9 GPa`
    # (1e18 Pa, which it used to suggest).
    bare = "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 20 0 0 1\nT = TENDON A B 20 mm 1e9 0.5 mm\n"
    c.notify("textDocument/didChange", {"textDocument": {"uri": main_uri, "version": 12},
                                        "contentChanges": [{"text": bare}]})
    c.diagnostics(main_uri)
    at = rng(bare, "1e9")
    actions = c.request("textDocument/codeAction", {"textDocument": doc, "range": at,
                                                    "context": {"diagnostics": []}})["result"]
    want = {"changes": {main_uri: [{"range": at, "newText": "1e9 Pa"}]}}
    check(len(actions) == 1 and actions[0]["edit"] == want and "1 GPa" in actions[0]["title"],
          f"W0301 code action: {actions}")

    # rename follows scopes: the first loop's `i` is renamed, the second loop's is not; a
    # submodel's `K` is renamed with `radial.K`, the file's `K` is left alone.
    loops_uri = (work / "loops.sinew").resolve().as_uri()
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": loops_uri, "languageId": "sinew", "version": 1, "text": LOOPS}})
    check(errors(c.diagnostics(loops_uri)) == [], "loops.sinew compiles")
    renamed = c.request("textDocument/rename", {"textDocument": {"uri": loops_uri},
                                                "position": pos(LOOPS, "i in"), "newName": "k"})
    got = apply_edits(LOOPS, renamed["result"]["changes"][loops_uri])
    check(got == LOOPS.replace("i in 0..2 {\n  A[i] = JOINT i", "k in 0..2 {\n  A[k] = JOINT k"),
          f"rename of the first loop's i: {got}")
    renamed = c.request("textDocument/rename", {"textDocument": {"uri": loops_uri},
                                                "position": pos(LOOPS, "K = JOINT 20 8"),
                                                "newName": "Knot"})
    got = apply_edits(LOOPS, renamed["result"]["changes"][loops_uri])
    want = (LOOPS.replace("K = JOINT 20 8", "Knot = JOINT 20 8").replace("TENDON P K", "TENDON P Knot")
            .replace("radial.K", "radial.Knot"))
    check(got == want, f"rename of the submodel's K: {got}")
    c.notify("textDocument/didClose", {"textDocument": {"uri": loops_uri}})

    c.notify("textDocument/didClose", {"textDocument": {"uri": main_uri}})
    check(c.request("shutdown")["result"] is None, "shutdown")
    c.notify("exit")
    rc = c.proc.wait(timeout=30)
    check(rc == 0, f"exit after shutdown: {rc}")
    print("lsp session: ok")


LOOPS = """for i in 0..2 {
  A[i] = JOINT i 0 0 1 /GROUNDED
}
for i in 0..2 {
  B[i] = JOINT i 5 0 1
  T[i] = TENDON A[i] B[i] 4 1e9 0.5
}
submodel Side(P) {
  K = JOINT 20 8 5 0.5
  S = TENDON P K 21 1e9 0.5
}
K = JOINT 20 0 0 0.5 /GROUNDED
radial = Side K
M = MUSCLE radial.K K 15 1e9 0.5
"""


FLOATING = """% nothing is grounded: the solve fails at C
A = JOINT 0 0 0 1
B = JOINT 60 0 0 1
C = JOINT 30 -20 0 1
AC = TENDON A C 35 mm 1 GPa 0.5 mm
BC = TENDON B C 35 mm 1 GPa 0.5 mm
case I {
  load C (0, -10, 0) N
}
"""


def solve_codes(params):
    return [(d["code"], d["range"]["start"]["line"]) for d in params["diagnostics"]
            if d["code"].startswith("S7")]


def solve_option(binary, work):
    """initializationOptions {"solve": true}: each check also solves the cases (S7xxx at the
    worst node); workspace/didChangeConfiguration settings.sinew.solve turns it off and on."""
    (work / "floating.sinew").write_text(FLOATING, encoding="utf-8")
    uri = (work / "floating.sinew").resolve().as_uri()
    c = Client(binary, cwd=str(work))
    c.initialize(work.resolve().as_uri(), {"solve": True})
    c.notify("textDocument/didOpen", {"textDocument": {
        "uri": uri, "languageId": "sinew", "version": 1, "text": FLOATING}})
    solved = c.diagnostics(uri)
    check(("S7001", 3) in solve_codes(solved), f"S7001 at C with solve on: {solved}")
    s7001 = next(d for d in solved["diagnostics"] if d["code"] == "S7001")
    check(s7001["severity"] == 1 and "newton tried" in s7001["message"]
          and any("W1002" in r["message"] for r in s7001.get("relatedInformation", [])),
          f"S7001 as an error, its notes, the lint that explains it as related: {s7001}")
    c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": {"solve": False}}})
    off = c.diagnostics(uri)
    check(solve_codes(off) == [], f"no S7xxx with solve off: {off}")
    check(any(d["code"] == "W1002" for d in off["diagnostics"]), f"the lint stays: {off}")
    c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": {"solve": True}}})
    check(("S7001", 3) in solve_codes(c.diagnostics(uri)), "S7001 again with solve on")
    # Grounded, it solves: the hover of an element gives its tension and length in case I,
    # as `sinew run` has them.
    grounded = FLOATING.replace("A = JOINT 0 0 0 1", "A = JOINT 0 0 0 1 /GROUNDED").replace(
        "B = JOINT 60 0 0 1", "B = JOINT 60 0 0 1 /GROUNDED")
    c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 2},
                                        "contentChanges": [{"text": grounded}]})
    check(solve_codes(c.diagnostics(uri)) == [], "the grounded model solves")
    (work / "grounded.sinew").write_text(grounded, encoding="utf-8")
    run = subprocess.run([binary, "run", str(work / "grounded.sinew"), "--format", "json"],
                         capture_output=True, text=True, check=True)
    ac = next(e for e in json.loads(run.stdout)["cases"][0]["elements"] if e["name"] == "AC")
    hover = c.request("textDocument/hover", {"textDocument": {"uri": uri},
                                             "position": pos(grounded, "AC =")})["result"]
    shown = hover["contents"]["value"]
    want = f"case `I`: tension {ac['tension_N']:.6g} N, length {ac['length_mm']:.6g} mm"
    check(want in shown, f"hover of AC: {want!r} in {shown!r}")
    # The client's params and solver (settings.sinew set / solver / threshold) are run's
    # --set / --solver / --threshold: the hover shows what `sinew run` gives with them.
    loaded = grounded.replace("load C (0, -10, 0) N", "load C (0 N, -w, 0 N)").replace(
        "case I {", "param w = 10 N\ncase I {")
    c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 3},
                                        "contentChanges": [{"text": loaded}]})
    check(solve_codes(c.diagnostics(uri)) == [], "the param model solves")
    c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": {
        "solve": True, "set": {"w": "20 N"}, "solver": "relax", "threshold": 0.01}}})
    check(errors(c.diagnostics(uri)) == [], "settings applied without an error")
    (work / "loaded.sinew").write_text(loaded, encoding="utf-8")
    for settings, args in ((None, ["--set", "w=20N", "--solver", "relax", "--threshold", "0.01"]),
                           ({"solve": True, "set": {"w": 30}, "solver": "newton"},
                            ["--set", "w=30"])):
        if settings:
            c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": settings}})
            c.diagnostics(uri)
        run = subprocess.run([binary, "run", str(work / "loaded.sinew"), "--format", "json", *args],
                             capture_output=True, text=True, check=True)
        ac = next(e for e in json.loads(run.stdout)["cases"][0]["elements"] if e["name"] == "AC")
        shown = c.request("textDocument/hover", {"textDocument": {"uri": uri}, "position": pos(
            loaded, "AC =")})["result"]["contents"]["value"]
        want = f"case `I`: tension {ac['tension_N']:.6g} N"
        check(want in shown, f"hover of AC with {args}: {want!r} in {shown!r}")
    # a setting's mistake is a diagnostic on the document that names it; a wrong kind a message
    c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": {"set": {"wx": 1}}}})
    unknown = c.diagnostics(uri)["diagnostics"]
    check(any(d["code"] == "E0311" and "in the settings (`--set wx=1`)" in d["message"] and
              d["range"]["start"] == {"line": 0, "character": 0} for d in unknown),
          f"an unknown param in the settings: {unknown}")
    c.notify("workspace/didChangeConfiguration", {"settings": {"sinew": {
        "set": {}, "solver": "fast"}}})
    shown = c.wait(lambda m: m.get("method") == "window/showMessage")["params"]
    check(shown["type"] == 2 and "`solver`" in shown["message"], f"a bad solver: {shown}")
    c.diagnostics(uri)  # the re-check without `set`
    # A model with an error is not solved.
    broken = FLOATING.replace("load C", "load Q")
    c.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": 4},
                                        "contentChanges": [{"text": broken}]})
    bad = c.diagnostics(uri)
    check(solve_codes(bad) == [] and any(d["code"] == "E0201" for d in bad["diagnostics"]),
          f"an error, no solve: {bad}")
    check(c.request("shutdown")["result"] is None, "shutdown (solve)")
    c.notify("exit")
    check(c.proc.wait(timeout=30) == 0, "exit (solve)")
    print("lsp solve option: ok")


if __name__ == "__main__":
    main()
    solve_option(sys.argv[1], pathlib.Path(sys.argv[2]))
