#!/usr/bin/env python3
"""An independent client: Debian's python3-grpcio and python3-grpc-tools calling zermelo-server.

Starts the real server binary on a free loopback port, generates the Python stubs from
proto/ with grpc_tools.protoc, and checks health, the forecast list, a streamed plan of the jet
benchmark (against T* from optimal control), and the status of bad input with its rich details
(google.rpc.Status in the trailing metadata, its protos from Debian's
golang-github-gogo-googleapis-dev).

Usage: planner_client_test.py SERVER_BINARY PROTO_DIR GOOGLEAPIS_DIR OUT_DIR
"""
import math
import os
import signal
import subprocess
import sys
import unittest

SERVER, PROTO_DIR, GOOGLEAPIS_DIR, OUT_DIR = sys.argv[1:5]
del sys.argv[1:5]

P1_OPTIMAL_TIME = 8.518127515  # DESIGN.md, from optimal control


def generate_stubs():
    from grpc_tools import protoc
    os.makedirs(OUT_DIR, exist_ok=True)
    protos = ["zermelo/v1/common.proto", "zermelo/v1/forecast.proto",
              "zermelo/v1/mission.proto", "zermelo/v1/planner.proto",
              "grpc/health/v1/health.proto"]
    include = os.path.join(os.path.dirname(protoc.__file__), "_proto")
    test_protos = os.path.join(os.path.dirname(os.path.abspath(__file__)), "proto")
    for root, files in ((PROTO_DIR, protos),
                        (test_protos, ["grpc/reflection/v1alpha/reflection.proto"]),
                        (GOOGLEAPIS_DIR, ["google/rpc/status.proto",
                                          "google/rpc/error_details.proto"])):
        args = ["protoc", "-I" + root, "-I" + include, "-I/usr/include",
                "--python_out=" + OUT_DIR, "--grpc_python_out=" + OUT_DIR] + files
        if protoc.main(args) != 0:
            raise RuntimeError("grpc_tools.protoc failed on " + " ".join(files))
    sys.path.insert(0, OUT_DIR)


generate_stubs()
import grpc  # noqa: E402

# The health stubs live under grpc/health/v1 (the protocol's own package), beside the installed
# grpc package: let that package find them (Debian has no python3-grpcio-health-checking).
grpc.__path__.append(os.path.join(OUT_DIR, "grpc"))
from google.protobuf import descriptor_pb2  # noqa: E402
from google.rpc import error_details_pb2, status_pb2  # noqa: E402
from grpc.health.v1 import health_pb2, health_pb2_grpc  # noqa: E402
from grpc.reflection.v1alpha import reflection_pb2, reflection_pb2_grpc  # noqa: E402
from zermelo.v1 import forecast_pb2, mission_pb2, planner_pb2, planner_pb2_grpc  # noqa: E402


def error_details(error):
    """The google.rpc.Status of a failed call, and its details by type: what a client shows."""
    raw = dict(error.trailing_metadata() or ()).get("grpc-status-details-bin")
    if raw is None:
        return None, {}
    status = status_pb2.Status.FromString(raw)
    found = {}
    for any_detail in status.details:
        for kind in (error_details_pb2.ErrorInfo, error_details_pb2.BadRequest,
                     error_details_pb2.RetryInfo):
            if any_detail.Is(kind.DESCRIPTOR):
                detail = kind()
                any_detail.Unpack(detail)
                found[kind.__name__] = detail
    return status, found


