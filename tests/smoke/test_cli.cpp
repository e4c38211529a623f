// Smoke tests of the runout executable: every case file validates, quick runs of both models
// write what the case asks for (and only that), and bad input exits 2 without touching results.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string runout = std::string(RUNOUT_BINARY_DIR) + "/runout";
const fs::path source = RUNOUT_SOURCE_DIR;

struct Result {
  int status;
  std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
  const std::string command = runout + " " + arguments + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, output};
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path fresh_directory(const std::string& name) {
  const fs::path directory = fs::temp_directory_path() / ("runout_smoke_" + name);
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

const std::string tutorial =
    (source / "cases/tutorials/t02_dam_break_ritter/t02_dam_break_ritter.toml").string();

TEST(Smoke, EveryCaseFileValidates) {
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(source / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    const Result result = run("check " + entry.path().string());
    EXPECT_EQ(result.status, 0) << entry.path() << "\n" << result.output;
    ++checked;
  }
  EXPECT_GE(checked, 21);  // Groups A (4), B (4), C (6), D (6) and the tutorials
}

TEST(Smoke, BadInputExitsTwoNamingFileLineAndKey) {
  const fs::path directory = fresh_directory("bad_input");
  std::string text = read_file(tutorial);
  text.replace(text.find("[run]"), 5, "[run]\nend_time = 1.0");
  const fs::path bad = directory / "bad.toml";
  std::ofstream(bad) << text;
  const Result result = run("check " + bad.string());
  EXPECT_EQ(result.status, 2) << result.output;
  // The tutorial's [run] table opens on line 28, so the inserted misspelt key sits on line 29.
  EXPECT_NE(result.output.find(bad.string() + ":29: unknown key 'run.end_time'"), std::string::npos)
      << result.output;

  const Result wrong_type = run("check " + tutorial + " --set column.width_m=wide");
  EXPECT_EQ(wrong_type.status, 2) << wrong_type.output;
  EXPECT_NE(wrong_type.output.find(
                "--set column.width_m=wide: key 'column.width_m': expected a number > 0 [m], "
                "found the string \"wide\""),
            std::string::npos)
      << wrong_type.output;

  const Result zero_cells = run("check " + tutorial + " --set savage_hutter.cells=0");
  EXPECT_EQ(zero_cells.status, 2) << zero_cells.output;
  EXPECT_NE(zero_cells.output.find("savage_hutter.cells"), std::string::npos) << zero_cells.output;
}

TEST(Smoke, QuickSavageHutterRunWritesResultsAndKeepsThemOnBadInput) {
  const fs::path out = fresh_directory("sh_run");
  const Result result =
      run("run " + tutorial + " --model sh --rheology coulomb --quiet --out " + out.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("Runout table"), std::string::npos) << result.output;
  const fs::path run_directory = out / "sh-coulomb";
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(run_directory / "time_series.csv"));
  EXPECT_TRUE(fs::exists(run_directory / "run.h5"));
  EXPECT_TRUE(fs::exists(run_directory / "run.xmf"));
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"model\": \"savage_hutter\""), std::string::npos) << summary;

  // A later run with bad input must not lose or overwrite what is there.
  const Result bad = run("run " + tutorial + " --model sh --quiet --out " + out.string() +
                         " --set column.width_m=-1");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_EQ(read_file(out / "summary.json"), summary);
  EXPECT_TRUE(fs::exists(run_directory / "run.xmf"));
}

TEST(Smoke, SceneWritesOnlyWhatItAsksFor) {
  const fs::path out = fresh_directory("no_fields");
  const Result result = run("run " + tutorial + " --model sh --rheology coulomb --quiet --out " +
                            out.string() + " --set run.write_fields=false");
  ASSERT_EQ(result.status, 0) << result.output;
  int snapshots = 0;
  for (const auto& entry : fs::directory_iterator(out / "sh-coulomb")) {
    if (entry.path().filename().string().rfind("snapshot_", 0) == 0) ++snapshots;
  }
  EXPECT_EQ(snapshots, 0);
  EXPECT_FALSE(fs::exists(out / "sh-coulomb" / "run.xmf"));
  EXPECT_TRUE(fs::exists(out / "sh-coulomb" / "time_series.csv"));
}

