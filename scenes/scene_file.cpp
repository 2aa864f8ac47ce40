// scene_file.cpp: the scene schema (one table of fields per section, used by both the reader
// and the writer), the reader with its checks, and the writer.
#include "scenes/scene_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <type_traits>
#include <vector>

#include <toml++/toml.h>

#include "scenes/grain_shape.hpp"
#include "scenes/input_file.hpp"
#include "scenes/joint_builder.hpp"

namespace gf {
namespace {

constexpr double kMm = 1e-3, kMpa = 1e6, kDeg = std::numbers::pi / 180.0;

enum class Rule { Any, Positive, NonNegative, OpenUnit, ClosedUnit, HalfOpenUnit, AtLeastOne, Angle90 };

const char* rule_text(Rule r) {
  switch (r) {
    case Rule::Positive:
      return "a number > 0";
    case Rule::NonNegative:
      return "a number >= 0";
    case Rule::OpenUnit:
      return "a number in (0, 1)";
    case Rule::ClosedUnit:
      return "a number in [0, 1]";
    case Rule::HalfOpenUnit:
      return "a number in [0, 1)";
    case Rule::AtLeastOne:
      return "a number >= 1";
    case Rule::Angle90:
      return "an angle in [0, 90) deg";
    default:
      return "a number";
  }
}

bool rule_holds(Rule r, double v) {
  if (!std::isfinite(v)) return false;
  switch (r) {
    case Rule::Positive:
      return v > 0.0;
    case Rule::NonNegative:
      return v >= 0.0;
    case Rule::OpenUnit:
      return v > 0.0 && v < 1.0;
    case Rule::ClosedUnit:
      return v >= 0.0 && v <= 1.0;
    case Rule::HalfOpenUnit:
      return v >= 0.0 && v < 1.0;
    case Rule::AtLeastOne:
      return v >= 1.0;
    case Rule::Angle90:
      return v >= 0.0 && v < 90.0;
    default:
      return true;
  }
}

// Where a key was set, for messages: "file:line".
struct Origin {
  std::string file;
  size_t line = 0;
  std::string text() const { return file + ":" + std::to_string(line); }
};

[[noreturn]] void fail(const Origin& o, const std::string& key, const std::string& what) {
  throw SceneError(o.text() + ": " + key + ": " + what);
}

Origin origin_of(const std::string& file, const toml::node& n) {
  return {file, static_cast<size_t>(n.source().begin.line)};
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

const char* si_unit_name(double unit) {
  return unit == kMm ? "m" : unit == kMpa ? "Pa" : unit == kDeg ? "rad" : "SI units";
}

// The value in SI units (file value times `unit`). The rule is checked on the file's value
// (the unit the key names), then the converted value must still be finite and, if the file's
// value is not zero, not zero: 1e305 MPa is inf Pa and 1e-322 mm is 0 m, and neither can run.
double read_number(const toml::node& n, const Origin& o, const std::string& key, Rule rule, double unit) {
  if (!n.is_number()) fail(o, key, std::string("expected ") + rule_text(rule) + ", got " + type_name(n));
  const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  std::ostringstream s;
  if (!rule_holds(rule, v)) {
    s << "expected " << rule_text(rule) << ", got " << v;
    fail(o, key, s.str());
  }
  const double si = v * unit;
  if (!std::isfinite(si) || (v != 0.0 && si == 0.0)) {
    s << "expected " << rule_text(rule) << " that stays within the double range in " << si_unit_name(unit)
      << ", got " << v << " (" << si << " " << si_unit_name(unit) << ")";
    fail(o, key, s.str());
  }
  return si;
}

// Shortest-trip formatting: v such that parsing v and multiplying by `unit` gives si exactly.
std::string format_number(double si, double unit) {
  double v = si / unit;
  for (int k = 0; k < 8 && v * unit != si; ++k) v = std::nextafter(v, (v * unit < si) ? 1e300 : -1e300);
  char buf[40];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;  // shortest text that parses to v
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string: quotes and backslashes escaped, control characters as \uXXXX, so that
// any string the reader accepted is written back as one the reader accepts.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// One key of a section, read into and written from a target (SceneDescription or JointSpec).
template <class T>
struct Field {
  std::string key;
  std::string doc;  // unit and meaning, for messages
  std::function<void(T&, const toml::node&, const Origin&, const std::string&)> read;
  std::function<std::string(const T&)> write;
  std::function<bool(const T&)> relevant = [](const T&) { return true; };
};

template <class T>
Field<T> number(std::string key, double unit, Rule rule, std::function<double&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    at(t) = read_number(n, o, k, rule, unit);
  };
  f.write = [=](const T& t) { return format_number(at(const_cast<T&>(t)), unit); };
  return f;
}

// An integer in [min, the largest value of I] (TOML integers are 64-bit signed, so a uint64_t
// key takes at most 2^63 - 1): a value beyond I's range is refused, never wrapped.
template <class T, class I>
Field<T> count(std::string key, int64_t min, std::function<I&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    const uint64_t max =
        std::min<uint64_t>(std::numeric_limits<I>::max(), std::numeric_limits<int64_t>::max());
    const std::string range =
        "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (!n.is_integer()) fail(o, k, range + ", got " + type_name(n));
    const int64_t v = n.as_integer()->get();
    if (v < min || static_cast<uint64_t>(v) > max) fail(o, k, range + ", got " + std::to_string(v));
    at(t) = static_cast<I>(v);
  };
  f.write = [=](const T& t) { return std::to_string(at(const_cast<T&>(t))); };
  return f;
}

template <class T>
Field<T> flag(std::string key, std::function<bool&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    if (!n.is_boolean()) fail(o, k, "expected true or false, got " + type_name(n));
    at(t) = n.as_boolean()->get();
  };
  f.write = [=](const T& t) { return std::string(at(const_cast<T&>(t)) ? "true" : "false"); };
  return f;
}

template <class T>
Field<T> text(std::string key, std::vector<std::string> choices, std::function<std::string&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + quote(c);
    if (!n.is_string())
      fail(o, k,
           "expected a string" + (choices.empty() ? "" : " (one of " + list + ")") + ", got " + type_name(n));
    const std::string v = n.as_string()->get();
    if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
      fail(o, k, "expected one of " + list + ", got " + quote(v));
    if (choices.empty() && v.empty()) fail(o, k, "expected a non-empty string");
    at(t) = v;
  };
  f.write = [=](const T& t) { return quote(at(const_cast<T&>(t))); };
  return f;
}

