#!/usr/bin/env python3
"""Three zermelo-server replicas behind one `zermelo --server A,B,C` (the CLI's round_robin
channel, client/service_config.h), driven through the real CLI binary.

  spread  a batch of unary CLI calls (forecasts, sample) reaches every replica, and each replica's
          count of served calls adds up to the calls made (no call is lost or sent twice);
  failover one replica gets SIGTERM during 200 unary CLI calls and 20 plans run by 4 workers:
          no unary call fails (gRPC retries UNAVAILABLE on the next replica), every plan finishes
          (a plan refused before its first message is retried once by the CLI, which says so on
          stderr), the stopped replica drains and exits 0, and the other two serve what follows.

Verdicts count outcomes (exit codes, calls served), never durations. The SIGTERM is sent once a
fixed number of calls has finished, so it falls inside the run on any machine; how many calls
were in flight on the replica at that moment is reported, not judged.

Usage: replicas.py SERVER_BIN CLIENT_BIN OUT_DIR
Standard library only (the CLI is the client). ZERMELO_SANITIZE=1 (the ASan/UBSan build, whose
CLI runs 4 times slower: 0.44 s a call against 0.11 s on the 2-core machine it was written on):
coarser plans and under a third of the failover calls (60 unary, 6 plans).
"""
import os
import queue
import subprocess
import sys
import threading

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import Server  # noqa: E402

SANITIZE = os.environ.get("ZERMELO_SANITIZE") == "1"
PLAN_GRID = "0.1" if SANITIZE else "0.05"  # the jet at 0.05: a few tenths of a second
CALL_GUARD_S = 300  # a hung CLI call fails the test instead of hanging ctest
WORKERS = 4
UNARY_CALLS = 60 if SANITIZE else 200
PLANS = 6 if SANITIZE else 20
FORECASTS, SAMPLES = 30, 15
KILL_AFTER = UNARY_CALLS * 3 // 10  # finished calls before the SIGTERM


def served_calls(server):
    """How many calls a replica has finished: its `rpc method=...` log lines (one per Planner
    call, server/planner_service.cc; the default health service logs none). The one place that
    reads it: once --metrics-listen is merged, the sum of zermelo_calls_total is the same."""
    return server.log_text().count(" rpc method=")


def served_by_method(server, method):
    return server.log_text().count(" rpc method=%s " % method)


class Cli:
    def __init__(self, binary, target, out_dir):
        self.binary, self.target, self.out_dir = binary, target, out_dir

    def run(self, args):
        """(exit code, stdout, stderr) of one `zermelo` call against all replicas."""
        try:
            done = subprocess.run([self.binary] + args + ["--server", self.target],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  timeout=CALL_GUARD_S, check=False)
        except subprocess.TimeoutExpired:
            return -1, "", "hung for %d s (killed)" % CALL_GUARD_S
        return done.returncode, done.stdout, done.stderr


UNARY = [
    ["forecasts"],
    ["sample", "--forecast", "jet", "--points", "1,1;2,0.5"],
    ["health"],
]
PLAN = ["plan", "--forecast", "jet", "--start", "1.2,-2", "--goal", "8.8,2", "--grid-m", PLAN_GRID,
        "--quiet"]


class Checks:
    def __init__(self):
        self.failures = []

    def expect(self, ok, what):
        print(("ok: " if ok else "FAIL: ") + what, flush=True)
        if not ok:
            self.failures.append(what)


