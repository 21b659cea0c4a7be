"""`sinew lsp` on hostile input: malformed JSON, bad headers, unknown methods, requests before
initialize and for documents never opened, wrong params, a 100 MB Content-Length (not sent),
deep nesting, and clients that disappear mid-message or mid-session. Each gets a protocol error
or a clean exit, never a crash. Usage: lsp_robustness_test.py SINEW"""
import json
import os
import signal
import subprocess
import sys

from lsp_client import Client


def check(condition, what):
    if not condition:
        raise AssertionError(what)


def error_code(message):
    return message.get("error", {}).get("code")


def exited_cleanly(rc, want, what):
    if rc < 0:
        raise AssertionError(f"{what}: killed by signal {signal.Signals(-rc).name}")
    check(rc == want, f"{what}: exit code {rc}, expected {want}")


def not_initialized(binary):
    c = Client(binary)
    check(error_code(c.request("textDocument/hover", {})) == -32002, "before initialize")
    c.initialize()
    check(error_code(c.request("initialize", {})) == -32600, "initialize twice")
    exited_cleanly(c.close(), 1, "end of input without shutdown")


def deep_params(binary):
    """100 000 levels inside `params` overflowed the stack when params was copied, even for an
    ignored notification before initialize: now a ParseError, and the server goes on."""
    c = Client(binary)
    n = 100000
    nested = b"[" * n + b"]" * n
    for head in (b'"method":"foo/notify"', b'"id":1,"method":"initialize"',
                 b'"method":"textDocument/didChange"'):
        body = b'{"jsonrpc":"2.0",' + head + b',"params":{"x":' + nested + b"}}"
        c.send_raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        m = c.wait(lambda m: "error" in m)
        check(error_code(m) == -32700 and "levels deep" in m["error"]["message"], f"deep: {m}")
    c.initialize()
    check(error_code(c.request("no/such/method")) == -32601, "still serving")
    exited_cleanly(c.close(), 1, "end of input after deep messages")


def malformed(binary):
    c = Client(binary)
    c.initialize()
    for junk in (b"{not json", b"[1, 2", b"\xff\xfe", b"42", b"[]", b'{"jsonrpc": "2.0"}x'):
        c.send_raw(b"Content-Length: %d\r\n\r\n" % len(junk) + junk)
        m = c.wait(lambda m: "error" in m)
        check(m["id"] is None and error_code(m) in (-32700, -32600), f"{junk!r}: {m}")
    deep = b"[" * 200000 + b"]" * 200000
    c.send_raw(b"Content-Length: %d\r\n\r\n" % len(deep) + deep)
    check(error_code(c.wait(lambda m: "error" in m)) == -32700, "deep nesting")
    c.send_raw(b"Content-Type: application/json\r\n\r\n")  # no Content-Length
    check(error_code(c.wait(lambda m: "error" in m)) == -32700, "no Content-Length")
    c.send_raw(b"Content-Length: twelve\r\n\r\n")
    check(error_code(c.wait(lambda m: "error" in m)) == -32700, "a bad Content-Length")
    c.send({"jsonrpc": "2.0", "id": {"x": 1}, "method": "shutdown"})
    check(error_code(c.wait(lambda m: "error" in m)) == -32600, "an object id")
    # Still serving after all that.
    check(error_code(c.request("no/such/method")) == -32601, "unknown request")
    c.notify("no/such/notification")  # ignored: the next answer is the next request's
    rid = c.request("textDocument/documentSymbol",
                    {"textDocument": {"uri": "file:///never/opened.sinew"}}, wait=False)
    m = c.wait(lambda m: "id" in m)
    check(m["id"] == rid and error_code(m) == -32602, f"never opened: {m}")
    check(error_code(c.request("textDocument/hover", {"textDocument": 3})) == -32602, "bad params")
    c.notify("textDocument/didChange", {"textDocument": {"uri": "file:///never/opened.sinew"},
                                        "contentChanges": [{"text": "x"}]})
    c.notify("textDocument/didOpen", {"textDocument": {"uri": "file:///tmp/h.sinew"}})  # no text
    uri = "file:///nonexistent/dir/x.sinew"
    c.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 1,
                                                       "text": "A = JOINT 0 0 0 1\n\u0000\n"}})
    check(c.diagnostics(uri)["diagnostics"], "a NUL in the text is a diagnostic")
    far = c.request("textDocument/hover", {"textDocument": {"uri": uri},
                                           "position": {"line": 10**6, "character": 10**6}})
    check("result" in far, f"a position past the end: {far}")
    check(c.request("shutdown")["result"] is None, "shutdown")
    check(error_code(c.request("textDocument/hover", {})) == -32600, "a request after shutdown")
    c.notify("exit")
    exited_cleanly(c.proc.wait(timeout=30), 0, "exit after shutdown")


def huge(binary):
    c = Client(binary)
    c.initialize()
    c.send_raw(b"Content-Length: 104857600\r\n\r\n" + b'{"jsonrpc": "2.0", ')
    m = c.wait(lambda m: "error" in m)
    check(m["id"] is None and "over the limit" in m["error"]["message"], f"100 MB: {m}")
    exited_cleanly(c.close(), 1, "the input ends inside the refused body")
    c = Client(binary)
    c.send_raw(b"Content-Length: 99999999999999999999999999\r\n\r\n")
    check("over the limit" in c.wait(lambda m: "error" in m)["error"]["message"], "overflow")
    exited_cleanly(c.close(), 1, "an overflowing length")


def disappearing(binary):
    c = Client(binary)
    c.initialize()
    c.send_raw(b"Content-Length: 100\r\n\r\n{\"jsonrpc\"")  # and gone
    exited_cleanly(c.close(), 1, "the input ends mid-message")
    c = Client(binary)
    c.send_raw(b"Content-Len")  # mid-header
    exited_cleanly(c.close(), 1, "the input ends mid-header")
    # The client stops reading: the server's writes fail (EPIPE, SIGPIPE ignored) and it ends.
    proc = subprocess.Popen([os.path.abspath(binary), "lsp"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE)
    proc.stdout.close()
    try:
        for i in range(50):
            body = json.dumps({"jsonrpc": "2.0", "id": i, "method": "initialize" if i == 0 else
                               "shutdown", "params": {}}).encode()
            proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
            proc.stdin.flush()
        proc.stdin.close()
    except BrokenPipeError:
        pass
    exited_cleanly(proc.wait(timeout=30), 1, "the client stopped reading")
    c = Client(binary)
    c.initialize()
    c.notify("exit")  # without shutdown
    exited_cleanly(c.proc.wait(timeout=30), 1, "exit without shutdown")


def main():
    binary = sys.argv[1]
    for test in (not_initialized, deep_params, malformed, huge, disappearing):
        test(binary)
        print(f"{test.__name__}: ok")


if __name__ == "__main__":
    main()