template <class T>
Field<T> vector3(std::string key, double unit, bool nonzero, std::function<Vec3&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(o, k, "expected an array of 3 numbers, got " + type_name(n));
    double v[3];
    for (size_t i = 0; i < 3; ++i) v[i] = read_number(*a->get(i), o, k, Rule::Any, unit);
    if (nonzero && v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) fail(o, k, "expected a non-zero vector");
    at(t) = {v[0], v[1], v[2]};
  };
  f.write = [=](const T& t) {
    const Vec3 v = at(const_cast<T&>(t));
    return "[" + format_number(v.x, unit) + ", " + format_number(v.y, unit) + ", " +
           format_number(v.z, unit) + "]";
  };
  return f;
}

template <class T>
Field<T> only_if(Field<T> f, std::type_identity_t<std::function<bool(const T&)>> when) {
  f.relevant = std::move(when);
  return f;
}

// A key whose string value names one of an enum's values: names[k] is E(k).
template <class T, class E, size_t N>
Field<T> choice(std::string key, std::array<const char*, N> names, std::function<E&(T&)> at) {
  Field<T> f;
  f.key = std::move(key);
  f.read = [=](T& t, const toml::node& n, const Origin& o, const std::string& k) {
    std::string list;
    for (const char* c : names) list += (list.empty() ? "" : ", ") + quote(c);
    const std::string got = n.is_string() ? quote(n.as_string()->get()) : type_name(n);
    if (n.is_string())
      for (size_t i = 0; i < N; ++i)
        if (n.as_string()->get() == names[i]) {
          at(t) = static_cast<E>(i);
          return;
        }
    fail(o, k, "expected one of " + list + ", got " + got);
  };
  f.write = [=](const T& t) { return quote(names[static_cast<size_t>(at(const_cast<T&>(t)))]); };
  return f;
}

// StiffnessConvention by name (ecs/materials.hpp order).
constexpr std::array<const char*, 2> kConventionNames = {"pfc5", "pfc4"};

using SceneField = Field<SceneDescription>;
using S = SceneDescription;

// A table of the scene: "grain", or "extensions.rate" for a table of the [extensions.*] group,
// which is off until given (enabled, null for the tables every scene has) and written only then.
struct Section {
  std::string name;
  std::vector<SceneField> fields;
  std::function<bool&(S&)> enabled = nullptr;
};

