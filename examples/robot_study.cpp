// The humanoid-robot study of Sec. 4.2 (Figs. 13-17) in simulation. Five subjects, each with
// hidden boundaries B_p < B_i (metres from the subject along the approach ray), answer each
// approach yes inside [B_p, B_i] and no inside B_p or beyond B_i. As in the paper, the robot's
// first estimate leaves it beyond B_i for four subjects and inside B_p for one. The robot starts
// from the paper's initial means and learns from the answers alone, with the personal memory.
// Prints a summary per subject (where it started, the trial from which it stays inside the band);
// --verbose adds the interaction distance per trial, --data FILE writes them as CSV for the plot.
#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/robot_study.hpp>

#include "common/cli.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ex = proxemics::experiment;
namespace cli = proxemics::examples::cli;
using proxemics::social::Gender;

namespace {
struct SubjectSpec {
  const char* name;
  Gender gender;
  double relationship;
  double distance_m;  // where the robot starts, metres in front of the subject (sets r_r)
  double b_p, b_i;    // the hidden boundaries, metres
};

const cli::Program program{"robot_study",
                           "usage: robot_study [--trials N] [--verbose] [--data FILE]\n",
                           "  --trials N   approaches per subject (default 150, at most 1000000)\n"
                           "  --verbose    print every trial's interaction distance and answer\n"
                           "  --data FILE  write subject,trial,distance,answer,b_p,b_i as CSV\n"
                           "  --help, -h   this text\n"};

int study(int argc, char** argv) {
  ex::StudyParameters params;
  // No seed: the subjects answer by their hidden boundaries and the memory's yes/no posterior
  // draws no random number, so every run is the same.
  const std::uint64_t seed = 1;
  std::string data;
  bool verbose = false;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--trials"))
      params.trials = static_cast<std::size_t>(args.count(1, 1000000));
    else if (args.is("--verbose"))
      verbose = true;
    else if (args.is("--data"))
      data = args.text();
    else
      args.unknown();
  }

  // Five subjects (Figs. 13-17). Their bands lie inside the distances the robot's model can
  // produce on the 45° ray (about 0.69-0.95 m with sigma_f0 = 0.5 m).
  const std::vector<SubjectSpec> subjects{{"Person 1", Gender::female, 0.6, 2.0, 0.74, 0.82},
                                          {"Person 2", Gender::female, 0.4, 2.0, 0.76, 0.84},
                                          {"Person 3", Gender::male, 0.8, 2.0, 0.86, 0.93},
                                          {"Person 4", Gender::female, 0.8, 4.0, 0.70, 0.76},
                                          {"Person 5", Gender::female, 0.6, 4.0, 0.72, 0.78}};
  std::ostringstream csv;  // written to --data at the end
  csv << "subject,trial,distance,answer,b_p,b_i\n";
  std::printf("Robot study in simulation (Sec. 4.2): %zu trials per subject, personal memory\n",
              params.trials);
  int inside_all = 0;
  for (std::size_t k = 0; k < subjects.size(); ++k) {
    const SubjectSpec& sub = subjects[k];
    proxemics::social::Person<double> person;
    person.position = ex::Point(0.0, 0.0);
    person.facing = 0.0;
    person.gender = sub.gender;
    person.relationship = sub.relationship;
    person.id = sub.name;
    const ex::Point robot(sub.distance_m, 0.0);
    ex::HiddenBoundaries b;
    b.private_distance = sub.b_p;
    b.interaction_distance = sub.b_i;
    const ex::StudySubject subject(b);
    const ex::StudyRecord rec =
        ex::run_study(person, robot, subject, params, ex::detail::mix(seed + k));
    std::printf("%s (%s, relationship %.1f, robot from %.1f m): B_p = %.3f m, B_i = %.3f m; ",
                sub.name, sub.gender == Gender::male ? "M" : "Fe", sub.relationship, sub.distance_m,
                b.private_distance, b.interaction_distance);
    std::printf("starts at %.3f m (%s); ", rec.distance.front(),
                rec.answer.front() > 0                      ? "inside the band"
                : rec.distance.front() < b.private_distance ? "inside the private area"
                                                            : "beyond the interaction boundary");
    if (rec.stays_from) {
      ++inside_all;
      std::printf("stays inside [B_p, B_i] from trial %zu on, at %.3f m\n", *rec.stays_from,
                  rec.distance.back());
    } else {
      std::printf("does NOT end inside [B_p, B_i]\n");
    }
    for (std::size_t t = 0; t < rec.distance.size(); ++t) {
      if (verbose)
        std::printf("%s   %4zu: %.3f %s\n",
                    t == 0 ? "  trial, interaction distance (m), answer:\n" : "", t + 1,
                    rec.distance[t], rec.answer[t] > 0 ? "yes" : "no");
      csv << k + 1 << ',' << t + 1 << ',' << rec.distance[t] << ',' << rec.answer[t] << ','
          << b.private_distance << ',' << b.interaction_distance << '\n';
    }
  }
  std::printf("\n%d of %zu subjects: the interaction distance converges into [B_p, B_i]\n",
              inside_all, subjects.size());
  if (!data.empty()) cli::write_file(data, [&](std::ostream& out) { out << csv.str(); });
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return study(argc, argv); });
}
