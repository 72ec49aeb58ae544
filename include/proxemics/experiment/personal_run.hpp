#pragma once
/// @file
/// @brief The paper's scenarios learned person by person (docs/reproduction.md): every tour the
/// robot asks its personal::PersonalMemory for each visited person's means, approaches to the
/// proposed distance, and feeds back that person's band reward R_i = ID_i / (UD_i + c_per_person)
/// (Eq. 11–13). The same memory a robot runs (personal/memory.hpp), the same simulated people
/// (PersonReferee) as personal_casts.
///
/// Only the final approaches count in the band reading, so no leg is planned here; the map error
/// (the referee's) is measured every `map_stride` tours on the field of the memory's means.

#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/experiment/run.hpp>
#include <proxemics/personal/memory.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace proxemics::experiment {

/// @brief What a personal run is asked to do.
struct PersonalRunOptions {
  std::size_t tours = 300;  ///< tours (each visits everyone once), ≥ 1
  std::size_t map_stride =
      10;  ///< the map error is measured every map_stride tours (and at the first), ≥ 1
  double tolerance =
      0.005;  ///< a best state: reward tie or approach within this of a best one, metres
};

/// @brief The scenario's people with an id each ("p1", "p2", … where a person has none).
inline std::vector<social::Person<double>> people_with_ids(const Scenario& s) {
  std::vector<social::Person<double>> people = s.people;
  for (std::size_t i = 0; i < people.size(); ++i)
    if (people[i].id.empty()) people[i].id = "p" + std::to_string(i + 1);
  return people;
}

/// @brief One referee per person of the scenario (ids as people_with_ids).
inline std::vector<PersonReferee> referees_for(const Scenario& s,
                                               const personal::MemoryParameters& mp) {
  Scenario c = s;
  c.people = people_with_ids(s);
  std::vector<PersonReferee> r;
  for (std::size_t i = 0; i < c.people.size(); ++i) r.emplace_back(c, i, mp);
  return r;
}

/// @brief The robot's estimated field with person i's means at grid indices means[i] (the
/// experiment's relationship model and field).
template <class Model, class Legs>
social::SocialField<double> personal_estimate(const Experiment<Model, Legs>& e,
                                              const std::vector<MeansIndex>& means,
                                              const personal::MemoryParameters& mp) {
  const Scenario& s = e.scenario();
  const std::vector<social::Person<double>> people = people_with_ids(s);
  if (means.size() != people.size())
    throw std::invalid_argument(
        "proxemics::experiment::personal_estimate: one means triple per person is needed");
  const auto spread = [&](const social::Person<double>& p, const Eigen::Vector2d& robot) {
    std::size_t i = 0;
    while (i < people.size() && people[i].id != p.id) ++i;
    // The model's engine with person i's means (no model is built per call).
    return mp.geometry.model.sigma_si(p.gender, 100.0 * (p.position - robot).norm(), p.relationship,
                                      mp.geometry.means_of(means.at(i)));
  };
  return detail::make_field(people, s.field, s.frontal_law, s.robot_start, spread);
}

/// @brief A personal learning run on an experiment's scenario, seeded by `seed` (the memory's
/// exploration). Iteration t records the tour's summed ID and UD, the mean R_i, and the map error
/// (measured every map_stride tours, carried between). `first_hit` is the first tour in which every
/// proposal was a best state; the final means are each person's `best_state`.
template <class Model, class Legs>
RunRecord run_personal(const Experiment<Model, Legs>& e, const std::vector<PersonReferee>& referees,
                       const personal::MemoryParameters& mp, std::uint64_t seed,
                       const PersonalRunOptions& o) {
  const Scenario& s = e.scenario();
  const std::vector<social::Person<double>> people = people_with_ids(s);
  if (referees.size() != people.size())
    throw std::invalid_argument(
        "proxemics::experiment::run_personal: one referee per person is needed");
  if (o.tours < 1 || o.map_stride < 1)
    throw std::invalid_argument(
        "proxemics::experiment::run_personal: tours and map_stride must be >= 1");
  const FeedbackParameters& fb = s.protocol.feedback;
  const auto estimate_error = [&](const personal::PersonalMemory& m) {
    return e.map_error(
        detail::make_field(people, s.field, s.frontal_law, s.robot_start, m.lateral_spread()));
  };
  // ID, UD and the scene reward of every person at `states`; the map error of the memory's field.
  const auto outcome_of = [&](const std::vector<std::size_t>& states,
                              const personal::PersonalMemory& m) {
    Outcome out;
    for (std::size_t i = 0; i < people.size(); ++i)
      out.feedback.band += referees[i].state_degrees(states[i]);
    out.feedback.band_reward = reward(out.feedback.band, fb.k1, fb.k2,
                                      fb.c_per_person * static_cast<double>(people.size()));
    out.map_error = estimate_error(m);
    return out;
  };
  personal::PersonalMemory memory(mp, seed);
  RunRecord rec;
  {
    const learning::GridSpace space = mp.geometry.space();
    const std::vector<std::size_t> initial(
        people.size(), space.encode(space.point_of(
                           {mp.initial.familiar, mp.initial.acquaintance, mp.initial.stranger})));
    rec.initial =
        outcome_of(initial, memory);  // the memory knows nobody yet: the initial means for all
  }
  rec.iterations.reserve(o.tours);
  const std::vector<std::size_t>& order = e.robot().visit_plan().order;
  // The shared loop (personal_study.hpp): each proposal answered with the person's band reward.
  struct Observer {
    const std::vector<PersonReferee>& referees;
    const PersonalRunOptions& o;
    RunRecord& rec;
    std::function<double(const personal::PersonalMemory&)> estimate_error;
    double map_error;
    double order_size;
    IterationRecord it{};
    double rewards = 0.0;
    bool all = true;
    void proposed(std::size_t, std::size_t i, const personal::Proposal& p) {
      all = all && referees[i].is_best(p.state, o.tolerance);
      it.band += referees[i].state_degrees(p.state);
    }
    void toured(std::size_t t, const personal::PersonalMemory& m) {
      if (all && !rec.first_hit) rec.first_hit = t + 1;
      if (t % o.map_stride == 0 || t + 1 == o.tours) map_error = estimate_error(m);
      it.reward = rewards / order_size;
      it.map_error = map_error;
      rec.iterations.push_back(it);
      it = IterationRecord{};
      rewards = 0.0;
      all = true;
    }
  } observer{
      referees, o, rec, estimate_error, rec.initial.map_error, static_cast<double>(order.size())};
  meet_people(
      memory, referees, order, o.tours,
      [&](std::size_t i, const personal::Proposal& p) {
        const double r = reward(referees[i].state_degrees(p.state), fb.k1, fb.k2, fb.c_per_person);
        observer.rewards += r;
        memory.feedback(people[i].id, personal::Reward{r});
      },
      observer);
  std::vector<std::size_t> finals;
  rec.all_best = true;
  const learning::GridSpace space = mp.geometry.space();
  for (std::size_t i = 0; i < people.size(); ++i) {
    finals.push_back(memory.best_state(people[i].id));
    rec.final_personal.push_back(space.decode(finals.back()));
    const bool best = referees[i].is_best(finals.back(), o.tolerance);
    rec.people_best += best ? 1 : 0;
    rec.all_best = rec.all_best && best;
  }
  rec.final_outcome = outcome_of(finals, memory);
  rec.final_outcome.map_error = e.map_error(personal_estimate(e, rec.final_personal, mp));
  rec.distinct_states = 0;
  return rec;
}

}  // namespace proxemics::experiment
