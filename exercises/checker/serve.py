"""The live window's child process: a student's file, loaded once, runs one update() per frame on the state that
the window sends, and sends x and v back. It draws nothing and decides nothing (app/live/child.py is the other end).

Run as `python -I serve.py` in a temporary folder (inside the sandbox, like runner.py, whose loader it shares).
Its stdin and stdout carry the protocol; what the file prints goes to output.txt. Messages are a type byte, a
4-byte length and a payload:
  parent -> child   J {"overrides": {...}}   load submission.py with these module constants replaced
                    F n, dim (2 x int32), x, v (n*dim float64 each), fixed (n int32)   one frame of this state
                    N                        one frame more of the state it holds (the last one's answer)
                    Q                        end
  child -> parent   R {}                     Taichi is up: ready for a job
                    J {"ok": true, "position", "constants", "applied"} or {"ok": false, "error"}
                    K seconds (float64), x, v          the frame's result, and how long update() took
                    E {"error"}              update() raised
"""

import importlib.util
import json
import os
import struct
import sys
import time

HEAD = struct.Struct("<cI")
HERE = os.path.dirname(os.path.abspath(__file__))


def _module(name):
    spec = importlib.util.spec_from_file_location(f"_biyon_{name}", os.path.join(HERE, f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _exactly(fh, n):
    data = b""
    while len(data) < n:
        more = fh.read(n - len(data))
        if not more:
            raise EOFError
        data += more
    return data


def main():
    # the protocol keeps private copies of fd 0 and 1; the file's own print() and input() meet a log and nothing
    proto_in = os.fdopen(os.dup(0), "rb", buffering=0)
    proto_out = os.fdopen(os.dup(1), "wb", buffering=0)
    log = os.open("output.txt", os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    null = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null, 0)
    os.dup2(log, 1)
    os.dup2(log, 2)
    sys.stdout = open(1, "w", buffering=1, closefd=False)
    sys.stderr = open(2, "w", buffering=1, closefd=False)

    def send(kind, payload=b""):
        proto_out.write(HEAD.pack(kind, len(payload)) + payload)

    def send_json(kind, data):
        send(kind, json.dumps(data).encode())

    runner = _module("runner")
    import numpy as np

    ti = runner.start_taichi()

    copy = runner.state_kernel(ti)  # the frame's state in one launch each way

    send_json(b"R", {})
    update, fields, current = None, {}, None  # current: the (n, dim) of the state the last frame ran on
    while True:
        try:
            kind, size = HEAD.unpack(_exactly(proto_in, HEAD.size))
            body = _exactly(proto_in, size)
        except EOFError:
            return
        if kind == b"Q":
            return
        if kind == b"J":
            job = json.loads(body)
            with open("submission.py", encoding="utf-8", errors="replace") as fh:
                source = fh.read()
            try:
                module, done = runner.load(source, "submission", job.get("overrides") or {})
            except BaseException as exc:  # SyntaxError, ImportError, SystemExit, anything
                send_json(b"J", {"ok": False, "error": runner._tail(exc)})
                continue
            update = getattr(module, "update", None)
            if not callable(update):
                send_json(b"J", {"ok": False, "error": "the file has no update(position, velocity, fixed)"})
                continue
            position = getattr(module, "position", None)
            try:
                position = np.asarray(position, dtype=float).tolist() if position is not None else None
            except (TypeError, ValueError):
                position = None
            constants = {n: runner._number(getattr(module, n)) for n in runner.CONSTANTS if hasattr(module, n)}
            send_json(b"J", {"ok": True, "position": position, "constants": constants, "applied": done})
        elif kind in (b"F", b"N"):
            if kind == b"F":
                n, dim = struct.unpack_from("<ii", body)
                at = 8
                x0 = np.frombuffer(body, np.float64, n * dim, at).reshape(n, dim)
                at += 8 * n * dim
                v0 = np.frombuffer(body, np.float64, n * dim, at).reshape(n, dim)
                at += 8 * n * dim
                fixed = np.frombuffer(body, np.int32, n, at)
                if (n, dim) not in fields:
                    fields[n, dim] = tuple(ti.Vector.field(dim, ti.f64, n) for _ in "xv") + (ti.field(ti.i32, n),)
                current = n, dim
                copy(*fields[current], x0, v0, fixed, 1)
            elif current is None:
                send_json(b"E", {"error": "the window asked for a next frame before any state"})
                continue
            n, dim = current
            x, v, pin = fields[current]
            start = time.perf_counter()
            try:
                update(x, v, pin)
                ti.sync()
            except BaseException as exc:
                send_json(b"E", {"error": runner._tail(exc)})
                continue
            took = time.perf_counter() - start
            x1, v1 = np.empty((n, dim)), np.empty((n, dim))
            copy(x, v, pin, x1, v1, np.empty(n, np.int32), 0)
            send(b"K", struct.pack("<d", took) + x1.tobytes() + v1.tobytes())


if __name__ == "__main__":
    main()