class PlannerFromPython(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = subprocess.Popen([SERVER, "--listen", "127.0.0.1:0", "--log-level", "warn"],
                                      stdout=subprocess.PIPE, text=True)
        line = cls.server.stdout.readline()
        if "listening on" not in line:
            raise RuntimeError("server did not start: " + repr(line))
        cls.address = line.split()[-1]
        cls.channel = grpc.insecure_channel(cls.address)
        grpc.channel_ready_future(cls.channel).result(timeout=120)
        cls.stub = planner_pb2_grpc.PlannerStub(cls.channel)

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        cls.server.send_signal(signal.SIGTERM)
        cls.exit_code = cls.server.wait(timeout=60)
        assert cls.exit_code == 0, "server exit code %d after SIGTERM" % cls.exit_code

    def jet_p1(self):
        m = mission_pb2.MissionRequest(forecast_id="jet", speed_mps=0.5, grid_spacing_m=0.4)
        m.start.frame.x, m.start.frame.y = 1.2, -2.0
        goal = m.goals.add()
        goal.frame.x, goal.frame.y = 8.8, 2.0
        m.depart.field_time = 0.0
        return m

    def test_health_is_serving(self):
        health = health_pb2_grpc.HealthStub(self.channel)
        reply = health.Check(health_pb2.HealthCheckRequest(service="zermelo.v1.Planner"),
                             timeout=60)
        self.assertEqual(reply.status, health_pb2.HealthCheckResponse.SERVING)

    def test_reflection_lists_and_describes_the_service(self):
        stub = reflection_pb2_grpc.ServerReflectionStub(self.channel)
        requests = [reflection_pb2.ServerReflectionRequest(list_services=""),
                    reflection_pb2.ServerReflectionRequest(
                        file_containing_symbol="zermelo.v1.Planner")]
        listed, described = list(stub.ServerReflectionInfo(iter(requests), timeout=60))
        names = [s.name for s in listed.list_services_response.service]
        self.assertIn("zermelo.v1.Planner", names)
        self.assertIn("grpc.health.v1.Health", names)
        files = [descriptor_pb2.FileDescriptorProto.FromString(b)
                 for b in described.file_descriptor_response.file_descriptor_proto]
        planner = [f for f in files if f.name == "zermelo/v1/planner.proto"]
        self.assertEqual(len(planner), 1)
        methods = [m.name for m in planner[0].service[0].method]
        self.assertIn("PlanMission", methods)
        self.assertIn("OptimizeDeparture", methods)

    def test_lists_the_jet(self):
        reply = self.stub.ListForecasts(forecast_pb2.ListForecastsRequest(), timeout=60)
        ids = [f.id for f in reply.forecasts]
        self.assertIn("jet", ids)
        self.assertEqual(ids, sorted(ids, key=lambda i: i.encode()))

    def test_gets_one_forecast_and_refuses_an_unknown_one(self):
        jet = self.stub.GetForecast(forecast_pb2.GetForecastRequest(id="jet"), timeout=60)
        self.assertEqual(jet.kind, forecast_pb2.FORECAST_KIND_ANALYTIC)
        with self.assertRaises(grpc.RpcError) as refused:
            self.stub.GetForecast(forecast_pb2.GetForecastRequest(id="nothing-here"), timeout=60)
        self.assertEqual(refused.exception.code(), grpc.StatusCode.NOT_FOUND)

    def test_streams_progress_then_a_plan_near_optimal_control(self):
        events = list(self.stub.PlanMission(planner_pb2.PlanMissionRequest(mission=self.jet_p1()),
                                            timeout=600))
        self.assertTrue(all(e.HasField("progress") for e in events[:-1]))
        self.assertTrue(events[-1].HasField("result"))
        result = events[-1].result
        self.assertEqual(result.outcome, mission_pb2.OUTCOME_REACHED)
        travel = result.plan.travel_time.field_time
        self.assertGreaterEqual(travel, P1_OPTIMAL_TIME * (1 - 1e-9))
        self.assertLessEqual(travel, P1_OPTIMAL_TIME * 1.02)
        last = result.plan.waypoints[-1].position.frame
        self.assertTrue(math.hypot(last.x - 8.8, last.y - 2.0) < 1e-9)

    def test_nan_start_is_invalid_argument_naming_the_field(self):
        m = self.jet_p1()
        m.start.frame.x = float("nan")
        with self.assertRaises(grpc.RpcError) as caught:
            list(self.stub.PlanMission(planner_pb2.PlanMissionRequest(mission=m), timeout=120))
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("start.frame.x", caught.exception.details())
        status, found = error_details(caught.exception)
        self.assertIsNotNone(status, "a google.rpc.Status in the trailing metadata")
        self.assertEqual(status.code, grpc.StatusCode.INVALID_ARGUMENT.value[0])
        self.assertEqual(status.message, caught.exception.details())
        self.assertEqual(found["ErrorInfo"].reason, "INVALID_FIELD")
        self.assertEqual(found["ErrorInfo"].domain, "zermelo.v1")
        violations = found["BadRequest"].field_violations
        self.assertEqual([v.field for v in violations], ["mission.start.frame.x"])

    def test_unknown_forecast_is_not_found(self):
        m = self.jet_p1()
        m.forecast_id = "atlantis"
        with self.assertRaises(grpc.RpcError) as caught:
            list(self.stub.PlanMission(planner_pb2.PlanMissionRequest(mission=m), timeout=120))
        self.assertEqual(caught.exception.code(), grpc.StatusCode.NOT_FOUND)
        _, found = error_details(caught.exception)
        self.assertEqual(found["ErrorInfo"].reason, "FORECAST_NOT_FOUND")
        self.assertNotIn("BadRequest", found)


if __name__ == "__main__":
    unittest.main(verbosity=2)
