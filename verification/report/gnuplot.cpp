#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace particula::report {

namespace {

// A gnuplot single-quoted string: '' stands for one quote; nothing else is special. Newlines
// would end the command, so they become spaces.
std::string quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\'') o += "''";
    else if (c == '\n' || c == '\r') o += ' ';
    else o += c;
  }
  return o + "'";
}

std::string log_tail(const fs::path& log, std::size_t chars = 1500) {
  std::ifstream in(log);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string t = s.str();
  return t.size() > chars ? "..." + t.substr(t.size() - chars) : t;
}

}  // namespace

PlotVars& PlotVars::text(const std::string& name, const std::string& value) {
  items_.emplace_back(name, quoted(value));
  return *this;
}

PlotVars& PlotVars::number(const std::string& name, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  std::string v = buf;
  if (v.find_first_of(".eEn") == std::string::npos) v += ".0";  // a float, not an integer
  if (v == "nan" || v == "-nan" || v == "inf" || v == "-inf") v = "NaN";
  items_.emplace_back(name, v);
  return *this;
}

PlotVars& PlotVars::integer(const std::string& name, long value) {
  items_.emplace_back(name, std::to_string(value));
  return *this;
}

std::string PlotVars::assignments() const {
  std::string s;
  for (const auto& [k, v] : items_) s += k + "=" + v + "; ";
  return s;
}

int run_program(const std::vector<std::string>& argv, const fs::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 126;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

bool have_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::istringstream s(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(s, d, ':'))
    if (!d.empty() && access((fs::path(d) / name).c_str(), X_OK) == 0) return true;
  return false;
}

Gnuplot::Gnuplot(std::string exe, fs::path script_dir, fs::path log)
    : exe_(std::move(exe)), dir_(std::move(script_dir)), log_(std::move(log)) {}

void Gnuplot::run(const fs::path& script, const PlotVars& vars) const {
  const fs::path file = script.is_absolute() || fs::exists(script) ? script : dir_ / script;
  if (!fs::exists(file)) throw std::runtime_error(file.string() + ": no such gnuplot script");
  {
    std::ofstream l(log_, std::ios::app);
    l << "### gnuplot " << file.string() << "\n";
  }
  PlotVars v = vars;
  v.text("plotdir", dir_.string());
  const int rc = run_program({exe_, "-e", v.assignments(), file.string()}, log_);
  if (rc != 0)
    throw std::runtime_error("gnuplot failed (status " + std::to_string(rc) + ") on " + file.string() + "; " +
                             log_.string() + " ends:\n" + log_tail(log_));
}

std::vector<fs::path> Gnuplot::plot(const fs::path& script, PlotVars vars, const fs::path& base,
                                    const std::vector<std::string>& formats) const {
  std::vector<fs::path> out;
  for (const auto& f : formats) {
    fs::path file = base;
    file += "." + f;
    fs::create_directories(file.parent_path());
    fs::remove(file);
    PlotVars v = vars;
    v.text("fmt", f).text("out", file.string());
    run(script, v);
    if (!fs::exists(file) || fs::file_size(file) == 0)
      throw std::runtime_error("gnuplot wrote nothing to " + file.string() + " (" + script.string() + ")");
    out.push_back(file);
  }
  return out;
}

void join_pdfs(const std::vector<fs::path>& pages, const fs::path& out, const fs::path& log) {
  if (pages.empty()) throw std::runtime_error("no pages to join into " + out.string());
  fs::create_directories(out.parent_path());
  if (pages.size() == 1) {
    fs::copy_file(pages.front(), out, fs::copy_options::overwrite_existing);
    return;
  }
  std::vector<std::string> argv{"pdfunite"};
  for (const auto& p : pages) argv.push_back(p.string());
  argv.push_back(out.string());
  const int rc = run_program(argv, log);
  if (rc != 0)
    throw std::runtime_error("pdfunite failed (status " + std::to_string(rc) + ") writing " + out.string() + "; " +
                             log.string() + " ends:\n" + log_tail(log));
}

}  // namespace particula::report