// The [extensions.*] tables: the model extensions (scenes/extension_laws.hpp).
std::vector<Section> extension_schema() {
  std::vector<Section> s;
  s.push_back({"extensions.rate",
               {
                   number<S>("strength_log_slope", 1.0, Rule::Any,
                             [](S& d) -> double& { return d.extensions.rate.strength_log_slope; }),
                   number<S>("stiffness_log_slope", 1.0, Rule::Any,
                             [](S& d) -> double& { return d.extensions.rate.stiffness_log_slope; }),
                   number<S>("reference_strain_rate_per_s", 1.0, Rule::Positive,
                             [](S& d) -> double& { return d.extensions.rate.reference_strain_rate; }),
                   number<S>("rate_scale", 1.0, Rule::Positive,
                             [](S& d) -> double& { return d.extensions.rate.rate_scale; }),
                   only_if(number<S>("nominal_strain_rate_per_s", 1.0, Rule::Positive,
                                     [](S& d) -> double& { return d.extensions.rate.nominal_strain_rate; }),
                           [](const S& d) { return d.extensions.rate.nominal_strain_rate > 0.0; }),
               },
               [](S& d) -> bool& { return d.extensions.rate.on; }});
  s.push_back({"extensions.temperature",
               {
                   number<S>("temperature_c", 1.0, Rule::Any,
                             [](S& d) -> double& { return d.extensions.temperature.temperature; }),
                   number<S>("reference_temperature_c", 1.0, Rule::Any,
                             [](S& d) -> double& { return d.extensions.temperature.reference_temperature; }),
                   number<S>("wlf_c1", 1.0, Rule::Positive,
                             [](S& d) -> double& { return d.extensions.temperature.wlf_c1; }),
                   number<S>("wlf_c2_k", 1.0, Rule::Positive,
                             [](S& d) -> double& { return d.extensions.temperature.wlf_c2; }),
               },
               [](S& d) -> bool& { return d.extensions.temperature.on; }});
  auto scatter_is = [](const char* name) {
    return [name](const S& d) { return d.extensions.heterogeneity.distribution == name; };
  };
  s.push_back(
      {"extensions.heterogeneity",
       {
           text<S>("distribution", {"weibull", "gaussian"},
                   [](S& d) -> std::string& { return d.extensions.heterogeneity.distribution; }),
           only_if(number<S>("weibull_modulus", 1.0, Rule::Positive,
                             [](S& d) -> double& { return d.extensions.heterogeneity.weibull_modulus; }),
                   scatter_is("weibull")),
           only_if(number<S>("sd_ratio", 1.0, Rule::NonNegative,
                             [](S& d) -> double& { return d.extensions.heterogeneity.sd_ratio; }),
                   scatter_is("gaussian")),
           count<S, uint64_t>("seed", 0, [](S& d) -> uint64_t& { return d.extensions.heterogeneity.seed; }),
       },
       [](S& d) -> bool& { return d.extensions.heterogeneity.on; }});
  s.push_back({"extensions.seating",
               {
                   number<S>("closure_mm", kMm, Rule::NonNegative,
                             [](S& d) -> double& { return d.extensions.seating.closure; }),
                   only_if(number<S>("toe_softness", 1.0, Rule::HalfOpenUnit,
                                     [](S& d) -> double& { return d.extensions.seating.softness; }),
                           [](const S& d) { return d.extensions.seating.softness > 0.0; }),
               },
               [](S& d) -> bool& { return d.extensions.seating.on; }});
  return s;
}

