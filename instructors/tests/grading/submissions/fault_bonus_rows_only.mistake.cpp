// SUBMISSION: fault
// TASK: bonus
// LOSES: 5.25
// CHECK: 9 checks, among them Bonus.MatchesTheReferenceTransforms, Bonus.DeltaHasFlatAmplitudeAndLinearPhase
// WHAT: the transform runs along the rows only and forgets the columns

// REPLACES: separable_dft
template <typename Real> ComplexImage separable_dft(const ComplexImage& input, DiscreteFourier2D::Direction direction)
{
    const int width = input.width, height = input.height;
    std::vector<std::complex<Real>> data(input.values.begin(), input.values.end());

    // Along every row (length width).
    std::vector<std::complex<Real>> line(static_cast<size_t>(width));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x)
            line[static_cast<size_t>(x)] = data[static_cast<size_t>(y) * width + x];
        line = centred_dft_1d(line, direction);
        for (int x = 0; x < width; ++x)
            data[static_cast<size_t>(y) * width + x] = line[static_cast<size_t>(x)];
    }

    ComplexImage output(width, height);
    for (size_t i = 0; i < output.values.size(); ++i)
        output.values[i] = std::complex<float>(data[i]);
    return output;
}
