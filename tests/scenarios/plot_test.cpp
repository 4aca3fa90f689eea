// Plots are drawn without a shell: a path with quotes, a dollar sign or a backslash reaches
// gnuplot unchanged and is never run as a command.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <fictel/scenarios/plot.h>

namespace fictel::scenarios {
namespace {

namespace fs = std::filesystem;

PlotSpec oneSeries() {
  PlotSpec spec;
  spec.title = "a \"quoted\" title";
  spec.panels.push_back({"y [m]", {{"y", "y"}}});
  return spec;
}

// One directory per test: ctest runs the tests of this file in parallel processes.
fs::path hostileDir(const std::string& test) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("fictel plot " + test + " \"q\" 'a' $(touch pwned) `touch pwned2` back\\slash");
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Plot, AHostilePathIsPlottedAndNeverExecuted) {
  const fs::path dir = hostileDir("hostile");
  const fs::path csv = dir / "log \"1\".csv";
  {
    std::ofstream out(csv);
    out << "time,y\n";
    for (int k = 0; k < 50; ++k) out << 0.01 * k << "," << 0.001 * k * k << "\n";
  }
  const fs::path png = dir / "it's \"here\".png";
  const std::string err = plotCsv(csv.string(), {"time", "y"}, png.string(), oneSeries());
  if (err.find("not installed") != std::string::npos) GTEST_SKIP() << err;
  EXPECT_EQ(err, "");
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  // Nothing in the name was run by a shell.
  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_FALSE(fs::exists("pwned2"));
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists(dir.parent_path() / "pwned"));
  fs::remove_all(dir);
}

// The incisions' view (scalpel): polylines from above, each labelled, through the same quoting.
TEST(Plot, PathsAreDrawnUnderAHostilePathWithHostileLabels) {
  const fs::path dir = hostileDir("paths");
  PathPlotSpec spec;
  spec.title = "cuts \"from above\"";
  spec.x_label = "x [mm]";
  spec.y_label = "y [mm]";
  spec.x_lo = -10.0;
  spec.x_hi = 10.0;
  spec.y_lo = -5.0;
  spec.y_hi = 5.0;
  spec.paths = {{{-8.0, -4.0}, {0.0, 0.5}, {8.0, 4.0}}, {{-8.0, 4.0}, {8.0, -4.0}}};
  spec.labels = {"1 \"a\"", "2 $(touch pwned)"};
  const fs::path png = dir / "cuts \"1\".png";
  const std::string err = plotPaths(png.string(), spec);
  if (err.find("not installed") != std::string::npos) GTEST_SKIP() << err;
  EXPECT_EQ(err, "");
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  spec.x_hi = spec.x_lo;
  EXPECT_EQ(plotPaths(png.string(), spec), "path plot: empty view");
  fs::remove_all(dir);
}

TEST(Plot, AMissingGnuplotIsReportedWithTheScriptKept) {
  const fs::path dir = hostileDir("missing");
  const fs::path csv = dir / "log.csv";
  std::ofstream(csv) << "time,y\n0,0\n1,1\n";
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", dir.c_str(), 1);  // no gnuplot there
  const std::string err =
      plotCsv(csv.string(), {"time", "y"}, (dir / "p.png").string(), oneSeries());
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(err.find("not installed"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "p.gp"));
  EXPECT_FALSE(fs::exists(dir / "p.gp.log"));
  fs::remove_all(dir);
}

TEST(Plot, AnUnknownColumnIsNamed) {
  const std::string err = plotCsv("/nonexistent.csv", {"time", "x"}, "/tmp/none.png", oneSeries());
  EXPECT_NE(err.find("y"), std::string::npos) << err;
}

}  // namespace
}  // namespace fictel::scenarios
