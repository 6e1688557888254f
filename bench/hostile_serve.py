#!/usr/bin/env python3
"""The figures of issue 24's probe, measured again against a real `lucent serve` on loopback.

    python3 bench/hostile_serve.py [build/server/lucent]

- resident peak of the service under 16 concurrent uploads of 63 MB of random bytes;
- /healthz latency with 300 connections open that send nothing;
- the time from SIGTERM to exit with a 4096^2 frame in flight;
- resident size with one renderer and with two (one a worker).
Each run starts a service of its own on a free port and stops it. Python 3 standard library only.
"""
import http.client
import os
import socket
import subprocess
import sys
import threading
import time

LUCENT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "build", "server", "lucent")
BUNNY = open(os.path.join(os.path.dirname(__file__), "..", "tests", "assets", "StanfordBunny-5k", "bunny.glb"), "rb").read()


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def serve(*flags):
    port = free_port()
    process = subprocess.Popen([LUCENT, "serve", "--port", str(port), *flags], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(200):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.1).close()
            return process, port
        except OSError:
            time.sleep(0.05)
    raise RuntimeError("lucent serve did not start")


def status(port, method, path, body=None, headers=None, timeout=120):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        c.request(method, path, body=body, headers=headers or {})
        r = c.getresponse()
        r.read()
        return r.status
    except OSError as e:
        return type(e).__name__
    finally:
        c.close()


def rss_mb(process, field):
    with open(f"/proc/{process.pid}/status") as f:
        return next(int(l.split()[1]) for l in f if l.startswith(field)) / 1024


def uploads():
    process, port = serve()
    body = os.urandom(63 << 20)
    answers = []
    threads = [threading.Thread(target=lambda: answers.append(status(port, "POST", "/v1/models", body, {"Content-Type": "model/gltf-binary"})))
               for _ in range(16)]
    [t.start() for t in threads]
    [t.join() for t in threads]
    print(f"16 concurrent uploads of 63 MB: peak resident {rss_mb(process, 'VmHWM'):.0f} MB; answers {sorted(map(str, answers))}")
    process.terminate()
    process.wait()


def idle_connections():
    process, port = serve()
    idle = [socket.create_connection(("127.0.0.1", port)) for _ in range(300)]
    time.sleep(0.5)
    times = []
    for _ in range(5):
        start = time.time()
        status(port, "GET", "/healthz")
        times.append((time.time() - start) * 1000)
    print(f"/healthz under 300 idle connections: {max(times):.1f} ms at most of 5")
    for s in idle:
        s.close()
    process.terminate()
    process.wait()


def renderers_and_sigterm(workers):
    process, port = serve("--workers", str(workers))
    for _ in range(3):
        threads = [threading.Thread(target=status, args=(port, "POST", "/v1/render?width=512&height=512", BUNNY,
                                                          {"Content-Type": "model/gltf-binary"})) for _ in range(2)]
        [t.start() for t in threads]
        [t.join() for t in threads]
    resident = rss_mb(process, "VmRSS")
    large = threading.Thread(target=status, args=(port, "POST", "/v1/render?width=4096&height=4096&format=exr", BUNNY,
                                                  {"Content-Type": "model/gltf-binary"}))
    large.start()
    time.sleep(0.8)
    start = time.time()
    process.terminate()
    code = process.wait()
    large.join()
    print(f"--workers {workers}: resident {resident:.0f} MB after six 512^2 renders; SIGTERM with a 4096^2 frame in flight: "
          f"exit {code} after {time.time() - start:.2f} s")


if __name__ == "__main__":
    uploads()
    idle_connections()
    renderers_and_sigterm(1)
    renderers_and_sigterm(2)