TEST(Smoke, QuickRunOfBothModelsOnTheDefaultCase) {
  const fs::path out = fresh_directory("sph_run");
  const std::string default_case = (source / "cases/column_collapse/group_a/a0.6.toml").string();
  // 4 mm spacing (about 260 particles) for 0.02 s: a few hundred steps.
  const Result result =
      run("run " + default_case + " --model both --rheology both --quiet --out " + out.string() +
          " --set sph.spacing_m=0.004 --set run.end_time_s=0.02 --set run.output_times_s=[0.01]");
  ASSERT_EQ(result.status, 0) << result.output;
  for (const std::string run_name : {"sph-coulomb", "sph-mu_i"}) {
    int snapshots = 0;
    for (const auto& entry : fs::directory_iterator(out / run_name)) {
      if (entry.path().filename().string().rfind("snapshot_", 0) == 0) ++snapshots;
    }
    EXPECT_GE(snapshots, 1) << run_name;  // the asked-for t = 0.01 s
    const std::string xmf = read_file(out / run_name / "run.xmf");
    EXPECT_NE(xmf.find("Polyvertex"), std::string::npos) << run_name;
    EXPECT_TRUE(fs::exists(out / run_name / "time_series.csv")) << run_name;
  }
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"model\": \"sph\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"resolution_unit\": \"particles\""), std::string::npos) << summary;
  // Both models ran: their deposits on one grid, and the cross-model difference in the table.
  const std::string deposits = read_file(out / "deposits.csv");
  EXPECT_EQ(deposits.rfind("s_m,savage_hutter_coulomb_thickness_m,savage_hutter_mu_i_thickness_m,"
                           "sph_coulomb_thickness_m,sph_mu_i_thickness_m\n",
                           0),
            0u)
      << deposits.substr(0, 200);
  EXPECT_NE(result.output.find("deposit difference sph vs savage_hutter (coulomb)"),
            std::string::npos);
}

TEST(Smoke, AxisymmetricCaseRunsInBothModels) {
  // Group B (issue #4): the same case file drives the radial depth-averaged model and the
  // (r, z) ISPH model; 4 mm spacing (about 80 particles) for 0.02 s.
  const fs::path out = fresh_directory("axisymmetric_run");
  const std::string group_b = (source / "cases/column_collapse/group_b/a0.6.toml").string();
  const Result result =
      run("run " + group_b + " --model both --rheology coulomb --quiet --out " + out.string() +
          " --set sph.spacing_m=0.004 --set run.end_time_s=0.02 --set run.output_times_s=[0.01]");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("axisymmetric ISPH"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("Lube"), std::string::npos) << result.output;  // the experiment row
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"model\": \"sph\""), std::string::npos) << summary;
  // Energies of the whole body [J], as the radial depth-averaged model reports them.
  const std::string series = read_file(out / "sph-coulomb" / "time_series.csv");
  EXPECT_FALSE(series.empty());
  // A numerics choice the axisymmetric ISPH form does not implement is refused at load time.
  const Result refused = run("check " + group_b + " --set sph.predictor.scheme=\"explicit\"");
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("sph.predictor.scheme"), std::string::npos) << refused.output;
}

