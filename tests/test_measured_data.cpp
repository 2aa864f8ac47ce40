// test_measured_data.cpp: the measured-data reader accepts what the contract allows and rejects
// what it forbids with a message naming the file, the line or key, and what was expected.
#include <catch2/catch.hpp>

#include "scratch.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include "tools/calibration/measured_data.hpp"

namespace {

using namespace gf;

const char* kGoodToml = R"(# the example of measured-data.md
[dataset]
name = "jA-rate-series"
material = "double-base propellant, -40 C"

[[test]]
id = "r1"
kind = "ucs"
curve = "r1.csv"
platen_speed_m_s = 5.7e-3
temperature_c = -40.0
role = "calibrate"

[test.specimen]
shape = "hex_prism"
height_mm = 11.4
side_mm = 5.7
holes = 0

[test.summary]
modulus_mpa = 585.09
poisson = 0.181
peak_mpa = 15.10
strain_at_peak = 0.029

[[test]]
id = "c1"
kind = "ucs"
platen_speed_m_s = 1
temperature_c = 20

[test.specimen]
shape = "cylinder"
height_mm = 20
diameter_mm = 10.37

[test.summary]
modulus_mpa = 400
peak_mpa = 9
)";

const char* kGoodCsv =
    "# strain compression positive\n"
    "axial_strain, axial_stress_mpa, lateral_strain, cracks\n"
    "0.000, 0.00, 0.0000, 0\n"
    "0.010, 5.85, 0.0018, 0\n"
    "# a comment between rows\n"
    "0.020, 11.60, 0.0036, 12\n"
    "0.029, 15.10, 0.0055, 80\n"
    "0.031, 12.00, 0.0070, 300\n";

