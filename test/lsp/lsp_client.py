"""A small scripted LSP client for the tests: starts `sinew lsp`, frames JSON-RPC messages,
reads the server's messages on a thread, and waits for the one a test wants."""
import json
import os
import queue
import subprocess
import threading
import time


class Client:
    def __init__(self, binary, cwd=None):
        self.proc = subprocess.Popen([os.path.abspath(binary), "lsp"], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, cwd=cwd)
        self.messages = queue.Queue()
        self.next_id = 1
        self.skipped = []  # the last messages wait() passed over, for a failure's report
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        out = self.proc.stdout
        while True:
            headers = {}
            while True:
                line = out.readline()
                if not line:
                    self.messages.put(None)
                    return
                line = line.decode("ascii").strip()
                if not line:
                    break
                key, _, value = line.partition(":")
                headers[key.strip().lower()] = value.strip()
            body = out.read(int(headers["content-length"]))
            self.messages.put(json.loads(body.decode("utf-8")))

    def send_raw(self, data):
        self.proc.stdin.write(data)
        self.proc.stdin.flush()

    def send(self, message):
        body = json.dumps(message).encode("utf-8")
        self.send_raw(b"Content-Length: %d\r\n\r\n" % len(body) + body)

    def notify(self, method, params=None):
        self.send({"jsonrpc": "2.0", "method": method, "params": params or {}})

    def request(self, method, params=None, wait=True):
        rid = self.next_id
        self.next_id += 1
        self.send({"jsonrpc": "2.0", "id": rid, "method": method, "params": params or {}})
        return self.response(rid) if wait else rid

    def wait(self, predicate, timeout=30):
        """The first message (skipping others) for which predicate holds."""
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            try:
                message = self.messages.get(timeout=max(left, 0.001))
            except queue.Empty:
                message = False
            if message is False or message is None:
                what = "timed out waiting" if message is False else "the server closed its output"
                raise AssertionError(f"{what} (exit code {self.proc.poll()}); last messages "
                                     f"passed over: {self.skipped[-5:]}")
            if predicate(message):
                return message
            self.skipped = self.skipped[-4:] + [message]

    def response(self, rid, timeout=30):
        return self.wait(lambda m: m.get("id") == rid and "method" not in m, timeout)

    def diagnostics(self, uri, timeout=30):
        return self.wait(lambda m: m.get("method") == "textDocument/publishDiagnostics"
                         and m["params"]["uri"] == uri, timeout)["params"]

    def initialize(self, root_uri=None, options=None):
        params = {"processId": None, "rootUri": root_uri, "capabilities": {}}
        if options is not None:
            params["initializationOptions"] = options
        result = self.request("initialize", params)
        self.notify("initialized")
        return result

    def close(self, timeout=30):
        """Closes the server's input; its exit code."""
        try:
            self.proc.stdin.close()
        except BrokenPipeError:
            pass
        return self.proc.wait(timeout=timeout)
