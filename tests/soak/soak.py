#!/usr/bin/env python3
"""Soak: mixed valid and invalid traffic, cancels, deadlines and slow readers from N concurrent
clients (one process each, one connection each) against a real zermelo-server, for a bounded time.

The script starts the server itself on a free loopback port, with a real forecast directory and
the built-in analytic fields, computes a reference answer for every valid request on the quiet
server, then lets the clients loose. It judges:
  - every call ends with a status in its kind's expected set (table KINDS below), and every
    finished valid result equals the reference (nothing lost or corrupted under load);
  - health (grpc.health.v1, a prober of its own on its own connection, every 0.2 s) says SERVING
    within 1 s, every time;
  - the server's resident memory (/proc/PID/status VmRSS, sampled every second) grows by at most
    5 % after warm-up (median of the last minute against the median of the minute after
    warm-up); judged only on runs of at least --rss-min-seconds (300 by default): a short run's
    memory is still warming up, so it is reported, not judged;
  - the server stays up and exits 0 on SIGTERM.
It prints a summary table (calls, throughput, status codes, p50/p99/max latency per kind), the
RSS curve and the health figures, and exits 1 when a criterion fails (2 on bad usage).

Usage: soak.py --server BIN --proto DIR --out DIR --forecast-dir DIR [--seconds 600] [--clients 8]
"""
import argparse
import math
import multiprocessing
import os
import random
import statistics
import sys
import threading
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness as h  # noqa: E402

T_STAR_P1 = 8.518127515  # the jet benchmark's optimum from optimal control (DESIGN.md)
# Sanitizer builds (ZERMELO_SANITIZE=1 in the environment, as CMake sets it for these tests, or
# --coarse) run the server 10 to 200 times slower: coarser graphs and a longer hang guard.
SANITIZED = os.environ.get("ZERMELO_SANITIZE") == "1"
CALL_TIMEOUT_S = 300.0 if SANITIZED else 120.0  # hang guard on calls not about deadlines
# Health's bound in the ctests (soak_short, faults_*) is a guard that a machine's speed cannot
# trip: 4 s, half a fault (faults.py's FAULT_S), so a check stuck behind a fault still fails,
# where the target of 1 s is judged by the standalone soak (scripts/soak.sh passes
# --health-bound 1) and the ctests print what they measured. A faults_idle_connections check took
# 1.005 s while clang-tidy shared the 2 cores. Under the sanitizers, on a shared 2-core machine
# (load average 25), one check of 1000 idle connections' server took 7.7 s: 30 s there.
HEALTH_BOUND_S = 30.0 if SANITIZED else 4.0

# ---- The valid requests, each with a reference answer computed before the load starts -------

JET_VARIANTS = {  # name: (grid, method)
    "jet_0.4_zatve": (0.4, 0), "jet_0.2_zatve": (0.2, 0), "jet_0.1_zatve": (0.1, 0),
    "jet_0.4_tve": (0.4, 1), "jet_0.2_itve": (0.2, 2), "jet_0.2_astar": (0.2, 3),
    "jet_0.4_ztve": (0.4, 4),
}


def valid_mission(name, coarse):
    """The valid missions by name; `coarse` (sanitizer builds) makes the forecast missions' graph
    spacing twice as wide (as the end-to-end test does; 3 times leaves RTOFS's goal behind land),
    their graphs sparser and their tolerance looser, and the jet's spacing at least 0.2."""
    if name in JET_VARIANTS:
        grid, method = JET_VARIANTS[name]
        m = h.jet_mission(grid=max(grid, 0.2) if coarse else grid)
        m.method = method
        return m
    m = forecast_mission(name, 2.0 if coarse else 1.0)
    if coarse:
        # A sanitized Debug build plans RTOFS 100 to 300 times slower than ci (6 to 17 s against
        # 0.05 s): 8 neighbours instead of 32 and a looser edge tolerance cut that by 3 to 5;
        # a plan is still a plan through the file's data, the same for every call.
        m.sectors = 1
        m.tolerance = 1e-3
    return m