const std::vector<Section>& scene_schema() {
  static const std::vector<Section> schema = [] {
    std::vector<Section> s;
    auto shape_is = [](std::initializer_list<const char*> names) {
      std::vector<std::string> v(names.begin(), names.end());
      return [v](const S& d) { return std::find(v.begin(), v.end(), d.grain.shape) != v.end(); };
    };
    s.push_back(
        {"grain",
         {
             text<S>("shape", {"hex_prism", "cylinder", "box", "mesh", "lattice"},
                     [](S& d) -> std::string& { return d.grain.shape; }),
             only_if(
                 number<S>("height_mm", kMm, Rule::Positive, [](S& d) -> double& { return d.grain.height; }),
                 shape_is({"hex_prism", "cylinder"})),
             only_if(number<S>("side_mm", kMm, Rule::Positive, [](S& d) -> double& { return d.grain.side; }),
                     shape_is({"hex_prism"})),
             only_if(
                 number<S>("radius_mm", kMm, Rule::Positive, [](S& d) -> double& { return d.grain.radius; }),
                 shape_is({"cylinder"})),
             only_if(vector3<S>("size_mm", kMm, true, [](S& d) -> Vec3& { return d.grain.box_size; }),
                     shape_is({"box"})),
             only_if(flag<S>("perforated", [](S& d) -> bool& { return d.grain.perforated; }),
                     shape_is({"hex_prism"})),
             only_if(number<S>("hole_diameter_mm", kMm, Rule::Positive,
                               [](S& d) -> double& { return d.grain.hole_diameter; }),
                     [](const S& d) { return d.grain.perforated; }),
             only_if(number<S>("hole_circle_radius_mm", kMm, Rule::Positive,
                               [](S& d) -> double& { return d.grain.hole_circle_radius; }),
                     [](const S& d) { return d.grain.perforated; }),
             only_if(number<S>("hole_angle_deg", kDeg, Rule::Any,
                               [](S& d) -> double& { return d.grain.hole_angle; }),
                     [](const S& d) { return d.grain.perforated; }),
             only_if(text<S>("mesh_file", {}, [](S& d) -> std::string& { return d.grain.mesh_file; }),
                     shape_is({"mesh"})),
             only_if(number<S>("mesh_voxel_mm", kMm, Rule::NonNegative,
                               [](S& d) -> double& { return d.grain.mesh_voxel; }),
                     shape_is({"mesh"})),
             only_if(
                 count<S, uint32_t>("lattice_nx", 1, [](S& d) -> uint32_t& { return d.grain.lattice_nx; }),
                 shape_is({"lattice"})),
             only_if(
                 count<S, uint32_t>("lattice_ny", 1, [](S& d) -> uint32_t& { return d.grain.lattice_ny; }),
                 shape_is({"lattice"})),
             only_if(
                 count<S, uint32_t>("lattice_nz", 2, [](S& d) -> uint32_t& { return d.grain.lattice_nz; }),
                 shape_is({"lattice"})),
         }});
    s.push_back(
        {"packing",
         {
             number<S>("radius_min_mm", kMm, Rule::Positive,
                       [](S& d) -> double& { return d.packing.radius_min; }),
             only_if(number<S>("radius_ratio", 1.0, Rule::AtLeastOne,
                               [](S& d) -> double& { return d.packing.radius_ratio; }),
                     [](const S& d) { return d.grain.shape != "lattice"; }),
             only_if(number<S>("porosity", 1.0, Rule::OpenUnit,
                               [](S& d) -> double& { return d.packing.porosity; }),
                     [](const S& d) { return d.grain.shape != "lattice"; }),
             only_if(text<S>("porosity_definition", {"mean_radius", "ball_volume"},
                             [](S& d) -> std::string& { return d.packing.porosity_definition; }),
                     [](const S& d) { return d.grain.shape != "lattice"; }),
             count<S, uint64_t>("seed", 0, [](S& d) -> uint64_t& { return d.packing.seed; }),
             number<S>("bond_gap_ratio", 1.0, Rule::NonNegative,
                       [](S& d) -> double& { return d.packing.bond_gap; }),
             number<S>("equilibrium_ratio", 1.0, Rule::OpenUnit,
                       [](S& d) -> double& { return d.packing.equilibrium_ratio; }),
             count<S, uint64_t>("max_settle_steps", 0,
                                [](S& d) -> uint64_t& { return d.packing.max_settle_steps; }),
             count<S, uint64_t>("settle_stall_steps", 0,
                                [](S& d) -> uint64_t& { return d.packing.settle_stall_steps; }),
             count<S, uint32_t>("min_contacts", 0, [](S& d) -> uint32_t& { return d.packing.min_contacts; }),
             number<S>("modulus_mpa", kMpa, Rule::NonNegative,
                       [](S& d) -> double& { return d.packing.modulus; }),
             number<S>("stiffness_ratio", 1.0, Rule::NonNegative,
                       [](S& d) -> double& { return d.packing.stiffness_ratio; }),
             number<S>("isotropic_stress_mpa", kMpa, Rule::NonNegative,
                       [](S& d) -> double& { return d.packing.isotropic_stress; }),
             only_if(number<S>("end_margin_mm", kMm, Rule::NonNegative,
                               [](S& d) -> double& { return d.packing.end_margin; }),
                     [](const S& d) { return d.grain.shape != "lattice"; }),
         }});
    s.push_back({"material",
                 {
                     number<S>("density_kg_m3", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.materials.density; }),
                     number<S>("contact_modulus_mpa", kMpa, Rule::Positive,
                               [](S& d) -> double& { return d.materials.contact.modulus; }),
                     number<S>("contact_stiffness_ratio", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.materials.contact.stiffness_ratio; }),
                     choice<S, StiffnessConvention>(
                         "stiffness_convention", kConventionNames,
                         [](S& d) -> StiffnessConvention& { return d.materials.contact.convention; }),
                     number<S>("friction", 1.0, Rule::NonNegative,
                               [](S& d) -> double& { return d.materials.contact.friction; }),
                     number<S>("bond_modulus_mpa", kMpa, Rule::Positive,
                               [](S& d) -> double& { return d.materials.bond.modulus; }),
                     number<S>("bond_stiffness_ratio", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.materials.bond.stiffness_ratio; }),
                     number<S>("bond_radius_multiplier", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.materials.bond.radius_multiplier; }),
                     number<S>("bond_tensile_strength_mpa", kMpa, Rule::Positive,
                               [](S& d) -> double& { return d.materials.bond.tensile_strength; }),
                     number<S>("bond_cohesion_mpa", kMpa, Rule::Positive,
                               [](S& d) -> double& { return d.materials.bond.cohesion; }),
                     number<S>("bond_friction_angle_deg", kDeg, Rule::Angle90,
                               [](S& d) -> double& { return d.materials.bond.friction_angle; }),
                     number<S>("bond_moment_factor", 1.0, Rule::ClosedUnit,
                               [](S& d) -> double& { return d.materials.bond.moment_factor; }),
                 }});
    s.push_back({"platens",
                 {
                     number<S>("modulus_mpa", kMpa, Rule::Positive,
                               [](S& d) -> double& { return d.materials.wall.modulus; }),
                     number<S>("stiffness_ratio", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.materials.wall.stiffness_ratio; }),
                     number<S>("friction", 1.0, Rule::NonNegative,
                               [](S& d) -> double& { return d.materials.wall.friction; }),
                     choice<S, StiffnessConvention>(
                         "stiffness_convention", kConventionNames,
                         [](S& d) -> StiffnessConvention& { return d.materials.wall.convention; }),
                     only_if(number<S>("normal_stiffness_n_per_m", 1.0, Rule::NonNegative,
                                       [](S& d) -> double& { return d.materials.wall.normal_stiffness; }),
                             [](const S& d) {
                               return d.materials.wall.convention == StiffnessConvention::Pfc4BallSeries;
                             }),
                 }});
    s.push_back({"loading",
                 {
                     number<S>("platen_speed_m_s", 1.0, Rule::Positive,
                               [](S& d) -> double& { return d.loading.platen_speed; }),
                     number<S>("max_strain", 1.0, Rule::OpenUnit,
                               [](S& d) -> double& { return d.loading.max_strain; }),
                     number<S>("post_peak_fraction", 1.0, Rule::HalfOpenUnit,
                               [](S& d) -> double& { return d.loading.post_peak_fraction; }),
                     number<S>("density_scaling", 1.0, Rule::AtLeastOne,
                               [](S& d) -> double& { return d.loading.density_scaling; }),
                     number<S>("local_damping", 1.0, Rule::HalfOpenUnit,
                               [](S& d) -> double& { return d.loading.local_damping; }),
                     number<S>("timestep_safety_factor", 1.0, Rule::OpenUnit,
                               [](S& d) -> double& { return d.loading.timestep_safety_factor; }),
                 }});
    s.push_back({"output",
                 {
                     text<S>("folder", {}, [](S& d) -> std::string& { return d.output.folder; }),
                     count<S, uint64_t>("history_every_steps", 1,
                                        [](S& d) -> uint64_t& { return d.output.history_every; }),
                     flag<S>("vtk", [](S& d) -> bool& { return d.output.vtk; }),
                     flag<S>("plots", [](S& d) -> bool& { return d.output.plots; }),
                 }});
    for (Section& e : extension_schema()) s.push_back(std::move(e));
    return s;
  }();
  return schema;
}

