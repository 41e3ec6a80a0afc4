#include "orfield/pipeline/tools/slurm_jobs.hpp"

#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "orfield/io/atomic_file.hpp"

extern char** environ;  // NOLINT: POSIX, for posix_spawnp

namespace orfield::pipeline {
namespace {

namespace fs = std::filesystem;

bool onlyChars(const std::string& text, const std::string& allowed) {
  for (char c : text) {
    const bool alnum = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    if (!alnum && allowed.find(c) == std::string::npos) return false;
  }
  return true;
}

bool digitsOnly(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// Every index of a task list ("1", "0,2", "3-5") below `shards`.
core::Status checkTasks(const std::string& tasks, int shards) {
  auto bad = [&](const std::string& why) {
    return core::invalidArgument("--tasks '" + tasks + "': " + why);
  };
  std::stringstream list(tasks);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto dash = item.find('-');
    const std::string first = item.substr(0, dash);
    const std::string last = dash == std::string::npos ? first : item.substr(dash + 1);
    if (!digitsOnly(first) || !digitsOnly(last))
      return bad("expected indices like 1 or 0,2 or 3-5");
    if (first.size() > 9 || last.size() > 9) return bad("index " + item + " is too large");
    if (std::stol(first) > std::stol(last)) return bad("range " + item + " runs backwards");
    if (std::stol(last) >= shards) {
      return bad("task " + last + " is not below --shards " + std::to_string(shards));
    }
  }
  return core::Status::ok();
}

std::string jobName(const SlurmJobSpec& spec, const std::string& what) {
  std::string stem = spec.config.stem().string();
  for (char& c : stem) {
    if (!onlyChars(std::string(1, c), "_.-")) c = '_';
  }
  return "orfield-" + what + "-" + stem;
}

void commonDirectives(std::ostream& os, const SlurmJobSpec& spec) {
  if (!spec.partition.empty()) os << "#SBATCH --partition=" << spec.partition << "\n";
  if (!spec.time_limit.empty()) os << "#SBATCH --time=" << spec.time_limit << "\n";
}

// The words after `orfield` that run one shard: training data is `dataset build`.
std::string taskCommand(const std::string& command) {
  return command == "dataset" ? "dataset build" : command;
}

std::string arrayScript(const SlurmJobSpec& spec, const fs::path& orfield, const fs::path& config,
                        const fs::path& out) {
  std::ostringstream os;
  const std::string n = std::to_string(spec.shards);
  os << "#!/usr/bin/env bash\n"
     << "# Written by `orfield slurm`: task I runs shard I/" << n << " of `orfield " << spec.command
     << "` into " << (out / "shard_I").string() << ".\n"
     << "# A task resubmitted alone (sbatch --array=I this file) resumes its folder.\n"
     << "#SBATCH --job-name=" << jobName(spec, spec.command) << "\n"
     << "#SBATCH --array=0-" << spec.shards - 1 << "\n"
     << "#SBATCH --output=" << (out / "slurm" / "shard_%a.log").string() << "\n"
     << "#SBATCH --requeue\n";
  commonDirectives(os, spec);
  os << "set -euo pipefail\n"
     << "shard=${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\n"
     << "exec " << shellQuote(orfield.string()) << " " << taskCommand(spec.command) << " "
     << shellQuote(config.string()) << " --shard \"${shard}/" << n << "\" --out "
     << shellQuote((out / "shard_").string()) << "\"${shard}\""
     << (spec.command == "dataset" ? "" : " --no-progress") << " --log-level warn";
  for (const auto& arg : spec.extra_args) os << " " << shellQuote(arg);
  os << "\n";
  return os.str();
}

std::string mergeScript(const SlurmJobSpec& spec, const fs::path& orfield, const fs::path& out) {
  std::ostringstream os;
  os << "#!/usr/bin/env bash\n"
     << "# Written by `orfield slurm`: joins the " << spec.shards
     << " shard folders once every array task has succeeded (afterok).\n"
     << "#SBATCH --job-name=" << jobName(spec, "merge") << "\n"
     << "#SBATCH --output=" << (out / "slurm" / "merge_%j.log").string() << "\n"
     << "#SBATCH --kill-on-invalid-dep=yes\n";
  commonDirectives(os, spec);
  os << "set -euo pipefail\n"
     << "exec " << shellQuote(orfield.string()) << " "
     << (spec.command == "dataset" ? "dataset merge" : "merge");
  for (int i = 0; i < spec.shards; ++i) {
    os << " " << shellQuote((out / ("shard_" + std::to_string(i))).string());
  }
  os << " --out " << shellQuote((out / "merged").string()) << "\n";
  return os.str();
}

struct ProcessResult {
  int exit_code = 0;
  std::string out;
  std::string err;
};

// Reads both pipes to their end (poll, so that neither can fill up and block the child).
void drainPipes(int out_fd, int err_fd, ProcessResult& result) {
  std::array<pollfd, 2> fds{{{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}}};
  std::array<std::string*, 2> sinks{&result.out, &result.err};
  int open = 2;
  char buffer[4096];
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof(buffer));
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
}

// Runs `argv` (looked up on PATH) and collects its exit code, stdout and stderr.
core::Expected<ProcessResult> runProcess(const std::vector<std::string>& argv) {
  int out_pipe[2];
  int err_pipe[2];
  if (::pipe(out_pipe) != 0) return core::ioError(std::string("pipe: ") + std::strerror(errno));
  if (::pipe(err_pipe) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    return core::ioError(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    if (rc == ENOENT) {
      return core::notFound(argv[0] +
                            ": not found on PATH (is this a Slurm login node? install "
                            "slurm-client or put sbatch on PATH)");
    }
    return core::ioError(argv[0] + ": cannot start: " + std::strerror(rc));
  }
  ProcessResult result;
  drainPipes(out_pipe[0], err_pipe[0], result);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

// `sbatch --parsable [options] FILE`: the job id ("<id>" or "<id>;<cluster>").
core::Expected<std::string> sbatch(const SlurmJobSpec& spec, std::vector<std::string> options,
                                   const fs::path& file) {
  std::vector<std::string> argv{spec.sbatch, "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(file.string());
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + a;
  auto run = runProcess(argv);
  if (!run) return run.status();
  if (run->exit_code != 0) {
    return core::failedPrecondition("`" + line + "` failed (exit " +
                                    std::to_string(run->exit_code) + "): " + trimmed(run->err));
  }
  const std::string out = trimmed(run->out);
  const std::string id = out.substr(0, out.find(';'));
  if (!digitsOnly(id)) {
    return core::parseError("`" + line + "` answered '" + out + "', not a job id" +
                            (run->err.empty() ? "" : " (stderr: " + trimmed(run->err) + ")"));
  }
  return id;
}

}  // namespace

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

core::Status SlurmJobSpec::validate() const {
  if (command != "ablate" && command != "drive" && command != "dataset") {
    return core::invalidArgument("--command '" + command +
                                 "': expected ablate, drive or dataset (dataset build)");
  }
  if (shards < 1) {
    return core::invalidArgument("--shards " + std::to_string(shards) + ": must be >= 1");
  }
  if (orfield.empty()) return core::invalidArgument("the orfield binary's path is empty");
  if (config.empty()) return core::invalidArgument("CONFIG is empty");
  if (out_dir.empty()) return core::invalidArgument("--out is empty");
  if (!onlyChars(partition, "_.,-")) {
    return core::invalidArgument("--partition '" + partition +
                                 "': letters, digits and _ . , - only");
  }
  if (!time_limit.empty() && (!digitsOnly(time_limit.substr(0, 1)) ||
                              time_limit.find_first_not_of("0123456789:-") != std::string::npos)) {
    return core::invalidArgument("--time '" + time_limit +
                                 "': expected Slurm's format, e.g. 90, 02:00:00 or 1-00:00:00");
  }
  if (!tasks.empty()) ORFIELD_RETURN_IF_ERROR(checkTasks(tasks, shards));
  return core::Status::ok();
}

core::Expected<SlurmBatchFiles> slurmBatchFiles(const SlurmJobSpec& spec) {
  ORFIELD_RETURN_IF_ERROR(spec.validate());
  const fs::path orfield = fs::absolute(spec.orfield).lexically_normal();
  const fs::path config = fs::absolute(spec.config).lexically_normal();
  const fs::path out = fs::absolute(spec.out_dir).lexically_normal();
  return SlurmBatchFiles{arrayScript(spec, orfield, config, out), mergeScript(spec, orfield, out)};
}

core::Expected<SlurmSubmission> submitSlurmJobs(const SlurmJobSpec& spec) {
  auto files = slurmBatchFiles(spec);
  if (!files) return files.status();
  const fs::path dir = fs::absolute(spec.out_dir).lexically_normal() / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return core::ioError(dir.string() + ": cannot create: " + ec.message());
  SlurmSubmission sub{dir / "array.sbatch", dir / "merge.sbatch", {}, {}};
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(sub.array_file, files->array_script));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(sub.merge_file, files->merge_script));
  std::vector<std::string> array_options;
  if (!spec.tasks.empty()) array_options.push_back("--array=" + spec.tasks);
  auto array_id = sbatch(spec, array_options, sub.array_file);
  if (!array_id) return array_id.status();
  sub.array_job_id = array_id.value();
  auto merge_id = sbatch(spec, {"--dependency=afterok:" + sub.array_job_id}, sub.merge_file);
  if (!merge_id) {
    return core::Status(merge_id.status().code(),
                        "the array was submitted as job " + sub.array_job_id +
                            " but its merge was not: " + merge_id.status().message());
  }
  sub.merge_job_id = merge_id.value();
  return sub;
}

}  // namespace orfield::pipeline
