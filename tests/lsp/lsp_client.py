"""A minimal LSP client over pipes, as an editor drives a server: framed
JSON-RPC requests and notifications, answers matched by id, notifications
collected (tests/lsp/protocol_test.py, bench/lsp_bench.py)."""
import json
import queue
import subprocess
import threading
import time


class Client:
    def __init__(self, hpn, cwd=None):
        self.proc = subprocess.Popen([hpn, "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, cwd=cwd)
        self.next_id = 1
        self.notes = []
        # A reader thread, so that a server writing much (diagnostics after
        # every change) never blocks on a full pipe while we write.
        self.inbox = queue.Queue()
        threading.Thread(target=self._reader, daemon=True).start()

    def _reader(self):
        out = self.proc.stdout
        while True:
            length = None
            while True:
                line = out.readline()
                if not line:
                    self.inbox.put(None)
                    return
                line = line.strip()
                if not line:
                    break
                if line.lower().startswith(b"content-length:"):
                    length = int(line.split(b":")[1])
            if length is None:
                continue
            self.inbox.put(json.loads(out.read(length)))

    def send(self, msg):
        body = json.dumps(msg).encode()
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()

    def send_raw(self, data):
        self.proc.stdin.write(data)
        self.proc.stdin.flush()

    def _read(self, timeout):
        try:
            m = self.inbox.get(timeout=timeout)
        except queue.Empty:
            raise TimeoutError("no message from the server")
        if m is None:
            raise EOFError("the server closed its output (exit %s)" % self.proc.poll())
        return m

    def request(self, method, params=None, timeout=10):
        rid = self.next_id
        self.next_id += 1
        self.send({"jsonrpc": "2.0", "id": rid, "method": method, "params": params or {}})
        while True:
            m = self._read(timeout)
            if m.get("id") == rid and "method" not in m:
                return m
            self.notes.append(m)

    def notify(self, method, params=None):
        self.send({"jsonrpc": "2.0", "method": method, "params": params or {}})

    def diagnostics(self, uri, timeout=10):
        """The next publishDiagnostics for uri (notes already received first)."""
        while True:
            for i, m in enumerate(self.notes):
                if m.get("method") == "textDocument/publishDiagnostics" and m["params"]["uri"] == uri:
                    del self.notes[i]
                    return m["params"]["diagnostics"]
            self.notes.append(self._read(timeout))

    def drain(self):
        self.notes = []

    def initialize(self, root_uri=None):
        r = self.request("initialize", {"processId": None, "rootUri": root_uri, "capabilities": {}})
        self.notify("initialized", {})
        return r

    def open(self, uri, text, version=1):
        self.notify("textDocument/didOpen",
                    {"textDocument": {"uri": uri, "languageId": "hpn", "version": version, "text": text}})

    def change(self, uri, text, version):
        self.notify("textDocument/didChange",
                    {"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": text}]})

    def close(self):
        try:
            self.request("shutdown", timeout=5)
            self.notify("exit")
            return self.proc.wait(timeout=5)
        except Exception:
            self.proc.kill()
            return -1