using J = JointSpec;

const std::vector<Field<J>>& joint_schema() {
  static const std::vector<Field<J>> schema = {
      text<J>("name", {}, [](J& j) -> std::string& { return j.name; }),
      vector3<J>("point_mm", kMm, false, [](J& j) -> Vec3& { return j.point; }),
      vector3<J>("normal", 1.0, true, [](J& j) -> Vec3& { return j.normal; }),
      text<J>("extent", {"infinite", "disc", "rectangle"}, [](J& j) -> std::string& { return j.extent; }),
      only_if(number<J>("radius_mm", kMm, Rule::Positive, [](J& j) -> double& { return j.radius; }),
              [](const J& j) { return j.extent == "disc"; }),
      only_if(vector3<J>("axis_u", 1.0, true, [](J& j) -> Vec3& { return j.axis_u; }),
              [](const J& j) { return j.extent == "rectangle"; }),
      only_if(number<J>("half_u_mm", kMm, Rule::Positive, [](J& j) -> double& { return j.half_u; }),
              [](const J& j) { return j.extent == "rectangle"; }),
      only_if(number<J>("half_v_mm", kMm, Rule::Positive, [](J& j) -> double& { return j.half_v; }),
              [](const J& j) { return j.extent == "rectangle"; }),
      number<J>("activated_ratio", 1.0, Rule::ClosedUnit, [](J& j) -> double& { return j.activated_ratio; }),
      flag<J>("open", [](J& j) -> bool& { return j.open; }),
      number<J>("zone_thickness_mm", kMm, Rule::NonNegative, [](J& j) -> double& { return j.thickness; }),
      count<J, uint64_t>("seed", 0, [](J& j) -> uint64_t& { return j.seed; }),
      number<J>("normal_stiffness_pa_m", 1.0, Rule::NonNegative,
                [](J& j) -> double& { return j.normal_stiffness; }),
      number<J>("shear_stiffness_pa_m", 1.0, Rule::NonNegative,
                [](J& j) -> double& { return j.shear_stiffness; }),
      number<J>("friction", 1.0, Rule::NonNegative, [](J& j) -> double& { return j.friction; }),
      number<J>("dilation_deg", kDeg, Rule::Angle90, [](J& j) -> double& { return j.dilation; }),
  };
  return schema;
}

// Keys that must be given somewhere in the extends chain, by condition.
struct Requirement {
  std::string key;
  std::function<bool(const S&)> when;
};

