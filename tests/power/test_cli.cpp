// `arena power ...` end to end: the built binary (ARENA_CLI) run with std::system, exit codes, outputs, and
// the one-line errors of bad inputs (no partial vehicle file left behind).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arena/io/vehicle_profile_io.hpp"
#include "arena/power/steady_flight.hpp"

namespace arena {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class PowerCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(testing::TempDir()) / ("arena_power_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CliRun run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = "cd '" + dir_.string() + "' && '" + std::string(ARENA_CLI) + "' " + args + " > '" +
                                out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  static void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  static fs::path path(const std::string& name) { return dir_ / name; }

  static fs::path dir_;
};

fs::path PowerCli::dir_;

TEST_F(PowerCli, SynthFitValidateThePaperProtocol) {
  CliRun r = run("power synth --preset paper42 --seed 1 --noise 2 -o p42.csv --trajectory traj.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readFlightTable(path("p42.csv").string()).size(), 42u);

  r = run("power fit p42.csv --axes-only --mass 2.04 --name synth42 -o synth42.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("name: synth42"), std::string::npos);  // the YAML block is printed
  const VehicleProfile p = loadVehicleProfile(path("synth42.yaml").string());
  const auto flights = readFlightTable(path("p42.csv").string());
  // The closed form returns the table's +z and -z flights (rows 1 and 2) exactly.
  EXPECT_NEAR(p.power({0, 0, 1}, 2), flights[0].power, 1e-9 * flights[0].power);
  EXPECT_NEAR(p.power({0, 0, -1}, 2), flights[1].power, 1e-9 * flights[1].power);

  r = run("power validate p42.csv --vehicle ./synth42.yaml --out plots --log traj.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("validation flights:            36 (6 fit flight(s) excluded"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limits of agreement"), std::string::npos);
  EXPECT_NE(r.out.find("trajectory log:"), std::string::npos);
  const std::string ba = slurp(path("plots/bland_altman.html"));
  EXPECT_NE(ba.find("<svg"), std::string::npos);
  EXPECT_NE(ba.find("Bland-Altman"), std::string::npos);
  EXPECT_NE(slurp(path("plots/trajectory_power.html")).find("<polyline"), std::string::npos);

  // Without --vehicle: the paper's protocol on the table itself gives the same statistics.
  const CliRun same = run("power validate p42.csv --out plots2");
  ASSERT_EQ(same.code, 0) << same.err;
  const auto statistics = [](const std::string& s) { return s.substr(s.find("validation flights"), 400); };
  EXPECT_EQ(statistics(same.out), statistics(r.out));
}

TEST_F(PowerCli, ExtractAndFitFromALog) {
  CliRun r = run("power synth --seed 4 --log log.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(path("log.csv")).find("t,vx,vy,vz,voltage,current"), slurp(path("log.csv")).find("t,vx"));
  r = run("power extract log.csv -o extracted.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readFlightTable(path("extracted.csv").string()).size(), 42u);
  EXPECT_NE(r.err.find("42 steady segments"), std::string::npos) << r.err;
  r = run("power fit log.csv --log --mass 2.04 --axes-only");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("axis_powers:"), std::string::npos);
}

TEST_F(PowerCli, SeveralSpeedsGiveASpeedDependentProfile) {
  CliRun r = run("power synth --preset speeds --seed 2 -o speeds.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("power fit speeds.csv --mass 2.04 --cruise-speed 2 -o speeds.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  const VehicleProfile p = loadVehicleProfile(path("speeds.yaml").string());
  ASSERT_TRUE(p.speed_dependent.has_value());
  EXPECT_EQ(p.speed_dependent->cruise().size(), 11u);
  EXPECT_EQ(p.cruise_speed, 2.0);
  EXPECT_EQ(p.max_speed, 20.0);  // the highest flown speed
}

TEST_F(PowerCli, BadInputsGiveOneLineErrorsAndExitCodeTwo) {
  const auto expectError = [](const CliRun& r, const std::string& message) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err, "arena: error: " + message + "\n");
  };
  write("empty.csv", "");
  expectError(run("power fit empty.csv --mass 2 -o never.yaml"), "empty.csv: empty file, expected a CSV header row");
  write("text.csv", "vx,vy,vz,power\n2,0,0,100\n0,2,0,lots\n");
  expectError(run("power fit text.csv --mass 2 -o never.yaml"),
              "text.csv:3:4 (column \"power\"): \"lots\" is not a number");
  // (NaN, negative power and malformed rows take the same path; their messages are checked in
  // test_flight_data.cpp without a process per case.)
  write("ramp.csv", "t,vx,vy,vz,power\n0,0.5,0,0,150\n1,1.5,0,0,150\n2,2.5,0,0,150\n");
  expectError(run("power fit ramp.csv --log --mass 2 -o never.yaml"),
              "ramp.csv:2-4 (columns t, vx, vy, vz): no steady segment: nowhere do speed (within ±0.15 m/s) and "
              "direction (within 8°) stay steady for 5 s plus 1 s trimmed at each end");
  EXPECT_FALSE(fs::exists(path("never.yaml")));

  // A missing axis: the fit fails and an existing profile at the output path is left untouched.
  write("keep.yaml", "precious");
  write("no_descent.csv", "vx,vy,vz,power\n2,0,0,1\n-2,0,0,1\n0,2,0,1\n0,-2,0,1\n0,0,2,1\n1.4,0,1.4,1\n");
  const CliRun r = run("power fit no_descent.csv --mass 2 -o keep.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no flight along -z (descent)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("arena: error: no_descent.csv: ", 0), 0u) << r.err;  // the fit's errors named no file
  write("two.csv", "vx,vy,vz,power\n2,0,0,1\n-2,0,0,1\n");
  expectError(run("power fit two.csv --mass 2 -o never.yaml"),
              "two.csv: flights = 2: the quadric has six coefficients and needs at least six moving flights");
  const CliRun two = run("power validate two.csv --out out-two");
  EXPECT_EQ(two.code, 2) << two.err;
  EXPECT_EQ(two.err.rfind("arena: error: two.csv: no flight along ", 0), 0u) << two.err;
  EXPECT_EQ(slurp(path("keep.yaml")), "precious");
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();

  expectError(run("power fit text.csv -o never.yaml"),
              "--mass = 0: the vehicle profile needs the vehicle's mass in kg (mass_kg), e.g. --mass 20");
  const CliRun unknown = run("power validate no_descent.csv --vehicle no_such_drone");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("no profile of that name"), std::string::npos);
}

}  // namespace
}  // namespace arena
