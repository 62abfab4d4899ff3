#!/usr/bin/env python3
"""Fault injection against a real zermelo-server: one case per run (each is its own ctest test).

Every case starts the server on a free loopback port over a temporary copy of the real forecast
files it needs (so that it may replace, truncate or delete them), injects its fault while loads
and plans run, and checks that
  - the other calls keep being served: a monitor on its own connection checks health (SERVING
    within 1 s; 30 s, a hang guard, under the sanitizers) and plans the jet (the answer a quiet
    server gave) every 0.25 s, during the fault and after it;
  - no finished result is lost or corrupted: every plan or sample that ends OK equals the answer
    the quiet server gave before the fault;
  - calls end with the codes the case expects, and the server exits 0 on SIGTERM.

Cases:
  replaced          forecast files replaced atomically (by an identical copy, by another valid
                    file and back) during loads and plans
  replaced_in_place a netCDF-4 file rewritten in place during loads and plans
  deleted           forecast files deleted (and put back) during loads and plans: each load is
                    OK or NOT_FOUND naming the forecast (never another code), a copy loaded
                    before is served (plans, LoadForecast without reload) while its file is gone
  truncated_nc4     netCDF-4 files truncated, then reloaded: the reloads fail naming the file,
                    the old copy keeps being served
  truncated_classic classic (CDF-1) file truncated, then reloaded: the load fails naming the file
                    and the old data keeps being served; a server that only has the truncated
                    file serves no plan from it. NEEDS the fix of issue 14 defect 2.
  truncated_during_load
                    RTOFS (classic) and WCOFS (netCDF-4) truncated and restored while loads read
                    them: never a load of zero-filled data (LoadForecast parses a checked copy of
                    the bytes: core/forecast/file_bytes.h)
  stalled_reader    clients that stop reading a stream (the result bigger than the flow-control
                    window): workers stay free, and the result arrives whole when they read again;
                    a stalled client that disconnects frees its call
  idle_connections  1000 idle connections (TCP only, HTTP/2 preface only, idle gRPC channels)
  cache_bound       the cache at its byte bound (--cache-bytes 4M) with concurrent loads of
                    different files and plans through them

Usage: faults.py SERVER PROTO_DIR OUT_DIR OCEAN_DIR CASE
"""
import os
import random
import resource
import shutil
import socket
import sys
import tempfile
import threading
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness as h  # noqa: E402
import soak  # noqa: E402 (the missions and their signatures)

COARSE = soak.SANITIZED  # sanitizer builds: coarser graphs (soak.valid_mission)
TIMEOUT_S = soak.CALL_TIMEOUT_S  # hang guard on each call
HEALTH_S = soak.HEALTH_BOUND_S  # health's guard (soak.py says why it is not 1 s)
FAULT_S = 8.0      # how long each fault runs
# Codes a failed load of a truncated or rewritten file may end with (a deleted file is exactly
# NOT_FOUND: case_deleted): each names the file (NOT_FOUND, INVALID_ARGUMENT,
# FAILED_PRECONDITION are core's load errors; DATA_LOSS would fit a short file as well).
# UNAVAILABLE: the file changed while it was read (core/forecast/file_identity.h); a retry works.
LOAD_ERRORS = {"NOT_FOUND", "INVALID_ARGUMENT", "FAILED_PRECONDITION", "DATA_LOSS", "UNAVAILABLE"}


class Checks:
    def __init__(self):
        self.failures = []
        self.lock = threading.Lock()

    def check(self, ok, what):
        with self.lock:
            print(("ok: " if ok else "FAIL: ") + what, flush=True)
            if not ok:
                self.failures.append(what)
        return ok


def reached(signature):
    """A plan's signature (soak.result_signature) that reached its goal."""
    return bool(signature) and signature[0] == "OUTCOME_REACHED"


def code_and_details(fn):
    """(code name, details, value) of a call."""
    try:
        return "OK", "", fn()
    except h.grpc.RpcError as e:
        return e.code().name, e.details() or "", None


class Monitor(threading.Thread):
    """Health and a jet plan every 0.25 s on a connection of its own; every failure recorded."""

    def __init__(self, address, jet_ref):
        super().__init__(daemon=True)
        self.address, self.jet_ref = address, jet_ref
        self.health_max_s = 0.0
        self.rounds = 0
        self.failures = []
        self.halt = threading.Event()
        self.lock = threading.Lock()  # held during a round: hold it to pause the monitor

    def one_round(self, stub, health):
        with self.lock:
            self._round(stub, health)

    def _round(self, stub, health):
        try:
            status, took = h.health_check(health, timeout=10)
            self.health_max_s = max(self.health_max_s, took)
            if status != "SERVING" or took > HEALTH_S:
                self.failures.append("health %s after %.3f s" % (status, took))
        except h.grpc.RpcError as e:
            self.failures.append("health: %s %s" % (e.code().name, e.details()))
        try:
            result, _ = h.plan(stub, soak.valid_mission("jet_0.4_zatve", COARSE), TIMEOUT_S)
            if soak.result_signature(result) != self.jet_ref:
                self.failures.append("jet plan %s, expected %s" % (
                    soak.result_signature(result), self.jet_ref))
        except h.grpc.RpcError as e:
            self.failures.append("jet plan: %s %s" % (e.code().name, e.details()))
        self.rounds += 1

    def run(self):
        chan = h.channel(self.address)
        stub = h.planner_pb2_grpc.PlannerStub(chan)
        health = h.health_pb2_grpc.HealthStub(chan)
        while not self.halt.is_set():
            self.one_round(stub, health)
            self.halt.wait(0.25)
        self.one_round(stub, health)  # after the fault
        chan.close()

    def finish(self, checks, during):
        # A fault that ends quickly (a refusal at open) must still overlap rounds of the
        # monitor: wait for two before the last one, however fast the machine is.
        waited = time.monotonic() + 2 * TIMEOUT_S
        while self.rounds < 2 and self.is_alive() and time.monotonic() < waited:
            time.sleep(0.05)
        self.halt.set()
        self.join(timeout=2 * TIMEOUT_S)
        checks.check(self.rounds >= 3, "the monitor ran %d rounds of health and a jet plan %s"
                     % (self.rounds, during))
        checks.check(not self.failures, "health within %.0f s (max %.0f ms) and jet plans equal "
                     "to the quiet server's, during and after %s%s" % (
                         HEALTH_S, self.health_max_s * 1000, during,
                         "" if not self.failures else ": " + "; ".join(self.failures[:5])))


