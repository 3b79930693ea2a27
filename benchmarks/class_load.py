"""A class opening the dashboard at the same moment, against the control page, on this machine.

For each page (the control page ``benchmarks/control.ipynb``: one plotly figure and one
slider; the vdm dashboard) and each N, a fresh server with ONE configuration
(``vdm serve`` with the same options, only ``--notebook`` differs) gets N simultaneous
visitors (``tests/visitors.py``): the page over HTTP, then the kernel's websocket
(protocol v1, as browsers): widget comms, every widget's state, one value change, the
new figure back. Then it measures the kernels' memory, stops the server with SIGTERM
and checks that nothing is left. Prints one table:

served / broken / failed / full, time to page p50 / p95 / max, time to the first answered
change (page + state + change) p50 / max, kernel RSS and USS (mean), total RSS (server +
kernels), and the ratio of the last visitor's time to page to the control's.

Only 127.0.0.1 is addressed. Run: ``.venv/bin/python benchmarks/class_load.py
[--counts 1 10 30 60] [--pool N] [--pages control vdm]`` (N = 60 takes about 3 minutes a page).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
import visitors  # noqa: E402
from servers import free_port, wait_for_port  # noqa: E402

import vdm  # noqa: E402

PAGES = {
    # page -> (notebook, the change a student makes: widget model, value shown at start)
    "control": (ROOT / "benchmarks" / "control.ipynb", ("FloatSliderModel", 1.0)),
    "vdm": (ROOT / "vdm" / "app" / "dashboard.ipynb", ("FloatTextModel", vdm.presets.paper().mass)),
}


def percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(fraction * (len(ordered) - 1))))] if ordered else float("nan")


def status(port: int) -> dict:
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/vdm/api/status", timeout=10) as response:
        return json.loads(response.read())


def kernel_memory(server: psutil.Process) -> tuple[list[float], list[float], float]:
    """RSS and USS of each kernel [MB], and the total RSS of server and kernels [MB]."""
    kernels = [p for p in server.children(recursive=True) if "ipykernel_launcher" in " ".join(p.cmdline())]
    rss, uss = [], []
    for kernel in kernels:
        info = kernel.memory_full_info()
        rss.append(info.rss / 1e6)
        uss.append(info.uss / 1e6)
    return rss, uss, server.memory_info().rss / 1e6 + sum(rss)


def run_one(page: str, count: int, pool: int, log_dir: Path) -> dict:
    notebook, (model, value) = PAGES[page]
    port = free_port()
    command = [sys.executable, "-m", "vdm", "serve", "--port", str(port), "--host", "127.0.0.1", "--pool", str(pool), "--notebook", str(notebook)]
    log = open(log_dir / f"{page}-{count}.log", "w")
    server = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        wait_for_port(port, server)
        deadline = time.monotonic() + 30 + 10 * pool
        while pool and status(port)["pool"]["ready"] < pool and time.monotonic() < deadline:
            time.sleep(1)
        pool_ready = status(port)["pool"]["ready"]
        start = time.perf_counter()
        visits = asyncio.run(visitors.crowd(f"http://127.0.0.1:{port}/", count, change=visitors.number_field(value, model), timeout=900, keep_open=2.0))
        wall = time.perf_counter() - start
        time.sleep(2)
        rss, uss, total = kernel_memory(psutil.Process(server.pid))
    finally:
        stop_start = time.perf_counter()
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
        stop_seconds = time.perf_counter() - stop_start
        log.close()
    outcomes = {name: sum(v.outcome == name for v in visits) for name in ("served", "broken", "failed", "full")}
    pages = [v.page_seconds for v in visits if v.page_seconds is not None and v.outcome == "served"]
    changes = [v.change_seconds for v in visits if v.change_seconds is not None]
    errors = sorted({v.error for v in visits if v.error})[:3]
    return {"page": page, "count": count, "pool ready": pool_ready, **outcomes, "wall": wall,
            "page p50": statistics.median(pages) if pages else float("nan"), "page p95": percentile(pages, 0.95), "page max": max(pages, default=float("nan")),
            "change p50": statistics.median(changes) if changes else float("nan"), "change max": max(changes, default=float("nan")),
            "kernel rss": statistics.mean(rss) if rss else float("nan"), "kernel uss": statistics.mean(uss) if uss else float("nan"), "kernels": len(rss),
            "total rss": total, "stop": stop_seconds, "errors": errors}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--counts", type=int, nargs="+", default=[1, 10, 30, 60])
    parser.add_argument("--pool", type=int, default=0, help="preheated dashboards (vdm serve --pool); filled before the burst")
    parser.add_argument("--pages", nargs="+", default=["control", "vdm"], choices=list(PAGES))
    args = parser.parse_args(argv)
    log_dir = Path(tempfile.mkdtemp(prefix="vdm-class-load-"))
    rows = []
    for count in args.counts:
        for page in args.pages:
            row = run_one(page, count, args.pool, log_dir)
            rows.append(row)
            print(json.dumps(row), flush=True)
    print(f"\nvdm class load: N simultaneous visitors (page, widget state, one change), vdm serve --pool {args.pool}, 2-core machine; server logs in {log_dir}\n")
    print("| page | N | served / broken / failed / full | page p50 / p95 / max [s] | first change p50 / max [s] | kernel RSS / USS [MB] | total RSS [MB] | last page vs control |")
    print("|---|---|---|---|---|---|---|---|")
    control = {r["count"]: r for r in rows if r["page"] == "control"}
    for r in rows:
        ratio = r["page max"] / control[r["count"]]["page max"] if r["count"] in control else float("nan")
        print(f"| {r['page']} | {r['count']} | {r['served']} / {r['broken']} / {r['failed']} / {r['full']} | {r['page p50']:.2f} / {r['page p95']:.2f} / {r['page max']:.2f} "
              f"| {r['change p50']:.2f} / {r['change max']:.2f} | {r['kernel rss']:.0f} / {r['kernel uss']:.0f} | {r['total rss']:.0f} | {ratio:.2f} |")
    return 0 if all(r["broken"] == r["failed"] == 0 for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
