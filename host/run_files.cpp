#include "run_files.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vn/error.hpp>

namespace vn::host {
namespace fs = std::filesystem;

void make_run_folder(const fs::path& folder, bool overwrite) {
  std::error_code ec;
  const bool holds_run = fs::exists(folder / "config.yaml", ec) || fs::exists(folder / "episodes.csv", ec);
  if (holds_run) {
    if (!overwrite) {
      throw Error("run folder " + folder.string() +
                  " already holds a run: pass --overwrite to replace it, or --out DIR for a new folder");
    }
    fs::remove_all(folder, ec);
  }
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create run folder " + folder.string() + ": " + ec.message());
}

void write_config(const fs::path& file, const YAML::Node& resolved) {
  YAML::Emitter out;
  out << resolved;
  std::ofstream stream(file);
  stream << "# The resolved config of this run: every value, defaults included. vnhost run FILE repeats it.\n"
         << out.c_str() << "\n";
  if (!stream) throw Error("cannot write " + file.string());
}

EpisodeCsv::EpisodeCsv(const fs::path& file, const std::vector<std::string>& term_names, bool append)
    : file_(std::fopen(file.c_str(), append ? "a" : "w")) {
  if (!file_) throw Error("cannot write " + file.string());
  if (!append) {
    std::string header = "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s";
    for (const auto& name : term_names) header += ",r_" + name;
    fmt::print(file_, "{}\n", header);
  }
  std::fflush(file_);
}

void keep_first_rows(const fs::path& file, std::size_t rows) {
  std::ifstream in(file);
  std::string kept, line;
  for (std::size_t n = 0; n <= rows && std::getline(in, line); ++n) kept += line + "\n";
  in.close();
  const fs::path temporary = file.string() + ".tmp";
  std::ofstream(temporary) << kept;
  fs::rename(temporary, file);
}

EpisodeCsv::~EpisodeCsv() { std::fclose(file_); }

void EpisodeCsv::write(const EpisodeResult& e) {
  // {:.9g}: enough digits to tell rewards apart, short enough to read.
  fmt::print(file_, "{},{},{:.9g},{:.9g},{},{},{:.6g},{:.6g}", e.episode, e.steps, e.total_return,
             e.discounted_return, int(e.success), int(e.collided), e.epsilon, e.wall_time_s);
  for (double term : e.terms) fmt::print(file_, ",{:.9g}", term);
  std::fputc('\n', file_);
  std::fflush(file_);
}

LearnCsv::LearnCsv(const fs::path& file, const std::vector<std::string>& stat_names, bool append)
    : file_(std::fopen(file.c_str(), append ? "a" : "w")) {
  if (!file_) throw Error("cannot write " + file.string());
  if (!append) {
    std::string header = "episode";
    for (const auto& name : stat_names) header += "," + name;
    fmt::print(file_, "{}\n", header);
  }
  std::fflush(file_);
}

LearnCsv::~LearnCsv() { std::fclose(file_); }

void LearnCsv::write(const EpisodeResult& e) {
  fmt::print(file_, "{}", e.episode);
  for (double stat : e.learn_stats) {
    if (std::isfinite(stat)) fmt::print(file_, ",{:.9g}", stat);
    else std::fputc(',', file_);
  }
  std::fputc('\n', file_);
  std::fflush(file_);
}

std::vector<EpisodeResult> read_episodes(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || !line.starts_with("episode,steps,return,discounted_return,")) {
    throw Error(file.string() + " is not an episodes file written by vnhost run");
  }
  std::vector<EpisodeResult> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> f;
    std::stringstream cells(line);
    try {
      for (std::string cell; std::getline(cells, cell, ',');) f.push_back(std::stod(cell));
    } catch (const std::exception&) {
      throw Error(file.string() + ":" + std::to_string(number) + ": not a row of numbers");
    }
    if (f.size() < 8) throw Error(file.string() + ":" + std::to_string(number) + ": a row needs at least 8 columns");
    EpisodeResult e;
    e.episode = static_cast<std::int64_t>(f[0]);
    e.steps = static_cast<std::int64_t>(f[1]);
    e.total_return = f[2];
    e.discounted_return = f[3];
    e.success = f[4] != 0;
    e.collided = f[5] != 0;
    e.epsilon = f[6];
    e.wall_time_s = f[7];
    e.terms.assign(f.begin() + 8, f.end());
    rows.push_back(std::move(e));
  }
  return rows;
}

JsonObject& JsonObject::number(const std::string& key, double value) {
  entries_.emplace_back(key, std::isfinite(value) ? fmt::format("{:.9g}", value) : "null");
  return *this;
}

JsonObject& JsonObject::integer(const std::string& key, std::int64_t value) {
  entries_.emplace_back(key, std::to_string(value));
  return *this;
}

JsonObject& JsonObject::string(const std::string& key, const std::string& value) {
  std::string quoted = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (static_cast<unsigned char>(c) < 0x20) quoted += fmt::format("\\u{:04x}", c);
    else quoted += c;
  }
  entries_.emplace_back(key, quoted + "\"");
  return *this;
}

void JsonObject::write(const fs::path& file) const {
  std::ofstream out(file);
  out << "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    out << "  \"" << entries_[i].first << "\": " << entries_[i].second << (i + 1 < entries_.size() ? ",\n" : "\n");
  }
  out << "}\n";
  if (!out) throw Error("cannot write " + file.string());
}

}  // namespace vn::host