LIVE_CASES = []  # cleaned up by main() when a case ends with an exception


class Case:
    """A server over a temporary copy of `files`; `stub` on a connection of its own."""

    def __init__(self, args, name, files, extra=(), log_level="info"):
        LIVE_CASES.append(self)
        self.server_bin, self.proto, self.out, self.ocean = args
        self.name = name
        self.checks = Checks()
        self.work = h.copy_ocean(self.ocean, files)
        self.server = h.Server(self.server_bin, os.path.join(self.out, name + ".log"),
                               forecast_dir=self.work, extra=extra, log_level=log_level)
        print("%s: zermelo-server pid %d on %s over %s" % (name, self.server.pid,
                                                         self.server.address, self.work))
        self.channel = h.channel(self.server.address)
        h.wait_ready(self.channel)
        self.stub = h.planner_pb2_grpc.PlannerStub(self.channel)
        result, _ = h.plan(self.stub, soak.valid_mission("jet_0.4_zatve", COARSE), TIMEOUT_S)
        self.jet_ref = soak.result_signature(result)

    def path(self, file_name):
        return os.path.join(self.work, file_name)

    def restore(self, file_name):
        """Puts the original file back (atomically)."""
        tmp = self.path(file_name + ".restore")
        shutil.copyfile(os.path.join(self.ocean, file_name), tmp)
        os.replace(tmp, self.path(file_name))

    def load(self, forecast_id, reload=False):
        return code_and_details(lambda: self.stub.LoadForecast(
            h.forecast_pb2.LoadForecastRequest(id=forecast_id, reload=reload), timeout=TIMEOUT_S))

    def plan(self, name, stub=None):
        stub = stub or self.stub
        return code_and_details(lambda: soak.result_signature(
            h.plan(stub, soak.valid_mission(name, COARSE), TIMEOUT_S)[0]))

    def monitor(self):
        m = Monitor(self.server.address, self.jet_ref)
        m.start()
        return m

    def end(self):
        self.channel.close()
        alive = self.server.alive()
        code = self.server.stop()
        self.checks.check(alive and code == 0, "the server ran throughout and exits 0 on SIGTERM "
                          "(alive %s, exit %s)" % (alive, code))
        shutil.rmtree(self.work, ignore_errors=True)
        if self in LIVE_CASES:
            LIVE_CASES.remove(self)
        if self.checks.failures:
            print("%d check(s) failed; server log: %s" % (len(self.checks.failures),
                                                          self.server.log_path))
            return 1
        print("all checks passed")
        return 0


def in_threads(n, target):
    threads = [threading.Thread(target=target, args=(i,), daemon=True) for i in range(n)]
    for t in threads:
        t.start()
    return threads


def join_all(threads, checks, what):
    for t in threads:
        t.join(timeout=FAULT_S + 4 * TIMEOUT_S)
    checks.check(not any(t.is_alive() for t in threads), what + ": every call ended")


def rtofs_samples_request(time_utc):
    """A node-by-node sample of the RTOFS grid (34 x 38, nearest node) at one time."""
    req = h.forecast_pb2.SampleCurrentsRequest(forecast_id="wa_RTOFS_global")
    for i in range(34):
        for j in range(38):
            p = req.points.add()
            p.geo.lon_deg = -126.763 + i * (2.7499 / 33)
            p.geo.lat_deg = 46.578 + j * (3.0832 / 37)
    req.time.utc.FromJsonString(time_utc)
    req.interpolation.space = h.common_pb2.SPACE_SCHEME_NEAREST
    return req


RTOFS_LAST = "2024-11-05T00:00:00Z"


def samples_of(stub, req):
    return code_and_details(lambda: [(s.valid, s.east_mps, s.north_mps) for s in
                                     stub.SampleCurrents(req, timeout=TIMEOUT_S).samples])


class Until:
    """True once `seconds` have passed and at least min_loads loads and min_plans plans have
    ended (so that a slow machine, or a sanitizer build, still injects enough), or after the hang
    guard MAX_STORM_S."""

    def __init__(self, seconds, loads, plans, min_loads, min_plans, more=None):
        self.started = time.monotonic()
        self.seconds, self.loads, self.plans = seconds, loads, plans
        self.min_loads, self.min_plans = min_loads, min_plans
        self.more = more or (lambda: True)

    def __call__(self):
        elapsed = time.monotonic() - self.started
        if elapsed >= MAX_STORM_S:
            return True
        return elapsed >= self.seconds and len(self.loads) >= self.min_loads and \
            len(self.plans) >= self.min_plans and self.more()


MAX_STORM_S = 300.0


