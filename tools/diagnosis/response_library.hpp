// response_library.hpp: the simulated curves a diagnosis predicts from: for every specimen
// geometry, the curves of its packing seeds at the baseline and at each simulated point of a
// shape cause's parameters (cause.hpp: one or two parameters, simulated on the product of their
// grid axes). A curve at any point between the simulated ones is interpolated
// (tools/lab/curve_similarity.hpp: linear in stress at equal normalised strain), along the first parameter
// within each value of the second, then between the two values of the second that bracket the point
// (bilinear), as the seed mean or for one seed; outside the grid it is clamped to the grid's edge. The
// baseline is stored as cause "none" at {0}; a shape cause's grid starts with the baseline's
// first value, which shares those curves for every value of the second parameter.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tools/lab/curve_features.hpp"

namespace gf::diagnosis {

class ResponseLibrary {
 public:
  // point: the cause's parameter values (one or two)
  void add(const std::string& geometry, const std::string& cause, const std::vector<double>& point,
           std::vector<LabCurve> seeds);
  bool has(const std::string& geometry, const std::string& cause) const;
  // seed < 0: the seed mean
  LabCurve curve(const std::string& geometry, const std::string& cause, const std::vector<double>& point,
                 int seed = -1) const;
  // the seeds of a simulated point of the first parameter (at the first value of a second)
  const std::vector<LabCurve>& seeds(const std::string& geometry, const std::string& cause = "none",
                                     double value = 0.0) const;

 private:
  struct Grid {                                // along the first parameter
    std::vector<double> values;                // ascending
    std::vector<std::vector<LabCurve>> seeds;  // per value
    std::vector<LabCurve> means;               // per value
    LabCurve curve(double value, int seed) const;
  };
  using Rows = std::map<double, Grid>;  // by the second parameter (0 for one parameter)
  const Rows& rows(const std::string& geometry, const std::string& cause) const;
  std::map<std::pair<std::string, std::string>, Rows> grids_;
};

}  // namespace gf::diagnosis
