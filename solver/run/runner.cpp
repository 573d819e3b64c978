#include "run/runner.hpp"

#include <chrono>

#include <omp.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <ctime>

#include <nlohmann/json.hpp>

#include "core/checksum.hpp"
#include "case/case_parser.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/series.hpp"
#include "io/snapshot.hpp"
#include "run/mach_watch.hpp"
#include "run/start.hpp"
#include "run/thread_tuner.hpp"
#include "sim/stability.hpp"
#include "version.hpp"

namespace particula {

namespace {

std::string snapshot_name(std::uint64_t k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshots/snap_%06llu.h5", static_cast<unsigned long long>(k));
  return buf;
}

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  const long s = static_cast<long>(seconds);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// The run's manifest, OUT/run.json: what made the folder's output (the case, its hash with the
// overrides, the binary) and how the run went (started, ended, status).
nlohmann::ordered_json manifest(const CheckpointMeta& meta, const std::string& status) {
  const std::string now = [] {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return std::string(buf);
  }();
  Checksum run, file;  // the case text with the overrides (this run); the case text alone
  run.text(meta.case_text);
  for (const auto& o : meta.overrides) run.text(o);
  file.text(meta.case_text);
  return {{"program", "particula run"}, {"revision", build_revision()}, {"build", build_type()},
          {"case", meta.case_path},     {"case_hash", run.hex()},        {"case_file_hash", file.hex()},
          {"overrides", meta.overrides},
          {"status", status},           {"updated", now}};
}

void write_manifest(const std::filesystem::path& out, nlohmann::ordered_json m, const std::string& started) {
  m["started"] = started;
  write_text_atomically(out / "run.json", m.dump(2) + "\n");
}

// The output folder a new run may write: a new or empty folder, or (overwrite) the folder of an
// earlier run, which is then removed whole. Anything else is refused before anything is written.
void claim_output_folder(const std::filesystem::path& out, bool overwrite) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw CaseError("--out " + out.string() + ": is a file, not a folder");
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec)) {
    const bool earlier_run = fs::exists(out / "run.json") || fs::exists(out / "checkpoint.h5");
    if (!earlier_run)
      throw CaseError("--out " + out.string() + ": the folder is not empty and holds no Particula run; give an empty or new folder");
    if (!overwrite)
      throw CaseError("--out " + out.string() + ": the folder holds an earlier run; give --overwrite to replace it, --restart " +
                      out.string() + " to continue it, or another folder");
    fs::remove_all(out, ec);
    if (ec) throw std::runtime_error("--out " + out.string() + ": cannot remove the earlier run: " + ec.message());
  }
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error("--out " + out.string() + ": cannot create the output folder: " + ec.message());
}

}  // namespace

