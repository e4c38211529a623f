// What a Slurm task of a sweep asks for: estimated from particles or cells x steps, or given;
// and the job array script that carries it.
#include <gtest/gtest.h>

#include "resource_estimate.hpp"
#include "slurm_script.hpp"

using namespace runout::sweep;

namespace {

Member member(std::size_t index, const std::string& case_id, const std::string& model) {
  Member m;
  m.index = index;
  m.case_id = case_id;
  m.model = model;
  m.rheology = "coulomb";
  m.id = case_id + "__" + m.pair();
  return m;
}

TEST(SlurmRequest, LargestEstimateOrOverridesAndArrayRanges) {
  EXPECT_EQ(array_ranges({0, 1, 2, 3, 5, 7, 8}), "0-3,5,7-8");
  EXPECT_EQ(array_ranges({4}), "4");
  std::vector<ManifestEntry> entries(2);
  entries[0].resources = {1, 300, 120, 10};
  entries[1].resources = {2, 256, 3720, 1000};
  const SlurmRequest estimated = slurm_request(entries, 0, "", "", 0);
  EXPECT_EQ(estimated.cpus, 2);
  EXPECT_EQ(estimated.memory, "300M");
  EXPECT_EQ(estimated.time, "01:02:00");
  const SlurmRequest given = slurm_request(entries, 4, "2G", "90", 8);
  EXPECT_EQ(given.cpus, 4);
  EXPECT_EQ(given.memory, "2G");
  EXPECT_EQ(given.time, "90");
  entries[0].member = member(0, "c", "sh");
  entries[1].member = member(1, "c", "sph");
  const std::string script =
      slurm_script(entries, {1}, given, "/s", "/bin/runout", "runout sweep c.toml");
  EXPECT_NE(script.find("#SBATCH --array=1%8\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=4\n#SBATCH --mem=2G\n#SBATCH --time=90\n"),
            std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=/s/logs/slurm-%A_%a.out\n"), std::string::npos);
  EXPECT_NE(script.find("members=(\n  'c__sh-coulomb'\n  'c__sph-coulomb'\n)"), std::string::npos)
      << script;
  EXPECT_EQ(slurm_time(2 * 86400 + 3661), "2-01:01:01");
}

TEST(ResourceEstimate, FromParticlesOrCellsTimesSteps) {
  CaseFacts facts;
  facts.sph_particles = 4150;
  facts.sph_steps = 8000;
  facts.sh_cells = 400;
  facts.sh_steps = 7000;
  const TaskResources sph = estimate_member_resources(facts, "sph");
  EXPECT_EQ(sph.cpus, 2);
  EXPECT_NEAR(sph.estimated_run_s, 4150.0 * 8000 / 1.1e5 / 1.27, 1e-9);
  EXPECT_EQ(sph.time_s, 780);  // 3 x 237.7 s + 60 s, rounded up to whole minutes
  EXPECT_EQ(sph.memory_mb, 256);
  facts.sph_particles = 1000000;
  EXPECT_EQ(estimate_member_resources(facts, "sph").cpus, 4);
  EXPECT_EQ(estimate_member_resources(facts, "sph").memory_mb,
            19032);  // 2 x (16 + 9.5e-3 x 1e6) MB
  const TaskResources sh = estimate_member_resources(facts, "sh");
  EXPECT_EQ(sh.cpus, 1);
  EXPECT_EQ(sh.time_s, 120);
  EXPECT_THROW(check_slurm_time("--time-per-task", "1h"), std::invalid_argument);
  EXPECT_NO_THROW(check_slurm_time("--time-per-task", "1-12:00:00"));
  EXPECT_THROW(check_slurm_memory("--mem-per-task", "2GB"), std::invalid_argument);
  EXPECT_NO_THROW(check_slurm_memory("--mem-per-task", "512M"));
}

}  // namespace