const std::vector<Requirement>& required_keys() {
  static const std::vector<Requirement> r = {
      {"grain.shape", [](const S&) { return true; }},
      {"grain.height_mm",
       [](const S& d) { return d.grain.shape == "hex_prism" || d.grain.shape == "cylinder"; }},
      {"grain.side_mm", [](const S& d) { return d.grain.shape == "hex_prism"; }},
      {"grain.radius_mm", [](const S& d) { return d.grain.shape == "cylinder"; }},
      {"grain.size_mm", [](const S& d) { return d.grain.shape == "box"; }},
      {"grain.mesh_file", [](const S& d) { return d.grain.shape == "mesh"; }},
      {"grain.hole_diameter_mm", [](const S& d) { return d.grain.perforated; }},
      {"grain.hole_circle_radius_mm", [](const S& d) { return d.grain.perforated; }},
      {"packing.radius_min_mm", [](const S&) { return true; }},
      {"packing.radius_ratio", [](const S& d) { return d.grain.shape != "lattice"; }},
      {"packing.porosity", [](const S& d) { return d.grain.shape != "lattice"; }},
      {"extensions.rate.reference_strain_rate_per_s", [](const S& d) { return d.extensions.rate.on; }},
      {"extensions.temperature.temperature_c", [](const S& d) { return d.extensions.temperature.on; }},
      {"extensions.temperature.reference_temperature_c",
       [](const S& d) { return d.extensions.temperature.on; }},
      {"extensions.heterogeneity.weibull_modulus",
       [](const S& d) {
         return d.extensions.heterogeneity.on && d.extensions.heterogeneity.distribution == "weibull";
       }},
      {"extensions.heterogeneity.sd_ratio",
       [](const S& d) {
         return d.extensions.heterogeneity.on && d.extensions.heterogeneity.distribution == "gaussian";
       }},
      {"extensions.seating.closure_mm", [](const S& d) { return d.extensions.seating.on; }},
  };
  return r;
}

// State of one load: where each key was set (across the extends chain) and the files on the
// chain (to catch cycles).
struct Reader {
  S scene;
  std::map<std::string, Origin> where;
  std::vector<Origin> joint_where;
  std::vector<std::map<std::string, Origin>> joint_keys;  // key -> where it was set
  std::set<std::string> active;
  size_t files_read = 0;

  void apply_file(const std::filesystem::path& file);
  void apply_text(std::string_view text, const std::string& name, const std::filesystem::path& dir);
  void apply_table(const toml::table& root, const std::string& name, const std::filesystem::path& dir);
  void apply_section(const std::string& key, const toml::node& node, const std::string& name,
                     const std::filesystem::path& dir);
  void finish(const std::string& top);
};

// A scene and its bases read at most this many files (repeats counted): a chain of bases that
// each list the same base many times would otherwise grow exponentially.
constexpr size_t kMaxSceneFiles = 256;

void Reader::apply_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(file, ec).string();
  if (active.count(canonical)) throw SceneError(file.string() + ": extends itself (cycle)");
  if (++files_read > kMaxSceneFiles)
    throw SceneError(file.string() + ": the extends chain reads more than " + std::to_string(kMaxSceneFiles) +
                     " files (expected a short chain of base scenes)");
  std::string why;
  const std::optional<std::string> text = read_input_file(file, kMaxTextInputBytes, "a TOML scene file", why);
  if (!text) throw SceneError(file.string() + ": cannot open the scene file: " + why);
  active.insert(canonical);
  apply_text(*text, file.string(), file.parent_path());
  active.erase(canonical);
}

void Reader::apply_text(std::string_view text, const std::string& name, const std::filesystem::path& dir) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw SceneError(name + ":" + std::to_string(e.source().begin.line) +
                     ": TOML syntax: " + std::string(e.description()));
  }
  apply_table(root, name, dir);
}

