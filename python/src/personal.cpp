// proxemics.personal: the personal memory (propose, the three kinds of feedback, best means,
// management, save and load in the C++ library's file format).

#include <proxemics/io/memory_json.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/field.hpp>

#include "common.hpp"

#include <optional>
#include <string>
#include <vector>

namespace proxemics::python {

namespace {

using personal::PersonalMemory;
using personal::Proposal;
using Means = social::RelationshipMeans<double>;

// One of the three answers, for the trial `trial` (the FeedbackStatus says whether it was
// learned) or, without a trial, for the pending proposal (exceptions when there is none).
personal::FeedbackStatus feedback(PersonalMemory& memory, const std::string& id,
                                  const py::object& reward, const py::object& acceptable,
                                  const py::object& reacted_at,
                                  const std::optional<std::uint64_t>& trial) {
  const int given =
      int(!reward.is_none()) + int(!acceptable.is_none()) + int(!reacted_at.is_none());
  if (given != 1)
    fail_input(
        "proxemics.personal.Memory.feedback: give exactly one of reward=, acceptable=, "
        "reacted_at=");
  const auto answer = [&](const auto& a) {
    if (trial) return memory.feedback(id, *trial, a);
    memory.feedback(id, a);
    return personal::FeedbackStatus::learned;
  };
  if (!reward.is_none()) return answer(personal::Reward{number_of(reward, "reward=")});
  if (!acceptable.is_none()) {
    if (!py::isinstance<py::bool_>(acceptable))
      fail_type("proxemics.personal.Memory.feedback: acceptable= must be True or False");
    return answer(personal::Acceptable{acceptable.cast<bool>()});
  }
  return answer(personal::ReactedAt{number_of(reacted_at, "reacted_at=")});
}

void save(const PersonalMemory& memory, const std::string& path) {
  // A copy made with the GIL held (another Python thread may change the memory), saved without
  // it: the write is synced to disk.
  const PersonalMemory copy(memory);
  py::gil_scoped_release release;
  io::save_memory(copy, path);
}

PersonalMemory load(const std::string& path) {
  py::gil_scoped_release release;
  return io::load_memory(path);
}

std::optional<PersonalMemory> load_if_exists(const std::string& path) {
  py::gil_scoped_release release;
  return io::load_memory_if_exists(path);
}

}  // namespace

void bind_personal(py::module_& m) {
  py::enum_<personal::FeedbackStatus>(m, "FeedbackStatus",
                                      "What became of an answer given for a trial.")
      .value("learned", personal::FeedbackStatus::learned, "the pending trial: learned")
      .value("unknown_person", personal::FeedbackStatus::unknown_person,
             "no person with this id (never seen, or erased)")
      .value("no_pending_trial", personal::FeedbackStatus::no_pending_trial,
             "the person has no pending proposal (answered or withdrawn)")
      .value("other_trial", personal::FeedbackStatus::other_trial,
             "the answer is for another trial than the pending one");
  py::class_<Proposal>(m, "Proposal",
                       "What the memory proposes for one approach: the means, their flat grid "
                       "state, sigma_si (m) and the approach distance (m from the person along "
                       "the approach ray, on B_p), and the person's trial number.")
      .def_readonly("means", &Proposal::means)
      .def_readonly("state", &Proposal::state)
      .def_readonly("sigma_si", &Proposal::sigma_si)
      .def_readonly("approach_distance", &Proposal::approach_distance)
      .def_readonly("trial", &Proposal::trial)
      .def("__repr__", [](const Proposal& p) {
        return "Proposal(means=(" + std::to_string(p.means.familiar) + ", " +
               std::to_string(p.means.acquaintance) + ", " + std::to_string(p.means.stranger) +
               "), sigma_si=" + std::to_string(p.sigma_si) +
               ", approach_distance=" + std::to_string(p.approach_distance) +
               ", trial=" + std::to_string(p.trial) + ")";
      });

  using Parameters = personal::MemoryParameters;
  py::class_<Parameters>(m, "MemoryParameters",
                         "The robot's model of approach (field parameters, B_p level, approach "
                         "angle, means grid), the initial means and the ReactedAt scale. The "
                         "learner's exploration settings keep their C++ defaults.")
      .def(py::init([](const py::object& field, double private_level, double approach_angle,
                       double grid_step, const py::object& initial, double reaction_scale) {
             Parameters p;
             if (!field.is_none()) p.geometry.field = field.cast<social::FieldParameters<double>>();
             p.geometry.private_level = private_level;
             p.geometry.approach_angle = approach_angle;
             p.geometry.grid_step = grid_step;
             if (!initial.is_none()) p.initial = initial.cast<Means>();
             p.reaction_scale = reaction_scale;
             p.validate();
             return p;
           }),
           py::arg("field") = py::none(),
           py::arg("private_level") = Parameters{}.geometry.private_level,
           py::arg("approach_angle") = Parameters{}.geometry.approach_angle,
           py::arg("grid_step") = Parameters{}.geometry.grid_step, py::arg("initial") = py::none(),
           py::arg("reaction_scale") = Parameters{}.reaction_scale)
      .def_property_readonly("field", [](const Parameters& p) { return p.geometry.field; })
      .def_property_readonly("private_level",
                             [](const Parameters& p) { return p.geometry.private_level; })
      .def_property_readonly("approach_angle",
                             [](const Parameters& p) { return p.geometry.approach_angle; })
      .def_property_readonly("grid_step", [](const Parameters& p) { return p.geometry.grid_step; })
      .def_property_readonly("model", [](const Parameters& p) { return p.geometry.model; })
      .def_readonly("initial", &Parameters::initial)
      .def_readonly("reaction_scale", &Parameters::reaction_scale);

  py::class_<PersonalMemory>(
      m, "Memory",
      "A memory of people keyed by id: before each approach propose() the relationship means for "
      "that person (and from them sigma_si and where to stop), after it learn from what they did "
      "with feedback(). save()/load() use the C++ library's file format (docs/formats.md).\n\n"
      "Not for concurrent use from several threads (propose and feedback change it).")
      .def(py::init([](const py::object& parameters, std::uint64_t seed) {
             return PersonalMemory(
                 parameters.is_none() ? Parameters{} : parameters.cast<Parameters>(), seed);
           }),
           py::arg("parameters") = py::none(), py::arg("seed") = 1)
      .def(
          "propose",
          [](PersonalMemory& memory, const social::Person<double>& person, const py::object& robot,
             double time) {
            personal::Observation o = personal::observation_of(person);
            o.time = time;
            return memory.propose(o, vector2(robot, "robot", true));
          },
          py::arg("person"), py::arg("robot"), py::arg("time") = 0.0,
          "Proposes the means for the next approach to `person` (a social.Person with an id), "
          "seen from `robot` (x, y) at `time` (seconds on the caller's clock: the person's "
          "last-seen time). A new id is added; with a proposal pending, the same means "
          "re-evaluated (the same trial). Raises InputError for an empty id or bad values.")
      .def("feedback", &feedback, py::arg("id"), py::kw_only(), py::arg("reward") = py::none(),
           py::arg("acceptable") = py::none(), py::arg("reacted_at") = py::none(),
           py::arg("trial") = py::none(),
           "Learns from an answer of `id`: exactly one of reward= (the paper's R, finite), "
           "acceptable= (True: +1, False: -1) or reacted_at= (the distance in m at which the "
           "person reacted). With trial= (Proposal.trial) the answer is learned only if that "
           "trial is the pending one, and the FeedbackStatus says what became of it (a late "
           "answer changes nothing). Without it, the answer is for the pending proposal "
           "(returns FeedbackStatus.learned) and NotFoundError (unknown id) or StateError (no "
           "pending proposal) is raised. InputError for a bad value, in both forms.")
      .def("withdraw", &PersonalMemory::withdraw, py::arg("id"),
           "Drops the pending proposal of `id` without learning.")
      .def(
          "pending",
          [](const PersonalMemory& memory, const std::string& id) -> std::optional<Proposal> {
            const Proposal* p = memory.pending(id);
            if (p == nullptr) return std::nullopt;
            return *p;
          },
          py::arg("id"), "The pending proposal of `id`, or None.")
      .def("means", &PersonalMemory::means, py::arg("id"),
           "The means to use now for `id` (pending, else current; initial for an unknown id).")
      .def("best_means", &PersonalMemory::best_means, py::arg("id"),
           "The learned means without exploration (initial for an unknown id).")
      .def("best_state", &PersonalMemory::best_state, py::arg("id"))
      .def(
          "sigma_si",
          [](const PersonalMemory& memory, const social::Person<double>& person,
             const py::object& robot) {
            return memory.sigma_si(person, vector2(robot, "robot", true));
          },
          py::arg("person"), py::arg("robot"),
          "sigma_si (m) of `person` with means(person.id), seen from robot.")
      .def("contains", &PersonalMemory::contains, py::arg("id"))
      .def("__contains__", &PersonalMemory::contains, py::arg("id"))
      .def("__len__", &PersonalMemory::size)
      .def_property_readonly("ids", &PersonalMemory::ids, "The ids, sorted.")
      .def("erase", &PersonalMemory::erase, py::arg("id"),
           "Forgets `id` (answers, pending proposal): True if they were there; gone from the "
           "next save.")
      .def("forget_unseen_since", &PersonalMemory::forget_unseen_since, py::arg("time"),
           "Forgets everyone last seen before `time` (strictly, propose's time); returns how "
           "many.")
      .def("last_seen", &PersonalMemory::last_seen, py::arg("id"),
           "The time `id` was last seen (the time of their latest proposal), None if unknown.")
      .def_property_readonly("parameters", &PersonalMemory::parameters)
      .def_property_readonly("seed", &PersonalMemory::seed)
      .def("copy", [](const PersonalMemory& memory) { return PersonalMemory(memory); })
      .def("save", &save, py::arg("path"),
           "Saves atomically (temporary file, synced, renamed) in the C++ format. Raises "
           "FileError naming the file; the previous file is then untouched. Releases the GIL "
           "while writing.")
      .def_static("load", &load, py::arg("path"),
                  "Loads a memory saved by save() or by the C++ library. Raises FileError "
                  "(an OSError) naming the file and the key for a missing, corrupt or "
                  "inconsistent file; never writes. Releases the GIL.")
      .def_static("load_if_exists", &load_if_exists, py::arg("path"),
                  "As load(), but None if (and only if) the file does not exist: every other "
                  "failure (permissions, a read error, a corrupt file) raises FileError, so a "
                  "memory that cannot be read is never taken for an empty one.");
}

}  // namespace proxemics::python
