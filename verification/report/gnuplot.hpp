#pragma once
// Runs the report's external tools: gnuplot on a script from scripts/plot/ (its inputs passed as
// `-e` variable assignments), pdfunite to join pages. Output of each tool goes to a log file;
// a tool that fails throws with the tail of its log.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace particula::report {

namespace fs = std::filesystem;

// The inputs of one gnuplot script, as gnuplot variables.
class PlotVars {
 public:
  PlotVars& text(const std::string& name, const std::string& value);
  PlotVars& number(const std::string& name, double value);
  PlotVars& integer(const std::string& name, long value);
  // The `-e` argument: name='value'; name=1.5; ...
  std::string assignments() const;
 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

// Runs a program (searched on PATH) with arguments, output appended to `log`; returns its status.
int run_program(const std::vector<std::string>& argv, const fs::path& log);
// True when the program can be found on PATH (or is a path that exists).
bool have_program(const std::string& name);

class Gnuplot {
 public:
  Gnuplot(std::string exe, fs::path script_dir, fs::path log);
  // Runs `script` (a path, or a name under the script folder) once per format: each run gets
  // fmt='png'|'pdf' and out=<base>.<fmt>. Returns the files written.
  std::vector<fs::path> plot(const fs::path& script, PlotVars vars, const fs::path& base,
                             const std::vector<std::string>& formats = {"png", "pdf"}) const;
  // Runs a script once with the variables as given (e.g. an animation).
  void run(const fs::path& script, const PlotVars& vars) const;
  const fs::path& script_dir() const { return dir_; }
 private:
  std::string exe_;
  fs::path dir_, log_;
};

// Joins PDF files into one (pdfunite); a single page is copied.
void join_pdfs(const std::vector<fs::path>& pages, const fs::path& out, const fs::path& log);

}  // namespace particula::report
