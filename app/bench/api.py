"""``cogito bench api``: the plan library's browse endpoints under load.

10,000 plans go into a temporary SQLite database through the repository layer, ``cogito serve``
starts on a free loopback port (no embedded worker), and a separate client process drives
``GET /api/v1/plans`` (paged, filtered) and ``GET /api/v1/plans/{id}`` from a few threads for a
bounded number of requests.  Figures: requests per second and p50/p95 latency.
"""
from __future__ import annotations

import json
import os
import random
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

from app import repository as repo
from app.db import dispose_all, session_scope
from app.migrate import upgrade
from app.models import PlanStatus

TASKS = ["SettingATable", "MakingPancakes", "CookingPasta", "BoilingWater", "MakingTea", "CleaningTheTable"]
SCENES = ["kitchen", "living_room"]

CLIENT = r'''
# A light client (http.client over keep-alive connections) so the server, not the client, is measured.
import http.client, json, random, sys, threading, time, urllib.parse
host, port = sys.argv[1].rsplit("//", 1)[1].split(":")
n_plans, total, threads, seconds = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
tasks = ["SettingATable", "MakingPancakes", "CookingPasta", "BoilingWater", "MakingTea", "CleaningTheTable"]
lat, errors, lock = [], [0], threading.Lock()
deadline = time.perf_counter() + seconds
def drive(seed, count):
    rnd = random.Random(seed)
    conn = http.client.HTTPConnection(host, int(port), timeout=10)
    for i in range(count):
        if time.perf_counter() > deadline:
            break
        kind = i % 4
        if kind == 0:
            path = "/api/v1/plans?" + urllib.parse.urlencode({"limit": 20, "offset": rnd.randrange(0, 2000, 20)})
        elif kind == 1:
            path = "/api/v1/plans?" + urllib.parse.urlencode({"task_concept": rnd.choice(tasks), "status": "optimized", "limit": 20})
        elif kind == 2:
            path = "/api/v1/plans?" + urllib.parse.urlencode({"q": "table", "scene": "kitchen", "limit": 10, "offset": rnd.randrange(0, 200, 10)})
        else:
            path = "/api/v1/plans/%d" % rnd.randint(1, n_plans)
        t = time.perf_counter()
        conn.request("GET", path)
        r = conn.getresponse()
        r.read()
        dt = time.perf_counter() - t
        with lock:
            lat.append(dt)
            if r.status != 200:
                errors[0] += 1
    conn.close()
start = time.perf_counter()
ts = [threading.Thread(target=drive, args=(k, total // threads)) for k in range(threads)]
[t.start() for t in ts]; [t.join() for t in ts]
print(json.dumps({"latencies": lat, "errors": errors[0], "wall": time.perf_counter() - start}))
'''


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def fill(url: str, n: int, seed: int = 7) -> None:
    rnd = random.Random(seed)
    statuses = list(PlanStatus)
    with session_scope(url) as s:
        for i in range(n):
            task = rnd.choice(TASKS)
            persons = rnd.randint(1, 6)
            plan = repo.create_plan(s, task_concept=task, signature="meal,persons" if persons > 1 else "persons",
                                    scene=rnd.choice(SCENES), title=f"How to {task} #{i}",
                                    status=rnd.choice(statuses))
            repo.add_version(s, plan, plan_json={"task": task, "persons": persons}, projected_duration=200.0)


def run(as_json: bool = False, plans: int = 10_000, requests: int = 6000, threads: int = 4,
        seconds: float = 30.0, api_workers: int = 2) -> dict:
    with tempfile.TemporaryDirectory(prefix="cogito-bench-") as tmp:
        url = f"sqlite:///{Path(tmp) / 'bench.db'}"
        upgrade(url)
        t0 = time.perf_counter()
        fill(url, plans)
        fill_s = time.perf_counter() - t0
        dispose_all()
        port = _free_port()
        env = dict(os.environ, COGITO_DATABASE_URL=url, COGITO_EMBEDDED_WORKER="0",
                   COGITO_QUEUE_PATH=str(Path(tmp) / "queue.db"), COGITO_DATA_DIR=tmp)
        server = subprocess.Popen([sys.executable, "-m", "app.cli", "serve", "--port", str(port),
                                   "--api-workers", str(api_workers)], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        base = f"http://127.0.0.1:{port}"
        try:
            _wait_healthy(base, server)
            for _ in range(50):  # warm-up
                httpx.get(base + "/api/v1/plans", params={"limit": 20})
            out = subprocess.run([sys.executable, "-c", CLIENT, base, str(plans), str(requests), str(threads),
                                  str(seconds)], capture_output=True, text=True, check=True)
        finally:
            server.terminate()
            server.wait(timeout=15)
    data = json.loads(out.stdout)
    lat = sorted(data["latencies"])
    result = {
        "plans": plans, "requests": len(lat), "errors": data["errors"], "client_threads": threads,
        "api_workers": api_workers, "fill_s": round(fill_s, 2),
        "req_per_s": round(len(lat) / data["wall"], 1),
        "p50_ms": round(1000 * statistics.median(lat), 2),
        "p95_ms": round(1000 * lat[int(0.95 * (len(lat) - 1))], 2),
        "p99_ms": round(1000 * lat[int(0.99 * (len(lat) - 1))], 2),
        "target": {"req_per_s": 500, "p95_ms": 50},
    }
    if not as_json:
        print(f"{plans} plans (filled in {result['fill_s']} s), {result['requests']} requests from "
              f"{threads} client threads, {result['errors']} errors")
        print(f"  {result['req_per_s']} req/s   p50 {result['p50_ms']} ms   p95 {result['p95_ms']} ms   "
              f"p99 {result['p99_ms']} ms   (target >= 500 req/s, p95 < 50 ms)")
    return result


def _wait_healthy(base: str, server: subprocess.Popen, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise RuntimeError(f"cogito serve exited with {server.returncode}")
        try:
            if httpx.get(base + "/health", timeout=1).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    raise RuntimeError("cogito serve did not become healthy in time")
