// output_files.cpp: CSV, JSON and text writers (full double precision, '.' decimal point).
#include "tools/io/output_files.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace gf {
namespace {

std::ostringstream table_stream() {
  std::ostringstream out;
  out << std::setprecision(17);
  return out;
}

// The path ("results.young_modulus_Pa", "runs[3]") of the first non-finite number, or "".
std::string first_non_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? "" : (path.empty() ? "(document)" : path);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      std::string found = first_non_finite(value, path.empty() ? key : path + "." + key);
      if (!found.empty()) return found;
    }
  } else if (j.is_array()) {
    for (size_t k = 0; k < j.size(); ++k) {
      std::string found = first_non_finite(j[k], path + "[" + std::to_string(k) + "]");
      if (!found.empty()) return found;
    }
  }
  return "";
}

}  // namespace

void write_history_csv(const std::filesystem::path& file, const std::vector<HistoryRow>& rows) {
  auto out = table_stream();
  out << "step,time_s,axial_strain,axial_stress_Pa,lateral_strain,top_force_N,bottom_force_N,"
         "tensile_breaks,shear_breaks,gauge_axial_strain\n";
  for (const auto& r : rows)
    out << r.step << ',' << r.time << ',' << r.axial_strain << ',' << r.axial_stress << ','
        << r.lateral_strain << ',' << r.top_force << ',' << r.bottom_force << ',' << r.tensile_breaks << ','
        << r.shear_breaks << ',' << r.gauge_strain << '\n';
  write_file_atomically(file, out.str());
}

void write_cracks_csv(const std::filesystem::path& file, const std::vector<CrackRecord>& cracks) {
  auto out = table_stream();
  out << "step,time_s,axial_strain,mode,ball1,ball2,x_m,y_m,z_m,nx,ny,nz,size_m,sigma_Pa,tau_Pa,"
         "strength_Pa,energy_J\n";
  for (const auto& c : cracks)
    out << c.step << ',' << c.time << ',' << c.axial_strain << ','
        << (c.mode == BondState::Tensile ? "tensile" : "shear") << ',' << c.id1 << ',' << c.id2 << ','
        << c.position.x << ',' << c.position.y << ',' << c.position.z << ',' << c.normal.x << ','
        << c.normal.y << ',' << c.normal.z << ',' << c.size << ',' << c.sigma << ',' << c.tau << ','
        << c.strength << ',' << c.energy << '\n';
  write_file_atomically(file, out.str());
}

void write_json(const std::filesystem::path& file, const nlohmann::json& j) {
  const std::string bad = first_non_finite(j, "");
  if (!bad.empty()) throw output_error(file, bad + " is not a finite number", 0);
  write_file_atomically(file, j.dump(2) + "\n");
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  write_file_atomically(file, text);
}

}  // namespace gf
