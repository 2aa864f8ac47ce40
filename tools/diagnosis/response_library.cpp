// response_library.cpp: storage and interpolation of the library's curves.
#include "tools/diagnosis/response_library.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "tools/lab/curve_similarity.hpp"

namespace gf::diagnosis {

void ResponseLibrary::add(const std::string& geometry, const std::string& cause,
                          const std::vector<double>& point, std::vector<LabCurve> seeds) {
  if (point.empty() || point.size() > 2)
    throw std::logic_error("response library: a point has one or two parameters");
  Grid& g = grids_[{geometry, cause}][point.size() == 2 ? point[1] : 0.0];
  const double value = point[0];
  const size_t at =
      static_cast<size_t>(std::lower_bound(g.values.begin(), g.values.end(), value) - g.values.begin());
  g.values.insert(g.values.begin() + static_cast<std::ptrdiff_t>(at), value);
  g.means.insert(g.means.begin() + static_cast<std::ptrdiff_t>(at), seed_mean(seeds));
  g.seeds.insert(g.seeds.begin() + static_cast<std::ptrdiff_t>(at), std::move(seeds));
}

bool ResponseLibrary::has(const std::string& geometry, const std::string& cause) const {
  return grids_.count({geometry, cause}) > 0;
}

const ResponseLibrary::Rows& ResponseLibrary::rows(const std::string& geometry,
                                                   const std::string& cause) const {
  const auto it = grids_.find({geometry, cause});
  if (it == grids_.end())
    throw std::logic_error("response library: no curves of " + cause + " for " + geometry);
  return it->second;
}

LabCurve ResponseLibrary::Grid::curve(double value, int seed) const {
  const auto pick = [&](size_t k) -> const LabCurve& {
    return seed < 0 ? means[k] : seeds[k][static_cast<size_t>(seed)];
  };
  if (values.size() == 1 || value <= values.front()) return pick(0);
  if (value >= values.back()) return pick(values.size() - 1);
  const size_t hi =
      static_cast<size_t>(std::upper_bound(values.begin(), values.end(), value) - values.begin());
  const size_t lo = hi - 1;
  return between(pick(lo), pick(hi), (value - values[lo]) / (values[hi] - values[lo]));
}

LabCurve ResponseLibrary::curve(const std::string& geometry, const std::string& cause,
                                const std::vector<double>& point, int seed) const {
  const Rows& r = rows(geometry, cause);
  const double second = point.size() == 2 ? point[1] : 0.0;
  auto hi = r.upper_bound(second);
  if (hi == r.begin()) return hi->second.curve(point[0], seed);
  const auto lo = std::prev(hi);
  if (hi == r.end()) return lo->second.curve(point[0], seed);
  return between(lo->second.curve(point[0], seed), hi->second.curve(point[0], seed),
                 (second - lo->first) / (hi->first - lo->first));
}

const std::vector<LabCurve>& ResponseLibrary::seeds(const std::string& geometry, const std::string& cause,
                                                    double value) const {
  const Grid& g = rows(geometry, cause).begin()->second;
  for (size_t k = 0; k < g.values.size(); ++k)
    if (g.values[k] == value) return g.seeds[k];
  throw std::logic_error("response library: " + cause + " was not simulated at that value");
}

}  // namespace gf::diagnosis
