#include "foothold/experiments/plot_tool.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "foothold/harness/shipped_files.hpp"

namespace foothold {
namespace {

// Single-quoted for /bin/sh.
std::string quote(const std::string& text) {
  std::string q(1, '\'');
  for (char c : text) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

// Runs a shell command with stdout discarded and stderr captured; returns
// the exit status (−1 when it could not run) and the captured text.
int runCaptured(const std::string& command, std::string& error_output) {
  char name[] = "/tmp/foothold-plot-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) {
    error_output = "cannot create a temporary file";
    return -1;
  }
  ::close(fd);
  const int status = std::system(fmt::format("{} >/dev/null 2>{}", command, quote(name)).c_str());
  std::ifstream in(name);
  std::stringstream text;
  text << in.rdbuf();
  error_output = text.str();
  std::filesystem::remove(name);
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string lastLines(const std::string& text, int count) {
  std::size_t pos = text.size();
  while (pos > 0 && (text[pos - 1] == '\n'))
    --pos;
  const std::size_t end = pos;
  for (int n = 0; n < count && pos > 0; ++n) {
    pos = text.rfind('\n', pos - 1);
    if (pos == std::string::npos) {
      pos = 0;
      break;
    }
  }
  std::string tail = text.substr(pos, end - pos);
  while (!tail.empty() && tail.front() == '\n')
    tail.erase(0, 1);
  return tail;
}

}  // namespace

PlotToolStatus findPlotTool(const std::optional<std::filesystem::path>& script) {
  PlotToolStatus status;
  PlotTool tool;
  if (const char* python = std::getenv("FOOTHOLD_PYTHON"); python != nullptr && *python != '\0') {
    tool.python = python;
  }
  if (script) {
    tool.script = *script;
  } else if (const char* env = std::getenv("FOOTHOLD_PLOTS"); env != nullptr && *env != '\0') {
    tool.script = env;
  } else {
    tool.script = shippedFile("scripts/plots");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(tool.script, ec)) {
    status.problem = fmt::format(
        "the figure script {} does not exist (set FOOTHOLD_PLOTS or --plots to scripts/plots)",
        tool.script.string());
    return status;
  }
  if (::access(tool.python.c_str(), X_OK) != 0) {
    status.problem = fmt::format(
        "{} is not an executable: no figures (install python3 and python3-matplotlib, or set "
        "FOOTHOLD_PYTHON)",
        tool.python.string());
    return status;
  }
  std::string error;
  const int code = runCaptured(
      fmt::format("{} -c 'import matplotlib, numpy'", quote(tool.python.string())), error);
  if (code != 0) {
    status.problem = fmt::format(
        "{} cannot import matplotlib and numpy: no figures (Debian: apt-get install "
        "python3-matplotlib){}{}",
        tool.python.string(), error.empty() ? "" : ": ", lastLines(error, 1));
    return status;
  }
  status.tool = tool;
  return status;
}

std::string runPlot(const PlotTool& tool, const std::vector<std::string>& args) {
  std::string command =
      fmt::format("{} {}", quote(tool.python.string()), quote(tool.script.string()));
  for (const std::string& a : args) {
    command += ' ';
    command += quote(a);
  }
  std::string error;
  const int code = runCaptured(command, error);
  if (code == 0) return {};
  const std::string tail = lastLines(error, 3);
  return fmt::format("scripts/plots {} failed (exit {}){}{}", args.empty() ? "" : args.front(),
                     code, tail.empty() ? "" : ": ", tail);
}

}  // namespace foothold
