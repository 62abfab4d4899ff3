// End-to-end check of zermelo-plan: run the real binary on DESIGN.md's case P1, parse its JSON and
// re-fly every leg with an integrator written here (fixed-step RK4 in arc length on
// dt/ds = 1/s, s = e.w + sqrt((e.w)^2 + V^2 - |w|^2), w from core::MeanderingJet::Velocity).
//
// Usage: plan_refly_test PATH_TO_ZERMELO_PLAN. Exit 0 when every check passes.
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/field/analytic_fields.h"
#include "tests/support/jet_cases.h"

namespace {

using zermelo::core::Vec2;

constexpr double kSpeed = 0.5;
const double kTStar = zermelo::test_support::kJetP1.t_star;  // P1's optimal-control minimum
constexpr double kMaxStep = 1e-3;                            // arc length per RK4 step
constexpr double kRelativeTolerance = 1e-6;
constexpr double kMaxExcess = 0.08;  // travel_time within 8 % of T*

// stdout of `command`, or nothing when it cannot be run or exits non-zero.
std::optional<std::string> RunCommand(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  std::string output;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0) {
    output.append(buffer.data(), n);
  }
  if (pclose(pipe.release()) != 0) return std::nullopt;
  return output;
}

// dt/ds on the leg with unit direction e at position p and time t, or NaN off the feasible set.
double Slowness(const zermelo::core::MeanderingJet& jet, const Vec2& p, const Vec2& e, double t) {
  const Vec2 w = jet.Velocity(p, 0.0, t);
  const double ew = e.dot(w);
  const double discriminant = ew * ew + kSpeed * kSpeed - w.squaredNorm();
  if (discriminant < 0.0) return std::nan("");
  const double ground_speed = ew + std::sqrt(discriminant);
  return ground_speed > 0.0 ? 1.0 / ground_speed : std::nan("");
}

// Arrival time at b leaving a at t0 on the straight leg, by RK4 in arc length.
double FlyLeg(const zermelo::core::MeanderingJet& jet, const Vec2& a, const Vec2& b, double t0) {
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length;
  const int steps = static_cast<int>(std::ceil(length / kMaxStep));
  const double h = length / steps;
  double t = t0;
  for (int i = 0; i < steps; ++i) {
    const Vec2 p = a + (i * h) * e;
    const double k1 = Slowness(jet, p, e, t);
    const double k2 = Slowness(jet, p + 0.5 * h * e, e, t + 0.5 * h * k1);
    const double k3 = Slowness(jet, p + 0.5 * h * e, e, t + 0.5 * h * k2);
    const double k4 = Slowness(jet, p + h * e, e, t + h * k3);
    t += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  }
  return t;
}

// The proto's JSON mapping (zermelo.v1.Waypoint): an analytic field's positions and times are
// `frame` {x, y} and `field_time`.
Vec2 Position(const nlohmann::json& waypoint) {
  const nlohmann::json& frame = waypoint.at("position").at("frame");
  return {frame.value("x", 0.0), frame.value("y", 0.0)};  // 0 is left out, as proto3 JSON does
}
double Time(const nlohmann::json& waypoint) {
  return waypoint.at("arrival").at("field_time").get<double>();
}

// Counts failed checks and names each on stderr.
class Checks {
 public:
  void Expect(bool ok, const std::string& what) {
    if (ok) return;
    std::cerr << "FAILED: " << what << '\n';
    ++failures_;
  }
  bool passed() const { return failures_ == 0; }

 private:
  int failures_ = 0;
};

void CheckEnds(const nlohmann::json& waypoints, Checks& checks) {
  checks.Expect(waypoints.size() >= 2, "at least two waypoints");
  if (waypoints.size() < 2) return;
  checks.Expect(Position(waypoints.front()) == zermelo::test_support::kJetP1.start,
                "first waypoint is the start");
  checks.Expect(Position(waypoints.back()) == zermelo::test_support::kJetP1.goal,
                "last waypoint is the goal");
  checks.Expect(Time(waypoints.front()) == 0.0, "first waypoint at t0");
}

// Re-flies the whole path from t0, leg after leg, and compares every arrival time.
void CheckArrivalTimes(const nlohmann::json& waypoints, Checks& checks) {
  const zermelo::core::MeanderingJet jet;
  const double t0 = Time(waypoints.front());
  double t = t0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    t = FlyLeg(jet, Position(waypoints[i - 1]), Position(waypoints[i]), t);
    const double reported = Time(waypoints[i]);
    const double error = std::abs(t - reported) / (reported - t0);
    std::cout << "waypoint " << i << ": t " << reported << ", re-flown " << t << ", rel " << error
              << '\n';
    checks.Expect(error <= kRelativeTolerance, "waypoint " + std::to_string(i) + " t within 1e-6");
  }
}

void CheckTravelTime(const nlohmann::json& plan, Checks& checks) {
  const double travel_time = plan.at("travel_time").at("field_time").get<double>();
  const double t0 = Time(plan.at("waypoints").front());
  const double last_t = Time(plan.at("waypoints").back());
  std::cout << "travel_time " << travel_time << ", T* " << kTStar << ", ratio "
            << travel_time / kTStar << '\n';
  checks.Expect(travel_time >= kTStar, "travel_time >= T*");
  checks.Expect(travel_time <= (1.0 + kMaxExcess) * kTStar, "travel_time within 8 % of T*");
  checks.Expect(std::abs(travel_time - (last_t - t0)) <= 1e-12 * travel_time,
                "travel_time = t_goal - t0");
}

// Runs the binary on P1 and checks its plan; throws on malformed JSON.
bool CheckPlanCommand(const std::string& binary) {
  const std::string command = "'" + binary +
                              "' --forecast jet --start 1.2,-2 --goal 8.8,2 --depart 0 --grid-m 0.4"
                              " --sectors 3 --method zatve --path graph --json";
  const std::optional<std::string> output = RunCommand(command);
  if (!output) {
    std::cerr << "FAILED: " << command << " did not exit 0\n";
    return false;
  }
  const nlohmann::json result = nlohmann::json::parse(*output).at("result");
  const nlohmann::json& plan = result.at("plan");
  Checks checks;
  checks.Expect(result.at("outcome") == "OUTCOME_REACHED", "outcome is reached");
  CheckEnds(plan.at("waypoints"), checks);
  if (checks.passed()) {
    CheckArrivalTimes(plan.at("waypoints"), checks);
    CheckTravelTime(plan, checks);
  }
  return checks.passed();
}

}  // namespace

int main(int argc, char** argv) {
  std::cout.precision(12);
  if (argc != 2) {
    std::cerr << "usage: plan_refly_test PATH_TO_ZERMELO_PLAN\n";
    return 2;
  }
  try {
    const bool passed = CheckPlanCommand(argv[1]);
    std::cout << (passed ? "all checks passed" : "some checks failed") << '\n';
    return passed ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "FAILED: " << e.what() << '\n';
    return 1;
  }
}