def forecast_mission(name, scale):
    """The missions through the real files, their graph spacing `scale` times the usual."""
    if name == "rtofs":
        return h.rtofs_mission(grid_m=4000 * scale)
    if name == "rtofs_exports":
        m = h.rtofs_mission(grid_m=4000 * scale)
        m.exports.extend([1, 2, 3, 4, 5, 6, 7])
        m.title = "soak"
        return m
    if name == "wcofs":
        # Four hours of forecast: the glider holds the last step's currents (with a warning).
        m = h.geo_mission("WCOFS_subset", (-124.3, 44.7), (-124.5, 45.2), 4000 * scale)
        m.beyond_forecast = h.mission_pb2.BEYOND_FORECAST_HOLD_LAST
        return m
    if name == "arctic_dive":
        m = h.geo_mission("Arctic20_1to5Feb_2016", (4.5, 70.5), (3.0, 70.0), 8000 * scale)
        m.dive.dive_to_m = 500
        return m
    raise KeyError(name)


def departure_request():
    w = h.planner_pb2.DepartureWindow(sample_grid_spacing_m=0.4)
    w.begin.field_time, w.end.field_time, w.step.field_time = 0.0, 4.0, 1.0
    return h.planner_pb2.OptimizeDepartureRequest(mission=h.jet_mission(), window=w)


def result_signature(result):
    """What must not change between a quiet server and a loaded one."""
    travel = result.plan.travel_time
    t = travel.field_time if travel.WhichOneof("kind") == "field_time" else \
        travel.duration.seconds + travel.duration.nanos * 1e-9
    return (h.mission_pb2.Outcome.Name(result.outcome), round(t, 6), len(result.plan.waypoints),
            tuple(sorted(h.mission_pb2.ExportFormat.Name(e.format) for e in result.exports)))


def departure_signature(result):
    return (round(result.best_travel_time.field_time, 6), result.searches, len(result.samples),
            result_signature(result.plan))


# ---- One client ------------------------------------------------------------------------------

class Outcome(Exception):
    """A call ended with `code`; `problem` is set when its answer was wrong."""


def code_of(fn):
    """Runs fn; returns (code name, problem or None)."""
    try:
        problem = fn()
        return "OK", problem
    except h.grpc.RpcError as e:
        return e.code().name, None


