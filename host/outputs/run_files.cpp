#include "outputs/run_files.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vn/error.hpp>

namespace vn::host {
namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = ".vnrun";

// What a run writes into its folder; a video adds its own name (add_run_file).
const std::vector<std::string> kRunFiles = {
    "config.yaml", "episodes.csv",   "learn.csv",        "eval.csv",         "summary.json",
    "log.txt",     "checkpoint.bin", "trajectories.csv", "trajectories.png", "eval_during_training.csv",
    "events.out.tfevents.vnhost"};

std::vector<std::string> named_files(const fs::path& folder) {
  std::ifstream in(folder / kMarker);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    // Plain names only: a marker someone edited to name ../x deletes nothing outside.
    if (!line.empty() && line[0] != '#' && line.find('/') == std::string::npos && line != "." && line != "..") {
      names.push_back(line);
    }
  }
  return names;
}

}  // namespace

bool is_run_folder(const fs::path& folder) {
  std::error_code ec;
  return fs::is_regular_file(folder / kMarker, ec);
}

// A run folder an older vnhost wrote, before run folders carried their marker: its
// episodes.csv begins with the header only vnhost writes. Such a folder gets its marker
// now, so that the runs and sweeps of earlier versions can be resumed and replaced.
bool adopt_earlier_run_folder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_regular_file(folder / "config.yaml", ec) || !fs::is_regular_file(folder / "episodes.csv", ec)) {
    return false;
  }
  std::ifstream csv(folder / "episodes.csv");
  std::string header;
  if (!std::getline(csv, header) || !header.starts_with("episode,steps,return,discounted_return,")) return false;
  std::string marker =
      "# A vnhost run folder (written by an earlier vnhost, marked later). --overwrite deletes the files named here, "
      "and only those.\n";
  for (const auto& name : kRunFiles) marker += name + "\n";
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("video_episode_") && name.ends_with(".avi")) marker += name + "\n";
  }
  write_atomically(folder / kMarker, marker);
  return true;
}

void refuse_foreign_folder(const fs::path& folder) {
  std::error_code ec;
  if (is_run_folder(folder) || !fs::is_directory(folder, ec) || adopt_earlier_run_folder(folder)) return;
  for (const auto& name : kRunFiles) {
    if (fs::exists(fs::symlink_status(folder / name, ec))) {
      throw Error("folder " + folder.string() + " holds " + name + " but is not a vnhost run folder (it has no " +
                  kMarker + "): nothing in it was changed; name another folder with --out, or move its files away");
    }
  }
}

void make_run_folder(const fs::path& folder, bool overwrite) {
  refuse_foreign_folder(folder);
  std::error_code ec;
  if (is_run_folder(folder)) {
    if (!overwrite) {
      throw Error("run folder " + folder.string() +
                  " already holds a run: pass --overwrite to replace it, or --out DIR for a new folder");
    }
    for (const auto& name : named_files(folder)) {
      for (const fs::path file : {folder / name, folder / (name + ".tmp")}) {
        fs::remove(file, ec);
        if (ec && ec != std::errc::no_such_file_or_directory) {
          throw Error("cannot remove " + file.string() + " of the earlier run: " + ec.message());
        }
      }
    }
  }
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create run folder " + folder.string() + ": " + ec.message());
  std::string marker = "# A vnhost run folder. --overwrite deletes the files named here, and only those.\n";
  for (const auto& name : kRunFiles) marker += name + "\n";
  write_atomically(folder / kMarker, marker);
}

void add_run_file(const fs::path& folder, const std::string& name) {
  LineFile(folder / kMarker, true).write(name + "\n");
}

RunFolderLock::RunFolderLock(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create run folder " + folder.string() + ": " + ec.message());
  // Before anything is written: a link where a run file belongs is refused now, not after
  // training (every write refuses links as well, this only says it early).
  const fs::path file = folder / ".vnrun.lock";
  std::vector<std::string> names = kRunFiles;
  names.push_back(kMarker);
  for (auto& name : named_files(folder)) names.push_back(std::move(name));
  refuse_link(file);
  for (const auto& name : names) {
    refuse_link(folder / name);
    refuse_link(folder / (name + ".tmp"));
  }
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot open " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    std::string holder(pid, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    throw Error("run folder " + folder.string() + " is in use by another vnhost (pid " +
                (holder.empty() ? "unknown" : holder) + "); wait for it to end, or stop it");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::close(fd_);
    throw Error("cannot write " + file.string() + ": " + std::strerror(error));
  }
}

RunFolderLock::~RunFolderLock() { ::close(fd_); }

bool run_finished(const fs::path& folder) {
  std::error_code ec;
  const auto size = fs::file_size(folder / "summary.json", ec);
  return !ec && size > 0;
}

void write_config(const fs::path& file, const YAML::Node& resolved, const std::string& provenance) {
  YAML::Emitter out;
  out << resolved;
  write_atomically(file, std::string("# The resolved config of this run: every value, defaults included. "
                                     "vnhost run FILE repeats it.\n") +
                             provenance + out.c_str() + "\n");
}

namespace {
// The columns of episodes.csv before the reward terms'.
constexpr std::string_view kEpisodeColumns =
    "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed";
constexpr std::size_t kWorldSeedCell = 8;  // its place in a row
}  // namespace

EpisodeCsv::EpisodeCsv(const fs::path& file, const std::vector<std::string>& term_names, bool append)
    : file_(file, append) {
  if (!append) {
    std::string header(kEpisodeColumns);
    for (const auto& name : term_names) header += ",r_" + name;
    file_.write(header + "\n");
  }
}

void keep_first_rows(const fs::path& file, std::size_t rows) {
  std::ifstream in(file);
  std::string kept, line;
  for (std::size_t n = 0; n <= rows && std::getline(in, line); ++n) kept += line + "\n";
  in.close();
  write_atomically(file, kept);
}

