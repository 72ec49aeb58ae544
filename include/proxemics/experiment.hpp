#pragma once
/// @file
/// @brief Umbrella header of the experiment area: the paper's learning loop composed from the
/// fuzzy model, the social field, the T-RRT, the R-learner and the visit order.

#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/concepts.hpp>
#include <proxemics/experiment/experiment.hpp>
#include <proxemics/experiment/feedback.hpp>
#include <proxemics/experiment/learners.hpp>
#include <proxemics/experiment/personal_run.hpp>
#include <proxemics/experiment/personal_study.hpp>
#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/robot_study.hpp>
#include <proxemics/experiment/run.hpp>
#include <proxemics/experiment/scenario.hpp>
#include <proxemics/experiment/summary.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/experiment/trrt_legs.hpp>
#include <proxemics/experiment/visit_plan.hpp>
