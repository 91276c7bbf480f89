// SUBMISSION: fault
// TASK: bonus
// LOSES: 7.25
// CHECK: 13 checks, among them Bonus.MatchesTheReferenceTransforms, Bonus.ForwardThenInverseIsIdentity
// WHAT: each 1D pass scales by 1/n instead of 1/sqrt(n), so the 2D transform has 1/(MN) instead of 1/sqrt(MN)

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
    const Real scale = static_cast<Real>(1.0 / n);

    std::vector<std::complex<Real>> result(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        Real re = 0, im = 0;
        int j = 0; // m * k modulo n
        for (int m = 0; m < n; ++m) {
            // The forward sign (-1)^m goes with each term, the inverse (-1)^k after the sum.
            std::complex<Real> term = x[static_cast<size_t>(m)];
            if (direction == DiscreteFourier2D::FORWARD && m % 2 == 1)
                term = -term;
            const std::complex<Real> wj = w[static_cast<size_t>(j)];
            // term * wj, written out: std::complex's operator* checks for NaN on every call.
            re += term.real() * wj.real() - term.imag() * wj.imag();
            im += term.real() * wj.imag() + term.imag() * wj.real();
            j += k;
            if (j >= n)
                j -= n;
        }
        const Real sign_k = direction == DiscreteFourier2D::INVERSE && k % 2 == 1 ? Real(-1) : Real(1);
        result[static_cast<size_t>(k)] = std::complex<Real>(sign_k * re * scale, sign_k * im * scale);
    }
    return result;
}
