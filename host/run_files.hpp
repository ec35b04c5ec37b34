// The files of a run folder: config.yaml, episodes.csv (and eval.csv), summary.json.
// log.txt is written by the logger (console.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "trainer.hpp"

namespace vn::host {

// Makes the run folder. An existing folder that holds a run is an error unless
// `overwrite`, so an earlier run's results are never replaced by accident.
void make_run_folder(const std::filesystem::path& folder, bool overwrite);

void write_config(const std::filesystem::path& file, const YAML::Node& resolved);

// One row per episode, flushed as it is written, so a killed run keeps its rows. The
// header is a contract:
//   episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,r_<term>...
class EpisodeCsv {
 public:
  // append: continue a file that holds a header already (a resumed run).
  EpisodeCsv(const std::filesystem::path& file, const std::vector<std::string>& term_names, bool append = false);
  ~EpisodeCsv();
  EpisodeCsv(const EpisodeCsv&) = delete;
  EpisodeCsv& operator=(const EpisodeCsv&) = delete;
  void write(const EpisodeResult& episode);

 private:
  std::FILE* file_;
};

// Cuts a CSV file down to its header and first `rows` rows (a resumed run redoes the rest).
void keep_first_rows(const std::filesystem::path& file, std::size_t rows);

// learn.csv: per training episode, the mean of each statistic the agent's learn() reports
// (critic_loss, ...), empty where it did not learn yet. Header: episode,<stat names>.
class LearnCsv {
 public:
  LearnCsv(const std::filesystem::path& file, const std::vector<std::string>& stat_names, bool append);
  ~LearnCsv();
  LearnCsv(const LearnCsv&) = delete;
  LearnCsv& operator=(const LearnCsv&) = delete;
  void write(const EpisodeResult& episode);

 private:
  std::FILE* file_;
};

// The rows of an episodes.csv (or eval.csv) written by EpisodeCsv; throws on a file that
// is not one.
std::vector<EpisodeResult> read_episodes(const std::filesystem::path& file);

// A flat JSON object, numbers and strings, written in the order given.
class JsonObject {
 public:
  JsonObject& number(const std::string& key, double value);  // NaN is written as null
  JsonObject& integer(const std::string& key, std::int64_t value);
  JsonObject& string(const std::string& key, const std::string& value);
  void write(const std::filesystem::path& file) const;

 private:
  std::vector<std::pair<std::string, std::string>> entries_;
};

}  // namespace vn::host