TEST(Smoke, SphRunWritesTheStationVelocityProfile) {
  const fs::path out = fresh_directory("sph_profile");
  const std::string default_case = (source / "cases/column_collapse/group_a/a0.6.toml").string();
  // 4 mm spacing for 0.02 s, the station inside the column (0.04 m < d_i), where the gate's
  // release has set the material moving: a few hundred steps.
  const Result result =
      run("run " + default_case + " --model sph --rheology coulomb --quiet --out " + out.string() +
          " --set sph.spacing_m=0.004 --set run.end_time_s=0.02 --set run.write_fields=false"
          " --set sph.profiles.interval_s=0.01 --set sph.profiles.station_m=0.04");
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string profile = read_file(out / "sph-coulomb" / "velocity_profile.csv");
  EXPECT_EQ(profile.rfind("time_s,station_m,n_m,u_along_m_s,u_normal_m_s,speed_m_s\n", 0), 0u)
      << profile.substr(0, 200);
  EXPECT_NE(profile.find("\n0.01"), std::string::npos);  // a row of the t = 0.01 s sample
  const std::string interface = read_file(out / "sph-coulomb" / "flow_interface.csv");
  // t = 0, 0.01, 0.02 s: the header and three rows.
  EXPECT_EQ(std::count(interface.begin(), interface.end(), '\n'), 4) << interface;
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"profile_station_m\": 0.04"), std::string::npos) << summary;
}

// The OpenMP team of a default run follows the free cores (thread_budget.hpp) and the summary
// says so; --threads N fixes it and leaves no such counters; a negative count is refused.
TEST(Smoke, RunSizesItsThreadTeamUnlessTold) {
  const std::string default_case = (source / "cases/column_collapse/group_a/a0.6.toml").string();
  const std::string quick =
      " --model sph --rheology coulomb --quiet --set sph.spacing_m=0.004"
      " --set run.end_time_s=0.005 --set run.write_fields=false --out ";
  const fs::path adaptive = fresh_directory("threads_adaptive");
  const Result budget = run("run " + default_case + quick + adaptive.string());
  ASSERT_EQ(budget.status, 0) << budget.output;
  EXPECT_NE(read_file(adaptive / "summary.json").find("\"threads_most\""), std::string::npos);
  const fs::path fixed = fresh_directory("threads_fixed");
  const Result one = run("run " + default_case + quick + fixed.string() + " --threads 1");
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(read_file(fixed / "summary.json").find("\"threads_most\""), std::string::npos);
  const Result refused = run("run " + default_case + " --threads -1");
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("--threads"), std::string::npos) << refused.output;
}

TEST(Smoke, SpreadStudyRunsPerturbedMembersAndRefusesTheDepthAveragedModel) {
  const fs::path out = fresh_directory("spread");
  const std::string default_case = (source / "cases/column_collapse/group_a/a0.6.toml").string();
  const std::string coarse =
      " --set sph.spacing_m=0.004 --set run.end_time_s=0.02 --set run.write_fields=false";
  const Result result =
      run("study spread " + default_case +
          " --model sph --rheology coulomb --members 2 --quiet --out " + out.string() + coarse);
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string csv = read_file(out / "spread_sph_coulomb.csv");
  // Header and one line per member.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_NE(result.output.find("delta_d/d_i  mean"), std::string::npos) << result.output;
  // The perturbation seed is a checked key; the depth-averaged model has no spread to sample.
  EXPECT_EQ(run("study spread " + default_case + " --model sh --members 2" + coarse).status, 2);
  EXPECT_EQ(run("check " + default_case + " --set sph.run.perturbation_seed=-1").status, 2);
  // The study sets the members' seeds itself.
  EXPECT_EQ(run("study spread " + default_case +
                " --model sph --members 2 --set sph.run.perturbation_seed=3" + coarse)
                .status,
            2);
}

TEST(Smoke, BenchmarkIsItsOwnProgramAndRunoutForwardsToIt) {
  const std::string benchmark = std::string(RUNOUT_BINARY_DIR) + "/runout_benchmark";
  ASSERT_TRUE(fs::exists(benchmark));
  const Result forwarded = run("benchmark --help");
  EXPECT_EQ(forwarded.status, 0) << forwarded.output;
  EXPECT_NE(forwarded.output.find("runout_benchmark"), std::string::npos) << forwarded.output;
  // The default case folder is the source tree's, whatever the working directory.
  EXPECT_NE(forwarded.output.find((source / "cases/column_collapse").string()), std::string::npos)
      << forwarded.output;
  const Result bad = run("benchmark nonsense");
  EXPECT_EQ(bad.status, 2) << bad.output;
}

}  // namespace
