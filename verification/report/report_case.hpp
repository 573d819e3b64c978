#pragma once
// One case's report: figures (PNG + one PDF page each) made by the generic gnuplot scripts in
// scripts/plot/ from the files the checks measured, and the case's PDF joining them.
#include <filesystem>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"
#include "report/report_data.hpp"

namespace particula::report {

struct ReportOptions {
  fs::path out;            // the report folder: <out>/<case>/..., <out>/verification.pdf
  fs::path reference_dir;  // reference/ (the checks' cited tables)
  std::string level;
  std::string footer;      // stamp printed on every page
  int snapshot_panels = 6;
};

struct CaseReport {
  std::string name;
  fs::path pdf;                 // <out>/<case>/<case>.pdf
  std::vector<fs::path> pages;  // one PDF per page, in order
  std::vector<fs::path> pngs;
};

CaseReport make_case_report(const CaseData& c, const ReportOptions& o, const Gnuplot& g);

// An animated GIF of the finest run (every snapshot), the fluid coloured by speed.
void make_animation(const CaseData& c, const fs::path& gif, const Gnuplot& g);

// "0.0123", "1.2e-05": the numbers of the tables and notes.
std::string num(double v, int digits = 4);

}  // namespace particula::report