def storm(case, seconds, loaders, planners, fault, load_ids, plan_names,
          min_loads=4 if COARSE else 20, min_plans=2 if COARSE else 6, loads=None, more=None):
    """Runs `fault()` in a loop while loader threads reload load_ids and planner threads plan
    plan_names, for `seconds` and at least min_loads loads and min_plans plans (and until
    `more()`, when given, is true); returns (load outcomes, plan outcomes) as lists of (id, code,
    details, value). `loads`: the list to append load outcomes to, for a fault that follows
    them."""
    loads, plans = ([] if loads is None else loads), []
    done = Until(seconds, loads, plans, min_loads if loaders else 0, min_plans if planners else 0,
                 more)

    def loader(i):
        rng = random.Random(i)
        while not done():
            fid = rng.choice(load_ids)
            code, details, reply = case.load(fid, reload=True)
            loads.append((fid, code, details, reply))
            time.sleep(rng.uniform(0.0, 0.05))  # lets a fault that follows the loads act

    def planner(i):
        rng = random.Random(100 + i)
        chan = h.channel(case.server.address)
        stub = h.planner_pb2_grpc.PlannerStub(chan)
        while not done():
            name = rng.choice(plan_names)
            code, details, sig = case.plan(name, stub)
            plans.append((name, code, details, sig))
        chan.close()

    def faulter():
        while not done():
            fault()

    threads = [threading.Thread(target=loader, args=(i,), daemon=True) for i in range(loaders)]
    threads += [threading.Thread(target=planner, args=(i,), daemon=True) for i in range(planners)]
    threads.append(threading.Thread(target=faulter, daemon=True))
    for t in threads:
        t.start()
    join_all(threads, case.checks, "the storm")
    return loads, plans


def summarize(what, outcomes):
    counts = {}
    for _, code, _, _ in outcomes:
        counts[code] = counts.get(code, 0) + 1
    print("   %s: %d calls, %s" % (what, len(outcomes),
                                   " ".join("%s=%d" % c for c in sorted(counts.items()))))
    return counts


# ---- The cases -------------------------------------------------------------------------------

def case_replaced(args):
    """Replaced under loads and plans, atomically (rename over it): by an identical copy, and by
    another valid file (WCOFS's bytes under RTOFS's name) and back."""
    files = ["wa_RTOFS_global.nc", "WCOFS_subset.nc"]
    case = Case(args, "replaced", files)
    c = case.checks
    refs = {name: case.plan(name)[2] for name in ("rtofs", "wcofs")}
    rtofs_area = case.load("wa_RTOFS_global")[2].forecast.area
    wcofs_area = case.load("WCOFS_subset")[2].forecast.area
    c.check(all(reached(r) for r in refs.values()), "reference plans through RTOFS and WCOFS "
            "reach their goals: %s" % refs)
    monitor = case.monitor()

    # 1. Atomic replacement by an identical copy: every load and plan succeeds, unchanged.
    def same_copy():
        case.restore("wa_RTOFS_global.nc")
        time.sleep(0.01)
    loads, plans = storm(case, FAULT_S, 2, 2, same_copy, ["wa_RTOFS_global"], ["rtofs"])
    summarize("identical copy renamed over the file: loads", loads)
    summarize("plans", plans)
    c.check(loads and all(code == "OK" for _, code, _, _ in loads),
            "every reload of a file atomically replaced by an identical copy succeeds")
    c.check(plans and all(code == "OK" and sig == refs["rtofs"] for _, code, _, sig in plans),
            "every plan during those replacements equals the quiet server's")

    # 2. Atomic replacement by another valid forecast, and back: each load sees one whole file
    #    (RTOFS's area or WCOFS's, never a mix); plans either equal RTOFS's answer or are refused
    #    because the start is outside the (now WCOFS) area.
    flip = [False]
    swap_loads = []
    flipped_at = [0]

    def other_file():
        # The next swap once a load that ended since the last one holds the file now in place,
        # so that however slow the loads (a sanitizer build on a busy machine made 6 in 5
        # minutes), and however many end together, both files are read in turn: counted, not
        # timed. (Swapping once per finished load swapped back before any load read WCOFS when
        # two loads ended at once.)
        source = "WCOFS_subset.nc" if not flip[0] else "wa_RTOFS_global.nc"
        in_place = wcofs_area if flip[0] else rtofs_area
        tmp = case.path("swap.tmp")
        if not os.path.exists(tmp):
            shutil.copyfile(os.path.join(case.ocean, source), tmp)
        if not any(reply is not None and reply.forecast.area == in_place
                   for _, _, _, reply in swap_loads[flipped_at[0]:]):
            time.sleep(0.001)
            return
        flipped_at[0] = len(swap_loads)
        os.replace(tmp, case.path("wa_RTOFS_global.nc"))
        flip[0] = not flip[0]
    def saw_both():
        areas = [reply.forecast.area for _, _, _, reply in swap_loads if reply is not None]
        return rtofs_area in areas and wcofs_area in areas
    loads, plans = storm(case, FAULT_S, 2, 2, other_file, ["wa_RTOFS_global"], ["rtofs"],
                         loads=swap_loads, more=saw_both)
    summarize("RTOFS and WCOFS renamed over the file in turn: loads", loads)
    summarize("plans", plans)
    # A load may fail when the file changes between the reader's two opens of it (the regular
    # reader, then the curvilinear one): reported in the fault tests' notes; it must name the file.
    bad = [(code, d[:120]) for _, code, d, reply in loads
           if not ((code == "OK" and reply.forecast.area in (rtofs_area, wcofs_area)) or
                   (code in LOAD_ERRORS and "wa_RTOFS_global" in d))]
    c.check(loads and not bad, "each reload holds one whole file (RTOFS's area or WCOFS's) or "
            "fails naming it%s" % (": %s" % bad[:3] if bad else ""))
    for _, code, d, _ in loads:
        if code != "OK":
            print("   a reload failed: %s: %s" % (code, d[:160]))
    c.check(any(r.forecast.area == wcofs_area for _, _, _, r in loads if r) and
            any(r.forecast.area == rtofs_area for _, _, _, r in loads if r),
            "reloads saw both files (the fault was real)")
    bad = [(code, d) for _, code, d, sig in plans
           if not ((code == "OK" and sig == refs["rtofs"]) or
                   (code in ("INVALID_ARGUMENT", "OUT_OF_RANGE") and
                    ("start" in d or "does not overlap" in d)))]
    c.check(plans and not bad, "each plan equals RTOFS's answer or is refused because it lies "
            "outside the swapped-in area%s" % (": %s" % bad[:3] if bad else ""))
    case.restore("wa_RTOFS_global.nc")
    code, _, _ = case.load("wa_RTOFS_global", reload=True)
    c.check(code == "OK" and case.plan("rtofs")[2] == refs["rtofs"],
            "after the original is back, a reload and a plan give the quiet server's answer")

    monitor.finish(c, "the replacements")
    return case.end()


