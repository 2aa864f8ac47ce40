// case_summary.cpp: the keys of summary.json, in one field list (summary_fields) that Writer and
// Reader walk. Objects are written with sorted keys (nlohmann::json's default), so the order of
// the list is the order a person reads, not the order in the file.
#include "tools/io/case_summary.hpp"

#include <cmath>
#include <fstream>

#include "tools/io/output_files.hpp"

namespace gf {

// The names summary.json gives genesis's stages and how each ended (read back by the same table).
NLOHMANN_JSON_SERIALIZE_ENUM(GenesisStage, {{GenesisStage::Expansion, "expansion"},
                                            {GenesisStage::Settle, "settle"},
                                            {GenesisStage::StressStep, "stress_step"},
                                            {GenesisStage::StressSettle, "stress_settle"},
                                            {GenesisStage::CarveRelax, "carve_relax"},
                                            {GenesisStage::FloaterRelax, "floater_relax"},
                                            {GenesisStage::BondRelax, "bond_relax"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SettleEnd, {{SettleEnd::Fixed, "fixed"},
                                         {SettleEnd::Threshold, "threshold"},
                                         {SettleEnd::Stalled, "stalled"},
                                         {SettleEnd::StepCap, "step cap"}})

namespace {

using nlohmann::json;

// Puts each field into a JSON object.
struct Writer {
  json& j;
  template <class T>
  void operator()(const char* key, const T& value) {
    j[key] = value;
  }
  void if_positive(const char* key, double value) {
    if (value > 0.0) j[key] = value;
  }
  // A measured value that may not exist (NaN: a failed fit): null, never a made-up number.
  void number_or_null(const char* key, double value) {
    j[key] = std::isfinite(value) ? json(value) : json(nullptr);
  }
  void note(const char* key, const std::string& text) { j[key] = text; }  // a description
  template <class Fields>
  void object(const char* key, Fields&& fields) {
    Writer inner{j[key] = json::object()};
    fields(inner);
  }
  template <class Item, class Fields>
  void array(const char* key, const std::vector<Item>& items, Fields&& fields) {
    json& a = j[key] = json::array();
    for (const Item& item : items) {
      Writer inner{a.emplace_back(json::object())};
      fields(inner, item);
    }
  }
};

// Takes each field from a JSON object; a missing key leaves the field as it is.
struct Reader {
  const json& j;
  template <class T>
  void operator()(const char* key, T& value) {
    if (j.contains(key)) j.at(key).get_to(value);
  }
  void if_positive(const char* key, double& value) { (*this)(key, value); }
  void number_or_null(const char* key, double& value) {
    if (!j.contains(key)) return;
    if (j.at(key).is_null())
      value = std::nan("");
    else
      j.at(key).get_to(value);
  }
  void note(const char*, const std::string&) {}
  template <class Fields>
  void object(const char* key, Fields&& fields) {
    if (!j.contains(key)) return;
    Reader inner{j.at(key)};
    fields(inner);
  }
  template <class Item, class Fields>
  void array(const char* key, std::vector<Item>& items, Fields&& fields) {
    if (!j.contains(key)) return;
    for (const json& e : j.at(key).get_ref<const json::array_t&>()) {
      Reader inner{e};
      fields(inner, items.emplace_back());
    }
  }
};

// Every key of summary.json. S is CaseSummary (reading) or const CaseSummary (writing).
template <class Io, class S>
void summary_fields(Io& io, S& s) {
  io("version", s.version);
  io("scene_hash", s.scene_hash);
  io.object("scene", [&](auto& o) {
    o("name", s.scene.name);
    o("source", s.scene.source);
    o("seed", s.scene.seed);
    o.note("file", "scene.toml");
  });
  io.object("specimen", [&](auto& o) {
    auto& sp = s.specimen;
    auto& g = sp.genesis;
    o("shape", sp.shape);
    o("balls", g.balls);
    o("bonds", g.bonds);
    o("area_m2", sp.area);
    o("volume_m3", sp.volume);
    o("balls_placed", g.balls_placed);
    o("balls_carved", g.balls_carved);
    o("floaters_found", g.floaters_found);
    o("floaters_removed", g.floaters_removed);
    o("porosity_ball_volume", g.porosity_ball_volume);
    o("porosity_mean_radius", g.porosity_mean_radius);
    o("coordination", g.coordination);
    o("bonds_per_ball", g.bonds_per_ball);
    o("locked_in_stress_Pa", g.locked_in_stress);
    o("installed_stress_Pa", g.installed_stress);
    o("radius_scale", g.radius_scale);
    o("residual_stress_Pa", g.residual_stress);
    o("unbalanced_ratio", g.unbalanced_ratio);
    o("settled", g.settled);
    o("settle_end", g.settle_end);
    o("genesis_steps", g.steps);
    o.array("genesis_steps_by_phase", g.phases, [](auto& ph, auto& phase) {
      ph("phase", phase.stage);
      ph("steps", phase.steps);
      ph("end", phase.end);
      ph("unbalanced_ratio", phase.unbalanced_ratio);
      ph("mean_stress_Pa", phase.mean_stress);
    });
    o.if_positive("analytic_young_modulus_Pa", sp.analytic_young);
    o.if_positive("analytic_young_modulus_gauge_Pa", sp.analytic_young_gauge);
  });
  io.array("joints", s.joints, [](auto& o, auto& jt) {
    o("name", jt.name);
    o("crossing_bonds", jt.crossing_bonds);
    o("activated", jt.activated);
  });
  io.object("test", [&](auto& o) {
    auto& t = s.test;
    o("platen_speed_m_per_s", t.platen_speed);
    o("area_m2", t.area);
    o("initial_height_m", t.initial_height);
    o("stop_reason", t.stop_reason);
    o("steps", t.steps);
    o("dt_s", t.dt);
    o("density_scaling", t.density_scaling);
    o.note("lateral_strain", "mean (r - r0)/r0 of the outer-quarter ring, middle third");
    o.note("axial_strain", "platen separation");
    o.note("gauge_axial_strain", "least-squares -du/dz0 over the balls of the middle third");
  });
  io.object("results", [&](auto& o) {
    auto& r = s.results;
    o.number_or_null("young_modulus_Pa", r.elastic.young);
    o.number_or_null("poisson_ratio", r.elastic.poisson);
    o.number_or_null("young_fit_r2", r.elastic.r2);
    o.number_or_null("young_modulus_gauge_Pa", r.elastic.young_gauge);
    o.number_or_null("poisson_ratio_gauge", r.elastic.poisson_gauge);
    o.note("fit_window", "least squares, 20-50 % of peak, pre-peak");
    o.note("fit_status", r.elastic.valid() ? "ok" : "failed");
    o("fit_reason", r.elastic.failure);
    o("fit_points", r.elastic.points);
    o("peak_stress_Pa", r.peak_stress);
    o("strain_at_peak", r.strain_at_peak);
    o("tensile_breaks", r.tensile_breaks);
    o("shear_breaks", r.shear_breaks);
    o("breaks_at_peak", r.breaks_at_peak);
    o("cracks", r.cracks);
  });
  io.object("phases", [&](auto& o) {
    const auto mark = [](auto& m, auto& phase) {
      m("found", phase.found);
      m("axial_strain", phase.strain);
      m("stress_Pa", phase.stress);
      m("stress_ratio", phase.stress_ratio);
    };
    o.object("initiation", [&](auto& m) { mark(m, s.phases.initiation); });
    o.object("stable", [&](auto& m) { mark(m, s.phases.stable); });
    o.object("unstable", [&](auto& m) { mark(m, s.phases.unstable); });
    o("end_stress_ratio", s.phases.end_stress_ratio);
  });
  io.object("mechanism", [&](auto& o) {
    auto& m = s.mechanism;
    o("name", m.name);
    o("reason", m.reason);
    o("tensile_fraction", m.tensile_fraction);
    o("middle_fraction", m.middle_fraction);
    o("plane_found", m.plane.found);
    o("plane_angle_to_axis_deg", m.plane.angle_to_axis_deg);
    o("plane_concentration", m.plane.concentration);
  });
  io.object("wall_time_s", [&](auto& o) {
    o("genesis", s.wall_time.genesis);
    o("test", s.wall_time.test);
    o("total", s.wall_time.total);
  });
  io.array("plots", s.plots, [](auto& o, auto& p) {
    o("png", p.png);
    o("rendered", p.rendered);
    o("message", p.message);
  });
}

}  // namespace

void to_json(json& j, const CaseSummary& s) {
  j = json::object();
  Writer w{j};
  summary_fields(w, s);
}

void from_json(const json& j, CaseSummary& s) {
  j.get_ref<const json::object_t&>();  // throws type_error for anything but an object
  Reader r{j};
  summary_fields(r, s);
}

void write_case_summary(const std::filesystem::path& folder, const CaseSummary& s) {
  write_json(folder / "summary.json", json(s));
}

std::optional<CaseSummary> read_case_summary(const std::filesystem::path& folder) {
  std::ifstream in(folder / "summary.json");
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (!j.is_object() || !j.contains("results") || !j["results"].is_object() ||
        !j["results"].contains("peak_stress_Pa") || !j["results"]["peak_stress_Pa"].is_number())
      return std::nullopt;
    return j.get<CaseSummary>();
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace gf
