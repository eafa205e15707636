// bad scenarios and command lines through the real binary: exit code 2, a message naming the
// key (or flag, or folder), and nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome talus(const std::string& arguments) {
  const std::string command = std::string(TALUS_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

// a folder of the running test's own: under ctest -j, cases run side by side and a shared
// case.toml would be overwritten under another case's feet.
fs::path work_folder() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(test->test_suite_name()) + "." + test->name();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const fs::path folder = fs::temp_directory_path() / "talus-bad-input" / name;
  fs::create_directories(folder);
  return folder;
}

struct BadScenario {
  const char* text;
  const char* named;  // what the message must name
};

// each: a scenario file that must be refused before anything is written.
const BadScenario bad_scenarios[] = {
    {"[flume\nslope_deg = 40\n", "case.toml:1:"},                   // syntax
    {"[flume]\nslope_deg = 40\nslope_deg = 41\n", "case.toml:3:"},  // duplicate key
    {"[flume]\nslope = 40\n", "flume.slope_deg"},                   // unknown, nearest suggested
    {"[flume]\nslope = 40\n", "case.toml:2:"},
    {"[nonsense]\nx = 1\n", "nonsense"},
    {"[flume]\nslope_deg = \"steep\"\n", "flume.slope_deg"},  // wrong type
    {"[flume]\nslope_deg = 90\n", "flume.slope_deg"},         // out of [0, 90)
    {"[flume]\nslope_deg = -5\n", "flume.slope_deg"},
    {"[contact]\nrestitution = 0\n", "contact.restitution"},  // out of (0, 1]
    {"[contact]\nrestitution = 1.2\n", "contact.restitution"},
    {"[contact]\ndamping_mass = \"wall\"\n", "contact.damping_mass"},
    {"[contact]\nkt_over_kn = 0\n", "contact.kt_over_kn"},
    {"[grain]\nshape = \"cube\"\n", "grain.shape"},
    {"[grain]\nfriction_deg = 95\n", "grain.friction_deg"},
    {"[grain]\nyoung_modulus = 0\n", "grain.young_modulus"},
    {"[grain]\nd_min = 0.03\n", "grain.d_min"},  // d_min > d_max
    {"[grain]\nd_max = 0.31\n", "grain.d_max"},  // cannot fit
    {"[grain.psd]\ndiameters = [0.01, 0.02]\npassing_percent = [0, 50, 100]\n",
     "grain.psd.diameters"},
    {"[grain.psd]\ndiameters = [0.01, 0.02]\npassing_percent = [0, 90]\n",
     "grain.psd.passing_percent"},
    {"[walls.base]\nfriction_deg = 90\n", "walls.base.friction_deg"},
    {"[walls]\nyoung_modulus = -1e9\n", "walls.young_modulus"},
    {"[sample]\nlength = 0\n", "sample.length"},
    {"[sample]\nheight = -0.1\n", "sample.height"},
    {"[sample]\nheight = 0.5\n", "sample.height"},  // taller than the flume
    {"[sample]\nlength = 2.5\n", "sample.length"},  // gate outside the flume
    {"[sample]\ngate_position = 2.5\n", "sample.gate_position"},
    {"[sample]\ngate_position = 0.021\n", "sample.gate_position"},  // cannot be placed
    {"[flume]\nsegment_count = 0\n", "flume.segment_count"},
    {"[flume]\nsegment_count = 10\n", "flume.segment_count"},  // taller than the end wall
    {"[run]\nflow_time = 0\n", "run.flow_time"},
    {"[run]\nsampling_interval = -0.001\n", "run.sampling_interval"},
    {"[run]\ndt_factor = 0\n", "run.dt_factor"},
    {"[report]\nsmoothing_lambda = -1e-4\n", "report.smoothing_lambda"},
    {"[report]\nresidual_window = 0\n", "report.residual_window"},
    {"[run]\nseed = -1\n", "run.seed"},
    {"[settling]\ndamping = 1\n", "settling.damping"},
    {"[settling]\nmax_time = 0\n", "settling.max_time"},
    {"[scenario]\nkind = \"chute\"\n", "scenario.kind"},
    {"[flume.barriers]\nx = [1.0]\n", "flume.barriers.height"},  // a height for each barrier
    {"[flume.barriers]\nx = [1.0, 1.5]\nheight = [0.1]\n", "flume.barriers.height"},
    {"[flume.barriers]\nx = [0.3]\nheight = [0.1]\n", "flume.barriers.x"},    // behind the gate
    {"[flume.barriers]\nx = [2.185]\nheight = [0.1]\n", "flume.barriers.x"},  // at the end wall
    {"[flume.barriers]\nx = [1.5, 1.2]\nheight = [0.1, 0.1]\n", "flume.barriers.x"},  // order
    {"[flume.barriers]\nx = [1.0]\nheight = [0.4]\n", "flume.barriers.height"},       // too tall
    {"[flume.barriers]\nx = [1.0]\nheight = [0.1]\ninclination_deg = [0]\n",
     "flume.barriers.inclination_deg"},
    {"[flume.barriers]\nx = [1.0]\nheight = [0.1]\nsegment_count = [1.5]\n",
     "flume.barriers.segment_count"},
    {"[flume.barriers]\nx = [1.0]\nheight = [0.1]\nsegment_count = [3]\n",
     "flume.barriers.segment_count"},  // 3 x 5 cm on a 10 cm face
    // obstacles: their keys and what they must keep (obstacles_test.cpp).
    {"[[flume.obstacles]]\nname = \"a\"\ntype = \"cone\"\n",
     "case.toml:3:8: flume.obstacles[0].type = 'cone'"},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [1, 0.15, 0.02]\nsize = [0.1, 0, 0.04]\n",
     "flume.obstacles[0].size = "},
    {"[[flume.obstacles]]\nname = \"a\"\ntype = \"stl\"\nfile = \"a.stl\"\nscale = -1\n",
     "flume.obstacles[0].scale = -1"},
    {"[[flume.obstacles]]\nname = \"a\"\ntype = \"stl\"\nfile = \"missing.stl\"\n", "missing.stl"},
    {"[[flume.obstacles]]\nname = \"a\"\ntype = \"stl\"\nfile = \"missing.stl\"\n",
     "flume.obstacles[0].file"},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [1, 0.28, 0.02]\nsize = [0.1, 0.1, 0.04]\n",
     "flume.obstacles[0].centre: obstacle \"a\" spans [0.95, 1.05] x [0.23, 0.33]"},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [0.4, 0.15, 0.02]\nsize = [0.1, 0.1, 0.04]\n",
     "overlaps the sample box"},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [1, 0.15, 0.02]\nsise = [0.1, 0.1, 0.04]\n",
     "flume.obstacles[0].sise"},
    // nets: what they must keep (net_test.cpp).
    {"[[flume.nets]]\nname = \"n\"\nx = 0.3\n", "flume.nets[0].x = 0.3 m"},
    {"[[flume.nets]]\nname = \"n\"\nx = 1.5\nnode_diameter = 0.05\n",
     "flume.nets[0].node_diameter = 0.05 m"},
    // contradictions between keys (the whole table: key_rules_test.cpp), refused before work.
    {"[sample]\nunit_weight = 27000\n", "grain.unit_weight = 26500"},  // porosity below 0
    {"[run]\nflow_time = 0.0015\n", "run.sampling_interval = 0.001 s"},
    {"[run]\nsampling_interval = 2\nflow_time = 4\n", "settling.max_time = 1 s"},
};

