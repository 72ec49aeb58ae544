// The paper's fuzzy social-relationship model (preset): values against fuzzylite 6 on
// examples/data/paper_social_relationship.fll (reference values from scripts/fuzzy_reference.sh),
// the effect of the means, sigma_si, and validation errors.
#include <proxemics/social/relationship_model.hpp>

#include "../fuzzy/reference_data.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace proxemics::social;
using Catch::Matchers::WithinAbs;

TEST_CASE("the preset agrees with fuzzylite 6 on the paper's FLL file",
          "[social][relationship_model]") {
  const RelationshipModeld model;
  const auto ref = proxemics_test::read_reference("paper_social_relationship");
  REQUIRE(ref.rows.size() > 300);
  const double tol = ref.tolerance.at(0);
  CHECK(tol == Approx(6e-11));  // 1e-9 x the output range 0.06
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    const auto& row = ref.rows[r];
    REQUIRE((row[0] == 0.0 || row[0] == 1.0));
    const Gender g = row[0] == 0.0 ? Gender::male : Gender::female;
    const double value = model.output(g, row[1], row[2]);
    INFO("row " << r << ": gender " << row[0] << " distance " << row[1] << " relationship "
                << row[2] << " -> " << value << " vs fuzzylite " << ref.outputs[r][0]);
    CHECK(proxemics_test::agrees(value, ref.outputs[r][0], tol));
  }
}

TEST_CASE("hand-checked points of the preset", "[social][relationship_model]") {
  const RelationshipModeld model;
  // fuzzylite 6 values (17 digits) of the FLL file.
  CHECK_THAT(model.output(Gender::male, 150, 0.2), WithinAbs(0.02999999999999995, 6e-11));
  CHECK_THAT(model.output(Gender::female, 450, 0.8), WithinAbs(0.03500254080085813, 6e-11));
  CHECK_THAT(model.output(Gender::female, 100, 0.0), WithinAbs(0.02787106613036526, 6e-11));
  // sigma_si [m] = 10 x output.
  CHECK(model.sigma_si(Gender::female, 450, 0.8) == 10 * model.output(Gender::female, 450, 0.8));
  // A stranger far from a man: PA dominates (0.035); near a man: SA (0.045) -> larger.
  CHECK(model.output(Gender::male, 100, 1.0) > model.output(Gender::male, 600, 1.0));
  CHECK_THAT(model.output(Gender::male, 100, 1.0), WithinAbs(0.045, 2e-3));
  CHECK_THAT(model.output(Gender::male, 600, 1.0), WithinAbs(0.035, 2e-3));
  // The float model agrees to float precision.
  const RelationshipModel<float> model_f;
  CHECK_THAT(double(model_f.output(Gender::female, 450.0f, 0.8f)),
             WithinAbs(0.03500254080085813, 1e-6));
}

TEST_CASE("no rule fires for a relationship degree far outside [0, 1]: the fallback output",
          "[social][relationship_model]") {
  const RelationshipModeld model;
  CHECK(model.output(Gender::male, 100, 3.0) == model.parameters().fallback_output);
  CHECK(model.parameters().fallback_output == 0.045);
  const auto s = model.rule_strengths(Gender::male, 100, 3.0);
  for (double v : s) CHECK(v < 1e-6);
}

TEST_CASE("rule strengths follow Table 1's order", "[social][relationship_model]") {
  const RelationshipModeld model;
  const auto s = model.rule_strengths(Gender::female, 300, 0.5);  // Near = Far = 0.5, Acq = 1
  for (std::size_t r = 0; r < 6; ++r) CHECK(s[r] == 0.0);         // the male rules
  CHECK_THAT(s[7], WithinAbs(0.5, 1e-15));                        // Fe Near Acq
  CHECK_THAT(s[10], WithinAbs(0.5, 1e-15));                       // Fe Far Acq
}

