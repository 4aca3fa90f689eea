// Config::path: a relative path is relative to the file that set it, whichever file that was
// after merge and overlay; a --set value is relative to the working directory.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <fictel/config/config.h>

namespace fictel::config {
namespace {

namespace fs = std::filesystem;

fs::path writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

TEST(ConfigPath, RelativeToTheFileThatSetTheValue) {
  const fs::path d = fs::temp_directory_path() / "fictel_config_path_test";
  fs::remove_all(d);
  Config c = Config::loadFile(writeFile(d / "base" / "a.yaml", "plant: {model: m.xml}\n").string());
  EXPECT_EQ(c.path("plant.model"), (d / "base" / "m.xml").string());

  c.overlay(
      Config::loadFile(writeFile(d / "user" / "b.yaml", "plant: {model: ../x.xml}\n").string()));
  EXPECT_EQ(c.path("plant.model"), (d / "x.xml").string()) << "the overlaying file's directory";

  c.set("plant.model", "y.xml");
  EXPECT_EQ(c.path("plant.model"), (fs::current_path() / "y.xml").string());

  c.set("plant.model", "/abs/z.xml");
  EXPECT_EQ(c.path("plant.model"), "/abs/z.xml");
}

TEST(ConfigPath, ResolvePathWritesTheAbsolutePathIntoTheDump) {
  const fs::path d = fs::temp_directory_path() / "fictel_config_path_test_dump";
  fs::remove_all(d);
  Config c = Config::loadFile(writeFile(d / "a.yaml", "plant: {model: m.xml}\n").string());
  c.resolvePath("plant.model");
  EXPECT_EQ(c.text("plant.model"), (d / "m.xml").string());
  EXPECT_NE(c.dump().find((d / "m.xml").string()), std::string::npos);
}

TEST(ConfigPath, EraseRemovesATopLevelKeyAndAnEmptyPathIsAnError) {
  Config c = Config::parse("scenario: reach\nplant: {model: ''}\n");
  c.erase("scenario");
  EXPECT_FALSE(c.has("scenario"));
  c.erase("scenario");  // absent: nothing to do
  EXPECT_THROW(c.path("plant.model"), ConfigError);
  EXPECT_THROW(c.path("plant.nosuch"), ConfigError);
}

}  // namespace
}  // namespace fictel::config