void Reader::apply_table(const toml::table& root, const std::string& name, const std::filesystem::path& dir) {
  if (const toml::node* ext = root.get("extends")) {  // bases first, in order
    const Origin o = origin_of(name, *ext);
    std::vector<std::string> bases;
    if (ext->is_string())
      bases.push_back(ext->as_string()->get());
    else if (const toml::array* a = ext->as_array()) {
      for (const auto& e : *a) {
        if (!e.is_string()) fail(o, "extends", "expected a file name string or an array of them");
        bases.push_back(e.as_string()->get());
      }
    } else
      fail(o, "extends", "expected a file name string or an array of them, got " + type_name(*ext));
    for (const auto& b : bases) {
      const std::filesystem::path p =
          std::filesystem::path(b).is_absolute() ? std::filesystem::path(b) : dir / b;
      try {
        apply_file(p);
      } catch (const SceneError& e) {
        throw SceneError(std::string(e.what()) + " (extended from " + o.text() + ")");
      }
    }
  }
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    const Origin o = origin_of(name, node);
    if (key == "extends") continue;
    if (key == "name") {
      if (!node.is_string() || !is_plain_file_name(node.as_string()->get()))
        fail(o, key,
             "expected a plain file name (the default output folder is runs/<name>): non-empty, "
             "no '/' or '\\', not \".\" or \"..\", no control characters");
      scene.name = node.as_string()->get();
      where[key] = o;
      continue;
    }
    if (key == "joint") {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables()) fail(o, key, "expected [[joint]] tables");
      for (const auto& e : *a) {
        JointSpec j;
        j.name = "joint" + std::to_string(scene.joints.size() + 1);
        std::map<std::string, Origin> seen;
        const Origin jo = origin_of(name, e);
        for (const auto& [jk, jn] : *e.as_table()) {
          const std::string sub(jk.str());
          const std::string full = "joint." + sub;
          const auto& fs = joint_schema();
          auto it = std::find_if(fs.begin(), fs.end(), [&](const auto& f) { return f.key == sub; });
          if (it == fs.end()) fail(origin_of(name, jn), full, "unknown key in [[joint]]");
          it->read(j, jn, origin_of(name, jn), full);
          seen[sub] = origin_of(name, jn);
        }
        for (const char* req : {"point_mm", "normal", "activated_ratio"})
          if (!seen.count(req)) fail(jo, std::string("joint.") + req, "missing required key in [[joint]]");
        scene.joints.push_back(j);
        joint_where.push_back(jo);
        joint_keys.push_back(seen);
      }
      continue;
    }
    if (key == "extensions") {  // the group of [extensions.*] tables
      const toml::table* t = node.as_table();
      if (!t) fail(o, key, "expected [extensions.<name>] tables, got " + type_name(node));
      for (const auto& [ek, en] : *t) apply_section(key + "." + std::string(ek.str()), en, name, dir);
      continue;
    }
    apply_section(key, node, name, dir);
  }
}

// One table of the schema (key "grain", or "extensions.rate") and its keys.
void Reader::apply_section(const std::string& key, const toml::node& node, const std::string& name,
                           const std::filesystem::path& dir) {
  const Origin o = origin_of(name, node);
  const auto& schema = scene_schema();
  auto sec = std::find_if(schema.begin(), schema.end(), [&](const Section& s) { return s.name == key; });
  if (sec == schema.end()) fail(o, key, "unknown key or section");
  const toml::table* t = node.as_table();
  if (!t) fail(o, key, "expected a [" + key + "] table, got " + type_name(node));
  if (sec->enabled) {  // an extension's table switches it on; its missing keys are told here
    sec->enabled(scene) = true;
    where[key] = o;
  }
  for (const auto& [fk, fn] : *t) {
    const std::string sub(fk.str());
    const std::string full = key + "." + sub;
    auto f =
        std::find_if(sec->fields.begin(), sec->fields.end(), [&](const auto& x) { return x.key == sub; });
    if (f == sec->fields.end()) fail(origin_of(name, fn), full, "unknown key in [" + key + "]");
    f->read(scene, fn, origin_of(name, fn), full);
    where[full] = origin_of(name, fn);
    if (full == "grain.mesh_file" && std::filesystem::path(scene.grain.mesh_file).is_relative())
      scene.grain.mesh_file = (dir / scene.grain.mesh_file).lexically_normal().string();
  }
}

