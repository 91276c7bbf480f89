// SUBMISSION: fault
// TASK: bonus
// LOSES: 4.75
// CHECK: 8 checks, among them Bonus.MatchesTheReferenceTransforms, Bonus.DeltaHasFlatAmplitudeAndLinearPhase
// WHAT: the transform drops the -1/2 terms of the sheet's exponents (the plain DFT e^{-+2 pi i m k / n})

// REPLACES: centred_dft_1d
template <typename Real>
std::vector<std::complex<Real>> centred_dft_1d(
    const std::vector<std::complex<Real>>& x, DiscreteFourier2D::Direction direction)
{
    const int n = static_cast<int>(x.size());
    const double pi = 3.14159265358979323846;
    const double sign = direction == DiscreteFourier2D::FORWARD ? -1.0 : 1.0;
    std::vector<std::complex<Real>> w(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j)
        w[static_cast<size_t>(j)] = std::complex<Real>(std::polar(1.0, sign * 2.0 * pi * j / n));
    const Real scale = static_cast<Real>(1.0 / std::sqrt(static_cast<double>(n)));

    std::vector<std::complex<Real>> result(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        Real re = 0, im = 0;
        int j = 0; // m * k modulo n
        for (int m = 0; m < n; ++m) {
            const std::complex<Real> term = x[static_cast<size_t>(m)];
            const std::complex<Real> wj = w[static_cast<size_t>(j)];
            // term * wj, written out: std::complex's operator* checks for NaN on every call.
            re += term.real() * wj.real() - term.imag() * wj.imag();
            im += term.real() * wj.imag() + term.imag() * wj.real();
            j += k;
            if (j >= n)
                j -= n;
        }
        result[static_cast<size_t>(k)] = std::complex<Real>(re * scale, im * scale);
    }
    return result;
}