struct DataSetDir {
  std::filesystem::path dir;
  explicit DataSetDir(const char* name, const std::string& toml, const std::string& csv = kGoodCsv)
      : dir(gf::test::scratch_root() / name) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "dataset.toml") << toml;
    std::ofstream(dir / "r1.csv") << csv;
  }
  ~DataSetDir() { std::filesystem::remove_all(dir); }
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// The reader must throw DataError whose message holds every fragment.
void check_rejected(const std::string& toml, const std::string& csv,
                    std::initializer_list<const char*> fragments) {
  DataSetDir d("grainfrac_test_bad_dataset", toml, csv);
  try {
    read_measured_dataset(d.dir);
    FAIL("accepted a bad data set");
  } catch (const DataError& e) {
    const std::string msg = e.what();
    INFO(msg);
    for (const char* f : fragments) CHECK(msg.find(f) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("measured data set: the contract's example is read completely", "[unit][measured]") {
  DataSetDir d("grainfrac_test_good_dataset", kGoodToml);
  const MeasuredDataset ds = read_measured_dataset(d.dir);
  CHECK(ds.name == "jA-rate-series");
  CHECK(ds.material == "double-base propellant, -40 C");
  REQUIRE(ds.tests.size() == 2);
  const MeasuredTest& t = ds.tests[0];
  CHECK(t.id == "r1");
  CHECK(t.role == "calibrate");
  CHECK(t.platen_speed_m_s == 5.7e-3);
  CHECK(t.temperature_c == -40.0);
  CHECK(t.specimen.shape == "hex_prism");
  CHECK(t.specimen.side_mm == 5.7);
  REQUIRE(t.summary);
  CHECK(t.summary->modulus_mpa == 585.09);
  CHECK(t.summary->poisson.value() == 0.181);
  CHECK(t.summary->peak_mpa == 15.10);
  REQUIRE(t.curve);
  CHECK(t.curve->axial_strain.size() == 5);
  CHECK(t.curve->axial_stress_mpa[3] == 15.10);
  CHECK(t.curve->lateral_strain.size() == 5);
  CHECK(t.curve->cracks[4] == 300);
  // second test: integers accepted as numbers, optional keys absent
  CHECK(ds.tests[1].platen_speed_m_s == 1.0);
  CHECK(ds.tests[1].specimen.diameter_mm == 10.37);
  CHECK_FALSE(ds.tests[1].summary->poisson);
  CHECK_FALSE(ds.tests[1].curve);
  // the dataset.toml path itself is accepted too
  CHECK(read_measured_dataset(d.dir / "dataset.toml").tests.size() == 2);
}

TEST_CASE("measured data set: bad dataset.toml is rejected with file, line and key", "[unit][measured]") {
  const std::string good = kGoodToml;
  check_rejected(replaced(good, "modulus_mpa = 585.09", "modulus_mp = 585.09"), kGoodCsv,
                 {"dataset.toml:21", "unknown key 'modulus_mp'", "[test.summary] of 'r1'"});
  check_rejected(replaced(good, "peak_mpa = 15.10", "peak_mpa = \"15.10\""), kGoodCsv,
                 {"dataset.toml:23", "'peak_mpa'", "expected a positive strength"});
  check_rejected(replaced(good, "modulus_mpa = 585.09", "modulus_mpa = -585.09"), kGoodCsv,
                 {"'modulus_mpa'", "positive"});
  check_rejected(replaced(good, "poisson = 0.181", "poisson = 0.6"), kGoodCsv, {"'poisson'", "(-1, 0.5)"});
  check_rejected(replaced(good, "temperature_c = -40.0\n", ""), kGoodCsv,
                 {"dataset.toml:6", "missing required key 'temperature_c'"});
  check_rejected(replaced(good, "temperature_c = -40.0", "temperature_c = 1e308"), kGoodCsv,
                 {"dataset.toml:11", "'temperature_c'", "below 1000"});  // ran, exit 0, gain -5.5e18 %
  check_rejected(replaced(good, "temperature_c = -40.0", "temperature_c = -273.15"), kGoodCsv,
                 {"'temperature_c'", "above -273.15"});
  check_rejected(replaced(good, "kind = \"ucs\"", "kind = \"brazilian\""), kGoodCsv, {"'kind'", "\"ucs\""});
  check_rejected(replaced(good, "id = \"c1\"", "id = \"r1\""), kGoodCsv, {"unique"});
  check_rejected(replaced(good, "shape = \"cylinder\"", "shape = \"sphere\""), kGoodCsv,
                 {"'shape'", "hex_prism"});
  check_rejected(replaced(good, "[[test]]\nid = \"r1\"", "[test]\nid = \"r1\""), kGoodCsv, {"dataset.toml"});
  check_rejected(replaced(good, "name = \"jA-rate-series\"", "name = jA"), kGoodCsv,
                 {"dataset.toml:3", "TOML syntax"});
  check_rejected(replaced(good, "role = \"calibrate\"", "role = \"fit\""), kGoodCsv,
                 {"'role'", "\"validate\""});
}

TEST_CASE("measured data set: a summary-less test needs a curve", "[unit][measured]") {
  std::string toml = kGoodToml;
  toml = toml.substr(0, toml.find("[test.summary]\nmodulus_mpa = 400"));
  check_rejected(toml, kGoodCsv, {"'c1'", "needs a 'curve' file or a [test.summary]"});
}

TEST_CASE("measured data set: bad curve files are rejected with file and line", "[unit][measured]") {
  const std::string csv = kGoodCsv;
  check_rejected(kGoodToml, replaced(csv, "0.020, 11.60", "0.005, 11.60"),
                 {"r1.csv:6", "axial_strain decreases"});
  check_rejected(
      kGoodToml, replaced(csv, "lateral_strain", "lateral_strian"),
      {"r1.csv:2", "field 3 is not a column name", "axial_strain, axial_stress_mpa, lateral_strain"});
  check_rejected(kGoodToml, replaced(csv, "5.85", "5,85"), {"r1.csv:4", "expected 4 comma-separated values"});
  check_rejected(kGoodToml, replaced(csv, "11.60", "11.6x"),
                 {"r1.csv:6", "'axial_stress_mpa'", "expected a finite decimal number"});
  check_rejected(kGoodToml, replaced(csv, "axial_strain, ", ""), {"r1.csv:2"});
  check_rejected(kGoodToml, "# only a comment\n", {"r1.csv", "no header"});
}
