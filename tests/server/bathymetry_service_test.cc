// MissionRequest.bathymetry through the service: the server resolves it by id or file name in
// its forecast directory with the catalog's rules (no paths from clients, no symlink out), and
// plans with it; a bad name, a missing file, a bad file and an analytic field are refused naming
// the field `bathymetry`, without the server's directory in the message.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"
#include "tests/support/test_paths.h"

namespace zermelo::server {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

class BathymetryServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dir_.path().empty());
    const fs::path data = test_paths::TestNcDir();
    for (const char* name : {"forecast_ridge.nc", "bathy_ridge.nc"}) {
      fs::copy_file(data / name, dir_.path() / name);
    }
    dir_.Write("broken.nc", "not netCDF at all");
    // A link out of the directory: the catalog refuses it.
    outside_.Write("outside.nc", "x");
    fs::create_symlink(outside_.path() / "outside.nc", dir_.path() / "escape.nc");
    ServerConfig config = test::InProcessServer::DefaultConfig();
    config.forecast_dir = dir_.path().string();
    server_ = std::make_unique<test::InProcessServer>(config);
  }

  static v1::MissionRequest Ridge(const std::string& bathymetry) {
    v1::MissionRequest m;
    m.set_forecast_id("forecast_ridge");
    m.mutable_start()->mutable_geo()->set_lon_deg(0.2);
    m.mutable_start()->mutable_geo()->set_lat_deg(45.2);
    auto* goal = m.add_goals()->mutable_geo();
    goal->set_lon_deg(1.8);
    goal->set_lat_deg(45.3);
    m.set_speed_mps(0.3);
    m.set_grid_spacing_m(4000.0);
    m.set_min_depth_m(6.0);
    m.set_bathymetry(bathymetry);
    return m;
  }

  test_util::TempDir dir_;
  test_util::TempDir outside_;
  std::unique_ptr<test::InProcessServer> server_;
};

TEST_F(BathymetryServiceTest, ResolvesTheFileByIdOrNameAndPlansWithIt) {
  for (const char* id : {"bathy_ridge", "bathy_ridge.nc"}) {
    const test::PlanStream stream = test::Plan(server_->stub(), Ridge(id));
    ASSERT_TRUE(stream.status.ok()) << id << ": " << stream.status.error_message();
    ASSERT_NE(stream.result(), nullptr);
    EXPECT_THAT(stream.result()->plan().warnings(),
                Contains(HasSubstr("the sea floor is the bathymetry 'bathy_ridge.nc'")));
  }
  const test::PlanStream plain = test::Plan(server_->stub(), Ridge(""));
  ASSERT_TRUE(plain.status.ok()) << plain.status.error_message();
  EXPECT_THAT(plain.result()->plan().warnings(), Not(Contains(HasSubstr("bathy_ridge"))));
}

TEST_F(BathymetryServiceTest, PathsAndBadFilesAreRefusedNamingTheField) {
  struct Case {
    std::string id;
    grpc::StatusCode code;
    std::string says;
  };
  for (const Case& c :
       {Case{"../bathy_ridge", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{"/etc/passwd", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{"..", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{".hidden", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{"sub/bathy_ridge.nc", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{"escape", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"},
        Case{"nosuch", grpc::StatusCode::NOT_FOUND, "bathymetry"},
        Case{"broken", grpc::StatusCode::INVALID_ARGUMENT, "bathymetry: broken.nc"},
        Case{std::string("bathy\nforged"), grpc::StatusCode::INVALID_ARGUMENT, "bathymetry"}}) {
    SCOPED_TRACE(c.id);
    const test::PlanStream stream = test::Plan(server_->stub(), Ridge(c.id));
    EXPECT_EQ(stream.status.error_code(), c.code) << stream.status.error_message();
    EXPECT_THAT(stream.status.error_message(), HasSubstr(c.says));
    EXPECT_THAT(stream.status.error_message(), Not(HasSubstr(dir_.path().string())));
  }
  v1::MissionRequest jet = test::JetP1();
  jet.set_bathymetry("bathy_ridge");
  const test::PlanStream analytic = test::Plan(server_->stub(), jet);
  EXPECT_EQ(analytic.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(analytic.status.error_message(), HasSubstr("bathymetry: jet is an analytic field"));
  // And the server keeps serving.
  EXPECT_TRUE(test::Plan(server_->stub(), Ridge("bathy_ridge")).status.ok());
}

}  // namespace
}  // namespace zermelo::server
