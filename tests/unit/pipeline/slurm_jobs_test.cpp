#include "orfield/pipeline/tools/slurm_jobs.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const auto dir =
      fs::path(::testing::TempDir()) / ("orfield_slurm_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SlurmJobSpec spec(const fs::path& dir) {
  SlurmJobSpec s;
  s.orfield = "/opt/orfield/bin/orfield";
  s.config = "/data/configs/paper.yaml";
  s.out_dir = dir / "out";
  s.shards = 3;
  return s;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fake sbatch: logs its arguments to calls.txt, then runs `body`.
fs::path fakeSbatch(const fs::path& dir, const std::string& body) {
  const auto file = dir / "sbatch";
  std::ofstream(file) << "#!/bin/sh\necho \"$@\" >> '" << (dir / "calls.txt").string() << "'\n"
                      << body << "\n";
  ::chmod(file.c_str(), 0755);
  return file;
}

TEST(SlurmJobs, ArrayTaskRunsItsShardOfNIntoItsOwnFolder) {
  const auto dir = tempDir("array");
  auto s = spec(dir);
  s.partition = "cpu";
  s.time_limit = "02:00:00";
  s.extra_args = {"--frames", "0:400:5"};
  auto files = slurmBatchFiles(s);
  ASSERT_TRUE(files.hasValue()) << files.status().message();
  const std::string& a = files->array_script;
  EXPECT_NE(a.find("#SBATCH --array=0-2\n"), std::string::npos) << a;
  EXPECT_NE(a.find("#SBATCH --partition=cpu\n"), std::string::npos) << a;
  EXPECT_NE(a.find("#SBATCH --time=02:00:00\n"), std::string::npos) << a;
  EXPECT_NE(a.find("#SBATCH --output=" + (dir / "out/slurm/shard_%a.log").string()),
            std::string::npos)
      << a;
  // N is a number in the script: a task resubmitted alone still runs shard I of 3.
  EXPECT_NE(a.find("exec '/opt/orfield/bin/orfield' ablate '/data/configs/paper.yaml' --shard "
                   "\"${shard}/3\" --out '" +
                   (dir / "out/shard_").string() +
                   "'\"${shard}\" --no-progress --log-level warn '--frames' '0:400:5'\n"),
            std::string::npos)
      << a;
  EXPECT_EQ(a.find("SLURM_ARRAY_TASK_COUNT"), std::string::npos) << a;
}

TEST(SlurmJobs, DatasetShardsRunDatasetBuildAndMergeWithDatasetMerge) {
  const auto dir = tempDir("dataset");
  auto s = spec(dir);
  s.command = "dataset";
  auto files = slurmBatchFiles(s);
  ASSERT_TRUE(files.hasValue()) << files.status().message();
  EXPECT_NE(
      files->array_script.find("exec '/opt/orfield/bin/orfield' dataset build "
                               "'/data/configs/paper.yaml' --shard \"${shard}/3\" --out '" +
                               (dir / "out/shard_").string() + "'\"${shard}\" --log-level warn\n"),
      std::string::npos)
      << files->array_script;
  EXPECT_NE(files->merge_script.find("exec '/opt/orfield/bin/orfield' dataset merge '" +
                                     (dir / "out/shard_0").string() + "'"),
            std::string::npos)
      << files->merge_script;
}

TEST(SlurmJobs, MergeJoinsEveryShardFolderIntoMerged) {
  const auto dir = tempDir("merge");
  auto s = spec(dir);
  s.command = "drive";
  auto files = slurmBatchFiles(s);
  ASSERT_TRUE(files.hasValue()) << files.status().message();
  const auto out = (dir / "out").string();
  EXPECT_NE(files->merge_script.find("exec '/opt/orfield/bin/orfield' merge '" + out +
                                     "/shard_0' '" + out + "/shard_1' '" + out +
                                     "/shard_2' --out '" + out + "/merged'\n"),
            std::string::npos)
      << files->merge_script;
  EXPECT_NE(files->merge_script.find("#SBATCH --kill-on-invalid-dep=yes"), std::string::npos);
  EXPECT_NE(files->array_script.find("' drive '"), std::string::npos) << files->array_script;
}

TEST(SlurmJobs, QuotesPathsForTheShell) {
  EXPECT_EQ(shellQuote("a b"), "'a b'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
}

TEST(SlurmJobs, RefusesBadSpecsNamingTheOption) {
  const auto dir = tempDir("bad");
  auto expectError = [&](SlurmJobSpec s, const std::string& needle) {
    auto status = s.validate();
    EXPECT_FALSE(status.isOk()) << needle;
    EXPECT_NE(status.message().find(needle), std::string::npos) << status.message();
    EXPECT_FALSE(slurmBatchFiles(s).hasValue());
  };
  auto s = spec(dir);
  s.shards = 0;
  expectError(s, "--shards 0: must be >= 1");
  s = spec(dir);
  s.command = "simulate";
  expectError(s, "--command 'simulate': expected ablate, drive or dataset");
  s = spec(dir);
  s.partition = "cpu\n#SBATCH --mem=1T";
  expectError(s, "--partition");
  s = spec(dir);
  s.time_limit = "two hours";
  expectError(s, "--time 'two hours'");
  s = spec(dir);
  s.tasks = "1,3";
  expectError(s, "task 3 is not below --shards 3");
  s.tasks = "x";
  expectError(s, "--tasks 'x'");
  s.tasks = "99999999999999999999";
  expectError(s, "is too large");
  s = spec(dir);
  s.tasks = "0,1-2";
  s.time_limit = "1-00:00:00";
  EXPECT_TRUE(s.validate().isOk()) << s.validate().message();
}

TEST(SlurmJobs, SubmitsTheArrayThenTheMergeAfterIt) {
  const auto dir = tempDir("submit");
  auto s = spec(dir);
  s.tasks = "1";
  // The first call (the array) answers 41;cluster, the second (the merge) 42.
  s.sbatch =
      fakeSbatch(dir, "if [ -f '" + (dir / "once").string() + "' ]; then echo 42; else touch '" +
                          (dir / "once").string() + "'; echo '41;cluster'; fi")
          .string();
  auto sub = submitSlurmJobs(s);
  ASSERT_TRUE(sub.hasValue()) << sub.status().message();
  EXPECT_EQ(sub->array_job_id, "41");
  EXPECT_EQ(sub->merge_job_id, "42");
  EXPECT_EQ(readFile(sub->array_file), slurmBatchFiles(s)->array_script);
  EXPECT_EQ(readFile(dir / "calls.txt"), "--parsable --array=1 " + sub->array_file.string() +
                                             "\n--parsable --dependency=afterok:41 " +
                                             sub->merge_file.string() + "\n");
}

TEST(SlurmJobs, ReportsSbatchMissingFailingOrAnsweringNoId) {
  const auto dir = tempDir("errors");
  auto s = spec(dir);
  s.sbatch = (dir / "no_such_sbatch").string();
  auto missing = submitSlurmJobs(s);
  ASSERT_FALSE(missing.hasValue());
  EXPECT_NE(missing.status().message().find("no_such_sbatch: not found on PATH"), std::string::npos)
      << missing.status().message();

  s.sbatch = fakeSbatch(dir, "echo 'sbatch: error: invalid partition specified: gpu' >&2; exit 1")
                 .string();
  auto failed = submitSlurmJobs(s);
  ASSERT_FALSE(failed.hasValue());
  EXPECT_NE(failed.status().message().find("failed (exit 1): sbatch: error: invalid partition "
                                           "specified: gpu"),
            std::string::npos)
      << failed.status().message();

  s.sbatch = fakeSbatch(dir, "echo 'Submitted batch job'").string();
  auto garbled = submitSlurmJobs(s);
  ASSERT_FALSE(garbled.hasValue());
  EXPECT_NE(garbled.status().message().find("answered 'Submitted batch job', not a job id"),
            std::string::npos)
      << garbled.status().message();

  // The array is queued but the merge is refused: the message names the queued array.
  s.sbatch = fakeSbatch(dir,
                        "case \"$*\" in *afterok*) echo 'bad dependency' >&2; exit 1;; "
                        "*) echo 7;; esac")
                 .string();
  auto half = submitSlurmJobs(s);
  ASSERT_FALSE(half.hasValue());
  EXPECT_NE(half.status().message().find("the array was submitted as job 7 but its merge was not"),
            std::string::npos)
      << half.status().message();
  EXPECT_NE(half.status().message().find("bad dependency"), std::string::npos);
}

}  // namespace
}  // namespace orfield::pipeline