class BadScenarioFile : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioFile, IsRefusedNamingTheKeyAndWritesNothing) {
  const fs::path work = work_folder();
  fs::create_directories(work);
  const fs::path file = work / "case.toml";
  std::ofstream(file) << GetParam().text;
  const fs::path out = work / "out";
  fs::remove_all(out);
  const Outcome r = talus("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().named), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Cases, BadScenarioFile, ::testing::ValuesIn(bad_scenarios));

// an obstacle's stl must be a closed surface: a cube with one facet missing is refused.
TEST(BadObstacle, AnOpenMeshIsRefusedNamingItsFile) {
  const fs::path work = work_folder();
  std::ofstream(work / "open.stl") << "solid open\n"
                                      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                      "vertex 0 1 0\nendloop\nendfacet\n"
                                      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\n"
                                      "vertex 0 0 1\nendloop\nendfacet\nendsolid open\n";
  const fs::path file = work / "case.toml";
  std::ofstream(file) << "[[flume.obstacles]]\nname = \"m\"\ntype = \"stl\"\nfile = "
                         "\"open.stl\"\nscale = 0.02\noffset = [1, 0.1, 0]\n";
  const fs::path out = work / "out";
  fs::remove_all(out);
  const Outcome r = talus("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("flume.obstacles[0].file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not closed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

struct BadCommand {
  const char* arguments;  // after "run <good scenario> --out <out>"
  const char* named;
};

const BadCommand bad_commands[] = {
    {"--set flume.slope=40", "flume.slope_deg"},
    {"--set flume.slope_deg=steep", "flume.slope_deg"},
    {"--set flume.slope_deg", "flume.slope_deg"},  // no value
    {"--set run.seed=1.5", "run.seed"},
    {"--set contact.damping_mass=heavy", "contact.damping_mass"},
    {"--threads 0", "--threads: got 0; must be a whole number from 1 to 1024 (threads)"},
    {"--threads 2.5", "--threads: got 2.5; must be a whole number from 1 to 1024"},
    {"--checkpoint-every 0", "--checkpoint-every: got 0; must be a number > 0 s of simulated time"},
    {"--checkpoint-every abc", "--checkpoint-every: got abc; must be a number > 0 s"},
    {"--vtk-every 1e400", "--vtk-every: got 1e400; must be a number > 0 s of simulated time"},
    {"--set report.smoothing_df=2", "report.smoothing_df = 2: expected a number in (2, inf]"},
};

class BadCommandLine : public ::testing::TestWithParam<BadCommand> {};

TEST_P(BadCommandLine, IsRefusedNamingTheFlagOrKey) {
  const fs::path work = work_folder();
  fs::create_directories(work);
  const fs::path file = work / "good.toml";
  std::ofstream(file) << "[sample]\nlength = 0.1\n";
  const fs::path out = work / "out";
  fs::remove_all(out);
  const Outcome r =
      talus("run " + file.string() + " --out " + out.string() + " " + GetParam().arguments);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().named), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Cases, BadCommandLine, ::testing::ValuesIn(bad_commands));

// every command's number flags: the flag, the value and the range in words, in a line or two.
TEST(BadFlags, AreRefusedInWordsOnEveryCommand) {
  const fs::path work = work_folder();
  std::ofstream(work / "good.toml") << "[sample]\nlength = 0.1\n";
  const std::string good = (work / "good.toml").string(), out = (work / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"resume " + out + " --threads 0", "--threads: got 0; must be a whole number from 1 to 1024"},
      {"resume " + out + " --checkpoint-every -1",
       "--checkpoint-every: got -1; must be a number > 0 s"},
      {"report " + out + " --df 1", "--df: got 1; must be a number > 2 degrees of freedom"},
      {"report " + out + " --lambda -1", "--lambda: got -1; must be a number >= 0 s^3"},
      {"report " + out + " --residual-window 0",
       "--residual-window: got 0; must be a number > 0 s"},
      {"report " + out + " --flow-time -0.1", "--flow-time: got -0.1; must be a number >= 0 s"},
      {"report " + out + " --flow-pool -1", "--flow-pool: got -1; must be a number >= 0 s"},
      {"ensemble " + good + " --out " + out + " --seeds 0",
       "--seeds: got 0; must be a whole number"},
      {"ensemble " + good + " --out " + out + " --seeds 2 --jobs 0",
       "--jobs: got 0; must be a whole number from 1 to 1024 (cases at once)"},
      {"ensemble " + good + " --out " + out + " --seeds 2 --checkpoint-every 0",
       "--checkpoint-every: got 0"},
      {"calibrate " + good + " --param contact.restitution --values 0.3 --target a=1 --out " + out +
           " --seeds 1001",
       "--seeds: got 1001; must be a whole number from 1 to 1000 (seeds)"},
  };
  for (const auto& [arguments, named] : cases) {
    const Outcome r = talus(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << arguments << "\n" << r.output;
    EXPECT_LT(r.output.size(), 200u) << r.output;  // no library limits with 300 digits
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }
}

TEST(BadFlags, CalibrationGridAndTargetsAreCheckedBeforeAnythingRuns) {
  const fs::path work = work_folder();
  std::ofstream(work / "good.toml") << "[sample]\nlength = 0.1\n";
  const std::string good = (work / "good.toml").string(), out = (work / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--param contact.restitution=0.3,0.5 --target curves.F_totl.peak=1",
       "curves.F_totl.peak: no run writes that metric into summary.json (did you mean "
       "'curves.F_total.peak'?)"},
      {"--param contact.restitution=0.3 --target curves.F1.peak=1 --target curves.F1.peak=2",
       "that metric has a target already"},
      {"--param contact.restitution=0.3 --target curves.F1.peak=high",
       "--target curves.F1.peak=high: VALUE is not a number"},
      {"--param contact.restitutio=0.3 --target curves.F1.peak=1",
       "unknown key (did you mean 'contact.restitution'?)"},
      {"--param contact.restitution --target curves.F1.peak=1", "expected KEY=V1,V2,..."},
      {"--param contact.restitution=0.3", "no target"},
      {"--param contact.restitution=0.3 --targets " + (work / "none.json").string(), "none.json"},
  };
  for (const auto& [arguments, named] : cases) {
    const Outcome r = talus("calibrate " + good + " --out " + out + " " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }
}

// input quoted back is cut at about 80 characters: a 100,000-character value gives a line.
TEST(BadFlags, LongInputIsQuotedCutInEveryMessage) {
  const fs::path work = work_folder();
  std::ofstream(work / "good.toml") << "[sample]\nlength = 0.1\n";
  const std::string good = (work / "good.toml").string(), out = (work / "out").string();
  const std::string huge(100000, 'x'), digits(100000, '7');
  const std::vector<std::string> cases = {
      "run " + good + " --out " + out + " --set grain.shape=" + huge,
      "run " + good + " --out " + out + " --set " + huge + "=1",
      "run " + good + " --out " + out + " --set " + huge,
      "run " + good + " --out " + out + " --threads " + digits,
      "calibrate " + good + " --out " + out + " --param contact.restitution=0.3 --target " + huge +
          "=1",
      "calibrate " + good + " --out " + out + " --param " + huge + "=0.3 --target curves.F1.peak=1",
  };
  for (const std::string& arguments : cases) {
    const Outcome r = talus(arguments);
    EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 300);
    EXPECT_LT(r.output.size(), 400u) << r.output.substr(0, 300);
    EXPECT_NE(r.output.find("…"), std::string::npos) << r.output.substr(0, 300);
    EXPECT_FALSE(fs::exists(out));
  }
}

// a folder, a device or a pipe where a file is read is refused naming the path and what it is
// (a folder read as a scenario once ran the default test; a pipe would block).
TEST(BadInputFile, AFolderADeviceOrAPipeIsRefusedNamingWhatItIs) {
  const fs::path work = work_folder();
  fs::create_directories(work / "folder");
  const fs::path pipe = work / "pipe";
  fs::remove(pipe);
  ASSERT_EQ(mkfifo(pipe.c_str(), 0644), 0);
  const std::string out = (work / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run " + (work / "folder").string() + " --out " + out, "is a folder, not a scenario file"},
      {"run /dev/null --out " + out, "/dev/null: is a device, not a scenario file"},
      {"run " + pipe.string() + " --out " + out, "is a pipe, not a scenario file"},
      {"sweep " + (work / "folder").string() + " --out " + out, "is a folder, not a sweep file"},
      {"calibrate " + pipe.string() + " --out " + out +
           " --param grain.friction_deg=20 --target "
           "curves.F1.peak=1",
       "is a pipe, not a scenario file"},
  };
  for (const auto& [arguments, named] : cases) {
    const Outcome r = talus(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << arguments;
  }
  // a packing named by a key: the csv reader refuses the folder.
  std::ofstream(work / "packed.toml")
      << "[sample]\nlength = 0.1\npacking = \"" << (work / "folder").string() << "\"\n";
  const Outcome r = talus("run " + (work / "packed.toml").string() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is a folder, not a csv file"), std::string::npos) << r.output;
}

TEST(BadOutputFolder, ForeignFolderIsRefusedEvenWithForce) {
  const fs::path work = work_folder();
  const fs::path out = work / "foreign";
  fs::create_directories(out);
  std::ofstream(out / "thesis.tex") << "mine";
  std::ofstream(work / "good.toml") << "[sample]\nlength = 0.1\n";
  const Outcome r =
      talus("run " + (work / "good.toml").string() + " --out " + out.string() + " --force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "thesis.tex"));
}

TEST(BadOutputFolder, UnwritableFolderIsRefused) {
  const fs::path work = work_folder();
  std::ofstream(work / "good.toml") << "[sample]\nlength = 0.1\n";
  const Outcome r = talus("run " + (work / "good.toml").string() + " --out /proc/talus-out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/proc/talus-out"), std::string::npos) << r.output;
}

TEST(BadOutputFolder, MissingScenarioFileIsNamed) {
  const fs::path work = work_folder();
  const Outcome r =
      talus("run " + (work / "absent.toml").string() + " --out " + (work / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("absent.toml"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(DivergenceGuard, StopsWithExitCode3NamingTheBodyAndASafeStep) {
  const fs::path work = work_folder();
  // grains a million times softer: overlaps grow far beyond a fifth of a radius while settling.
  fs::create_directories(work);
  std::ofstream(work / "soft.toml")
      << "[sample]\nlength = 0.1\nheight = 0.04\n[grain]\nyoung_modulus = 100\n"
         "[walls]\nyoung_modulus = 1e9\n";
  const fs::path out = work / "soft-out";
  fs::remove_all(out);
  const Outcome r = talus("run " + (work / "soft.toml").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("diverged at"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("body "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run.dt_factor="), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "wall_forces.csv"));  // nothing under a final name
  EXPECT_TRUE(fs::exists(out / "checkpoint-diverged.bin"));
  fs::remove_all(out);
}

}  // namespace
