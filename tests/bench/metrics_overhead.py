#!/usr/bin/env python3
"""Server CPU per plan with --metrics-listen on and off, side by side: a figure, not a test.

Starts two zermelo-server processes from one binary (one with --metrics-listen, one without;
both --pool-threads 1), then for each of --reps repetitions runs the same --plans jet plans one
after another against each (which goes first alternates), reading each server's user + system
CPU from /proc/PID/stat around its batch. The metrics-on server is scraped once a second during
its batches (15 times Prometheus' default rate), so the scrapes' cost counts too. Prints each
repetition and the median CPU per plan of each side, and the median of the repetitions' on/off
ratios (adjacent batches, so a change in the machine's load touches both alike).

Usage: metrics_overhead.py --server BIN --proto DIR --out DIR [--reps 8] [--plans 20]
       [--grid 0.05]
Run by scripts/metrics_overhead.sh. Needs Debian's python3-grpcio and python3-grpc-tools.
"""
import argparse
import os
import statistics
import subprocess
import sys
import threading
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "soak"))
import harness  # noqa: E402

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def cpu_s(pid):
    """User + system CPU seconds of a process, all its threads."""
    with open("/proc/%d/stat" % pid) as stat:
        fields = stat.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS


def metrics_address(process):
    for _ in range(3):
        line = process.stdout.readline()
        if line.startswith("zermelo-server metrics listening on "):
            return line.split()[-1]
    raise RuntimeError("the server printed no metrics address")


class Scraper(threading.Thread):
    """GETs /metrics once a second while running."""

    def __init__(self, address):
        super().__init__(daemon=True)
        self.address, self.scrapes = address, 0
        self._halt = threading.Event()

    def run(self):
        while not self._halt.wait(1.0):
            with urllib.request.urlopen("http://%s/metrics" % self.address, timeout=10) as r:
                r.read()
            self.scrapes += 1

    def stop(self):
        self._halt.set()
        self.join(timeout=30)


def batch(server, stub, mission, plans, scrape_address=None):
    """CPU seconds the server spent on `plans` plans."""
    scraper = Scraper(scrape_address) if scrape_address else None
    if scraper:
        scraper.start()
    before = cpu_s(server.pid)
    for _ in range(plans):
        result, _ = harness.plan(stub, mission, timeout=600)
        if result.outcome != harness.mission_pb2.OUTCOME_REACHED:
            raise AssertionError("the jet plan did not reach its goal")
    used = cpu_s(server.pid) - before
    if scraper:
        scraper.stop()
    return used


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--server", required=True)
    parser.add_argument("--proto", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--reps", type=int, default=8)
    parser.add_argument("--plans", type=int, default=20)
    parser.add_argument("--grid", type=float, default=0.05, help="jet grid spacing")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    harness.generate_stubs(args.proto, os.path.join(args.out, "stubs"))

    common = ["--pool-threads", "1"]
    off = harness.Server(args.server, os.path.join(args.out, "off.log"), extra=common,
                         log_level="warn")
    on = harness.Server(args.server, os.path.join(args.out, "on.log"),
                        extra=common + ["--metrics-listen", "127.0.0.1:0"], log_level="warn")
    scrape_at = metrics_address(on.process)
    mission = harness.jet_mission(grid=args.grid)
    channels = {name: harness.channel(s.address) for name, s in (("off", off), ("on", on))}
    stubs = {name: harness.planner_pb2_grpc.PlannerStub(c) for name, c in channels.items()}
    try:
        for name, server in (("off", off), ("on", on)):  # warm up: page in, first allocations
            batch(server, stubs[name], mission, 3)
        per_plan = {"off": [], "on": []}
        ratios = []
        print("jet P1 at grid %g, %d plans per batch, CPU ms per plan:" % (args.grid, args.plans))
        print("%4s %10s %10s %8s" % ("rep", "off", "on", "on/off"))
        for rep in range(args.reps):
            order = ("off", "on") if rep % 2 == 0 else ("on", "off")
            got = {}
            for name in order:
                server = off if name == "off" else on
                used = batch(server, stubs[name], mission, args.plans,
                             scrape_at if name == "on" else None)
                got[name] = 1000.0 * used / args.plans
                per_plan[name].append(got[name])
            ratios.append(got["on"] / got["off"])
            print("%4d %10.2f %10.2f %8.4f" % (rep + 1, got["off"], got["on"], ratios[-1]),
                  flush=True)
        print("median CPU per plan: off %.2f ms, on %.2f ms" %
              (statistics.median(per_plan["off"]), statistics.median(per_plan["on"])))
        print("on/off ratio: median %.4f (%+.2f %%), min %.4f, max %.4f over %d repetitions" %
              (statistics.median(ratios), 100 * (statistics.median(ratios) - 1), min(ratios),
               max(ratios), len(ratios)))
    finally:
        for c in channels.values():
            c.close()
        off.stop()
        on.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
