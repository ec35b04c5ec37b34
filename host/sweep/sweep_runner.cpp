#include "sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vn/error.hpp>

#include "train/stop_request.hpp"

extern char** environ;

namespace vn::host {
namespace fs = std::filesystem;
namespace {

// How a run's process stands to the sweep's: in its process group (a local sweep, where
// Ctrl-C at the terminal reaches every run), or in one of its own (an MPI rank's, whose
// runs mpirun's teardown must not kill before they have written their checkpoints).
enum class Group { the_sweeps, its_own };

pid_t spawn(const SweepRun& run, int threads, Group group = Group::the_sweeps) {
  std::vector<std::string> args{vnhost_program(boost::dll::program_location().string()), "run", run.config.string()};
  for (const auto& s : run.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  args.insert(args.end(), {"--out", run.folder.string(), "--resume"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The child's environment: ours, with its share of the cores as OMP_NUM_THREADS, which the
  // agents' network threads take when agent.params.threads is 0 (Eigen's own threading is off).
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    if (!std::string_view(*e).starts_with("OMP_NUM_THREADS=")) env_strings.emplace_back(*e);
  }
  env_strings.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  fs::create_directories(run.folder.parent_path());
  const std::string log = run.folder.string() + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  if (group == Group::its_own) {
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
  }
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw Error("cannot start " + args[0] + " for run " + run.folder.string());
  return pid;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

}  // namespace

std::string vnhost_program(std::string running) {
  // Linux names a program whose file was replaced while it ran "PATH (deleted)": a rebuild
  // during a sweep. The runs still to start take the program now at PATH.
  constexpr std::string_view deleted = " (deleted)";
  if (running.ends_with(deleted)) running.erase(running.size() - deleted.size());
  return running;
}

int run_child(const SweepRun& run, int threads) {
  // mpirun, stopped, sends its ranks SIGTERM and soon SIGKILL, which would kill a run in the
  // rank's process group before its checkpoint is written. The run is in a group of its
  // own, and gets the signal from here: it stops after its step with its checkpoint, as a
  // local sweep's runs do, even when this rank is killed meanwhile.
  const pid_t pid = spawn(run, threads, Group::its_own);
  int status = 0;
  bool passed_on = false;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("lost run " + run.folder.string() + ": " + std::strerror(errno));
    if (const int signal = stop_signal(); signal != 0 && !passed_on) {
      ::kill(pid, signal);
      passed_on = true;
    }
  }
  return exit_code(status);
}

SweepProgress::SweepProgress(std::size_t runs) : runs_(runs), start_(std::chrono::steady_clock::now()) {}

bool SweepProgress::ended(int exit_code, int stop_signal) {
  const bool stopped_as_asked = stop_signal != 0 && exit_code == 128 + stop_signal;
  if (stopped_as_asked) {
    ++stopped_;
  } else {
    ++ended_;
    if (exit_code != 0) ++failed_;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string eta = ended_ > 0 && ended_ < runs_ && stop_signal == 0
                              ? fmt::format(", ETA {:.0f} s", seconds / ended_ * (runs_ - ended_))
                              : "";
  fmt::print("sweep: {}/{} runs done{}{}{}\n", ended_, runs_, failed_ == 0 ? "" : fmt::format(" ({} failed)", failed_),
             stopped_ == 0
                 ? ""
                 : fmt::format(", {} stopped at {}", stopped_, stopped_ == 1 ? "its checkpoint" : "their checkpoints"),
             eta);
  std::fflush(stdout);
  return !stopped_as_asked && exit_code != 0;
}

std::vector<const SweepRun*> run_locally(const std::vector<const SweepRun*>& todo, int jobs, int threads) {
  // Ctrl-C reaches the runs from the terminal; a SIGTERM to the sweep alone is passed on.
  // Each run then stops after its episode with its checkpoint, and no new run starts.
  watch_for_stop_signals(true);
  std::vector<const SweepRun*> failed;
  std::map<pid_t, const SweepRun*> running;
  std::size_t next = 0;
  bool passed_on = false;
  SweepProgress progress(todo.size());
  while ((next < todo.size() && stop_signal() == 0) || !running.empty()) {
    while (next < todo.size() && stop_signal() == 0 && static_cast<int>(running.size()) < jobs) {
      running[spawn(*todo[next], threads)] = todo[next];
      ++next;
    }
    if (const int signal = stop_signal(); signal != 0 && !passed_on) {
      for (const auto& [pid, run] : running) ::kill(pid, signal);
      passed_on = true;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, 0);
    if (done < 0 && errno != EINTR) break;
    auto it = running.find(done);
    if (it == running.end()) continue;
    if (progress.ended(exit_code(status), stop_signal())) failed.push_back(it->second);
    running.erase(it);
  }
  return failed;
}

}  // namespace vn::host
