#include "engine/motion/stroke_split.h"

#include <algorithm>

#include "engine/core/error.h"

namespace quern {

namespace {

struct Run {
  std::size_t first = 0, last = 0;  // samples, inclusive
};

// The runs of samples farther than tau from the reference that last at least min_s.
std::vector<Run> excursions(const std::vector<double>& t_s, const std::vector<double>& d,
                            double tau, double min_s) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < d.size();) {
    if (d[k] <= tau) {
      ++k;
      continue;
    }
    Run r{k, k};
    while (r.last + 1 < d.size() && d[r.last + 1] > tau) ++r.last;
    if (t_s[r.last] - t_s[r.first] >= min_s) runs.push_back(r);
    k = r.last + 1;
  }
  return runs;
}

}  // namespace

std::vector<double> strokeBounds(const std::vector<double>& t_s, const std::vector<Vec3>& p_W,
                                 const StrokeSplitSettings& settings) {
  if (t_s.size() != p_W.size()) throw InputError("stroke split needs one point per time");
  if (t_s.empty()) return {};
  std::vector<double> d(p_W.size());
  for (std::size_t k = 0; k < p_W.size(); ++k) d[k] = (p_W[k] - p_W.front()).norm();
  const double tau = std::max(settings.min_excursion_m,
                              settings.excursion_fraction * *std::max_element(d.begin(), d.end()));
  const std::vector<Run> runs = excursions(t_s, d, tau, settings.min_stroke_s);
  std::vector<double> bounds{t_s.front()};
  for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
    const auto begin = d.begin() + static_cast<std::ptrdiff_t>(runs[r].last + 1);
    const auto end = d.begin() + static_cast<std::ptrdiff_t>(runs[r + 1].first);
    bounds.push_back(t_s[static_cast<std::size_t>(std::min_element(begin, end) - d.begin())]);
  }
  if (t_s.back() > bounds.back()) bounds.push_back(t_s.back());
  return bounds;
}

}  // namespace quern
