"""What the soak and the fault tests share: stubs generated from proto/, a real zermelo-server on a
free loopback port, its resident memory, and the requests they send.

Standard library plus Debian's python3-grpcio and python3-grpc-tools only. Import it after
`generate_stubs(PROTO_DIR, OUT_DIR)` has run once (in the process, or in a parent that passed
OUT_DIR on: `import_stubs(OUT_DIR)` then makes the generated modules importable).
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

PROTOS = ["zermelo/v1/common.proto", "zermelo/v1/forecast.proto", "zermelo/v1/mission.proto",
          "zermelo/v1/planner.proto", "grpc/health/v1/health.proto"]

# The five real forecast files (../shared/data/ocean) and, for each, a short mission in its
# water: (id, start lon/lat, goal lon/lat, depart RFC 3339 or None for the first step, grid m).
OCEAN_FILES = ["wa_RTOFS_global.nc", "WCOFS_subset.nc", "Nordic_subset.nc",
               "Arctic20_1to5Feb_2016.nc", "dataset_french_coast.nc"]


def generate_stubs(proto_dir, out_dir):
    """Writes the Python stubs of proto/ into out_dir (grpc_tools.protoc) and imports them."""
    from grpc_tools import protoc
    os.makedirs(out_dir, exist_ok=True)
    include = os.path.join(os.path.dirname(protoc.__file__), "_proto")
    args = ["protoc", "-I" + proto_dir, "-I" + include, "-I/usr/include",
            "--python_out=" + out_dir, "--grpc_python_out=" + out_dir] + PROTOS
    if protoc.main(args) != 0:
        raise RuntimeError("grpc_tools.protoc failed on " + " ".join(PROTOS))
    import_stubs(out_dir)


def import_stubs(out_dir):
    """Makes the stubs in out_dir importable and binds them to this module's globals."""
    if out_dir not in sys.path:
        sys.path.insert(0, out_dir)
    import grpc
    # The health stubs live under grpc/health/v1 (the protocol's own package), beside the
    # installed grpc package: let that package find them (Debian has no grpcio-health-checking).
    health_dir = os.path.join(out_dir, "grpc")
    if health_dir not in grpc.__path__:
        grpc.__path__.append(health_dir)
    from grpc.health.v1 import health_pb2, health_pb2_grpc
    from zermelo.v1 import common_pb2, forecast_pb2, mission_pb2, planner_pb2, planner_pb2_grpc
    globals().update(grpc=grpc, health_pb2=health_pb2, health_pb2_grpc=health_pb2_grpc,
                     common_pb2=common_pb2, forecast_pb2=forecast_pb2, mission_pb2=mission_pb2,
                     planner_pb2=planner_pb2, planner_pb2_grpc=planner_pb2_grpc)


def rss_kib(pid):
    """VmRSS of a process in KiB (None once it is gone)."""
    try:
        with open("/proc/%d/status" % pid) as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def open_fds(pid):
    """How many file descriptors a process holds (sockets included)."""
    return len(os.listdir("/proc/%d/fd" % pid))


class Server:
    """A zermelo-server on 127.0.0.1:0; `address` is the port it printed. Its stderr (the log)
    goes to `log_path`. stop() sends SIGTERM and returns the exit code."""

    def __init__(self, binary, log_path, forecast_dir=None, extra=(), log_level="info"):
        args = [binary, "--listen", "127.0.0.1:0", "--log-level", log_level]
        if forecast_dir:
            args += ["--forecast-dir", forecast_dir]
        args += list(extra)
        self.log_path = log_path
        self._log = open(log_path, "w")
        self.process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=self._log, text=True)
        line = self.process.stdout.readline()
        if "listening on" not in line:
            self.process.kill()
            self.process.wait()
            raise RuntimeError("server did not start (%r); log:\n%s" % (line, self.log_text()))
        self.address = line.split()[-1]
        self.pid = self.process.pid
        # With --metrics-listen (or --health-listen) the server prints one more line for each,
        # after the first and before it serves.
        self.metrics_address = None
        self.health_address = None
        for flag in ("--health-listen", "--metrics-listen"):
            if flag in extra:
                side = self.process.stdout.readline()
                if "metrics listening on" in side:
                    self.metrics_address = side.split()[-1]
                elif "health listening on" in side:
                    self.health_address = side.split()[-1]

    def alive(self):
        return self.process.poll() is None

    def log_text(self):
        if not self._log.closed:
            self._log.flush()
        with open(self.log_path, errors="replace") as log:
            return log.read()

    def stop(self, timeout=60):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            code = self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            code = "hung after SIGTERM (killed)"
        self._log.close()
        return code


