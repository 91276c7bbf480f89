/// \file
/// The extremes of numerical stability: inputs where float arithmetic breaks (tiny and huge
/// sigmas, kernels wider than the image, values near FLT_MAX and denormals, prime and 1xN
/// transforms, scenes scaled by 1e-6 and 1e6, degenerate triangles, ...). Each is measured
/// against an independent reference (double or long double arithmetic, or brute force) and
/// is the GoogleTest of its name (tests/extremes_test.cpp asserts error <= bound); the
/// report of `cg --tradeoffs` lists each with its measured error.
#pragma once

#include <string>
#include <vector>

namespace cglib::jobs {

/// One extreme case.
struct Extreme {
    /// The GoogleTest that asserts it, "Suite.Name"; empty for a case that is only measured
    /// and reported (its bound is then NaN).
    std::string test;
    std::string area; ///< "Gauss", "Fourier", "BVH" or "Intersection"
    std::string input; ///< what goes in, one line
    std::string measure; ///< what the error is, one line
    double bound = 0.0; ///< the test holds if error <= bound
};

/// A measured case.
struct ExtremeResult {
    Extreme extreme;
    double error = 0.0; ///< the largest error over the case's inputs
    std::string detail; ///< where that error is, and the numbers per method
    bool holds() const { return error <= extreme.bound; }
};

/// Every case, in the report's order.
std::vector<Extreme> extremes();

/// Measures the case of that test name (or, for a reported-only case, that `input`).
/// Throws `std::invalid_argument` for a name no case has.
ExtremeResult measure_extreme(const std::string& name);

} // namespace cglib::jobs
