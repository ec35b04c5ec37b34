// vnhost report: a sweep's tables and figures again, from its run folders.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/commands.hpp"
#include "sweep/report.hpp"
#include "sweep/sweep.hpp"

namespace vn::host {
namespace fs = std::filesystem;

void report_command(const fs::path& folder, const std::string& x) {
  Sweep sweep = read_manifest(folder);
  if (!x.empty()) sweep.report.x = x;
  fmt::print("report in {}/: {}\n", folder.string(), fmt::join(write_report(sweep), " "));
}

}  // namespace vn::host
