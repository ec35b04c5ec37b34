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
  EpisodeCsv(const std::filesystem::path& file, const std::vector<std::string>& term_names);
  ~EpisodeCsv();
  EpisodeCsv(const EpisodeCsv&) = delete;
  EpisodeCsv& operator=(const EpisodeCsv&) = delete;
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