void EpisodeCsv::on_episode(const EpisodeResult& e) {
  // {:.9g}: enough digits to tell rewards apart, short enough to read.
  std::string row = fmt::format("{},{},{:.9g},{:.9g},{},{},{:.6g},{:.6g},{}", e.episode, e.steps, e.total_return,
                                e.discounted_return, int(e.success), int(e.collided), e.epsilon, e.wall_time_s,
                                e.world_seed ? std::to_string(*e.world_seed) : "");
  for (double term : e.terms) row += fmt::format(",{:.9g}", term);
  file_.write(row + "\n");
}

LearnCsv::LearnCsv(const fs::path& file, const std::vector<std::string>& stat_names, bool append)
    : file_(file, append) {
  if (!append) {
    std::string header = "episode,step";
    for (const auto& name : stat_names) header += "," + name;
    file_.write(header + "\n");
  }
}

void LearnCsv::on_episode(const EpisodeResult& e) {
  std::string row = std::to_string(e.episode) + "," + std::to_string(e.total_steps);
  for (double stat : e.learn_stats) row += e.learn_calls > 0 ? fmt::format(",{:.9g}", stat) : ",";
  file_.write(row + "\n");
}

namespace {
constexpr const char* kEvalPointHeader =
    "step,episode,return_mean,return_std,success_rate,collision_rate,out_of_bounds_rate,world_seed";
// A file of a vnhost from before world_seed, which a resumed run goes on with.
constexpr const char* kEvalPointHeaderWithoutWorlds =
    "step,episode,return_mean,return_std,success_rate,collision_rate,out_of_bounds_rate";
}  // namespace

EvalDuringTrainingCsv::EvalDuringTrainingCsv(const fs::path& file, bool append) : file_(file, append) {
  if (!append) file_.write(std::string(kEvalPointHeader) + "\n");
}

void EvalDuringTrainingCsv::write(const EvalPoint& p) {
  file_.write(fmt::format("{},{},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{}\n", p.step, p.episode, p.return_mean,
                          p.return_std, p.success_rate, p.collision_rate, p.out_of_bounds_rate, p.world_seed));
}

std::vector<EvalPoint> read_evals_during_training(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || (line != kEvalPointHeader && line != kEvalPointHeaderWithoutWorlds)) {
    throw Error(file.string() + " is not an eval_during_training.csv written by vnhost run");
  }
  std::vector<EvalPoint> points;
  while (std::getline(in, line)) {
    EvalPoint p;
    char comma = 0;
    std::istringstream row(line);
    row >> p.step >> comma >> p.episode >> comma >> p.return_mean >> comma >> p.return_std >> comma >> p.success_rate >>
        comma >> p.collision_rate >> comma >> p.out_of_bounds_rate;
    if (!row) throw Error(file.string() + ": row '" + shorten(line) + "' is not step,episode and five numbers");
    if (row >> comma) std::getline(row, p.world_seed);
    points.push_back(p);
  }
  return points;
}

std::vector<EpisodeResult> read_episodes(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || !line.starts_with("episode,steps,return,discounted_return,")) {
    throw Error(file.string() + " is not an episodes file written by vnhost run");
  }
  const auto columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',') + 1);
  // world_seed, empty where the run flew the env's own world, came after the first files.
  const bool has_world = line.starts_with(kEpisodeColumns);
  std::vector<EpisodeResult> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> f;
    std::optional<std::uint64_t> world;
    std::stringstream cells(line);
    try {
      for (std::string cell; std::getline(cells, cell, ',');) {
        if (has_world && f.size() == kWorldSeedCell) {
          if (!cell.empty()) world = std::stoull(cell);
          f.push_back(0);  // its place, so that the columns count as the header's
          continue;
        }
        f.push_back(std::stod(cell));
      }
    } catch (const std::exception&) {
      throw Error(file.string() + ":" + std::to_string(number) + ": not a row of numbers");
    }
    if (f.size() < 8) throw Error(file.string() + ":" + std::to_string(number) + ": a row needs at least 8 columns");
    if (f.size() != columns) {
      throw Error(file.string() + ":" + std::to_string(number) + ": the row has " + std::to_string(f.size()) +
                  " columns, the header " + std::to_string(columns));
    }
    EpisodeResult e;
    e.episode = static_cast<std::int64_t>(f[0]);
    e.steps = static_cast<std::int64_t>(f[1]);
    e.total_return = f[2];
    e.discounted_return = f[3];
    e.success = f[4] != 0;
    e.collided = f[5] != 0;
    e.epsilon = f[6];
    e.wall_time_s = f[7];
    e.world_seed = world;
    e.terms.assign(f.begin() + (has_world ? kWorldSeedCell + 1 : kWorldSeedCell), f.end());
    rows.push_back(std::move(e));
  }
  return rows;
}

void add_world_seed_column(const fs::path& file) {
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header) || header.find("world_seed") != std::string::npos) return;
  // In episodes.csv after its 8th cell (wall_time_s); in eval_during_training.csv last.
  const bool episodes = header.starts_with("episode,");
  const auto with_cell = [&](const std::string& line, const std::string& cell) {
    std::size_t comma = episodes ? line.find(',') : std::string::npos;
    for (std::size_t n = 1; n < kWorldSeedCell && comma != std::string::npos; ++n) comma = line.find(',', comma + 1);
    return comma == std::string::npos ? line + "," + cell : line.substr(0, comma) + "," + cell + line.substr(comma);
  };
  std::string text = with_cell(header, "world_seed") + "\n";
  for (std::string line; std::getline(in, line);) text += with_cell(line, "") + "\n";
  in.close();
  write_atomically(file, text);
}

}  // namespace vn::host