TEST_CASE("the means change the output as the learner expects", "[social][relationship_model]") {
  const RelationshipModeld initial;
  CHECK(initial.means().familiar == 0.0);
  CHECK(initial.means().acquaintance == 0.5);
  CHECK(initial.means().stranger == 1.0);
  const RelationshipModeld truth = initial.with_means(paper_ground_truth_means());
  CHECK(truth.means().familiar == 0.2);
  CHECK(truth.means().stranger == 0.8);
  CHECK(truth.parameters().relationship_sd == initial.parameters().relationship_sd);
  // A man at relationship 0.8, far: with mu_Str = 0.8 the Str rule (PA) fires fully -> closer to
  // PA.
  const double a = initial.output(Gender::male, 500, 0.8), b = truth.output(Gender::male, 500, 0.8);
  CHECK(a != b);
  CHECK(std::fabs(b - 0.035) < std::fabs(a - 0.035));
  // Moving mu_Str onto the person's degree strengthens rule "M Far Str -> PA".
  CHECK(truth.rule_strengths(Gender::male, 500, 0.8)[5] >
        initial.rule_strengths(Gender::male, 500, 0.8)[5]);
  // The literal off-grid ground truth is accepted too.
  CHECK_NOTHROW(initial.with_means({0.15, 0.5, 0.8}));
  CHECK(paper_initial_means<float>().acquaintance == 0.5f);
}

TEST_CASE("the swapped reading of FPA/NPA is a parameter choice", "[social][relationship_model]") {
  const auto p = RelationshipModeld::Parameters::swapped_fpa_npa();
  CHECK(p.fpa.mean == 0.06);
  CHECK(p.fpa.standard_deviation == 0.0035);
  CHECK(p.npa.mean == 0.065);
  const RelationshipModeld swapped(p);
  const RelationshipModeld printed;
  // A familiar man: NPA only. Printed NPA is nearly flat (centroid ~0.03); swapped NPA sits at the
  // top.
  CHECK(swapped.output(Gender::male, 100, 0.0) > printed.output(Gender::male, 100, 0.0));
}

TEST_CASE("bad parameters throw std::invalid_argument naming the parameter",
          "[social][relationship_model]") {
  auto error_of = [](auto change) {
    RelationshipModeld::Parameters p;
    change(p);
    try {
      RelationshipModeld m(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  using P = RelationshipModeld::Parameters;
  CHECK(error_of([](P& p) { p.means.familiar = -0.1; }) ==
        "proxemics::social::RelationshipModel: means.familiar must be in [0, 1], got -0.1");
  CHECK(error_of([](P& p) { p.means.stranger = 1.5; }) ==
        "proxemics::social::RelationshipModel: means.stranger must be in [0, 1], got 1.5");
  CHECK(error_of([](P& p) { p.means.acquaintance = std::nan(""); }) ==
        "proxemics::social::RelationshipModel: means.acquaintance must be in [0, 1], got nan");
  CHECK(error_of([](P& p) { p.relationship_sd = 0; }) ==
        "proxemics::social::RelationshipModel: relationship_sd must be > 0 and finite, got 0");
  CHECK(error_of([](P& p) { p.near_slope = 0.35; }) ==
        "proxemics::social::RelationshipModel: near_slope must be in [-inf, 0], got 0.35");
  CHECK(error_of([](P& p) { p.far_slope = 0; }) ==
        "proxemics::social::RelationshipModel: far_slope must be > 0 and finite, got 0");
  CHECK(
      error_of([](P& p) { p.pa.standard_deviation = -1; }) ==
      "proxemics::social::RelationshipModel: pa.standard_deviation must be > 0 and finite, got -1");
  CHECK(error_of([](P& p) { p.npa.mean = std::nan(""); }) ==
        "proxemics::social::RelationshipModel: npa.mean must be finite, got nan");
  CHECK(error_of([](P& p) { p.output_maximum = 0; }) ==
        "proxemics::social::RelationshipModel: output_minimum must be < output_maximum (0), both "
        "finite, got 0");
  CHECK(error_of([](P& p) { p.resolution = 0; }) ==
        "proxemics::social::RelationshipModel: resolution must be in [1, 1024], got 0");
  CHECK(error_of([](P& p) { p.fallback_output = std::nan(""); }) ==
        "proxemics::social::RelationshipModel: fallback_output must be finite, got nan");
  CHECK(error_of([](P& p) { p.output_to_metres = 0; }) ==
        "proxemics::social::RelationshipModel: output_to_metres must be > 0 and finite, got 0");
  CHECK_THROWS_AS(RelationshipModeld().with_means({0.2, 0.5, 2.0}), std::invalid_argument);
}