def replaced_in_place(args):
    """WCOFS (netCDF-4) rewritten in place (truncated to nothing, then written again in 64 KB
    steps) while loads and plans run: each load holds the whole file or fails naming it, and the
    server survives (netCDF-C and HDF5 crashed on bytes changing under them before loads parsed
    a checked copy of the bytes)."""
    case = Case(args, "replaced_in_place", ["WCOFS_subset.nc"])
    c = case.checks
    refs = {"wcofs": case.plan("wcofs")[2]}
    c.check(reached(refs["wcofs"]), "reference plan through WCOFS: %s" % (refs["wcofs"],))
    monitor = case.monitor()

    def in_place():
        with open(case.path("WCOFS_subset.nc"), "r+b") as f, \
                open(os.path.join(case.ocean, "WCOFS_subset.nc"), "rb") as src:
            f.truncate(0)
            while True:
                chunk = src.read(64 * 1024)
                if not chunk:
                    break
                f.write(chunk)
                f.flush()
                time.sleep(0.005)
        time.sleep(0.02)
    loads, plans = storm(case, FAULT_S, 2, 2, in_place, ["WCOFS_subset"], ["wcofs"])
    summarize("WCOFS rewritten in place: loads", loads)
    summarize("plans", plans)
    if not c.check(case.server.alive(), "the server survived the rewrites (exit %s; the log's "
                   "last line: %s)" % (case.server.process.returncode,
                                       case.server.log_text().strip().splitlines()[-1:])):
        return case.end()
    ref_bytes = case.load("WCOFS_subset")[2].forecast.bytes_in_memory
    bad_loads = [(code, d[:100]) for _, code, d, reply in loads
                 if not ((code == "OK" and reply.forecast.bytes_in_memory == ref_bytes and
                          reply.forecast.time_steps == 4) or
                         (code in LOAD_ERRORS and "WCOFS_subset" in d))]
    c.check(loads and not bad_loads, "each reload of a file being rewritten loads it whole or "
            "fails naming it%s" % (": %s" % bad_loads[:3] if bad_loads else ""))
    wrong = [(code, sig or d[:80]) for _, code, d, sig in plans
             if code != "OK" or sig != refs["wcofs"]]
    c.check(plans and not wrong, "every plan through WCOFS during the rewrites equals the quiet "
            "server's %s%s" % (refs["wcofs"], ": %d differ: %s" % (len(wrong), wrong[:3])
                               if wrong else ""))
    case.restore("WCOFS_subset.nc")
    c.check(case.load("WCOFS_subset", reload=True)[0] == "OK" and
            case.plan("wcofs")[2] == refs["wcofs"], "after the rewrites, reload and plan as before")
    monitor.finish(c, "the rewrites")
    return case.end()