class Client:
    def __init__(self, address, refs, coarse, rng):
        self.address, self.refs, self.coarse, self.rng = address, refs, coarse, rng
        self.connect()

    def connect(self):
        self.channel = h.channel(self.address)
        self.stub = h.planner_pb2_grpc.PlannerStub(self.channel)

    def check_plan(self, name, result):
        got = result_signature(result)
        if got != self.refs[name]:
            return "%s: got %s, reference %s" % (name, got, self.refs[name])
        return None

    # Each kind returns (code, problem, variant); see KINDS for the codes each may end with.
    def list_forecasts(self):
        def call():
            r = self.stub.ListForecasts(h.forecast_pb2.ListForecastsRequest(), timeout=CALL_TIMEOUT_S)
            ids = {f.id for f in r.forecasts}
            if "jet" not in ids or len(ids) < 6:
                return "ListForecasts lists %s" % sorted(ids)
            if r.cache_bytes_used > r.cache_bytes_limit:
                return "cache holds %d bytes over its %d limit" % (r.cache_bytes_used,
                                                                   r.cache_bytes_limit)
            return None
        return code_of(call) + ("",)

    def load(self):
        name = self.rng.choice(h.OCEAN_FILES)
        # The French coast (35 MB in memory, a quarter of the server's RSS) is loaded, never
        # reloaded: each reload's transient copies (the old one lives on while requests hold it)
        # and the reader's buffers move RSS by 25 % or more, which would drown the 5 % leak
        # criterion. The other four (0.1 to 3.3 MB) are reloaded.
        reload = self.rng.random() < 0.15 and not name.startswith("dataset_french")

        def call():
            r = self.stub.LoadForecast(h.forecast_pb2.LoadForecastRequest(id=name[:-3],
                                                                           reload=reload),
                                       timeout=CALL_TIMEOUT_S)
            if r.forecast.id != name[:-3] or not r.forecast.loaded:
                return "LoadForecast %s answered %s" % (name, r.forecast.id)
            return None
        return code_of(call) + (name[:-3] + (" reload" if reload else ""),)

    BAD_IDS = {"../etc/passwd": "path", "nosuch": "unknown", "": "empty", ".hidden": "hidden",
               "a/b": "separator", "x\ny": "newline", "README.md": "not .nc", "é" * 300: "long"}

    def load_bad(self):
        bad = self.rng.choice(sorted(self.BAD_IDS))
        return code_of(lambda: self.stub.LoadForecast(
            h.forecast_pb2.LoadForecastRequest(id=bad), timeout=CALL_TIMEOUT_S)) + \
            (self.BAD_IDS[bad],)

    def sample(self):
        if self.rng.random() < 0.5:
            req = h.forecast_pb2.SampleCurrentsRequest(forecast_id="jet")
            for k in range(200):
                p = req.points.add()
                p.frame.x, p.frame.y = (k % 20) * 0.5, (k // 20) * 0.8 - 4
            variant = "jet"
        else:
            req = h.forecast_pb2.SampleCurrentsRequest(forecast_id="wa_RTOFS_global")
            for k in range(200):
                p = req.points.add()
                p.geo.lon_deg, p.geo.lat_deg = -126.5 + (k % 20) * 0.12, 46.7 + (k // 20) * 0.28
            req.interpolation.space = self.rng.choice([1, 2, 3])
            variant = "rtofs"

        def call():
            r = self.stub.SampleCurrents(req, timeout=CALL_TIMEOUT_S)
            if len(r.samples) != len(req.points) or not any(s.valid for s in r.samples):
                return "SampleCurrents %s: %d samples, %d valid" % (
                    variant, len(r.samples), sum(s.valid for s in r.samples))
            return None
        return code_of(call) + (variant,)

    def sample_bad(self):
        req = h.forecast_pb2.SampleCurrentsRequest(forecast_id="jet")
        if self.rng.random() < 0.5:
            p = req.points.add()
            p.frame.x, p.frame.y = float("nan"), 0.0
            variant = "nan"
        else:
            for _ in range(10001):
                p = req.points.add()
                p.frame.x, p.frame.y = 1.0, 0.0
            variant = "too many points"
        return code_of(lambda: self.stub.SampleCurrents(req, timeout=CALL_TIMEOUT_S)) + (variant,)

    def plan_valid(self, names):
        name = self.rng.choice(names)
        mission = valid_mission(name, self.coarse)

        def call():
            result, _ = h.plan(self.stub, mission, CALL_TIMEOUT_S)
            return self.check_plan(name, result)
        return code_of(call) + (name,)

    def plan_jet(self):
        return self.plan_valid(sorted(JET_VARIANTS))

    def plan_forecast(self):
        return self.plan_valid(["rtofs", "wcofs", "arctic_dive"])

    def plan_exports(self):
        return self.plan_valid(["rtofs_exports"])

    BAD_PLANS = ["nan", "unknown", "path", "huge grid", "time outside", "start outside",
                 "no goal", "zero speed", "sectors 9"]

    def plan_bad(self):
        variant = self.rng.choice(self.BAD_PLANS)
        m = h.jet_mission()
        if variant == "nan":
            m.start.frame.x = float("nan")
        elif variant == "unknown":
            m.forecast_id = "atlantis"
        elif variant == "path":
            m.forecast_id = "../ocean/wa_RTOFS_global"
        elif variant == "huge grid":
            m.grid_spacing_m = 1e-4
        elif variant == "time outside":
            m = h.rtofs_mission()
            m.depart.utc.FromJsonString("2030-01-01T00:00:00Z")
        elif variant == "start outside":
            m = h.rtofs_mission()
            m.start.geo.lon_deg = 10.0
        elif variant == "no goal":
            del m.goals[:]
        elif variant == "zero speed":
            m.speed_mps = 0.0
        elif variant == "sectors 9":
            m.sectors = 9
        return code_of(lambda: h.plan(self.stub, m, CALL_TIMEOUT_S) and None) + (variant,)

    def long_jet(self):
        m = h.jet_mission(grid=0.01)  # seconds of work even for a fast build: it is stopped
        m.method = h.mission_pb2.SEARCH_METHOD_TVE
        m.path = h.mission_pb2.PATH_QUALITY_GRAPH
        return m

    def plan_cancel(self):
        """A long plan cancelled after its first event, or after a random moment (maybe while it
        waits in the queue)."""
        call = self.stub.PlanMission(h.planner_pb2.PlanMissionRequest(mission=self.long_jet()),
                                     timeout=CALL_TIMEOUT_S)
        variant = "after first event" if self.rng.random() < 0.5 else "after a moment"
        try:
            if variant == "after first event":
                next(call)
            else:
                time.sleep(self.rng.uniform(0.0, 0.3))
            call.cancel()
            for _ in call:
                pass
            return "OK", "a cancelled plan finished", variant
        except h.grpc.RpcError:
            return call.code().name, None, variant

    def plan_deadline(self):
        timeout = self.rng.uniform(0.1, 0.5)
        return code_of(lambda: h.plan(self.stub, self.long_jet(), timeout) and
                       "a plan that cannot finish in %.2f s finished" % timeout) + ("",)

    def plan_slow_reader(self):
        """Reads each event late (up to 0.3 s), and the result after a pause of up to 2 s."""
        name = self.rng.choice(["rtofs_exports", "jet_0.1_zatve"])
        mission = valid_mission(name, self.coarse)

        def call():
            events = []
            it = self.stub.PlanMission(h.planner_pb2.PlanMissionRequest(mission=mission),
                                       timeout=CALL_TIMEOUT_S)
            time.sleep(self.rng.uniform(0.5, 2.0))
            for event in it:
                events.append(event)
                time.sleep(self.rng.uniform(0.0, 0.3))
            if not events or not events[-1].HasField("result"):
                return "no result"
            return self.check_plan(name, events[-1].result)
        return code_of(call) + (name,)

    def optimize(self):
        def call():
            events = list(self.stub.OptimizeDeparture(departure_request(), timeout=CALL_TIMEOUT_S))
            got = departure_signature(events[-1].result)
            if got != self.refs["departure"]:
                return "OptimizeDeparture: got %s, reference %s" % (got, self.refs["departure"])
            return None
        return code_of(call) + ("",)

    def optimize_bad(self):
        req = departure_request()
        variant = self.rng.choice(["no window", "zero step", "end before begin"])
        if variant == "no window":
            req.ClearField("window")
        elif variant == "zero step":
            req.window.step.field_time = 0.0
        else:
            req.window.end.field_time = -1.0
        return code_of(lambda: list(self.stub.OptimizeDeparture(req, timeout=CALL_TIMEOUT_S)) and
                       None) + (variant,)

    METHODS = ["ListForecasts", "LoadForecast", "SampleCurrents", "PlanMission",
               "OptimizeDeparture"]

    def garbage(self):
        """Bytes that are no protobuf message, to a random method."""
        method = self.rng.choice(self.METHODS)
        path = "/zermelo.v1.Planner/" + method
        body = bytes(self.rng.getrandbits(8) for _ in range(self.rng.randint(1, 64)))
        body = b"\xff\xff\xff\xff\x0f" + body  # a varint tag that no field can have
        if method in ("PlanMission", "OptimizeDeparture"):
            rpc = self.channel.unary_stream(path)
            return code_of(lambda: list(rpc(body, timeout=CALL_TIMEOUT_S)) and None) + (method,)
        rpc = self.channel.unary_unary(path)
        return code_of(lambda: rpc(body, timeout=CALL_TIMEOUT_S) and None) + (method,)

    def reconnect(self):
        """Drops this client's connection and opens a new one (connection churn)."""
        self.channel.close()
        self.connect()

        def call():
            h.wait_ready(self.channel, timeout=CALL_TIMEOUT_S)
            return None
        return code_of(call) + ("",)


# kind: (weight, method of Client, expected codes). RESOURCE_EXHAUSTED is expected nowhere: each
# client has one call in flight, so 8 clients never fill 2 workers plus a queue of 16.
# Bytes that are no message end as UNIMPLEMENTED: gRPC 1.51's callback server answers a request
# it cannot parse so, before the service runs; the server logs and counts it all the same
# (server/unparsed_request_log.h).
KINDS = {
    "list": (6, Client.list_forecasts, {"OK"}),
    "load": (6, Client.load, {"OK"}),
    "load_bad": (5, Client.load_bad, {"INVALID_ARGUMENT", "NOT_FOUND"}),
    "sample": (8, Client.sample, {"OK"}),
    "sample_bad": (4, Client.sample_bad, {"INVALID_ARGUMENT"}),
    "plan_jet": (14, Client.plan_jet, {"OK"}),
    "plan_forecast": (8, Client.plan_forecast, {"OK"}),
    "plan_exports": (3, Client.plan_exports, {"OK"}),
    "plan_bad": (10, Client.plan_bad, {"INVALID_ARGUMENT", "NOT_FOUND", "OUT_OF_RANGE"}),
    "plan_cancel": (5, Client.plan_cancel, {"CANCELLED"}),
    "plan_deadline": (5, Client.plan_deadline, {"DEADLINE_EXCEEDED"}),
    "plan_slow_reader": (3, Client.plan_slow_reader, {"OK"}),
    "optimize": (4, Client.optimize, {"OK"}),
    "optimize_bad": (3, Client.optimize_bad, {"INVALID_ARGUMENT"}),
    "garbage": (3, Client.garbage, {"UNIMPLEMENTED"}),
    "reconnect": (1, Client.reconnect, {"OK"}),
}
# Codes a variant may end with beyond its kind's set (none at present: each bad request's code
# is one of its kind's).


def client_main(index, address, out_dir, refs, coarse, end_at, seed, results):
    """One client process: calls until end_at (time.time()), then reports its records."""
    records = []  # (kind, variant, code, latency_s, problem)
    try:
        h.import_stubs(out_dir)
        rng = random.Random(seed * 1000 + index)
        client = Client(address, refs, coarse, rng)
        kinds = sorted(KINDS)
        weights = [KINDS[k][0] for k in kinds]
        # Every kind once first (in a random order), past end_at if need be, so that a run on a
        # slow machine makes each kind's call however short it is; then kinds drawn by weight.
        first = rng.sample(kinds, len(kinds))
        while first or time.time() < end_at:
            kind = first.pop() if first else rng.choices(kinds, weights)[0]
            started = time.monotonic()
            code, problem, variant = KINDS[kind][1](client)
            records.append((kind, variant, code, time.monotonic() - started, problem))
            time.sleep(rng.uniform(0.0, 0.02))  # a little think time
        client.channel.close()
        results.put((index, records, None))
    except Exception:  # noqa: BLE001 (reported as a failure of the run)
        results.put((index, records, traceback.format_exc()))


# ---- The run ---------------------------------------------------------------------------------

def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    k = min(len(ordered) - 1, max(0, math.ceil(q * len(ordered)) - 1))
    return ordered[k]


def references(address, coarse):
    """Every valid request's answer on the quiet server (after loading each forecast once)."""
    chan = h.channel(address)
    h.wait_ready(chan)
    stub = h.planner_pb2_grpc.PlannerStub(chan)
    for name in h.OCEAN_FILES:
        stub.LoadForecast(h.forecast_pb2.LoadForecastRequest(id=name[:-3]), timeout=CALL_TIMEOUT_S)
    refs = {}
    for name in sorted(JET_VARIANTS) + ["rtofs", "rtofs_exports", "wcofs", "arctic_dive"]:
        result, _ = h.plan(stub, valid_mission(name, coarse), CALL_TIMEOUT_S)
        if result.outcome != h.mission_pb2.OUTCOME_REACHED:
            raise RuntimeError("reference %s not reached: %s" % (name, result.reason))
        refs[name] = result_signature(result)
        if name.startswith("jet"):
            t = refs[name][1]
            if not T_STAR_P1 * (1 - 1e-9) <= t <= T_STAR_P1 * 1.02:
                raise RuntimeError("reference %s: travel time %g, T* %g" % (name, t, T_STAR_P1))
    events = list(stub.OptimizeDeparture(departure_request(), timeout=CALL_TIMEOUT_S))
    refs["departure"] = departure_signature(events[-1].result)
    chan.close()
    return refs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--server", required=True, help="the zermelo-server binary")
    parser.add_argument("--proto", required=True, help="the repository's proto/ directory")
    parser.add_argument("--out", required=True, help="a directory for stubs, the log and figures")
    parser.add_argument("--forecast-dir", required=True, help="the real forecast files")
    parser.add_argument("--seconds", type=float, default=600.0, help="length of the load phase")
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--warmup", type=float, default=None,
                        help="seconds of load before RSS is judged (default: 20 %% of the run)")
    parser.add_argument("--rss-growth", type=float, default=0.05,
                        help="largest RSS growth after warm-up, as a fraction")
    parser.add_argument("--rss-min-seconds", type=float, default=300.0,
                        help="shorter runs report RSS without judging it")
    parser.add_argument("--health-bound", type=float, default=HEALTH_BOUND_S,
                        help="seconds (default 1, 10 when ZERMELO_SANITIZE=1)")
    parser.add_argument("--coarse", action="store_true", default=SANITIZED,
                        help="coarser graphs, for sanitizer builds (default when "
                        "ZERMELO_SANITIZE=1)")
    parser.add_argument("--seed", type=int, default=14)
    args = parser.parse_args()
    if not os.path.isdir(args.forecast_dir):
        parser.error("--forecast-dir %s: not a directory" % args.forecast_dir)

    os.makedirs(args.out, exist_ok=True)
    stubs = os.path.join(args.out, "stubs")
    h.generate_stubs(args.proto, stubs)
    server = h.Server(args.server, os.path.join(args.out, "server.log"),
                      forecast_dir=args.forecast_dir, log_level="warn")
    failures = []
    print("zermelo-server pid %d on %s; forecast dir %s; %d clients for %.0f s"
          % (server.pid, server.address, args.forecast_dir, args.clients, args.seconds),
          flush=True)
    try:
        refs = references(server.address, args.coarse)
        run(args, server, refs, stubs, failures)
    finally:
        code = server.stop()
        if code != 0:
            failures.append("server exit code after SIGTERM: %s" % code)
    if failures:
        print("\nSOAK FAILED (%d):" % len(failures))
        for f in failures[:50]:
            print("  - " + f)
        if len(failures) > 50:
            print("  ... and %d more" % (len(failures) - 50))
        print("server log: %s" % server.log_path)
        return 1
    print("\nSOAK PASSED")
    return 0


def run(args, server, refs, stubs, failures):
    rss_samples, fd_samples = [], []  # (seconds since start, KiB), (seconds, count)
    prober = h.HealthProber(server.address, period=0.2, bound=args.health_bound)
    stop_sampling = threading.Event()
    t0 = time.monotonic()

    def sample():
        while not stop_sampling.is_set():
            rss = h.rss_kib(server.pid)
            if rss is None:
                break
            rss_samples.append((time.monotonic() - t0, rss))
            try:
                fd_samples.append((time.monotonic() - t0, h.open_fds(server.pid)))
            except OSError:
                pass
            stop_sampling.wait(1.0)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    prober.start()
    ctx = multiprocessing.get_context("spawn")  # gRPC does not survive fork
    results = ctx.Queue()
    end_at = time.time() + args.seconds
    procs = [ctx.Process(target=client_main,
                         args=(i, server.address, stubs, refs, args.coarse, end_at, args.seed,
                               results), daemon=True)
             for i in range(args.clients)]
    for p in procs:
        p.start()
    records = []
    for _ in procs:
        try:
            # A hang guard: every kind once (each call within its guard), and the run.
            index, recs, error = results.get(
                timeout=args.seconds + (len(KINDS) + 2) * CALL_TIMEOUT_S + 60)
        except Exception:  # noqa: BLE001 (queue.Empty: a client hung past every guard)
            failures.append("a client did not report within its hang guard")
            break
        records.extend(recs)
        if error:
            failures.append("client %d failed:\n%s" % (index, error))
    for p in procs:
        p.join(timeout=30)
        if p.is_alive():
            p.kill()
    elapsed = time.monotonic() - t0
    if not server.alive():
        failures.append("the server died during the run (exit %s)" % server.process.returncode)
    prober.stop()
    stop_sampling.set()
    sampler.join(timeout=10)
    report(args, records, elapsed, prober, rss_samples, fd_samples, failures)


def report(args, records, elapsed, prober, rss_samples, fd_samples, failures):
    by_kind = {}
    for kind, variant, code, latency, problem in records:
        by_kind.setdefault(kind, []).append((variant, code, latency, problem))
    print("\n%-17s %7s %7s %9s %9s %9s  %s" % ("kind", "calls", "per s", "p50 ms", "p99 ms",
                                               "max ms", "codes"))
    total = 0
    for kind in sorted(KINDS):
        rows = by_kind.get(kind, [])
        total += len(rows)
        latencies = [r[2] * 1000 for r in rows]
        codes = {}
        for _, code, _, _ in rows:
            codes[code] = codes.get(code, 0) + 1
        print("%-17s %7d %7.2f %9.1f %9.1f %9.1f  %s" % (
            kind, len(rows), len(rows) / elapsed, percentile(latencies, 0.5),
            percentile(latencies, 0.99), max(latencies) if latencies else float("nan"),
            " ".join("%s=%d" % c for c in sorted(codes.items()))))
        if not rows:
            failures.append("%s: no call made (the run is too short to judge it)" % kind)
        expected = KINDS[kind][2]
        for variant, code, latency, problem in rows:
            if code not in expected:
                failures.append("%s (%s): %s after %.3f s, expected %s" % (
                    kind, variant or "-", code, latency, "/".join(sorted(expected))))
            elif problem:
                failures.append("%s (%s): %s" % (kind, variant or "-", problem))
    print("%-17s %7d %7.2f" % ("all", total, total / elapsed))

    lat = prober.latencies
    print("\nhealth: %d checks, p50 %.1f ms, p99 %.1f ms, max %.1f ms (bound %.0f ms), %d failures"
          % (len(lat), percentile(lat, 0.5) * 1000, percentile(lat, 0.99) * 1000,
             prober.max_latency() * 1000, args.health_bound * 1000, len(prober.failures)))
    # The prober ran throughout: a check every 0.2 s plus its own latency, a quarter of that at
    # least (counted against what each check took, so a slow server is not a failure here).
    mean = statistics.mean(lat) if lat else 0.0
    if len(lat) < max(5, elapsed / (0.2 + mean) / 4):
        failures.append("health: only %d checks in %.0f s" % (len(lat), elapsed))
    for f in prober.failures:
        failures.append("health: " + f)

    if fd_samples:
        print("server file descriptors: min %d, max %d, last %d" % (
            min(f for _, f in fd_samples), max(f for _, f in fd_samples), fd_samples[-1][1]))
    judge_rss(args, elapsed, rss_samples, failures)


def judge_rss(args, elapsed, rss_samples, failures):
    if not rss_samples:
        failures.append("RSS: no sample")
        return
    with open(os.path.join(args.out, "rss.csv"), "w") as f:
        f.write("seconds,vmrss_kib\n")
        f.writelines("%.1f,%d\n" % s for s in rss_samples)
    warmup = args.warmup if args.warmup is not None else 0.2 * args.seconds
    window = max(10.0, min(60.0, 0.1 * args.seconds))
    points = sorted({0.0, warmup} | {warmup + k * (elapsed - warmup) / 4 for k in range(1, 5)})
    print("\nRSS (VmRSS, MiB) at:", ", ".join(
        "%.0f s %.1f" % (t, nearest(rss_samples, t) / 1024) for t in points))
    print("RSS max %.1f MiB over %d samples (all in %s)" % (
        max(r for _, r in rss_samples) / 1024, len(rss_samples),
        os.path.join(args.out, "rss.csv")))
    early = [r for t, r in rss_samples if warmup <= t < warmup + window]
    late = [r for t, r in rss_samples if t >= elapsed - window]
    if not early or not late:
        print("RSS growth: not enough samples after warm-up (%.0f s)" % warmup)
        return
    growth = statistics.median(late) / statistics.median(early) - 1
    judged = args.seconds >= args.rss_min_seconds
    print("RSS growth after warm-up (median of the last %.0f s against the %.0f s after %.0f s of "
          "warm-up): %+.2f %% (bound %.0f %%%s)" % (
              window, window, warmup, growth * 100, args.rss_growth * 100,
              "" if judged else "; not judged: runs shorter than %.0f s are still warming up"
              % args.rss_min_seconds))
    if judged and growth > args.rss_growth:
        failures.append("RSS grew %.2f %% after warm-up (bound %.0f %%)" % (
            growth * 100, args.rss_growth * 100))


def nearest(samples, t):
    return min(samples, key=lambda s: abs(s[0] - t))[1]


if __name__ == "__main__":
    sys.exit(main())
