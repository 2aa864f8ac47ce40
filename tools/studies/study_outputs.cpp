// study_outputs.cpp: reading the case summaries of a study (tools/studies/study.hpp) and writing
// its tables (cases.csv, series.csv, study.json), figures and study.md, one stage each.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "tools/io/case_summary.hpp"
#include "tools/io/plots.hpp"
#include "tools/io/run_identity.hpp"
#include "tools/studies/study.hpp"

namespace gf {
namespace {

namespace fs = std::filesystem;

// One case in the tables (counts as doubles, as the tables print them).
struct CaseRow {
  const StudyCase* c = nullptr;
  bool done = false;
  double peak = 0.0, strain_at_peak = 0.0, young = 0.0, poisson = 0.0;
  double tensile = 0.0, shear = 0.0, breaks_at_peak = 0.0;
  double activated = 0.0, crossing = 0.0, balls = 0.0, bonds = 0.0, wall = 0.0;
  double relative = 0.0;  // peak / peak of the same series and seed at the first value (0: n/a)
  std::string mechanism, reason, stop_reason;
  double total() const { return tensile + shear; }
};

// The case's summary if it is complete and of the case's current scene and program version.
std::optional<CaseSummary> current_summary(const StudyCase& c) {
  std::optional<CaseSummary> s = read_case_summary(c.folder);
  if (s && s->scene_hash != scene_hash(c.scene)) s.reset();
  return s;
}

CaseRow read_row(const StudyCase& c) {
  CaseRow r;
  r.c = &c;
  const std::optional<CaseSummary> s = current_summary(c);
  if (!s) return r;
  const auto count = [](uint64_t n) { return static_cast<double>(n); };
  r.done = true;
  r.peak = s->results.peak_stress;
  r.strain_at_peak = s->results.strain_at_peak;
  r.young = s->results.elastic.young;
  r.poisson = s->results.elastic.poisson;
  r.tensile = count(s->results.tensile_breaks);
  r.shear = count(s->results.shear_breaks);
  r.breaks_at_peak = count(s->results.breaks_at_peak);
  r.balls = count(s->specimen.genesis.balls);
  r.bonds = count(s->specimen.genesis.bonds);
  r.wall = s->wall_time.total;
  for (const CaseSummary::Joint& jt : s->joints) {
    r.activated += count(jt.activated);
    r.crossing += count(jt.crossing_bonds);
  }
  r.mechanism = s->mechanism.name;
  r.reason = s->mechanism.reason;
  r.stop_reason = s->test.stop_reason;
  return r;
}

// Paired relative strength: the same packing (seed) at the first value is the reference, so
// packing scatter cancels (the flaws of a larger ratio contain those of a smaller one).
void pair_relative_strengths(std::vector<CaseRow>& rows) {
  for (CaseRow& r : rows) {
    for (const CaseRow& ref : rows)
      if (ref.done && r.done && ref.c->series == r.c->series && ref.c->value_index == 0 &&
          ref.c->seed == r.c->seed && ref.peak > 0.0)
        r.relative = r.peak / ref.peak;
  }
}

struct Stat {
  size_t n = 0;
  double mean = 0.0, sd = 0.0;
};

Stat stat(const std::vector<double>& x) {  // fixed order: seeds as listed
  Stat s;
  s.n = x.size();
  if (x.empty()) return s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  return s;
}

struct Point {
  size_t series = 0;
  double value = 0.0;
  Stat peak, breaks, tensile_fraction;
  double relative = 0.0, relative_sd = 0.0;  // mean and sd over seeds of the paired ratio
                                             // peak(seed) / peak(first value, same seed)
  std::vector<std::string> mechanisms;       // per done seed
};

// Per (series, value): statistics over the seeds that are done, in seed order.
std::vector<Point> series_points(const StudySpec& spec, const std::vector<CaseRow>& rows) {
  std::vector<Point> points;
  for (size_t s = 0; s < spec.series.size(); ++s) {
    for (size_t v = 0; v < spec.parameter.values.size(); ++v) {
      Point pt;
      pt.series = s;
      pt.value = spec.parameter.values[v];
      std::vector<double> peak, breaks, tf, rel;
      for (const CaseRow& r : rows) {
        if (!r.done || r.c->series != s || r.c->value_index != v) continue;
        peak.push_back(r.peak);
        breaks.push_back(r.total());
        tf.push_back(r.total() > 0 ? r.tensile / r.total() : 0.0);
        if (r.relative > 0.0) rel.push_back(r.relative);
        pt.mechanisms.push_back(r.mechanism);
      }
      pt.peak = stat(peak);
      pt.breaks = stat(breaks);
      pt.tensile_fraction = stat(tf);
      const Stat relative = stat(rel);
      pt.relative = relative.mean;
      pt.relative_sd = relative.sd;
      points.push_back(pt);
    }
  }
  return points;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

fs::path write_cases_csv(const StudySpec& spec, const std::vector<CaseRow>& rows) {
  fs::path file = spec.out / "cases.csv";
  std::ofstream f(file);
  f << "series," << spec.parameter.name
    << ",seed,done,peak_stress_MPa,strain_at_peak,young_modulus_MPa,poisson_ratio,"
       "peak_relative,tensile_breaks,shear_breaks,total_breaks,breaks_at_peak,activated_flaws,crossing_bonds,"
       "balls,bonds,mechanism,stop_reason,wall_s,folder\n";
  f.precision(10);
  for (const CaseRow& r : rows) {
    f << spec.series[r.c->series].name << ',' << r.c->value << ',' << r.c->seed << ',' << (r.done ? 1 : 0)
      << ',' << r.peak * 1e-6 << ',' << r.strain_at_peak << ',' << r.young * 1e-6 << ',' << r.poisson << ','
      << r.relative << ',' << r.tensile << ',' << r.shear << ',' << r.total() << ',' << r.breaks_at_peak
      << ',' << r.activated << ',' << r.crossing << ',' << r.balls << ',' << r.bonds << ','
      << csv_text(r.mechanism) << ',' << csv_text(r.stop_reason) << ',' << r.wall << ','
      << csv_text(r.c->folder.string()) << '\n';
  }
  return file;
}

fs::path write_series_csv(const StudySpec& spec, const std::vector<Point>& points) {
  fs::path file = spec.out / "series.csv";
  std::ofstream f(file);
  f << "series," << spec.parameter.name
    << ",n,peak_mean_MPa,peak_sd_MPa,peak_relative,peak_relative_sd,"
       "breaks_mean,breaks_sd,tensile_fraction_mean,mechanisms\n";
  f.precision(10);
  for (const Point& pt : points) {
    std::string mech;
    for (const auto& m : pt.mechanisms) mech += (mech.empty() ? "" : " ") + m;
    f << spec.series[pt.series].name << ',' << pt.value << ',' << pt.peak.n << ',' << pt.peak.mean * 1e-6
      << ',' << pt.peak.sd * 1e-6 << ',' << pt.relative << ',' << pt.relative_sd << ',' << pt.breaks.mean
      << ',' << pt.breaks.sd << ',' << pt.tensile_fraction.mean << ',' << csv_text(mech) << '\n';
  }
  return file;
}

fs::path write_study_json(const StudySpec& spec, const std::vector<CaseRow>& rows,
                          const std::vector<Point>& points) {
  const StudyParameter& p = spec.parameter;
  nlohmann::json j;
  j["study"] = {{"name", spec.name}, {"file", spec.source_file}, {"parameter", p.name}, {"key", p.key},
                {"scale", p.scale},  {"values", p.values},       {"seeds", spec.seeds}};
  nlohmann::json cs = nlohmann::json::array();
  for (const CaseRow& r : rows)
    cs.push_back({{"series", spec.series[r.c->series].name},
                  {"value", r.c->value},
                  {"seed", r.c->seed},
                  {"done", r.done},
                  {"peak_stress_Pa", r.peak},
                  {"strain_at_peak", r.strain_at_peak},
                  {"young_modulus_Pa", r.young},
                  {"poisson_ratio", r.poisson},
                  {"peak_relative", r.relative},
                  {"tensile_breaks", r.tensile},
                  {"shear_breaks", r.shear},
                  {"total_breaks", r.total()},
                  {"breaks_at_peak", r.breaks_at_peak},
                  {"activated_flaws", r.activated},
                  {"crossing_bonds", r.crossing},
                  {"balls", r.balls},
                  {"bonds", r.bonds},
                  {"mechanism", r.mechanism},
                  {"mechanism_reason", r.reason},
                  {"stop_reason", r.stop_reason},
                  {"wall_s", r.wall},
                  {"folder", r.c->folder.string()}});
  j["cases"] = cs;
  nlohmann::json ps = nlohmann::json::array();
  for (const Point& pt : points)
    ps.push_back({{"series", spec.series[pt.series].name},
                  {"value", pt.value},
                  {"n", pt.peak.n},
                  {"peak_mean_Pa", pt.peak.mean},
                  {"peak_sd_Pa", pt.peak.sd},
                  {"peak_relative", pt.relative},
                  {"peak_relative_sd", pt.relative_sd},
                  {"breaks_mean", pt.breaks.mean},
                  {"breaks_sd", pt.breaks.sd},
                  {"tensile_fraction_mean", pt.tensile_fraction.mean},
                  {"mechanisms", pt.mechanisms}});
  j["series"] = ps;
  fs::path file = spec.out / "study.json";
  std::ofstream(file) << j.dump(2) << '\n';
  return file;
}

// One figure against the parameter: per series the mean over the seeds (mean_of a Point) as
// lines and every done case (case_of a CaseRow, if > 0) as points. Returns the PNG, or the
// script if gnuplot could not draw it.
// A series' published values, if any, are drawn as a dashed line: reference_of maps the list of
// reference peaks (MPa) to the figure's quantity (empty: the figure has no reference).
template <class MeanOf, class CaseOf, class ReferenceOf>
fs::path plot_figure(const StudySpec& spec, const std::vector<CaseRow>& rows,
                     const std::vector<Point>& points, const std::string& stem, const std::string& title,
                     const std::string& ylabel, MeanOf mean_of, CaseOf case_of, ReferenceOf reference_of) {
  static const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  PlotSpec plot;
  plot.stem = stem;
  plot.title = title;
  plot.xlabel = spec.parameter.label;
  plot.ylabel = ylabel;
  for (size_t s = 0; s < spec.series.size(); ++s) {
    PlotSeries mean{spec.series[s].name + " (mean of seeds)", {}, {}, "linespoints", colours[s % 6], false};
    PlotSeries each{spec.series[s].name + " (each seed)", {}, {}, "points", colours[s % 6], false};
    for (const Point& pt : points)
      if (pt.series == s && pt.peak.n > 0) {
        mean.x.push_back(pt.value);
        mean.y.push_back(mean_of(pt));
      }
    for (const CaseRow& r : rows)
      if (r.done && r.c->series == s && case_of(r) > 0.0) {
        each.x.push_back(r.c->value);
        each.y.push_back(case_of(r));
      }
    plot.series.push_back(mean);
    plot.series.push_back(each);
    const StudySeries& ser = spec.series[s];
    const std::vector<double> ref = reference_of(ser.reference_peak_mpa);
    if (!ref.empty())
      plot.series.push_back({ser.name + ": " + ser.reference_label, ser.reference_values, ref,
                             "linespoints dt 2 pt 6 ps 1.5", colours[s % 6], false});
  }
  const PlotFiles f = plot_xy(spec.out, plot);
  return f.rendered ? f.png : f.script;
}

// Fig. 13 (peak strength, absolute and relative) and Fig. 10 (bond failures).
std::vector<fs::path> plot_figures(const StudySpec& spec, const std::vector<CaseRow>& rows,
                                   const std::vector<Point>& points) {
  const StudyParameter& p = spec.parameter;
  const auto absolute = [](const std::vector<double>& peaks) { return peaks; };
  const auto relative = [](std::vector<double> peaks) {
    const double first = peaks.empty() ? 0.0 : peaks.front();
    for (double& v : peaks) v = 100.0 * v / first;
    return peaks;
  };
  const auto none = [](const std::vector<double>&) { return std::vector<double>{}; };
  return {
      plot_figure(
          spec, rows, points, "fig13_peak_strength", "Peak strength vs " + p.label, "peak strength (MPa)",
          [](const Point& pt) { return pt.peak.mean * 1e-6; }, [](const CaseRow& r) { return r.peak * 1e-6; },
          absolute),
      plot_figure(
          spec, rows, points, "fig13_relative_strength",
          "Peak strength relative to " + p.name + " = " + study_value_text(p.values.front()) + " (same seed)",
          "peak / reference peak (%)", [](const Point& pt) { return 100.0 * pt.relative; },
          [](const CaseRow& r) { return 100.0 * r.relative; }, relative),
      plot_figure(
          spec, rows, points, "fig10_bond_failures", "Total bond failures vs " + p.label,
          "bond failures at the end of the test", [](const Point& pt) { return pt.breaks.mean; },
          [](const CaseRow& r) { return r.total(); }, none),
  };
}

// Figs. 11 and 12: the crack views of the chosen case of each series (first seed), copied.
std::vector<fs::path> copy_crack_views(const StudySpec& spec, const std::vector<CaseRow>& rows) {
  std::vector<fs::path> copied;
  for (size_t s = 0; s < spec.series.size(); ++s) {
    if (!spec.series[s].crack_view) continue;
    for (const CaseRow& r : rows) {
      if (r.c->series != s || r.c->value != spec.series[s].crack_view_value ||
          r.c->seed != spec.seeds.front())
        continue;
      for (const char* view : {"front", "top"}) {
        const fs::path from = r.c->folder / (std::string("cracks_") + view + ".png");
        const fs::path to = spec.out / ("cracks_" + spec.series[s].name + "_" + view + ".png");
        if (!fs::exists(from)) continue;
        fs::copy_file(from, to, fs::copy_options::overwrite_existing);
        copied.push_back(to);
      }
    }
  }
  return copied;
}

// The reference column of study.md: its header, and the published peak and its share of the
// first published peak at a parameter value ("" where none is published).
std::string reference_header(const StudySeries& ser) {
  return ser.reference_values.empty() ? "" : ser.reference_label + " | ";
}

std::string reference_cell(const StudySeries& ser, double value) {
  if (ser.reference_values.empty()) return "";
  char buf[96] = "";
  for (size_t i = 0; i < ser.reference_values.size(); ++i)
    if (ser.reference_values[i] == value)
      std::snprintf(buf, sizeof buf, "%.2f (%.1f %%)", ser.reference_peak_mpa[i],
                    100.0 * ser.reference_peak_mpa[i] / ser.reference_peak_mpa.front());
  return std::string(buf) + " | ";
}

// study.md: the table for a person, mechanism of every case.
fs::path write_study_md(const StudySpec& spec, const std::vector<Point>& points, size_t cases, size_t done) {
  const StudyParameter& p = spec.parameter;
  fs::path file = spec.out / "study.md";
  std::ofstream f(file);
  f << "# Study " << spec.name << "\n\nStudy file: `" << spec.source_file << "`. Parameter `" << p.name
    << "` sets `" << p.key << "` = " << study_value_text(p.scale) << " x value. Seeds:";
  for (uint64_t s : spec.seeds) f << ' ' << s;
  f << ". Cases done: " << done << " of " << cases << ".\n";
  char buf[512];
  for (size_t s = 0; s < spec.series.size(); ++s) {
    f << "\n## " << spec.series[s].name << " (`" << spec.series[s].scene.filename().string() << "`)\n\n"
      << "| " << p.name << " | n | peak (MPa) | relative | " << reference_header(spec.series[s])
      << "bond failures | tensile share | mechanisms (by seed) |\n"
      << "|---|---|---|---|" << (spec.series[s].reference_values.empty() ? "" : "---|") << "---|---|---|\n";
    for (const Point& pt : points) {
      if (pt.series != s) continue;
      std::string mech;
      for (const auto& m : pt.mechanisms) mech += (mech.empty() ? "" : ", ") + m;
      std::snprintf(buf, sizeof buf,
                    "| %s | %zu | %.2f +- %.2f | %.1f %% +- %.1f | %s%.0f +- %.0f | %.2f | %s |\n",
                    study_value_text(pt.value).c_str(), pt.peak.n, pt.peak.mean * 1e-6, pt.peak.sd * 1e-6,
                    100 * pt.relative, 100 * pt.relative_sd, reference_cell(spec.series[s], pt.value).c_str(),
                    pt.breaks.mean, pt.breaks.sd, pt.tensile_fraction.mean, mech.c_str());
      f << buf;
    }
  }
  f << "\nFigures: fig13_peak_strength.png, fig13_relative_strength.png, fig10_bond_failures.png";
  for (const auto& ser : spec.series)
    if (ser.crack_view)
      f << ", cracks_" << ser.name << "_front.png / _top.png (" << p.name << " = "
        << study_value_text(ser.crack_view_value) << ", seed " << spec.seeds.front() << ")";
  f << ".\n";
  return file;
}

}  // namespace

bool case_done(const StudyCase& c) { return current_summary(c).has_value(); }

StudyOutputs write_study_outputs(const StudySpec& spec, const std::vector<StudyCase>& cases) {
  StudyOutputs out;
  fs::create_directories(spec.out);
  std::vector<CaseRow> rows;
  for (const StudyCase& c : cases) {
    rows.push_back(read_row(c));
    (rows.back().done ? out.cases_done : out.cases_missing)++;
  }
  pair_relative_strengths(rows);
  const std::vector<Point> points = series_points(spec, rows);
  out.files = {write_cases_csv(spec, rows), write_series_csv(spec, points),
               write_study_json(spec, rows, points)};
  for (const fs::path& f : plot_figures(spec, rows, points)) out.files.push_back(f);
  for (const fs::path& f : copy_crack_views(spec, rows)) out.files.push_back(f);
  out.files.push_back(write_study_md(spec, points, rows.size(), out.cases_done));
  return out;
}

}  // namespace gf