// Checks that need several keys: requirements, the scaled density, shape geometry, ball size,
// joint placement, the temperature shift.
void Reader::finish(const std::string& top) {
  const Origin top_origin{top, 1};
  auto at = [&](const std::string& key) { return where.count(key) ? where.at(key) : top_origin; };
  for (const auto& r : required_keys())  // told at the key's extension table, else the file
    if (r.when(scene) && !where.count(r.key))
      fail(at(r.key.substr(0, r.key.rfind('.'))), r.key, "missing required key");
  if (scene.extensions.temperature.on) {
    const TemperatureExtension& t = scene.extensions.temperature;
    const double shifted = t.wlf_c2 + t.temperature - t.reference_temperature;
    const std::string key = "extensions.temperature.temperature_c";
    if (!(shifted > 0.0))
      fail(at(key), key,
           "expected wlf_c2_k + temperature_c - reference_temperature_c > 0 (the WLF "
           "shift is undefined there), got " +
               format_number(shifted, 1.0));
    if (!(std::fabs(t.wlf_c1 * (t.temperature - t.reference_temperature) / shifted) <= 300.0))
      fail(at(key), key, "expected a WLF shift |log10 a_T| <= 300 (a_T a finite number)");
  }
  if (!std::isfinite(scene.materials.density * scene.loading.density_scaling))  // the scaled masses
    fail(at("loading.density_scaling"), "loading.density_scaling",
         "expected density_kg_m3 x density_scaling within the double range, got " +
             format_number(scene.materials.density, 1.0) + " x " +
             format_number(scene.loading.density_scaling, 1.0));
  const auto& g = scene.grain;
  Vec3 lo, hi;
  if (g.shape == "lattice") {
    const double d = 2.0 * scene.packing.radius_min;
    lo = {0, 0, 0};
    hi = {d * g.lattice_nx, d * g.lattice_ny, d * g.lattice_nz};
  } else if (g.shape == "mesh") {
    lo = {-1e300, -1e300, -1e300};  // known only once the mesh is read
    hi = {1e300, 1e300, 1e300};
  } else {
    GrainShape shape;
    try {
      shape = make_grain_shape(g);
    } catch (const std::invalid_argument& e) {
      fail(at(g.perforated ? "grain.hole_diameter_mm" : "grain.shape"), "grain", e.what());
    }
    lo = shape.lo;
    hi = shape.hi;
    if (!balls_fit(shape, scene.packing.radius_min * scene.packing.radius_ratio))
      fail(at("packing.radius_min_mm"), "packing.radius_min_mm", kBallsTooLarge);
  }
  for (size_t k = 0; k < scene.joints.size(); ++k) {  // the plane must cut the grain's box
    const JointSpec& j = scene.joints[k];
    if (j.extent == "disc" && !joint_keys[k].count("radius_mm"))
      fail(joint_where[k], "joint.radius_mm", "missing required key for extent = \"disc\"");
    if (j.extent == "rectangle")
      for (const char* req : {"axis_u", "half_u_mm", "half_v_mm"})
        if (!joint_keys[k].count(req))
          fail(joint_where[k], std::string("joint.") + req,
               "missing required key for extent = \"rectangle\"");
    try {  // the builder's own checks, so that check refuses what run would
      joint_geometry(j);
    } catch (const JointSpecError& e) {
      const auto it = joint_keys[k].find(e.key);
      fail(it != joint_keys[k].end() ? it->second : joint_where[k], "joint." + e.key, e.what());
    }
    if (g.shape == "mesh") continue;
    double smin = 1e300, smax = -1e300;
    for (int c = 0; c < 8; ++c) {
      const Vec3 x{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
      const double s = dot(x - j.point, j.normal);
      smin = std::min(smin, s);
      smax = std::max(smax, s);
    }
    if (smin >= 0.0 || smax <= 0.0)
      fail(joint_where[k], "joint.point_mm", "the plane of joint '" + j.name + "' misses the grain");
  }
  if (!where.count("output.folder")) scene.output.folder = "runs/" + scene.name;
  scene.source_file = top;
}

}  // namespace

bool is_plain_file_name(std::string_view name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return c == '/' || c == '\\' || u < 0x20 || u == 0x7f;
  });
}

SceneDescription load_scene_file(const std::filesystem::path& file) {
  Reader r;
  r.apply_file(file);
  r.finish(file.string());
  return r.scene;
}

SceneDescription parse_scene_text(std::string_view text, const std::string& name,
                                  const std::filesystem::path& dir) {
  Reader r;
  r.apply_text(text, name, dir);
  r.finish(name);
  return r.scene;
}

void check_scene(const SceneDescription& scene) { parse_scene_text(write_scene(scene), "(resolved scene)"); }

std::string write_scene(const SceneDescription& scene) {
  std::ostringstream out;
  out << "# grainfrac scene (written by grainfrac; schema: scenes/README.md)\n";
  out << "name = " << quote(scene.name) << "\n";
  for (const Section& sec : scene_schema()) {
    if (sec.enabled && !sec.enabled(const_cast<S&>(scene))) continue;
    out << "\n[" << sec.name << "]\n";
    for (const auto& f : sec.fields)
      if (f.relevant(scene)) out << f.key << " = " << f.write(scene) << "\n";
  }
  for (const JointSpec& j : scene.joints) {
    out << "\n[[joint]]\n";
    for (const auto& f : joint_schema())
      if (f.relevant(j)) out << f.key << " = " << f.write(j) << "\n";
  }
  return out.str();
}

SceneDescription paper_intact_scene() {
  SceneDescription s;  // scene.hpp and materials.hpp defaults are the paper's Tab. 1 and Tab. 3
  s.name = "paper-intact";
  s.output.folder = "runs/paper-intact";
  s.loading.density_scaling = 100.0;        // quasi-static: changes E and peak < 2 % (test_uniaxial)
  s.packing.isotropic_stress = 0.1e6;       // P&C 2004 sigma0
  s.packing.max_settle_steps = 4000;        // the creep at sigma0 cut short (README "Specimen genesis")
  s.loading.timestep_safety_factor = 0.95;  // 16 % fewer steps (README "Fewer steps")
  s.materials.contact.convention = StiffnessConvention::Pfc4BallSeries;  // the paper's PFC 4
  s.materials.wall.convention = StiffnessConvention::Pfc4BallSeries;     // rigid platens
  s.source_file = "(built-in paper-intact)";
  return s;
}

}  // namespace gf
