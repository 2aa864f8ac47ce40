// test_plots.cpp: each plot leaves its data, its gnuplot script and a PNG (checked by the PNG
// signature and a non-trivial size) in the folder.
#include <catch2/catch.hpp>

#include "scratch.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tools/io/plots.hpp"

namespace {

using namespace gf;

bool is_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  const std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (size_t k = 0; k < 8; ++k)
    if (static_cast<unsigned char>(head[k]) != signature[k]) return false;
  return true;
}

void check_files(const PlotFiles& f) {
  INFO(f.message);
  REQUIRE(f.rendered);
  CHECK(std::filesystem::file_size(f.data) > 0);
  CHECK(std::filesystem::file_size(f.script) > 0);
  CHECK(is_png(f.png));
  CHECK(std::filesystem::file_size(f.png) > 2000);  // an empty 1000x700 canvas is ~1 kB smaller
}

std::filesystem::path fresh_dir(const char* name) {
  auto dir = gf::test::scratch_root() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("generic y-vs-x plot with two series produces data, script and PNG", "[unit][plots]") {
  const auto dir = fresh_dir("grainfrac_test_plot_xy");
  PlotSpec spec;
  spec.stem = "peak_vs_defects";
  spec.title = "Peak strength against defect percentage";
  spec.xlabel = "initial defects (%)";
  spec.ylabel = "peak strength (MPa)";
  spec.series = {{"surface defects",
                  {0, 5, 10, 15, 20, 25},
                  {15.2, 14.3, 13.5, 12.6, 11.7, 10.8},
                  "linespoints",
                  "",
                  false},
                 {"internal defects",
                  {0, 5, 10, 15, 20, 25},
                  {15.2, 14.6, 14.0, 13.3, 12.7, 12.1},
                  "linespoints",
                  "",
                  false}};
  const PlotFiles f = plot_xy(dir, spec);
  check_files(f);
  std::ifstream script(f.script);
  const std::string text((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  CHECK(text.find("index 1") != std::string::npos);  // both series plotted
  std::filesystem::remove_all(dir);
}

TEST_CASE("stress-strain plot with crack counts and phase marks", "[unit][plots]") {
  const auto dir = fresh_dir("grainfrac_test_plot_stress");
  std::vector<HistoryRow> h;
  for (int k = 0; k <= 200; ++k) {
    HistoryRow r;
    r.axial_strain = 2e-4 * k;
    const double u = r.axial_strain / 0.03;
    r.axial_stress = 15e6 * (u <= 1.0 ? 1.0 - (1.0 - u) * (1.0 - u) : 1.0 - 2.0 * (u - 1.0));
    r.tensile_breaks = k > 80 ? 2 * (k - 80) : 0;
    r.shear_breaks = k > 110 ? 5 * (k - 110) : 0;
    h.push_back(r);
  }
  const FracturePhases phases = detect_fracture_phases(h);
  check_files(plot_stress_strain_cracks(dir, h, &phases));
  std::filesystem::remove_all(dir);
}

TEST_CASE("front and top crack views", "[unit][plots]") {
  const auto dir = fresh_dir("grainfrac_test_plot_cracks");
  std::vector<CrackRecord> cracks;
  std::vector<Vec3> balls;
  for (int k = 0; k < 400; ++k) {
    const double t = k / 400.0;
    CrackRecord c;
    c.position = {(t - 0.5) * 8e-3, 2e-3 * std::sin(37.0 * t), 5.7e-3 + (t - 0.5) * 8e-3};
    c.mode = k % 3 == 0 ? BondState::Tensile : BondState::Shear;
    cracks.push_back(c);
    balls.push_back({4e-3 * std::cos(0.3 * k), 4e-3 * std::sin(0.3 * k), 11.4e-3 * t});
  }
  const auto files = plot_crack_views(dir, cracks, balls);
  REQUIRE(files.size() == 2);
  for (const auto& f : files) check_files(f);
  CHECK(files[0].png.filename() == "cracks_front.png");
  CHECK(files[1].png.filename() == "cracks_top.png");
  std::filesystem::remove_all(dir);
}