def copy_ocean(ocean_dir, names=OCEAN_FILES):
    """A temporary directory holding copies of the named real forecast files (writable, so that
    tests may replace, truncate or delete them); the caller removes it."""
    work = tempfile.mkdtemp(prefix="zermelo-faults-")
    for name in names:
        shutil.copyfile(os.path.join(ocean_dir, name), os.path.join(work, name))
        os.chmod(os.path.join(work, name), 0o644)
    return work


def channel(address, **options):
    """A channel of its own (its own TCP connection: gRPC Python otherwise shares one between
    channels with the same arguments)."""
    opts = [("grpc.use_local_subchannel_pool", 1)] + list(options.items())
    return grpc.insecure_channel(address, options=opts)


def wait_ready(chan, timeout=120):
    grpc.channel_ready_future(chan).result(timeout=timeout)


# ---- Requests -------------------------------------------------------------------------------

def jet_mission(grid=0.4, speed=0.5):
    """The jet benchmark P1 (DESIGN.md): (1.2, -2) to (8.8, 2) at t = 0."""
    m = mission_pb2.MissionRequest(forecast_id="jet", speed_mps=speed, grid_spacing_m=grid)
    m.start.frame.x, m.start.frame.y = 1.2, -2.0
    goal = m.goals.add()
    goal.frame.x, goal.frame.y = 8.8, 2.0
    m.depart.field_time = 0.0
    return m


def rtofs_mission(grid_m=4000.0, forecast_id="wa_RTOFS_global"):
    """RTOFS into the Strait of Juan de Fuca (the README's example) at the forecast's first step."""
    m = mission_pb2.MissionRequest(forecast_id=forecast_id, speed_mps=0.3, grid_spacing_m=grid_m)
    m.start.geo.lon_deg, m.start.geo.lat_deg = -125.0, 48.0
    goal = m.goals.add()
    goal.geo.lon_deg, goal.geo.lat_deg = -124.3, 48.3
    return m


def geo_mission(forecast_id, start, goal, grid_m, speed=0.3):
    m = mission_pb2.MissionRequest(forecast_id=forecast_id, speed_mps=speed, grid_spacing_m=grid_m)
    m.start.geo.lon_deg, m.start.geo.lat_deg = start
    g = m.goals.add()
    g.geo.lon_deg, g.geo.lat_deg = goal
    return m


def plan(stub, mission, timeout):
    """Runs PlanMission to its end: (the result event, the number of events)."""
    events = list(stub.PlanMission(planner_pb2.PlanMissionRequest(mission=mission),
                                   timeout=timeout))
    if not events or not events[-1].HasField("result"):
        raise AssertionError("PlanMission ended without a result (%d events)" % len(events))
    return events[-1].result, len(events)


def health_check(chan_or_stub, timeout):
    """One Check of the Planner service: (status name, seconds it took)."""
    stub = chan_or_stub
    if not isinstance(stub, health_pb2_grpc.HealthStub):
        stub = health_pb2_grpc.HealthStub(chan_or_stub)
    started = time.monotonic()
    reply = stub.Check(health_pb2.HealthCheckRequest(service="zermelo.v1.Planner"),
                       timeout=timeout)
    return health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status), \
        time.monotonic() - started


class HealthProber(threading.Thread):
    """Checks health every `period` s on a channel of its own; records every latency and every
    failure (an answer other than SERVING, or an error, or more than `bound` s)."""

    def __init__(self, address, period=0.2, bound=1.0):
        super().__init__(daemon=True)
        self.channel = channel(address)
        self.period, self.bound = period, bound
        self.latencies, self.failures = [], []
        self._halt = threading.Event()

    def run(self):
        stub = health_pb2_grpc.HealthStub(self.channel)
        while not self._halt.is_set():
            started = time.monotonic()
            try:
                status, took = health_check(stub, timeout=max(5.0, 5 * self.bound))
                self.latencies.append(took)
                if status != "SERVING" or took > self.bound:
                    self.failures.append("%s after %.3f s" % (status, took))
            except grpc.RpcError as e:
                self.latencies.append(time.monotonic() - started)
                self.failures.append("%s: %s" % (e.code().name, e.details()))
            self._halt.wait(self.period)

    def stop(self):
        self._halt.set()
        self.join(timeout=30)
        self.channel.close()

    def max_latency(self):
        return max(self.latencies) if self.latencies else float("nan")
