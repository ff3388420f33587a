#!/usr/bin/env python3
"""A stand-in OpenAI-compatible chat-completions server for the llm tests.

Standard library only, loopback only. It replays a script of answers, one per
request, and records every request it receives.

    fake_openai_server.py --script SCRIPT.json --log REQUESTS.jsonl --port-file PORT

SCRIPT.json is a list; each entry answers one request, in order:
    {"content": "...",            # the assistant's text (wrapped in a completion)
     "status": 200,               # HTTP status (default 200)
     "headers": {"Retry-After": "1"},
     "delay_s": 0,                # sleep before answering (timeouts)
     "body": {...} | "raw_body": "...",   # instead of a completion
     "usage": {"prompt_tokens": 10, "completion_tokens": 5},
     "finish_reason": "stop"}
When the script runs out, requests get HTTP 418 with an error body.

Each request is appended to REQUESTS.jsonl as one JSON line:
    {"method", "path", "headers": {lower-case name: value}, "body": parsed JSON or null, "raw": text}
The port (the OS picks a free one) is written to PORT once listening.
"""
import argparse
import json
import os
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


class State:
    def __init__(self, script, log_path):
        self.script = script
        self.log_path = log_path
        self.index = 0
        self.lock = threading.Lock()

    def next_entry(self, record):
        with self.lock:
            with open(self.log_path, "a", encoding="utf-8") as f:
                f.write(json.dumps(record) + "\n")
                f.flush()
            if self.index < len(self.script):
                entry = self.script[self.index]
            else:
                entry = {"status": 418, "body": {"error": {"message": "fake server: script exhausted"}}}
            self.index += 1
            return entry


def completion(entry):
    usage = entry.get("usage", {"prompt_tokens": 11, "completion_tokens": 7})
    if usage is not None and "total_tokens" not in usage:
        usage = dict(usage)
        usage["total_tokens"] = usage.get("prompt_tokens", 0) + usage.get("completion_tokens", 0)
    body = {
        "id": "chatcmpl-fake",
        "object": "chat.completion",
        "created": int(time.time()),
        "model": entry.get("model", "fake-model"),
        "choices": [{
            "index": 0,
            "message": {"role": "assistant", "content": entry.get("content", "")},
            "finish_reason": entry.get("finish_reason", "stop"),
        }],
    }
    if usage is not None:
        body["usage"] = usage
    return body


class Handler(BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"
    state = None

    def log_message(self, fmt, *args):  # quiet
        pass

    def do_GET(self):
        self._answer({"status": 404, "body": {"error": {"message": "only POST /v1/chat/completions"}}})

    def do_POST(self):
        length = int(self.headers.get("Content-Length", "0") or 0)
        raw = self.rfile.read(length).decode("utf-8", errors="replace") if length else ""
        try:
            body = json.loads(raw)
        except ValueError:
            body = None
        record = {
            "method": "POST",
            "path": self.path,
            "headers": {k.lower(): v for k, v in self.headers.items()},
            "body": body,
            "raw": raw,
            "time": time.time(),
        }
        entry = self.state.next_entry(record)
        delay = float(entry.get("delay_s", 0))
        if delay > 0:
            time.sleep(delay)
        self._answer(entry)

    def _answer(self, entry):
        status = int(entry.get("status", 200))
        if "raw_body" in entry:
            payload = entry["raw_body"].encode("utf-8")
        elif "body" in entry:
            payload = json.dumps(entry["body"]).encode("utf-8")
        else:
            payload = json.dumps(completion(entry)).encode("utf-8")
        try:
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(payload)))
            for k, v in entry.get("headers", {}).items():
                self.send_header(k, str(v))
            self.end_headers()
            self.wfile.write(payload)
            self.wfile.flush()
        except (BrokenPipeError, ConnectionResetError):
            pass  # the client gave up (timeout tests)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--port-file", required=True)
    args = ap.parse_args()
    with open(args.script, encoding="utf-8") as f:
        script = json.load(f)
    open(args.log, "w").close()
    Handler.state = State(script, args.log)
    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    server.daemon_threads = True
    tmp = args.port_file + ".tmp"
    with open(tmp, "w") as f:
        f.write(str(server.server_address[1]))
    os.replace(tmp, args.port_file)
    # Belt and braces with the test's PR_SET_PDEATHSIG: once the test that
    # started us is gone, stop.
    parent = os.getppid()

    def watch_parent():
        while os.getppid() == parent:
            time.sleep(0.2)
        os._exit(0)

    threading.Thread(target=watch_parent, daemon=True).start()
    try:
        server.serve_forever(poll_interval=0.05)
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
