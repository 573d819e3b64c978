#include "report/compare_findings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace particula::report {

namespace {

std::string g3(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool passes_all(const ComparedCombination& c) {
  return c.stable && !c.pass.empty() && std::all_of(c.pass.begin(), c.pass.end(), [](int p) { return p == 1; });
}

int passed(const ComparedCombination& c) {
  return c.stable ? static_cast<int>(std::count(c.pass.begin(), c.pass.end(), 1)) : 0;
}

std::string with_cost(const ComparedCombination& c) {
  return c.label + " (error " + g3(c.error) + ", " + g3(c.us_per_particle_step) + " us per particle-step)";
}

std::string listed(const std::vector<const ComparedCombination*>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "; " : "") + with_cost(*v[k]);
  return s;
}

// The groups of one model choice (viscosity, kernel or density), in the table's order.
std::vector<std::pair<std::string, std::vector<const ComparedCombination*>>> grouped(
    const std::vector<ComparedCombination>& rows, const std::function<std::string(const ComparedCombination&)>& key) {
  std::vector<std::pair<std::string, std::vector<const ComparedCombination*>>> groups;
  for (const auto& r : rows) {
    const std::string k = key(r);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == k; });
    if (it == groups.end()) {
      groups.push_back({k, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(&r);
  }
  return groups;
}

std::string group_sentence(const std::string& what, const std::string& name,
                           const std::vector<const ComparedCombination*>& g, std::size_t checks) {
  int all = 0;
  std::vector<double> err, order, cost, npass;
  for (const auto* c : g) {
    all += passes_all(*c);
    err.push_back(c->error);
    order.push_back(c->order);
    cost.push_back(c->us_per_particle_step);
    npass.push_back(passed(*c));
  }
  const auto [lo, hi] = std::minmax_element(err.begin(), err.end());
  std::string s = what + " " + name + ": " + std::to_string(all) + " of " + std::to_string(g.size()) +
                  " combinations pass all checks (median " + g3(median(npass)) + " of " + std::to_string(checks) +
                  " checks passed)";
  if (std::isfinite(median(err)))
    s += "; error at the finest level " + g3(*lo) + " to " + g3(*hi) + " (median " + g3(median(err)) + ")";
  if (std::isfinite(median(order))) s += ", median observed order " + g3(median(order));
  if (std::isfinite(median(cost))) s += "; median cost " + g3(median(cost)) + " us per particle-step";
  return s + ".";
}

}  // namespace

std::vector<std::string> compare_findings(const std::vector<ComparedCombination>& rows,
                                          const std::vector<std::string>& check_names, const std::string& error_check) {
  std::vector<std::string> out;
  if (rows.empty()) return out;
  const std::size_t K = check_names.size();
  const std::size_t N = rows.size();

  // Every check.
  std::vector<const ComparedCombination*> all;
  for (const auto& r : rows)
    if (passes_all(r)) all.push_back(&r);
  std::sort(all.begin(), all.end(),
            [](const auto* a, const auto* b) { return a->us_per_particle_step < b->us_per_particle_step; });
  if (!all.empty()) {
    out.push_back(std::to_string(all.size()) + " of " + std::to_string(N) + " combinations pass all " +
                  std::to_string(K) + " checks, cheapest first: " + listed(all) + ".");
  } else {
    int best = 0;
    for (const auto& r : rows) best = std::max(best, passed(r));
    std::vector<const ComparedCombination*> top;
    for (const auto& r : rows)
      if (passed(r) == best) top.push_back(&r);
    out.push_back("No combination passes all " + std::to_string(K) + " checks. The most passed, " +
                  std::to_string(best) + " of " + std::to_string(K) + ", by: " + listed(top) + ".");
  }

  // Each check, and which viscosity variants pass it.
  const auto by_viscosity = grouped(rows, [](const auto& c) { return c.viscosity; });
  for (std::size_t j = 0; j < K; ++j) {
    int n = 0;
    for (const auto& r : rows) n += r.stable && j < r.pass.size() && r.pass[j] == 1;
    std::string s = "C";
    s += std::to_string(j + 1) + " (" + check_names[j] + "): passed by " + std::to_string(n) + " of " + std::to_string(N);
    std::string per;
    for (const auto& [name, g] : by_viscosity) {
      int m = 0;
      for (const auto* c : g) m += c->stable && j < c->pass.size() && c->pass[j] == 1;
      per += (per.empty() ? "" : ", ") + name + " " + std::to_string(m) + "/" + std::to_string(g.size());
    }
    out.push_back(s + " (" + per + ").");
  }

  // Each model choice.
  for (const auto& [name, g] : by_viscosity) out.push_back(group_sentence("Viscosity", name, g, K));
  for (const auto& [name, g] : grouped(rows, [](const auto& c) { return c.kernel; }))
    out.push_back(group_sentence("Kernel", name, g, K));
  for (const auto& [name, g] : grouped(rows, [](const auto& c) { return c.density; }))
    out.push_back(group_sentence("Density", name, g, K));

  // The extremes of the error check.
  const ComparedCombination* lowest = nullptr;
  for (const auto& r : rows)
    if (r.stable && std::isfinite(r.error) && (!lowest || r.error < lowest->error)) lowest = &r;
  if (lowest) out.push_back("Lowest error (" + error_check + ", finest level): " + with_cost(*lowest) + ".");

  std::vector<std::string> unstable;
  for (const auto& r : rows)
    if (!r.stable) unstable.push_back(r.label);
  if (!unstable.empty()) {
    std::string s = "Unstable (stopped by the stability check): ";
    for (std::size_t k = 0; k < unstable.size(); ++k) s += (k ? ", " : "") + unstable[k];
    out.push_back(s + ".");
  }
  return out;
}

}  // namespace particula::report
