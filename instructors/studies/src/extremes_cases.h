// Internal to the extremes (extremes_*.cpp): a case is its description and the function
// that measures it.
#pragma once

#include <cglib/studies/extremes.h>

#include <functional>
#include <vector>

namespace cglib::jobs {

struct ExtremeCase {
    Extreme extreme;
    std::function<ExtremeResult()> measure; // fills error and detail
};

std::vector<ExtremeCase> gauss_extreme_cases();
std::vector<ExtremeCase> fourier_extreme_cases();
std::vector<ExtremeCase> bvh_extreme_cases();

} // namespace cglib::jobs
