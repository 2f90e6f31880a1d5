// A broken model, a missing file or directory, a bad spec: nullptr and a
// message that names the problem and where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "sim_rig.hpp"

namespace vigil::test {
namespace {

namespace fs = std::filesystem;

// A scratch folder per test, removed afterwards.
class LoadErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vigil-sim-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  // The shipped templates, with `from` replaced by `to` in `file`.
  void copy_models_editing(const std::string& file, const std::string& from,
                           const std::string& to) {
    for (const char* f : {"road.xml", "car.xml", "pedestrian.xml"}) {
      std::ifstream in(fs::path(VIGIL_SIM_MODELS_DIR) / f, std::ios::binary);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (file == f) {
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
      }
      write(f, text);
    }
  }
  fs::path dir_;
};

sim::WorldSpec one_car() {
  sim::WorldSpec spec;
  spec.cars = {{"car0", {0, 0, 0, 0, 0, 0}}};
  return spec;
}

::testing::AssertionResult has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in: " << text;
}

::testing::AssertionResult fails_with(const std::unique_ptr<sim::World>& w,
                                      const std::string& error) {
  if (w) return ::testing::AssertionFailure() << "loaded";
  if (error.empty()) return ::testing::AssertionFailure() << "no message";
  return ::testing::AssertionSuccess();
}

TEST_F(LoadErrors, BrokenFileNamesTheFileTheElementAndTheLine) {
  const std::string path = write("broken.xml",
                                 "<mujoco>\n"
                                 "  <worldbody>\n"
                                 "    <geom type=\"sphre\" size=\"0.1\"/>\n"
                                 "  </worldbody>\n"
                                 "</mujoco>\n");
  std::string error;
  auto w = sim::World::load_file(path, error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, path));
  EXPECT_TRUE(has(error, "invalid keyword: 'sphre'"));  // MuJoCo's own words
  EXPECT_TRUE(has(error, "line 3"));
}

TEST_F(LoadErrors, MalformedXmlIsReported) {
  const std::string path = write("unclosed.xml", "<mujoco>\n  <worldbody>\n</mujoco>\n");
  std::string error;
  auto w = sim::World::load_file(path, error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, path));
  EXPECT_TRUE(has(error, "XML_ERROR_MISMATCHED_ELEMENT"));
}

TEST_F(LoadErrors, MissingFileSaysSo) {
  std::string error;
  auto w = sim::World::load_file((dir_ / "nowhere.xml").string(), error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, "nowhere.xml' does not exist"));
}

TEST_F(LoadErrors, MissingModelsDirectorySaysSo) {
  std::string error;
  auto w = sim::World::build(one_car(), (dir_ / "no-models").string(), error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(
      has(error, "models directory '" + (dir_ / "no-models").string() + "' does not exist"));
}

TEST_F(LoadErrors, MissingTemplateIsNamed) {
  copy_models_editing("", "", "");
  fs::remove(dir_ / "car.xml");
  std::string error;
  auto w = sim::World::build(one_car(), dir_.string(), error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, "cannot read model file '" + (dir_ / "car.xml").string() + "'"));
}

// An error inside a template is reported in the template's own lines, with
// the instance, even though MuJoCo saw one composed document.
TEST_F(LoadErrors, ErrorInATemplateNamesTheTemplateLineAndInstance) {
  copy_models_editing("car.xml", "type=\"box\"", "type=\"boks\"");
  std::ifstream in(dir_ / "car.xml");
  int line = 0, broken_line = 0;
  for (std::string s; std::getline(in, s);) {
    ++line;
    if (s.find("boks") != std::string::npos) broken_line = line;
  }
  ASSERT_GT(broken_line, 0);
  std::string error;
  auto w = sim::World::build(one_car(), dir_.string(), error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, "car.xml line " + std::to_string(broken_line) + " (car 'car0')"));
  EXPECT_TRUE(has(error, "invalid keyword: 'boks'"));
}

TEST_F(LoadErrors, UnknownPlaceholderIsNamed) {
  copy_models_editing("pedestrian.xml", "euler=\"0 0 {yaw_rad}\"", "euler=\"0 0 {heading}\"");
  sim::WorldSpec spec;
  spec.pedestrians = {{"p", {0, 0, 0, 0}}};
  std::string error;
  auto w = sim::World::build(spec, dir_.string(), error);
  ASSERT_TRUE(fails_with(w, error));
  EXPECT_TRUE(has(error, "pedestrian.xml line"));
  EXPECT_TRUE(has(error, "unknown placeholder '{heading}'"));
}

TEST_F(LoadErrors, BadSpecsAreNamed) {
  const std::string models = VIGIL_SIM_MODELS_DIR;
  std::string error;
  sim::WorldSpec spec = one_car();
  spec.cars.push_back(spec.cars[0]);
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "car name 'car0' is used twice"));

  spec = one_car();
  spec.cars[0].name = "car 0";
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "car name 'car 0' must be"));

  spec = one_car();
  spec.cars[0].x0[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "car 'car0': initial state is not finite"));

  spec = one_car();
  spec.cars[0].x0[4] = 0.7;
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "car 'car0': initial steering 0.7"));

  spec = one_car();
  spec.markings = {sim::Marking{{{0, 0}}}};
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "marking 0 needs at least 2 finite points"));

  spec = one_car();
  spec.timestep_s = 0;
  EXPECT_FALSE(sim::World::build(spec, models, error));
  EXPECT_TRUE(has(error, "timestep_s must be a positive finite number"));
}

}  // namespace
}  // namespace vigil::test