def case_deleted(args):
    """Deleted (and put back) during loads and plans."""
    case = Case(args, "deleted", ["wa_RTOFS_global.nc", "WCOFS_subset.nc", "Nordic_subset.nc"])
    c = case.checks
    refs = {name: case.plan(name)[2] for name in ("rtofs", "wcofs")}
    c.check(all(reached(r) for r in refs.values()), "reference plans through RTOFS and WCOFS "
            "reach their goals: %s" % refs)
    rtofs_bytes = case.load("wa_RTOFS_global")[2].forecast.bytes_in_memory
    monitor = case.monitor()

    # A loaded forecast whose file is deleted keeps being served from the cache.
    os.remove(case.path("wa_RTOFS_global.nc"))
    code, details, _ = case.load("wa_RTOFS_global", reload=True)
    c.check(code == "NOT_FOUND" and "wa_RTOFS_global" in details,
            "reloading a deleted file is NOT_FOUND naming it (%s: %s)" % (code, details))
    code, _, sig = case.plan("rtofs")
    c.check(code == "OK" and sig == refs["rtofs"],
            "a plan through a loaded forecast whose file was deleted equals the quiet server's")
    listed = {f.id: f.loaded for f in case.stub.ListForecasts(
        h.forecast_pb2.ListForecastsRequest(), timeout=TIMEOUT_S).forecasts}
    c.check(listed.get("wa_RTOFS_global") is True, "ListForecasts still lists it as loaded")
    code, details, reply = case.load("wa_RTOFS_global")
    c.check(code == "OK" and reply.forecast.bytes_in_memory == rtofs_bytes and
            reply.load_time.ToTimedelta().total_seconds() == 0,
            "LoadForecast (no reload) of the loaded forecast whose file is gone answers the cached "
            "copy, not read again (%s %s)" % (code, details))
    # A forecast never loaded whose file is gone: NOT_FOUND naming it.
    os.remove(case.path("Nordic_subset.nc"))
    code, details, _ = case.load("Nordic_subset")
    c.check(code == "NOT_FOUND" and "Nordic_subset" in details, "loading a forecast never loaded "
            "whose file is gone is NOT_FOUND naming it (%s: %s)" % (code, details))
    case.restore("wa_RTOFS_global.nc")

    # Deleted and put back over and over while loads and plans of both files run.
    def delete_and_restore():
        name = random.choice(["wa_RTOFS_global.nc", "WCOFS_subset.nc"])
        os.remove(case.path(name))
        time.sleep(random.uniform(0.0, 0.05))
        case.restore(name)
        time.sleep(random.uniform(0.0, 0.05))
    deleted_loads = []

    def saw_both():  # counted, not timed: a few slow loads may all find the file, or none
        codes = [code for _, code, _, _ in deleted_loads]
        return "OK" in codes and "NOT_FOUND" in codes
    loads, plans = storm(case, FAULT_S, 3, 2, delete_and_restore,
                         ["wa_RTOFS_global", "WCOFS_subset"], ["rtofs", "wcofs"],
                         loads=deleted_loads, more=saw_both)
    counts = summarize("files deleted and put back: loads", loads)
    summarize("plans", plans)
    # The file is there (OK) or gone (NOT_FOUND): a reader that opened it holds the whole file
    # whatever happens to the name, so no other code can occur (forecast.proto, LoadForecast).
    bad = [(fid, code, d[:100]) for fid, code, d, reply in loads
           if not (code == "OK" or (code == "NOT_FOUND" and fid in d))]
    c.check(loads and not bad, "each reload succeeds or is NOT_FOUND naming the forecast%s" % (
        ": %s" % bad[:3] if bad else ""))
    c.check(counts.get("NOT_FOUND", 0) > 0 and counts.get("OK", 0) > 0,
            "some reloads found the file gone and some found it (the fault was real)")
    c.check(plans and all(code == "OK" and sig == refs[name] for name, code, _, sig in plans),
            "every plan during the deletions equals the quiet server's (the cache keeps serving)")
    for name in ("rtofs", "wcofs"):
        fid = "wa_RTOFS_global" if name == "rtofs" else "WCOFS_subset"
        c.check(case.load(fid, reload=True)[0] == "OK" and case.plan(name)[2] == refs[name],
                "after the files are back, %s reloads and plans as before" % fid)
    monitor.finish(c, "the deletions")
    return case.end()


def truncated_nc4(args):
    """netCDF-4 (HDF5) files truncated, then reloaded: each reload fails naming the file, and
    the copy loaded before keeps being served."""
    case = Case(args, "truncated_nc4", ["WCOFS_subset.nc", "Nordic_subset.nc"])
    c = case.checks
    ref = case.plan("wcofs")[2]
    c.check(reached(ref), "reference plan through WCOFS: %s" % (ref,))
    nordic_bytes = case.load("Nordic_subset")[2].forecast.bytes_in_memory
    monitor = case.monitor()
    for name, cut in (("WCOFS_subset.nc", 100), ("WCOFS_subset.nc", 200000),
                      ("Nordic_subset.nc", 100)):
        fid = name[:-3]
        os.truncate(case.path(name), os.path.getsize(case.path(name)) - cut)
        code, details, _ = case.load(fid, reload=True)
        c.check(code in LOAD_ERRORS and fid in details, "%s short by %d bytes: the reload fails "
                "naming it (%s: %s)" % (name, cut, code, details[:120]))
        if fid == "WCOFS_subset":
            code, _, sig = case.plan("wcofs")
            c.check(code == "OK" and sig == ref, "the copy loaded before keeps being served")
        else:
            code, _, reply = case.load(fid)
            c.check(code == "OK" and reply.forecast.bytes_in_memory == nordic_bytes,
                    "the copy of %s loaded before keeps being served" % fid)
        case.restore(name)

    monitor.finish(c, "the truncations")
    return case.end()