def spread(cli, servers, checks):
    """FORECASTS forecasts and SAMPLES samples (2 calls each: the list, then the sample), 4 at a
    time."""
    before = [served_calls(s) for s in servers]
    jobs = [["forecasts"]] * FORECASTS + [UNARY[1]] * SAMPLES
    failed = []
    lock = threading.Lock()
    work = queue.Queue()
    for job in jobs:
        work.put(job)

    def worker():
        while True:
            try:
                job = work.get_nowait()
            except queue.Empty:
                return
            code, _, err = cli.run(job)
            if code != 0:
                with lock:
                    failed.append((job[0], code, err.strip()))

    threads = [threading.Thread(target=worker) for _ in range(WORKERS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    served = [served_calls(s) - b for s, b in zip(servers, before)]
    print("spread: calls served per replica: %s" % served, flush=True)
    checks.expect(not failed, "spread: every call succeeded %s" % failed[:3])
    # With the list shuffled per process (client/server_target.cc), a replica misses all 45
    # processes with probability (2/3)^45 < 1e-7 (and a sample's second call rotates).
    checks.expect(all(n > 0 for n in served), "spread: every replica served calls %s" % served)
    made = FORECASTS + 2 * SAMPLES
    checks.expect(sum(served) == made,
                  "spread: the replicas served %d calls, the CLI made %d" % (sum(served), made))


def failover(cli, servers, checks):
    victim, survivors = servers[0], servers[1:]
    # Plans spread through the run: one every 11 calls.
    jobs = []
    unary = 0
    for i in range(UNARY_CALLS + PLANS):
        if i % 11 == 5 and len(jobs) - unary < PLANS:
            jobs.append(("plan", PLAN))
        else:
            jobs.append(("unary", UNARY[unary % len(UNARY)]))
            unary += 1
    while len([j for j in jobs if j[0] == "plan"]) < PLANS:
        jobs.append(("plan", PLAN))
    work = queue.Queue()
    for job in jobs:
        work.put(job)
    lock = threading.Lock()
    results = []  # (kind, code, stdout, stderr)
    kill_now = threading.Event()
    state = {"finished": 0, "in_flight_at_kill": 0, "in_flight": 0}

    def worker():
        while True:
            try:
                kind, args = work.get_nowait()
            except queue.Empty:
                return
            with lock:
                state["in_flight"] += 1
            code, out, err = cli.run(args)
            with lock:
                state["in_flight"] -= 1
                state["finished"] += 1
                results.append((kind, code, out, err))
                if state["finished"] == KILL_AFTER:
                    state["in_flight_at_kill"] = state["in_flight"]
                    kill_now.set()

    threads = [threading.Thread(target=worker) for _ in range(WORKERS)]
    for t in threads:
        t.start()
    while not kill_now.wait(1.0) and any(t.is_alive() for t in threads):
        pass
    before_kill = [served_calls(s) for s in servers]
    victim.process.send_signal(15)
    code = victim.process.wait(timeout=CALL_GUARD_S)
    after_exit = [served_calls(s) for s in servers]
    for t in threads:
        t.join()
    after = [served_calls(s) for s in servers]
    victim_log = victim.log_text()

    unary_runs = [r for r in results if r[0] == "unary"]
    plan_runs = [r for r in results if r[0] == "plan"]
    unary_failed = [r for r in unary_runs if r[1] != 0]
    plan_failed = [r for r in plan_runs if r[1] != 0 or "ETA" not in r[2]]
    plan_retried = [r for r in plan_runs if "retrying once" in r[3]]
    print("failover: %d calls done when SIGTERM was sent, %d CLI calls then running; the "
          "replica served %d calls, refused %d while stopping; %d plan(s) retried"
          % (KILL_AFTER, state["in_flight_at_kill"], after_exit[0],
             victim_log.count("code=UNAVAILABLE"), len(plan_retried)), flush=True)
    print("failover: calls served per replica before SIGTERM %s, at the end %s"
          % (before_kill, after), flush=True)
    checks.expect(len(unary_runs) == UNARY_CALLS and len(plan_runs) == PLANS,
                  "failover: ran %d unary calls and %d plans" % (len(unary_runs), len(plan_runs)))
    checks.expect(not unary_failed, "failover: no unary call failed (%d did: %s)"
                  % (len(unary_failed), [(r[1], r[3].strip()) for r in unary_failed[:3]]))
    checks.expect(not plan_failed, "failover: every plan finished (%d did not: %s)"
                  % (len(plan_failed), [(r[1], r[3].strip()) for r in plan_failed[:3]]))
    for r in plan_retried:
        checks.expect(r[1] == 0, "failover: a retried plan finished: %s" % r[3].strip())
    checks.expect(code == 0, "failover: the stopped replica exited 0 (got %s)" % code)
    checks.expect("stopped (all work finished)" in victim_log,
                  "failover: the stopped replica drained its calls")
    checks.expect(all(a > b for a, b in zip(after[1:], after_exit[1:])),
                  "failover: both other replicas served calls after the SIGTERM %s"
                  % [a - b for a, b in zip(after[1:], after_exit[1:])])
    checks.expect(all(s.alive() for s in survivors), "failover: the other replicas still run")


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    server_bin, client_bin, out_dir = sys.argv[1:]
    os.makedirs(out_dir, exist_ok=True)
    servers = []
    checks = Checks()
    try:
        for i in range(3):
            # A grace period far above any plan here: a drain never cuts a plan.
            servers.append(Server(server_bin, os.path.join(out_dir, "replica%d.log" % i),
                                  extra=["--grace-period", "120"]))
        target = ",".join(s.address for s in servers)
        print("replicas: %s" % target, flush=True)
        cli = Cli(client_bin, target, out_dir)
        for s in servers:  # each serving before the counts start
            code, out, err = Cli(client_bin, s.address, out_dir).run(["health"])
            checks.expect(code == 0 and "SERVING" in out, "%s is serving %s" % (s.address, err))
        spread(cli, servers, checks)
        failover(cli, servers, checks)
    finally:
        for s in servers:
            s.stop()
    if checks.failures:
        print("%d check(s) failed; logs in %s" % (len(checks.failures), out_dir))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