RunSummary run_case(const RunOptions& o) {
  namespace fs = std::filesystem;
  CheckpointMeta meta;
  std::string case_text;
  State saved;
  if (o.restart) {
    if (!fs::is_directory(o.out)) throw CaseError("--restart " + o.out.string() + ": no such folder");
    if (!fs::exists(o.out / "checkpoint.h5"))
      throw CaseError("--restart " + o.out.string() + ": no checkpoint.h5 there: no run to continue");
    saved = read_checkpoint(o.out / "checkpoint.h5", meta);
    if (meta.revision != build_revision())
      throw CaseError("--restart " + o.out.string() + ": the checkpoint was written by particula " + meta.revision +
                      ", this is " + build_revision() + ": a restart continues with the same binary only (same bits)");
    case_text = meta.case_text;
  } else {
    case_text = read_case_text(o.case_path);
    meta.case_path = o.case_path;
    meta.case_text = case_text;
    meta.overrides = o.overrides;
    meta.revision = build_revision();
  }
  // The case and its scene first: a bad case leaves no output folder behind.
  const Case c = parse_case(case_text, meta.case_path, meta.overrides);
  Simulation sim = o.restart ? restore_simulation(c, std::move(saved)) : start_simulation(c);
  if (!o.restart) claim_output_folder(o.out, o.overwrite);
  if (o.restart && o.progress)
    std::fprintf(stderr, "  continuing %s from its checkpoint: t = %.6g s, step %llu\n", o.out.string().c_str(), sim.state().time,
                 static_cast<unsigned long long>(sim.state().step));
  std::string started;
  {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    started = buf;
  }
  write_manifest(o.out, manifest(meta, "running"), started);

  write_text_atomically(o.out / "case.resolved.toml",
                        "# Resolved case: every default filled in.\n# source: " + meta.case_path +
                            "\n# particula " + std::string(build_revision()) + " (" + build_type() + ")\n" +
                            c.resolved_toml);

  // One grid of sampling times t_k = k * delta; every n_sub-th is also an output time. Integer
  // indices (not accumulated sums) keep a restarted run on exactly the same times.
  const double interval = c.output.interval;
  const std::uint64_t n_sub = o.series_interval > 0
                                  ? std::max<std::uint64_t>(1, std::llround(interval / o.series_interval))
                                  : 10;
  const double delta = interval / static_cast<double>(n_sub);
  const double end = o.stop_after >= 0 ? std::min(o.stop_after, c.output.end_time) : c.output.end_time;

  std::vector<SnapshotEntry> entries;
  Series series(sim);
  std::uint64_t snap = 0, k_next = 1;
  if (o.restart) {
    snap = meta.snapshot_count;
    k_next = meta.next_sample;
    for (std::uint64_t k = 0; k < snap; ++k)
      entries.push_back({static_cast<double>(k * n_sub) * delta, snapshot_name(k), sim.state().fluid.size(),
                         sim.state().walls.size(), sim.state().body_particles.size()});
    if (fs::exists(o.out / "series.csv")) {
      series = Series::read_csv(o.out / "series.csv");
      series.truncate_after(sim.state().time);
    }
  } else {
    series.record(sim);
  }
  MachWatch mach{c.fluid.c_s};
  if (o.restart) mach.resume(meta.largest_mach);
  auto watch_mach = [&]() {
    const std::string warning = mach.observe(sim.state());
    if (!warning.empty()) {
      if (o.progress) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "  %s\n", warning.c_str());
    }
  };
  watch_mach();

  auto checkpoint = [&]() {
    meta.next_sample = k_next;
    meta.snapshot_count = snap;
    meta.largest_mach = mach.largest;
    write_checkpoint(o.out / "checkpoint.h5", sim.state(), meta);
  };
  auto output = [&]() {
    if (c.output.snapshots) {
      entries.push_back(write_snapshot(o.out, snapshot_name(snap), sim.state(), "ok"));
      write_xdmf(o.out, entries);
    }
    ++snap;
    series.write(o.out);
    checkpoint();
  };
  if (!o.restart) output();

  RunSummary summary;
  summary.fluid = sim.state().fluid.size();
  summary.walls = sim.state().walls.size();
  summary.body_particles = sim.state().body_particles.size();
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  const double t0 = sim.state().time;
  const double eps = 1e-12 * std::max(1.0, end);
  const int allowed_threads = omp_get_max_threads();
  ThreadTuner tuner(o.tune_threads ? allowed_threads : 1);
  if (!o.tune_threads) omp_set_num_threads(allowed_threads);
  struct RestoreThreads {  // the next run of this process is allowed as many again
    int n;
    ~RestoreThreads() { omp_set_num_threads(n); }
  } restore{allowed_threads};
  try {
    while (sim.state().time < end - eps) {
      const double t_sample = static_cast<double>(k_next) * delta;
      tuner.before_step();
      const auto step_start = std::chrono::steady_clock::now();
      sim.step(std::min(t_sample, end) - sim.state().time);
      tuner.after_step(std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count());
      if (sim.state().time >= t_sample - eps) {
        series.record(sim);
        watch_mach();
        const bool is_output = k_next % n_sub == 0;
        ++k_next;
        if (is_output) output();
      }
      if (o.stop_flag && *o.stop_flag) {
        summary.interrupted = true;
        break;
      }
      const auto now = std::chrono::steady_clock::now();
      if (o.progress && std::chrono::duration<double>(now - last_print).count() > 1.0) {
        last_print = now;
        const double wall = std::chrono::duration<double>(now - start).count();
        const double rate = (sim.state().time - t0) / wall;
        std::fprintf(stderr, "\r  t = %.4f / %.4f s  step %llu  dt = %.3e s  %.3f sim s/wall s  ETA %s   ",
                     sim.state().time, end, static_cast<unsigned long long>(sim.state().step), sim.state().dt, rate,
                     clock((end - sim.state().time) / rate).c_str());
        std::fflush(stderr);
      }
    }
    // The end time (or an interruption) fell between output times: keep the series and a
    // checkpoint of the last state.
    if (summary.interrupted || (k_next - 1) % n_sub != 0 || sim.state().time > static_cast<double>(k_next - 1) * delta + eps) {
      series.write(o.out);
      checkpoint();
    }
    summary.ok = true;
  } catch (const UnstableRun& e) {
    summary.ok = false;
    summary.message = e.what();
    write_snapshot(o.out, "snapshots/failed.h5", sim.state(), std::string("failed: ") + e.what());
    series.write(o.out);
  }
  if (o.progress) std::fprintf(stderr, "\n");
  summary.steps = sim.state().step;
  summary.time = sim.state().time;
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // what the run cost (this invocation's wall time; a restarted run's steps count from t = 0)
  auto m = manifest(meta, summary.ok ? (summary.interrupted ? "interrupted" : "finished") : "unstable: " + summary.message);
  m["time"] = summary.time;
  m["steps"] = summary.steps;
  m["particles"] = summary.fluid + summary.walls + summary.body_particles;
  m["wall_seconds"] = summary.wall_seconds;
  m["largest_mach"] = mach.largest;  // at the series' times, from t = 0 (a restart carries it in the checkpoint)
  write_manifest(o.out, m, started);
  return summary;
}

}  // namespace particula