def truncated_classic(args):
    """A classic (CDF-1) file short by 100 bytes (the issue's case) and by 5000 bytes (within the
    last record's water_v: the velocities there read as zeros) must never be served."""
    case = Case(args, "truncated_classic", ["wa_RTOFS_global.nc"])
    c = case.checks
    ref_plan = case.plan("rtofs")[2]
    samples_req = rtofs_samples_request(RTOFS_LAST)
    ref_samples = samples_of(case.stub, samples_req)[2]
    c.check(reached(ref_plan) and ref_samples is not None, "reference plan (%s) and samples"
            % (ref_plan,))
    monitor = case.monitor()
    name = "wa_RTOFS_global.nc"
    for cut in (100, 5000):
        os.truncate(case.path(name), os.path.getsize(case.path(name)) - cut)
        code, details, _ = case.load("wa_RTOFS_global", reload=True)
        c.check(code in LOAD_ERRORS and "wa_RTOFS_global" in details,
                "RTOFS (classic netCDF) short by %d bytes: the reload fails naming it (%s: %s)"
                % (cut, code, details[:120]))
        code, _, got = samples_of(case.stub, samples_req)
        c.check(code == "OK" and got == ref_samples,
                "the copy loaded before keeps being served (samples at its last step unchanged)")
        code, _, sig = case.plan("rtofs")
        c.check(code == "OK" and sig == ref_plan, "plans give the quiet server's answer")
        case.restore(name)
    monitor.finish(c, "the truncations")
    status = case.end()

    # A server that only ever sees the truncated file serves nothing from it.
    fresh = Case(args, "truncated_classic_fresh", [name])
    os.truncate(fresh.path(name), os.path.getsize(fresh.path(name)) - 5000)
    code, details, _ = fresh.load("wa_RTOFS_global")
    fresh.checks.check(code in LOAD_ERRORS and "wa_RTOFS_global" in details,
                       "a fresh server: loading the short file fails naming it (%s: %s)"
                       % (code, details[:120]))
    code, details, _ = fresh.plan("rtofs")
    fresh.checks.check(code in LOAD_ERRORS, "a fresh server: no plan through the short file (%s)"
                       % code)
    code, details, _ = samples_of(fresh.stub, samples_req)
    fresh.checks.check(code in LOAD_ERRORS, "a fresh server: no samples of the short file (%s)"
                       % code)
    return max(status, fresh.end())


def truncated_during_load(args):
    """RTOFS (classic CDF-1) and WCOFS (netCDF-4) truncated and restored while loads read them:
    every load that succeeds holds the file's real data. Both readers fill what lies past the
    end of a file with zeros (netCDF-C for classic files, HDF5's sec2 driver for netCDF-4), so a
    size check at open alone cannot see a file that shrinks while it is read."""
    files = ["wa_RTOFS_global.nc", "WCOFS_subset.nc"]
    case = Case(args, "truncated_during_load", files)
    c = case.checks
    samples_req = rtofs_samples_request(RTOFS_LAST)
    fingerprints = {  # what each file's data gives on the quiet server
        "wa_RTOFS_global": lambda: samples_of(case.stub, samples_req),
        "WCOFS_subset": lambda: case.plan("wcofs"),
    }
    refs = {fid: f()[2] for fid, f in fingerprints.items()}
    c.check(refs["wa_RTOFS_global"] is not None and reached(refs["WCOFS_subset"]),
            "reference samples of RTOFS and plan through WCOFS")
    monitor = case.monitor()
    served_wrong, loads = [], []

    def outcomes_seen():  # both a failed and a successful reload of each file: the fault was real
        return all(any(l[0] == fid and (l[1] == "OK") == ok for l in list(loads))
                   for fid in fingerprints for ok in (True, False))
    # Counted, not timed: on a slow machine the storm goes on until both outcomes were seen.
    done = Until(2 * FAULT_S, loads, [], 4 if COARSE else 20, 0, outcomes_seen)

    def truncate_and_restore(i):
        name = files[i]
        size = os.path.getsize(case.path(name))
        rng = random.Random(i)
        while not done():
            # RTOFS: inside its last record (time stays whole, velocities go); WCOFS: anywhere.
            cut = rng.randint(1, 9000) if i == 0 else rng.randint(1, size - 1)
            os.truncate(case.path(name), size - cut)
            time.sleep(rng.uniform(0.0, 0.02))
            case.restore(name)
            time.sleep(rng.uniform(0.0, 0.02))

    def loader(i):
        fid = files[i % 2][:-3]
        while not done():
            code, details, _ = case.load(fid, reload=True)
            loads.append((fid, code, details, None))
            if code == "OK":
                got = fingerprints[fid]()
                if got[0] != "OK" or got[2] != refs[fid]:
                    served_wrong.append((fid, got[0], str(got[2])[:80]))
    join_all(in_threads(2, truncate_and_restore) + in_threads(4, loader), c, "the truncations")
    counts = summarize("RTOFS and WCOFS truncated and restored: loads", loads)
    bad = [(fid, code, d[:100]) for fid, code, d, _ in loads
           if not (code == "OK" or (code in LOAD_ERRORS and fid in d))]
    c.check(loads and not bad, "each reload succeeds or fails naming the file%s"
            % (": %s" % bad[:3] if bad else ""))
    c.check(outcomes_seen(), "reloads of each file failed and succeeded (the fault was real)")
    c.check(not served_wrong, "no successful reload served other data than the file's (%d of %d "
            "did: %s)" % (len(served_wrong), counts.get("OK", 0), served_wrong[:3]))
    for name in files:
        case.restore(name)
        fid = name[:-3]
        c.check(case.load(fid, reload=True)[0] == "OK" and fingerprints[fid]()[2] == refs[fid],
                "after %s is back, it reloads and serves as before" % fid)
    monitor.finish(c, "the truncations")
    return case.end()


