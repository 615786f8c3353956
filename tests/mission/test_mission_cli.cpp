// `arena risks` and `arena mission` as a user runs them: bad telemetry gives one line naming the file, line
// and column and a non-zero exit; a short mission on the real-map example writes mission.json, flown.csv
// and a result.json with the mission attached.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/command.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;

using arena::test::CommandRun;

CommandRun run(const std::string& args) { return arena::test::runArena(args); }

std::string write(const std::string& name, const std::string& text) {
  const std::string path = arena::test::scratchPath(name);
  std::ofstream(path) << text;
  return path;
}

const std::string kHeader =
    "time_s,wind_speed_mps,wind_gust_mps,motor_saturation,link_rate_kbps,packet_loss,gps_satellites,hdop,"
    "battery_soc,battery_energy_J\n";

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(RisksCli, PrintsTheRisksOverTime) {
  const std::string path = write("t.csv", kHeader + "0,1,2,0.3,3000,0,16,0.8,0.9,1e6\n10,6.5,9,0.5,1125,0.01,9,2.5,0.275,1e5\n");
  const CommandRun r = run("risks " + path);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("time_s,wind,communication,localization,battery,k_time,k_safety,k_energy,k_clearance"),
            std::string::npos);
  EXPECT_NE(r.out.find("0,0.0000,0.0000,0.0000,0.0000,0.3333,0.3333,0.3333,0.0000"), std::string::npos) << r.out;
  // (6.5 - 3) / 7, (2000 - 1125) / 1750, (12 - 9) / 6, (0.4 - 0.275) / 0.25
  EXPECT_NE(r.out.find("10,0.5000,0.5000,0.5000,0.5000,"), std::string::npos) << r.out;
  const CommandRun e = run("risks " + path + " --energy-needed 80000");  // ratio 0.8: 0.75
  EXPECT_NE(e.out.find("10,0.5000,0.5000,0.5000,0.7500,"), std::string::npos) << e.out;
  // The coefficients at t = 10 (all risks 0.5): arena: time 1/3 + 8 * 0.5, clearance 8 * 0.5, sum 9; the
  // paper's: s = 0.5 - 0.5 = 0, k_E (1 + 0.5) over 3.5.
  EXPECT_NE(r.out.find("10,0.5000,0.5000,0.5000,0.5000,0.4815,0.0370,0.0370,0.4444"), std::string::npos) << r.out;
  const CommandRun paper = run("risks " + path + " --selection paper");
  EXPECT_NE(paper.out.find("10,0.5000,0.5000,0.5000,0.5000,0.2857,0.2857,0.4286,0.0000"), std::string::npos)
      << paper.out;
}

TEST(RisksCli, BadTelemetryIsOneLineNamingLineAndColumn) {
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {kHeader + "0,1,2,0.3,3000,0,16,0.8,0.9,1e6\n0,1,2,0.3,3000,0,16,0.8,0.9,1e6\n", ":3:1 (column \"time_s\")"},
      {kHeader + "0,1,2,0.3,3000,0,16,nan,0.9,1e6\n", ":2:8 (column \"hdop\")"},
      {kHeader + "0,-1,2,0.3,3000,0,16,0.8,0.9,1e6\n", ":2:2 (column \"wind_speed_mps\")"},
      {kHeader + "0,1,2,0.3,3000,0,16,0.8,1.5,1e6\n", ":2:9 (column \"battery_soc\")"},
      {"time_s,wind_speed_mps\n0,1\n", ":1: missing column(s) \"wind_gust_mps\""},
  };
  for (const auto& c : cases) {
    const std::string path = write("bad.csv", c.text);
    const CommandRun r = run("risks " + path);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find(path + c.expect), std::string::npos) << r.out;
  }
  const CommandRun r = run("risks " + write("g.csv", kHeader + "0,1,2,0.3,3000,0,16,0.8,0.9,1e6\n") + " --mapping hdop=2:2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("hdop"), std::string::npos) << r.out;
}

TEST(MissionCli, ShortMissionWritesItsOutputs) {
  const fs::path out = arena::test::scratchPath("mission_out");
  const CommandRun r = run("mission " + std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml --telemetry " +
                           std::string(ARENA_SOURCE_DIR) +
                           "/examples/telemetry/wind_rising.csv --generations 200 --replan-generations 100 "
                           "--replan-period 15 --risk-threshold 0.3 --no-report -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("arrived"), std::string::npos) << r.out;
  std::ifstream in(out / "mission.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  ASSERT_TRUE(m["summary"]["arrived"].get<bool>());
  ASSERT_GE(m["replans"].size(), 3u);  // start, 15 s, and wind risk steps of more than 0.3
  EXPECT_EQ(m["replans"][0]["trigger"], "start");
  for (const auto& p : m["replans"]) {
    EXPECT_TRUE(p.contains("risks") && p.contains("coefficients") && p.contains("planning_ms")) << p.dump();
    if (p["adopted"].get<bool>()) {
      EXPECT_TRUE(p["chosen"]["metrics"]["collision_free"].get<bool>());
    }
  }
  EXPECT_EQ(m["flown"]["columns"][0], "t");
  std::ifstream result(out / "result.json");
  const nlohmann::json doc = nlohmann::json::parse(result);
  EXPECT_TRUE(doc.contains("pareto"));
  EXPECT_EQ(doc["mission"]["flown"]["rows"].size(), m["flown"]["rows"].size());
  std::ifstream csv(out / "flown.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x,y,z,vx,vy,vz,speed,plan,wind,communication,localization,battery,energy_needed_J");
}

TEST(MissionCli, BadTelemetryStopsBeforeFlying) {
  const std::string path = write("m.csv", kHeader + "0,1,2,0.3,3000,0,16,0.8,0.9,1e6\n-1,1,2,0.3,3000,0,16,0.8,0.9,1e6\n");
  const fs::path out = arena::test::scratchPath("mission_bad");
  const CommandRun r = run("mission " + std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml -q --telemetry " +
                           path + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(path + ":3:1 (column \"time_s\")"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "mission.json"));
}
