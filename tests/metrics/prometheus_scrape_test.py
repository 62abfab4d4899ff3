#!/usr/bin/env python3
"""A real Prometheus scraping zermelo-server's /metrics.

Starts zermelo-server with --metrics-listen on a free loopback port, runs one plan through the
zermelo CLI, starts Debian's prometheus (a generated config scraping the server every second,
its own temporary TSDB, loopback only), and queries its HTTP API until the plan's call shows up
in zermelo_calls_total. The scrape must also be healthy (up == 1, no target error): Prometheus
drops a whole scrape for one malformed line, so this checks the exposition format as well.

Usage: prometheus_scrape_test.py SERVER_BINARY CLIENT_BINARY WORK_DIR
Exit 77 (ctest's skip) when /usr/bin/prometheus is missing.
"""
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

PROMETHEUS = "/usr/bin/prometheus"
SKIP = 77
WAIT_S = 120  # a guard against a hang, never a verdict on speed


def fail(message):
    print("FAIL: " + message, flush=True)
    sys.exit(1)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(server, log):
    process = subprocess.Popen(
        [server, "--listen", "127.0.0.1:0", "--metrics-listen", "127.0.0.1:0",
         "--log-level", "warn"], stdout=subprocess.PIPE, stderr=log, text=True)
    lines = {}
    deadline = time.monotonic() + WAIT_S
    while "metrics" not in lines and time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            break
        if line.startswith("zermelo-server listening on "):
            lines["main"] = line.split()[-1]
        elif line.startswith("zermelo-server metrics listening on "):
            lines["metrics"] = line.split()[-1]
    if "main" not in lines or "metrics" not in lines:
        process.kill()
        process.wait()
        fail("zermelo-server did not print its main and metrics addresses: %r" % lines)
    return process, lines["main"], lines["metrics"]


def query(prometheus_address, promql):
    url = "http://%s/api/v1/query?%s" % (prometheus_address,
                                         urllib.parse.urlencode({"query": promql}))
    with urllib.request.urlopen(url, timeout=10) as reply:
        body = json.load(reply)
    if body.get("status") != "success":
        raise RuntimeError("query %s: %r" % (promql, body))
    return body["data"]["result"]


def targets(prometheus_address):
    url = "http://%s/api/v1/targets" % prometheus_address
    with urllib.request.urlopen(url, timeout=10) as reply:
        return json.load(reply)["data"]["activeTargets"]


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    server_bin, client_bin, work = sys.argv[1:4]
    if not os.access(PROMETHEUS, os.X_OK):
        print("SKIP: %s is not installed (apt-get install prometheus)" % PROMETHEUS)
        return SKIP
    os.makedirs(work, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="prometheus-", dir=work)
    server_log = open(os.path.join(tmp, "server.err"), "w")
    prometheus_log_path = os.path.join(tmp, "prometheus.log")
    server = prometheus = prometheus_log = None
    try:
        server, main_address, metrics_address = start_server(server_bin, server_log)
        plan = subprocess.run(
            [client_bin, "plan", "--server", main_address, "--forecast", "jet", "--start",
             "1.2,-2", "--goal", "8.8,2", "--speed", "0.5", "--grid-m", "0.4"],
            capture_output=True, text=True, timeout=WAIT_S)
        if plan.returncode != 0:
            fail("the plan failed (exit %d): %s" % (plan.returncode, plan.stderr))

        config = os.path.join(tmp, "prometheus.yml")
        with open(config, "w") as out:
            out.write("global:\n  scrape_interval: 1s\n  scrape_timeout: 1s\n"
                      "scrape_configs:\n  - job_name: zermelo\n    static_configs:\n"
                      "      - targets: ['%s']\n" % metrics_address)
        prometheus_address = "127.0.0.1:%d" % free_port()
        prometheus_log = open(prometheus_log_path, "w")
        prometheus = subprocess.Popen(
            [PROMETHEUS, "--config.file=" + config,
             "--storage.tsdb.path=" + os.path.join(tmp, "tsdb"),
             "--web.listen-address=" + prometheus_address, "--log.level=warn"],
            stdout=prometheus_log, stderr=prometheus_log)

        wanted = 'zermelo_calls_total{method="PlanMission",code="OK"}'
        deadline = time.monotonic() + WAIT_S
        found, last_error = None, "no answer yet"
        while time.monotonic() < deadline:
            if prometheus.poll() is not None:
                fail("prometheus exited (%d); its log:\n%s" %
                     (prometheus.returncode, open(prometheus_log_path).read()))
            try:
                result = query(prometheus_address, wanted)
                if result and float(result[0]["value"][1]) >= 1:
                    found = result[0]
                    break
                last_error = "query answered %r" % result
            except (OSError, ValueError, RuntimeError) as e:  # not listening yet, or no data
                last_error = repr(e)
            time.sleep(0.5)
        if found is None:
            detail = ""
            try:
                detail = json.dumps(targets(prometheus_address), indent=1)
            except (OSError, ValueError) as e:
                detail = repr(e)
            fail("within %d s Prometheus at %s never had %s >= 1 (last: %s); targets: %s; log:\n%s"
                 % (WAIT_S, prometheus_address, wanted, last_error, detail,
                    open(prometheus_log_path).read()))
        print("Prometheus has %s = %s (job %s, instance %s)" %
              (wanted, found["value"][1], found["metric"].get("job"),
               found["metric"].get("instance")))
        if float(found["value"][1]) != 1:
            fail("one plan ran, but %s = %s" % (wanted, found["value"][1]))
        if found["metric"].get("instance") != metrics_address:
            fail("the series came from %r, not the server at %s" %
                 (found["metric"].get("instance"), metrics_address))

        target = [t for t in targets(prometheus_address) if t["labels"].get("job") == "zermelo"]
        if not target or target[0]["health"] != "up" or target[0]["lastError"]:
            fail("the zermelo target is not healthy: %r" % target)
        up = query(prometheus_address, 'up{job="zermelo"}')
        if not up or up[0]["value"][1] != "1":
            fail("up{job=\"zermelo\"} is %r" % up)
        for promql, expected in (
                ('zermelo_plans_total{outcome="REACHED"}', 1.0),
                ('zermelo_call_duration_seconds_count{method="PlanMission"}', 1.0),
                ('zermelo_refusals_total{reason="queue_full"}', 0.0)):
            result = query(prometheus_address, promql)
            if not result or float(result[0]["value"][1]) != expected:
                fail("%s is %r, expected %g" % (promql, result, expected))
        print("ok: the target is up, and the plan's call, outcome and latency are in Prometheus")
        return 0
    finally:
        for process in (prometheus, server):
            if process is not None and process.poll() is None:
                process.terminate()
                try:
                    process.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        server_log.close()
        if prometheus_log is not None:
            prometheus_log.close()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