def stalled_reader(args):
    """Clients that stop reading a stream whose result (about 80 KB: a plan with every export)
    is bigger than their receive window, so the server cannot send it."""
    case = Case(args, "stalled_reader", ["wa_RTOFS_global.nc"], extra=["--pool-threads", "2"])
    c = case.checks
    ref = case.plan("rtofs_exports")[2]
    c.check(reached(ref), "reference plan with every export: %s" % (ref,))
    mission = soak.valid_mission("rtofs_exports", COARSE)
    size = h.plan(case.stub, mission, TIMEOUT_S)[0].ByteSize()
    c.check(size > 2 * 16384, "the result (%d bytes) is bigger than the stalled clients' 16 KB "
            "receive window" % size)
    monitor = case.monitor()
    rss_before = h.rss_kib(case.server.pid)

    def log_finished():  # the call's one "rpc" line, not the "plan" line of its mission
        return case.server.log_text().count(" rpc method=PlanMission ")

    stalled = []
    # More stalled streams than workers (2), each on its own connection: six times as many, three
    # times under the sanitizers (each of their plans costs a Debug build seconds of CPU).
    n_stalled = 6 if COARSE else 12
    # A small receive window (no BDP probing, which would grow it): the client stops taking
    # data after 16 KB, as a client that stops reading does once gRPC's buffers are full.
    small_window = {"grpc.http2.bdp_probe": 0, "grpc.http2.lookahead_bytes": 16384}
    for _ in range(n_stalled):
        chan = h.channel(case.server.address, **small_window)
        stub = h.planner_pb2_grpc.PlannerStub(chan)
        stalled.append((chan, stub.PlanMission(h.planner_pb2.PlanMissionRequest(mission=mission),
                                               timeout=TIMEOUT_S)))
    # Another stalled stream that never reads again: its client disconnects.
    quitter = h.channel(case.server.address, **small_window)
    quit_call = h.planner_pb2_grpc.PlannerStub(quitter).PlanMission(
        h.planner_pb2.PlanMissionRequest(mission=mission), timeout=TIMEOUT_S)
    # While they stall: other calls are served (the workers are not stuck in writes).
    deadline = time.monotonic() + FAULT_S
    plans = []
    while time.monotonic() < deadline:
        plans.append(case.plan("rtofs_exports"))
    summarize("plans while %d streams stall" % (n_stalled + 1), [(None,) + p for p in plans])
    c.check(plans and all(code == "OK" and sig == ref for code, _, sig in plans),
            "plans on another connection succeed while %d streams stall, equal to the quiet "
            "server's" % (n_stalled + 1))
    with monitor.lock:  # every PlanMission so far has ended, but for the stalled ones
        started = 3 + monitor.rounds + len(plans) + len(stalled) + 1
        unfinished = started - log_finished()
    print("   server RSS %d KiB before the stall, %d KiB during it; %d of the %d stalled calls "
          "not finished on the server" % (rss_before, h.rss_kib(case.server.pid), unfinished,
                                          n_stalled + 1))
    c.check(unfinished > 0, "the stall was real: the server could not finish a stalled call")
    quit_call.cancel()
    quitter.close()
    # The stalled clients read again: each gets the whole result.
    got = []
    for chan, call in stalled:
        try:
            events = list(call)
            got.append(soak.result_signature(events[-1].result))
        except h.grpc.RpcError as e:
            got.append(e.code().name)
        chan.close()
    c.check(all(g == ref for g in got), "each stalled client, reading again, gets the whole "
            "result, equal to the quiet server's%s" % (
                "" if all(g == ref for g in got) else ": %s" % got))
    time.sleep(1.0)
    fds = h.open_fds(case.server.pid)
    c.check(fds < 40, "the server holds %d file descriptors after the stalled clients left" % fds)
    monitor.finish(c, "the stall")
    return case.end()


def raise_fd_limit(needed):
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < needed:
        if hard != resource.RLIM_INFINITY and hard < needed:
            raise RuntimeError("idle_connections needs %d file descriptors; the hard limit is %d"
                               % (needed, hard))
        resource.setrlimit(resource.RLIMIT_NOFILE, (needed, hard))


def idle_connections(args):
    """1000 idle connections: 400 TCP connections that never send a byte, 400 that send the
    HTTP/2 preface and SETTINGS and then nothing, 200 gRPC channels connected and idle."""
    raise_fd_limit(4096)  # for this process and the server it starts
    case = Case(args, "idle_connections", [])
    c = case.checks
    host, port = case.server.address.rsplit(":", 1)
    fds_before = h.open_fds(case.server.pid)
    monitor = case.monitor()
    sockets = []
    preface = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + b"\x00\x00\x00\x04\x00\x00\x00\x00\x00"
    for k in range(800):
        s = socket.create_connection((host, int(port)), timeout=30)
        if k % 2:
            s.sendall(preface)
        sockets.append(s)
    channels = []
    for _ in range(200):
        chan = h.channel(case.server.address)
        h.wait_ready(chan, timeout=60)
        channels.append(chan)
    # The server accepts them all (its descriptors show it), and keeps serving.
    accepted = 0
    for _ in range(100):
        accepted = h.open_fds(case.server.pid) - fds_before
        if accepted >= 1000:
            break
        time.sleep(0.1)
    c.check(accepted >= 1000, "the server holds the 1000 idle connections (%d more descriptors)"
            % accepted)
    fresh = h.channel(case.server.address)
    code, _, sig = case.plan("jet_0.4_zatve", h.planner_pb2_grpc.PlannerStub(fresh))
    c.check(code == "OK" and sig == case.jet_ref, "a new connection is served with 1000 idle ones "
            "open")
    fresh.close()
    time.sleep(FAULT_S / 2)  # the monitor keeps checking while they idle
    status, took = h.health_check(case.channel, timeout=10)
    c.check(status == "SERVING" and took <= HEALTH_S, "health %s in %.0f ms with 1000 idle "
            "connections" % (status, took * 1000))
    for s in sockets:
        s.close()
    for chan in channels:
        chan.close()
    remaining = None
    for _ in range(300):  # the server notices closed connections at once; 30 s hang guard
        remaining = h.open_fds(case.server.pid) - fds_before
        if remaining <= 10:
            break
        time.sleep(0.1)
    c.check(remaining <= 10, "the server lets go of them once closed (%d descriptors above the "
            "start)" % remaining)
    monitor.finish(c, "1000 idle connections")
    return case.end()


