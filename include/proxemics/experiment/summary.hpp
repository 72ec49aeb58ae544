#pragma once
/// @file
/// @brief Tables 2 and 3: a scenario's runs over several seeds summarized as the paper reports
/// them (average ID, UD and social map error, initial vs after learning, mean ± sd over seeds),
/// plus convergence statistics and per-iteration curves (Figs. 8–10).
///
/// "Average" ID/UD is per person (the sums of Eq. 12/13 divided by the number of people); "after
/// learning" is the value at the learner's final greedy state (see RunRecord::final_greedy).

#include <proxemics/experiment/run.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace proxemics::experiment {

/// @brief Mean and sample standard deviation.
struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
};

inline MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return r;
}

/// @brief Initial vs after-learning figures of one model over seeds.
struct ModelSummary {
  MeanSd id_initial, id_after, ud_initial, ud_after, map_error_initial, map_error_after;
};

/// @brief Which reading's ID/UD a summary reports.
inline Degrees degrees_of(const Outcome& o, Reading r) {
  return r == Reading::band ? o.feedback.band : o.feedback.literal;
}

/// @brief Summarizes runs; ID and UD per person, in reading `r`.
inline ModelSummary summarize(const std::vector<RunRecord>& runs, Reading r, std::size_t people) {
  std::vector<double> a, b, c, d, e, f;
  const double n = static_cast<double>(people);
  for (const RunRecord& run : runs) {
    const Degrees i = degrees_of(run.initial, r), l = degrees_of(run.final_outcome, r);
    a.push_back(i.interaction_degree / n);
    b.push_back(l.interaction_degree / n);
    c.push_back(i.unacceptable_degree / n);
    d.push_back(l.unacceptable_degree / n);
    e.push_back(run.initial.map_error);
    f.push_back(run.final_outcome.map_error);
  }
  return ModelSummary{mean_sd(a), mean_sd(b), mean_sd(c), mean_sd(d), mean_sd(e), mean_sd(f)};
}

/// @brief Fraction of runs whose final greedy state equals `target` (0 without a target).
inline double converged_fraction(const std::vector<RunRecord>& runs,
                                 const std::optional<MeansIndex>& target) {
  if (!target || runs.empty()) return 0.0;
  std::size_t k = 0;
  for (const RunRecord& r : runs) k += r.final_greedy == *target ? 1 : 0;
  return static_cast<double>(k) / static_cast<double>(runs.size());
}

/// @brief Median (lower median for an even count) first-hit iteration over the runs that hit
/// the target; empty if none did.
inline std::optional<double> first_hit_median(const std::vector<RunRecord>& runs) {
  std::vector<double> v;
  for (const RunRecord& r : runs)
    if (r.first_hit) v.push_back(static_cast<double>(*r.first_hit));
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// @brief Per-iteration means over seeds (Figs. 8–10), every `stride` iterations.
struct Curves {
  std::vector<std::size_t> iteration;  ///< 1-based iteration numbers
  std::vector<double> map_error, id, ud, reward;
};

/// @brief Mean over runs, and over each window of `stride` iterations, of the per-iteration map
/// error, per-person ID/UD (reading `r`) and reward; the first iteration is its own window.
inline Curves mean_curves(const std::vector<RunRecord>& runs, Reading r, std::size_t people,
                          std::size_t stride) {
  Curves c;
  if (runs.empty()) return c;
  const std::size_t len = runs.front().iterations.size();
  const double n = static_cast<double>(people);
  stride = std::max<std::size_t>(stride, 1);
  for (std::size_t t = 0; t < len;) {
    const std::size_t end = t == 0 ? 1 : std::min(len, t + stride);
    double me = 0, id = 0, ud = 0, rw = 0;
    for (const RunRecord& run : runs) {
      for (std::size_t u = t; u < end; ++u) {
        const IterationRecord& it = run.iterations.at(u);
        const Degrees& dg = r == Reading::band ? it.band : it.literal;
        me += it.map_error;
        id += dg.interaction_degree / n;
        ud += dg.unacceptable_degree / n;
        rw += it.reward;
      }
    }
    const double k = static_cast<double>(runs.size() * (end - t));
    t = end;
    c.iteration.push_back(t);
    c.map_error.push_back(me / k);
    c.id.push_back(id / k);
    c.ud.push_back(ud / k);
    c.reward.push_back(rw / k);
  }
  return c;
}

}  // namespace proxemics::experiment
