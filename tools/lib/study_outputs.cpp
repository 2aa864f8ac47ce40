// study_outputs.cpp: reading the case summaries of a study (tools/lib/study.hpp) and writing
// its tables (cases.csv, series.csv, study.json), study.md and figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tools/lib/plots.hpp"
#include "tools/lib/study.hpp"

namespace gf {
namespace {

namespace fs = std::filesystem;

// ---- outputs ----------------------------------------------------------------------------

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

double number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return 0.0;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : 0.0;
}

std::string string_at(const nlohmann::json& j, const char* section, const char* key) {
  if (!j.contains(section) || !j[section].contains(key) || !j[section][key].is_string()) return "";
  return j[section][key].get<std::string>();
}

bool read_summary(const fs::path& folder, nlohmann::json& out) {
  std::ifstream in(folder / "summary.json");
  if (!in) return false;
  try {
    out = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return out.is_object() && out.contains("results") && out["results"].contains("peak_stress_Pa") &&
         out["results"]["peak_stress_Pa"].is_number();
}

CaseRow read_row(const StudyCase& c) {
  CaseRow r;
  r.c = &c;
  nlohmann::json j;
  if (!read_summary(c.folder, j)) return r;
  r.done = true;
  r.peak = number_at(j, {"results", "peak_stress_Pa"});
  r.strain_at_peak = number_at(j, {"results", "strain_at_peak"});
  r.young = number_at(j, {"results", "young_modulus_Pa"});
  r.poisson = number_at(j, {"results", "poisson_ratio"});
  r.tensile = number_at(j, {"results", "tensile_breaks"});
  r.shear = number_at(j, {"results", "shear_breaks"});
  r.breaks_at_peak = number_at(j, {"results", "breaks_at_peak"});
  r.balls = number_at(j, {"specimen", "balls"});
  r.bonds = number_at(j, {"specimen", "bonds"});
  r.wall = number_at(j, {"wall_time_s", "total"});
  if (j.contains("joints") && j["joints"].is_array())
    for (const auto& jt : j["joints"]) {
      r.activated += jt.value("activated", 0.0);
      r.crossing += jt.value("crossing_bonds", 0.0);
    }
  r.mechanism = string_at(j, "mechanism", "name");
  r.reason = string_at(j, "mechanism", "reason");
  r.stop_reason = string_at(j, "test", "stop_reason");
  return r;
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

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

bool case_done(const fs::path& folder) {
  nlohmann::json j;
  return read_summary(folder, j);
}


StudyOutputs write_study_outputs(const StudySpec& spec, const std::vector<StudyCase>& cases) {
  StudyOutputs out;
  fs::create_directories(spec.out);
  const StudyParameter& p = spec.parameter;
  std::vector<CaseRow> rows;
  for (const StudyCase& c : cases) {
    rows.push_back(read_row(c));
    (rows.back().done ? out.cases_done : out.cases_missing)++;
  }

  // paired relative strength: the same packing (seed) at the first value is the reference, so
  // packing scatter cancels (the flaws of a larger ratio contain those of a smaller one)
  for (CaseRow& r : rows) {
    for (const CaseRow& ref : rows)
      if (ref.done && r.done && ref.c->series == r.c->series && ref.c->value_index == 0 &&
          ref.c->seed == r.c->seed && ref.peak > 0.0)
        r.relative = r.peak / ref.peak;
  }

  // per (series, value): statistics over the seeds that are done, in seed order
  std::vector<Point> points;
  for (size_t s = 0; s < spec.series.size(); ++s) {
    for (size_t v = 0; v < p.values.size(); ++v) {
      Point pt;
      pt.series = s;
      pt.value = p.values[v];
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

  // cases.csv and study.json
  const fs::path cases_csv = spec.out / "cases.csv";
  {
    std::ofstream f(cases_csv);
    f << "series," << p.name << ",seed,done,peak_stress_MPa,strain_at_peak,young_modulus_MPa,poisson_ratio,"
         "peak_relative,tensile_breaks,shear_breaks,total_breaks,breaks_at_peak,activated_flaws,crossing_bonds,"
         "balls,bonds,mechanism,stop_reason,wall_s,folder\n";
    f.precision(10);
    for (const CaseRow& r : rows) {
      f << spec.series[r.c->series].name << ',' << r.c->value << ',' << r.c->seed << ',' << (r.done ? 1 : 0) << ','
        << r.peak * 1e-6 << ',' << r.strain_at_peak << ',' << r.young * 1e-6 << ',' << r.poisson << ','
        << r.relative << ',' << r.tensile << ',' << r.shear << ',' << r.total() << ',' << r.breaks_at_peak << ',' << r.activated << ','
        << r.crossing << ',' << r.balls << ',' << r.bonds << ',' << csv_text(r.mechanism) << ','
        << csv_text(r.stop_reason) << ',' << r.wall << ',' << csv_text(r.c->folder.string()) << '\n';
    }
  }
  const fs::path series_csv = spec.out / "series.csv";
  {
    std::ofstream f(series_csv);
    f << "series," << p.name << ",n,peak_mean_MPa,peak_sd_MPa,peak_relative,peak_relative_sd,"
         "breaks_mean,breaks_sd,tensile_fraction_mean,mechanisms\n";
    f.precision(10);
    for (const Point& pt : points) {
      std::string mech;
      for (const auto& m : pt.mechanisms) mech += (mech.empty() ? "" : " ") + m;
      f << spec.series[pt.series].name << ',' << pt.value << ',' << pt.peak.n << ',' << pt.peak.mean * 1e-6 << ','
        << pt.peak.sd * 1e-6 << ',' << pt.relative << ',' << pt.relative_sd << ',' << pt.breaks.mean << ','
        << pt.breaks.sd << ',' << pt.tensile_fraction.mean << ',' << csv_text(mech) << '\n';
    }
  }
  const fs::path json_file = spec.out / "study.json";
  {
    nlohmann::json j;
    j["study"] = {{"name", spec.name}, {"file", spec.source_file}, {"parameter", p.name}, {"key", p.key},
                  {"scale", p.scale}, {"values", p.values}, {"seeds", spec.seeds}};
    nlohmann::json cs = nlohmann::json::array();
    for (const CaseRow& r : rows)
      cs.push_back({{"series", spec.series[r.c->series].name}, {"value", r.c->value}, {"seed", r.c->seed},
                    {"done", r.done}, {"peak_stress_Pa", r.peak}, {"strain_at_peak", r.strain_at_peak},
                    {"young_modulus_Pa", r.young}, {"poisson_ratio", r.poisson},
                    {"peak_relative", r.relative}, {"tensile_breaks", r.tensile}, {"shear_breaks", r.shear}, {"total_breaks", r.total()},
                    {"breaks_at_peak", r.breaks_at_peak}, {"activated_flaws", r.activated},
                    {"crossing_bonds", r.crossing}, {"balls", r.balls}, {"bonds", r.bonds},
                    {"mechanism", r.mechanism}, {"mechanism_reason", r.reason},
                    {"stop_reason", r.stop_reason}, {"wall_s", r.wall}, {"folder", r.c->folder.string()}});
    j["cases"] = cs;
    nlohmann::json ps = nlohmann::json::array();
    for (const Point& pt : points)
      ps.push_back({{"series", spec.series[pt.series].name}, {"value", pt.value}, {"n", pt.peak.n},
                    {"peak_mean_Pa", pt.peak.mean}, {"peak_sd_Pa", pt.peak.sd}, {"peak_relative", pt.relative},
                    {"peak_relative_sd", pt.relative_sd}, {"breaks_mean", pt.breaks.mean},
                    {"breaks_sd", pt.breaks.sd}, {"tensile_fraction_mean", pt.tensile_fraction.mean},
                    {"mechanisms", pt.mechanisms}});
    j["series"] = ps;
    std::ofstream(json_file) << j.dump(2) << '\n';
  }
  out.files = {cases_csv, series_csv, json_file};

  // figures: Fig. 13 (peak strength, absolute and relative) and Fig. 10 (bond failures)
  static const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  auto figure = [&](const std::string& stem, const std::string& title, const std::string& ylabel,
                    auto mean_of, auto case_of) {
    PlotSpec plot;
    plot.stem = stem;
    plot.title = title;
    plot.xlabel = p.label;
    plot.ylabel = ylabel;
    for (size_t s = 0; s < spec.series.size(); ++s) {
      PlotSeries mean{spec.series[s].name + " (mean of seeds)", {}, {}, "linespoints", colours[s % 6], false};
      PlotSeries each{spec.series[s].name + " (each seed)", {}, {}, "points", colours[s % 6], false};
      for (const Point& pt : points)
        if (pt.series == s && pt.peak.n > 0) { mean.x.push_back(pt.value); mean.y.push_back(mean_of(pt)); }
      for (const CaseRow& r : rows)
        if (r.done && r.c->series == s && case_of(r) > 0.0) { each.x.push_back(r.c->value); each.y.push_back(case_of(r)); }
      plot.series.push_back(mean);
      plot.series.push_back(each);
    }
    const PlotFiles f = plot_xy(spec.out, plot);
    out.files.push_back(f.rendered ? f.png : f.script);
  };
  figure("fig13_peak_strength", "Peak strength vs " + p.label, "peak strength (MPa)",
         [](const Point& pt) { return pt.peak.mean * 1e-6; }, [](const CaseRow& r) { return r.peak * 1e-6; });
  figure("fig13_relative_strength",
         "Peak strength relative to " + p.name + " = " + study_value_text(p.values.front()) + " (same seed)",
         "peak / reference peak (%)", [](const Point& pt) { return 100.0 * pt.relative; },
         [](const CaseRow& r) { return 100.0 * r.relative; });
  figure("fig10_bond_failures", "Total bond failures vs " + p.label, "bond failures at the end of the test",
         [](const Point& pt) { return pt.breaks.mean; }, [](const CaseRow& r) { return r.total(); });

  // Figs. 11 and 12: crack views of the chosen case of each series (first seed), copied
  for (size_t s = 0; s < spec.series.size(); ++s) {
    if (!spec.series[s].crack_view) continue;
    for (const CaseRow& r : rows) {
      if (r.c->series != s || r.c->value != spec.series[s].crack_view_value || r.c->seed != spec.seeds.front()) continue;
      for (const char* view : {"front", "top"}) {
        const fs::path from = r.c->folder / (std::string("cracks_") + view + ".png");
        const fs::path to = spec.out / ("cracks_" + spec.series[s].name + "_" + view + ".png");
        if (!fs::exists(from)) continue;
        fs::copy_file(from, to, fs::copy_options::overwrite_existing);
        out.files.push_back(to);
      }
    }
  }

  // study.md: the table for a person, mechanism of every case
  const fs::path md = spec.out / "study.md";
  {
    std::ofstream f(md);
    f << "# Study " << spec.name << "\n\nStudy file: `" << spec.source_file << "`. Parameter `" << p.name
      << "` sets `" << p.key << "` = " << study_value_text(p.scale) << " x value. Seeds:";
    for (uint64_t s : spec.seeds) f << ' ' << s;
    f << ". Cases done: " << out.cases_done << " of " << rows.size() << ".\n";
    char buf[512];
    for (size_t s = 0; s < spec.series.size(); ++s) {
      f << "\n## " << spec.series[s].name << " (`" << spec.series[s].scene.filename().string() << "`)\n\n"
        << "| " << p.name << " | n | peak (MPa) | relative | bond failures | tensile share | mechanisms (by seed) |\n"
        << "|---|---|---|---|---|---|---|\n";
      for (const Point& pt : points) {
        if (pt.series != s) continue;
        std::string mech;
        for (const auto& m : pt.mechanisms) mech += (mech.empty() ? "" : ", ") + m;
        std::snprintf(buf, sizeof buf, "| %s | %zu | %.2f +- %.2f | %.1f %% +- %.1f | %.0f +- %.0f | %.2f | %s |\n",
                      study_value_text(pt.value).c_str(), pt.peak.n, pt.peak.mean * 1e-6, pt.peak.sd * 1e-6,
                      100 * pt.relative, 100 * pt.relative_sd, pt.breaks.mean, pt.breaks.sd,
                      pt.tensile_fraction.mean, mech.c_str());
        f << buf;
      }
    }
    f << "\nFigures: fig13_peak_strength.png, fig13_relative_strength.png, fig10_bond_failures.png";
    for (const auto& ser : spec.series)
      if (ser.crack_view) f << ", cracks_" << ser.name << "_front.png / _top.png (" << p.name << " = "
                            << study_value_text(ser.crack_view_value) << ", seed " << spec.seeds.front() << ")";
    f << ".\n";
  }
  out.files.push_back(md);
  return out;
}

}  // namespace gf