def cache_bound(args):
    """--cache-bytes 4M holds RTOFS (0.66 MB), WCOFS (0.12 MB), Nordic (0.22 MB) and Arctic
    (3.3 MB) only in part, and never the French coast (35 MB): concurrent loads of different files
    and plans through them."""
    files = h.OCEAN_FILES
    case = Case(args, "cache_bound", files, extra=["--cache-bytes", "4M"])
    c = case.checks
    limit = 4 << 20
    refs = {}
    for name in ("rtofs", "wcofs", "arctic_dive"):
        refs[name] = case.plan(name)[2]
    c.check(all(reached(r) for r in refs.values()), "reference plans through RTOFS, WCOFS and "
            "Arctic, one at a time, reach their goals: %s" % refs)
    sizes = {}
    for f in files:
        code, details, reply = case.load(f[:-3])
        sizes[f[:-3]] = reply.forecast.bytes_in_memory if reply else None
        if f.startswith("dataset_french"):
            c.check(code == "RESOURCE_EXHAUSTED", "the French coast (35 MB) never fits in 4 MiB "
                    "(%s: %s)" % (code, details[:120]))
    monitor = case.monitor()
    over_limit = []
    stop_listing = threading.Event()

    def lister():
        chan = h.channel(case.server.address)
        stub = h.planner_pb2_grpc.PlannerStub(chan)
        while not stop_listing.is_set():
            r = stub.ListForecasts(h.forecast_pb2.ListForecastsRequest(), timeout=TIMEOUT_S)
            held = sum(f.bytes_in_memory for f in r.forecasts if f.loaded and f.source_file)
            if r.cache_bytes_used > limit or held > limit:
                over_limit.append((r.cache_bytes_used, held))
            time.sleep(0.05)
        chan.close()

    listing = threading.Thread(target=lister, daemon=True)
    listing.start()
    # Sanitizer builds take a minute or more to read the French coast (only to refuse it), and
    # reads are serialised: the storm there loads the four that can fit.
    ids = [f[:-3] for f in files if not (COARSE and f.startswith("dataset_french"))]
    loads, plans = storm(case, FAULT_S, 4, 3, lambda: time.sleep(0.1), ids,
                         ["rtofs", "wcofs", "arctic_dive"])
    stop_listing.set()
    listing.join(timeout=TIMEOUT_S)
    counts = summarize("concurrent loads of the five files", loads)
    summarize("plans", plans)
    evicted = sum(len(reply.evicted) for _, code, _, reply in loads if code == "OK")
    print("   %d evictions" % evicted)
    c.check(not over_limit, "the cache never held more than its 4 MiB bound (ListForecasts every "
            "50 ms)%s" % (": %s" % over_limit[:3] if over_limit else ""))
    bad = []
    for fid, code, details, reply in loads:
        fits = fid != "dataset_french_coast"
        if code == "OK":
            if not fits or reply.forecast.bytes_in_memory != sizes[fid]:
                bad.append((fid, "OK", reply.forecast.bytes_in_memory))
        elif code != "RESOURCE_EXHAUSTED" or "busy" in details:
            bad.append((fid, code, details[:100]))
    c.check(not bad, "each load succeeds whole or is refused as RESOURCE_EXHAUSTED by the cache "
            "(never the queue)%s" % (": %s" % bad[:3] if bad else ""))
    c.check(evicted > 0 and counts.get("OK", 0) > 0, "loads succeeded and evicted others (the "
            "bound was reached)")
    bad_plans = [(n, code, d[:100]) for n, code, d, sig in plans
                 if not ((code == "OK" and sig == refs[n]) or
                         (code == "RESOURCE_EXHAUSTED" and "busy" not in d))]
    c.check(plans and any(code == "OK" for _, code, _, _ in plans) and not bad_plans,
            "each plan equals the quiet server's answer or is refused by the cache%s"
            % (": %s" % bad_plans[:3] if bad_plans else ""))
    for name in ("rtofs", "wcofs", "arctic_dive"):
        code, details, sig = case.plan(name)
        c.check(code == "OK" and sig == refs[name], "afterwards, %s plans as before (%s)" % (
            name, code))
    monitor.finish(c, "the cache at its bound")
    return case.end()


CASES = {"replaced": case_replaced, "replaced_in_place": replaced_in_place, "deleted": case_deleted, "truncated_nc4": truncated_nc4,
         "truncated_classic": truncated_classic,
         "truncated_during_load": truncated_during_load,
         "stalled_reader": stalled_reader, "idle_connections": idle_connections,
         "cache_bound": cache_bound}


def main():
    if len(sys.argv) != 6 or sys.argv[5] not in CASES:
        print(__doc__, file=sys.stderr)
        return 2
    server, proto, out, ocean, name = sys.argv[1:6]
    os.makedirs(out, exist_ok=True)
    stubs = tempfile.mkdtemp(prefix="stubs-", dir=out)
    try:
        h.generate_stubs(proto, stubs)
        return CASES[name]((server, proto, out, ocean))
    except Exception:  # noqa: BLE001 (a broken case is a failed test, with its trace)
        traceback.print_exc()
        for case in LIVE_CASES:
            print("FAIL: %s: the case broke off; server %s (log %s)" % (
                case.name, "alive" if case.server.alive() else
                "DEAD, exit %s" % case.server.process.returncode, case.server.log_path))
        return 1
    finally:
        for case in LIVE_CASES:
            case.server.stop()
            shutil.rmtree(case.work, ignore_errors=True)
        shutil.rmtree(stubs, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
