// Growing a study: a study folder holds runs of one or more versions of a
// study file. A run's identity (and so its seed) depends only on the study
// seed, its algorithm and problem labels, its dimension and run index, so a
// study may gain algorithms, problems, dimensions and runs without its old
// runs changing. What must not change is what decides an existing label's
// runs: its optimizer and parameter values, budget, population and
// checkpoints (algorithms), its function and box (problems), the study seed
// and whether improvements are recorded. Removing entries only hides them.
//
// The folder keeps those settings for every label it has runs of
// (DIR/tasks.json, "task settings"); a grown study is checked against them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/study/study.hpp"

namespace mh {

// {"seed", "record_improvements", "algorithms": {label: {optimizer, params
// (every parameter's value in this build, as text), max_fes, population,
// checkpoints}}, "problems": {label: {id, bounds}}}.
nlohmann::json task_settings(const Study& study);

// The settings of `a` and `b` together (labels of both). Throws
// std::invalid_argument naming the field ("algorithms.LSHADE.population: 100
// in A, 50 in B") where a label of both has different settings.
nlohmann::json union_settings(const nlohmann::json& a, const nlohmann::json& b, const std::string& a_name,
                              const std::string& b_name);

// The union of studies whose common labels agree (union_settings): every
// algorithm and problem label of any of them (first seen first), each
// problem with the dimensions of all, the largest run count, the rest from
// the first. An algorithm whose budget, population or checkpoints differ
// from the union's study-wide values keeps them as its own. `names` name the
// studies in errors.
Study union_study(const std::vector<Study>& studies, const std::vector<std::string>& names);

}  // namespace mh
