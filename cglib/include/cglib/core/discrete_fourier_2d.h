/// \file
/// `DiscreteFourier2D`: the centred, unitary 2D discrete Fourier transform of the bonus
/// task of exercise sheet 4. Its body is the students' work, in `04_bvh/exercise_04.cpp`.
///
/// For an image x of M rows and N columns (x_{kl}: row k, column l) the sheet defines
///   forward (1):  X_{kl} = 1/sqrt(MN) sum_{m,n} x_{mn} e^{-2 pi i m (k/M - 1/2)} e^{-2 pi i n (l/N - 1/2)}
///   inverse (2):  x_{kl} = 1/sqrt(MN) sum_{m,n} X_{mn} e^{+2 pi i k (m/M - 1/2)} e^{+2 pi i l (n/N - 1/2)}
/// The -1/2 terms centre the spectrum: for even sizes the constant part of an image lands
/// at (M/2, N/2). Both transforms are unitary (they keep the sum of |x|^2) and each undoes
/// the other.
///
/// The students' `transform` computes both directions; the sheet asks for the inverse, the
/// tests and the benchmark also need the forward one, and one function with a direction
/// keeps the two from drifting apart. Other transforms of the registry (jobs/methods.h)
/// follow the same convention.
#pragma once

#include <cglib/core/complex_image.h>

/// The sheet's separable discrete Fourier transform.
class DiscreteFourier2D
{
public:
    /// Which of the sheet's two transforms.
    enum Direction {
        FORWARD, ///< equation (1): image to spectrum
        INVERSE, ///< equation (2): spectrum to image (what the sheet asks for)
    };

    /// The number type the sums are accumulated in. Float loses about log10(M) digits on
    /// sums of M terms; double keeps the result at float's rounding.
    enum Accumulation {
        FLOAT,
        DOUBLE,
    };

    /// The transform of `input` (any width and height, not only powers of two or squares),
    /// computed separably: first along every row, then along every column, O(MN (M + N)).
    /// An empty input gives an empty result. Throws `std::invalid_argument` if
    /// `input.values` does not hold `width * height` numbers.
    static ComplexImage transform(
        const ComplexImage& input, Direction direction = INVERSE, Accumulation accumulation = DOUBLE);
};
