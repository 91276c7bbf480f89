// cglib::fft_2d: batched Stockham mixed-radix FFT with Bluestein for lengths with large
// prime factors. See fft.h for the method.
//
// Layout: a 1D transform works on a *batch* of `width` signals side by side, element i of
// signal b at [i * width + b], with real and imaginary parts in separate arrays. Every
// butterfly then runs over `stride * width` contiguous floats with one twiddle factor, a
// loop the compiler vectorises. The 2D transform copies blocks of rows (transposed) or
// columns of the image into such a batch, transforms it, and copies it back.
//
// Built for the compiler's baseline like the rest of cglib. Compiled a second time for
// AVX2 and picked at load time (target_clones), the 1021 x 1021 transform took about 15 %
// less (22-27 ms against 27-39 ms, 1.3-1.5 against 1.6-2.3 times FFTW's in the same runs):
// a few milliseconds no user notices. -DCGLIB_ARCH=x86-64-v3 builds everything for AVX2.
#include <cglib/methods/fft.h>

#include <cglib/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER)
#define CGLIB_RESTRICT __restrict
#else
#define CGLIB_RESTRICT
#endif

namespace cglib {
namespace {

constexpr double pi = 3.14159265358979323846;
// Signals transformed together. Eight complex floats are one 64-byte cache line when a
// block of columns is gathered from the image, and a batch of the longest signals (a
// Bluestein length of a few thousand, ping-pong buffers included) stays within L2.
constexpr int batch_signals = 8;
// The longest 1D transform, as many as the largest image has pixels.
constexpr int max_length = 1 << 28;
// Primes up to this are radices of the mixed-radix transform; a larger prime factor makes
// the O(p^2) butterfly slower than Bluestein's three transforms of a smooth length.
constexpr int largest_direct_radix = 13;

// e^{sign 2 pi i numerator / denominator}, the phase reduced exactly in integers first.
void unit_root(long long numerator, long long denominator, int sign, float& re, float& im)
{
    const long long reduced = ((numerator % denominator) + denominator) % denominator;
    const double angle = sign * 2.0 * pi * static_cast<double>(reduced) / static_cast<double>(denominator);
    re = static_cast<float>(std::cos(angle));
    im = static_cast<float>(std::sin(angle));
}

std::vector<int> prime_factors(int n)
{
    std::vector<int> factors;
    for (int p = 2; static_cast<long long>(p) * p <= n; ++p)
        while (n % p == 0) {
            factors.push_back(p);
            n /= p;
        }
    if (n > 1)
        factors.push_back(n);
    return factors;
}

// The smallest length >= n with no prime factor other than 2, 3 and 5.
int smooth_length_at_least(int n)
{
    for (int length = std::max(n, 1);; ++length) {
        int rest = length;
        for (int p : { 2, 3, 5 })
            while (rest % p == 0)
                rest /= p;
        if (rest == 1)
            return length;
    }
}

// A batch of complex signals in split form; see the file comment for the layout.
struct Batch {
    float* re;
    float* im;
};

// One Stockham stage: radix r on sub-transforms of length `length` = r * m, `stride`
// signals interleaved (stride = product of the earlier radices). For p in [0, m) and
// j, k in [0, r):
//   a_j = x[stride * (p + j m)],  y[stride * (r p + k)] = w^{p k} sum_j a_j e^{sign 2 pi i j k / r},
// with w = e^{sign 2 pi i / length}; every index carries the batch (times `width`).
struct Stage {
    int radix = 0;
    int m = 0;
    int stride = 0;
    std::vector<float> twiddle_re, twiddle_im; // w^{p k} at [(k - 1) * m + p], k >= 1
    std::vector<float> root_re, root_im; // e^{sign 2 pi i q / r} at [q], q in [0, r)
};

// Multiplies the `count` numbers at (re, im) by (wr, wi) and stores them at (out_re, out_im).
void store_rotated(const float* re, const float* im, float wr, float wi, float* out_re, float* out_im, int count)
{
    for (int t = 0; t < count; ++t) {
        const float a = re[t], b = im[t];
        out_re[t] = a * wr - b * wi;
        out_im[t] = a * wi + b * wr;
    }
}

// The radix-2, -4 and -3 butterflies of one index p over `count` floats. Every pointer is
// its own parameter marked restrict: a stage reads one buffer and writes the other
// (Stockham ping-pong), and only restrict parameters let the compiler vectorise these
// loops without run-time overlap checks, of which it allows only a few per loop.
void butterflies_2(const float* CGLIB_RESTRICT a0r, const float* CGLIB_RESTRICT a0i, const float* CGLIB_RESTRICT a1r,
    const float* CGLIB_RESTRICT a1i, float* CGLIB_RESTRICT y0r, float* CGLIB_RESTRICT y0i, float* CGLIB_RESTRICT y1r,
    float* CGLIB_RESTRICT y1i, float w1r, float w1i, int count)
{
    for (int t = 0; t < count; ++t) {
        const float sr = a0r[t] + a1r[t], si = a0i[t] + a1i[t];
        const float dr = a0r[t] - a1r[t], di = a0i[t] - a1i[t];
        y0r[t] = sr;
        y0i[t] = si;
        y1r[t] = dr * w1r - di * w1i;
        y1i[t] = dr * w1i + di * w1r;
    }
}

// Twiddle factors w^p, w^2p, w^3p of a radix-4 butterfly (real, imaginary).
struct Twiddles3 {
    float w1r, w1i, w2r, w2i, w3r, w3i;
};

void butterflies_4(const float* CGLIB_RESTRICT a0r, const float* CGLIB_RESTRICT a0i, const float* CGLIB_RESTRICT a1r,
    const float* CGLIB_RESTRICT a1i, const float* CGLIB_RESTRICT a2r, const float* CGLIB_RESTRICT a2i,
    const float* CGLIB_RESTRICT a3r, const float* CGLIB_RESTRICT a3i, float* CGLIB_RESTRICT y0r,
    float* CGLIB_RESTRICT y0i, float* CGLIB_RESTRICT y1r, float* CGLIB_RESTRICT y1i, float* CGLIB_RESTRICT y2r,
    float* CGLIB_RESTRICT y2i, float* CGLIB_RESTRICT y3r, float* CGLIB_RESTRICT y3i, Twiddles3 w, float sign, int count)
{
    for (int t = 0; t < count; ++t) {
        const float s02r = a0r[t] + a2r[t], s02i = a0i[t] + a2i[t];
        const float d02r = a0r[t] - a2r[t], d02i = a0i[t] - a2i[t];
        const float s13r = a1r[t] + a3r[t], s13i = a1i[t] + a3i[t];
        // e^{sign 2 pi i / 4} (a1 - a3) = sign i (a1 - a3)
        const float e13r = -sign * (a1i[t] - a3i[t]), e13i = sign * (a1r[t] - a3r[t]);
        const float b1r = d02r + e13r, b1i = d02i + e13i;
        const float b2r = s02r - s13r, b2i = s02i - s13i;
        const float b3r = d02r - e13r, b3i = d02i - e13i;
        y0r[t] = s02r + s13r;
        y0i[t] = s02i + s13i;
        y1r[t] = b1r * w.w1r - b1i * w.w1i;
        y1i[t] = b1r * w.w1i + b1i * w.w1r;
        y2r[t] = b2r * w.w2r - b2i * w.w2i;
        y2i[t] = b2r * w.w2i + b2i * w.w2r;
        y3r[t] = b3r * w.w3r - b3i * w.w3i;
        y3i[t] = b3r * w.w3i + b3i * w.w3r;
    }
}

// Twiddle factors w^p, w^2p of a radix-3 butterfly (real, imaginary).
struct Twiddles2 {
    float w1r, w1i, w2r, w2i;
};

void butterflies_3(const float* CGLIB_RESTRICT a0r, const float* CGLIB_RESTRICT a0i, const float* CGLIB_RESTRICT a1r,
    const float* CGLIB_RESTRICT a1i, const float* CGLIB_RESTRICT a2r, const float* CGLIB_RESTRICT a2i,
    float* CGLIB_RESTRICT y0r, float* CGLIB_RESTRICT y0i, float* CGLIB_RESTRICT y1r, float* CGLIB_RESTRICT y1i,
    float* CGLIB_RESTRICT y2r, float* CGLIB_RESTRICT y2i, Twiddles2 w, float sign, int count)
{
    const float h = sign * static_cast<float>(std::sqrt(3.0) / 2.0); // Im e^{sign 2 pi i / 3}
    for (int t = 0; t < count; ++t) {
        const float s12r = a1r[t] + a2r[t], s12i = a1i[t] + a2i[t];
        const float cr = a0r[t] - 0.5f * s12r, ci = a0i[t] - 0.5f * s12i;
        // i h (a1 - a2)
        const float er = -h * (a1i[t] - a2i[t]), ei = h * (a1r[t] - a2r[t]);
        const float b1r = cr + er, b1i = ci + ei, b2r = cr - er, b2i = ci - ei;
        y0r[t] = a0r[t] + s12r;
        y0i[t] = a0i[t] + s12i;
        y1r[t] = b1r * w.w1r - b1i * w.w1i;
        y1i[t] = b1r * w.w1i + b1i * w.w1r;
        y2r[t] = b2r * w.w2r - b2i * w.w2i;
        y2i[t] = b2r * w.w2i + b2i * w.w2r;
    }
}

// The accumulation of the generic odd radix: y += a * c over `count` floats.
void add_rotated(const float* CGLIB_RESTRICT ar, const float* CGLIB_RESTRICT ai, float cr, float ci,
    float* CGLIB_RESTRICT yr, float* CGLIB_RESTRICT yi, int count)
{
    for (int t = 0; t < count; ++t) {
        const float a = ar[t], b = ai[t];
        yr[t] += a * cr - b * ci;
        yi[t] += a * ci + b * cr;
    }
}

// The butterflies of one stage, `run` floats (stride * width) per index.
void run_stage(const Stage& s, int sign, Batch x, Batch y, int width)
{
    const int r = s.radix;
    const int m = s.m;
    const size_t run = static_cast<size_t>(s.stride) * width;
    const int count = static_cast<int>(run);
    for (int p = 0; p < m; ++p) {
        // Inputs a_j at stride * (p + j m), outputs at stride * (r p + k).
        auto in_re = [&](int j) { return x.re + (static_cast<size_t>(p) + static_cast<size_t>(j) * m) * run; };
        auto in_im = [&](int j) { return x.im + (static_cast<size_t>(p) + static_cast<size_t>(j) * m) * run; };
        auto out_re = [&](int k) { return y.re + (static_cast<size_t>(r) * p + k) * run; };
        auto out_im = [&](int k) { return y.im + (static_cast<size_t>(r) * p + k) * run; };
        auto tw_re = [&](int k) { return s.twiddle_re[static_cast<size_t>(k - 1) * m + p]; };
        auto tw_im = [&](int k) { return s.twiddle_im[static_cast<size_t>(k - 1) * m + p]; };

        if (r == 2) {
            butterflies_2(in_re(0), in_im(0), in_re(1), in_im(1), out_re(0), out_im(0), out_re(1), out_im(1), tw_re(1),
                tw_im(1), count);
        } else if (r == 4) {
            butterflies_4(in_re(0), in_im(0), in_re(1), in_im(1), in_re(2), in_im(2), in_re(3), in_im(3), out_re(0),
                out_im(0), out_re(1), out_im(1), out_re(2), out_im(2), out_re(3), out_im(3),
                { tw_re(1), tw_im(1), tw_re(2), tw_im(2), tw_re(3), tw_im(3) }, static_cast<float>(sign), count);
        } else if (r == 3) {
            butterflies_3(in_re(0), in_im(0), in_re(1), in_im(1), in_re(2), in_im(2), out_re(0), out_im(0), out_re(1),
                out_im(1), out_re(2), out_im(2), { tw_re(1), tw_im(1), tw_re(2), tw_im(2) }, static_cast<float>(sign),
                count);
        } else {
            // Any odd prime radix: the O(r^2) DFT of the r inputs, one output at a time,
            // accumulated in the output row and then rotated by its twiddle factor.
            for (int k = 0; k < r; ++k) {
                float* yr = out_re(k);
                float* yi = out_im(k);
                std::copy(in_re(0), in_re(0) + count, yr);
                std::copy(in_im(0), in_im(0) + count, yi);
                for (int j = 1; j < r; ++j) {
                    const int q = static_cast<int>((static_cast<long long>(j) * k) % r);
                    const float cr = s.root_re[static_cast<size_t>(q)], ci = s.root_im[static_cast<size_t>(q)];
                    add_rotated(in_re(j), in_im(j), cr, ci, yr, yi, count);
                }
                if (k > 0)
                    store_rotated(yr, yi, tw_re(k), tw_im(k), yr, yi, count);
            }
        }
    }
}

// The unnormalised transform X_k = sum_j x_j e^{sign 2 pi i j k / n} of a batch.
class BatchTransform
{
public:
    BatchTransform(int n, int sign)
        : m_n(n)
        , m_sign(sign)
    {
        const std::vector<int> factors = prime_factors(n);
        if (!factors.empty() && factors.back() > largest_direct_radix)
            plan_bluestein();
        else
            plan_mixed_radix(factors);
    }

    int length() const { return m_n; }

    /// Floats per part of scratch that `run` needs for a batch of `width` signals.
    size_t scratch_floats(int width) const
    {
        const size_t n = static_cast<size_t>(m_n) * width;
        if (!m_convolution)
            return n;
        const size_t l = static_cast<size_t>(m_convolution->length()) * width;
        return 2 * l + m_convolution->scratch_floats(width);
    }

    /// Transforms the batch `data` (`length() * width` numbers) in place, using `scratch`
    /// (`scratch_floats(width)` floats per part).
    void run(Batch data, Batch scratch, int width) const
    {
        if (m_convolution)
            run_bluestein(data, scratch, width);
        else
            run_mixed_radix(data, scratch, width);
    }

private:
    void plan_mixed_radix(std::vector<int> factors)
    {
        // Factors 2 are grouped into radix 4, which needs fewer passes over the data.
        std::vector<int> radices;
        long long twos = std::count(factors.begin(), factors.end(), 2);
        for (; twos >= 2; twos -= 2)
            radices.push_back(4);
        if (twos == 1)
            radices.push_back(2);
        for (int f : factors)
            if (f != 2)
                radices.push_back(f);

        int length = m_n;
        int stride = 1;
        for (int r : radices) {
            Stage stage;
            stage.radix = r;
            stage.m = length / r;
            stage.stride = stride;
            stage.twiddle_re.resize(static_cast<size_t>(r - 1) * stage.m);
            stage.twiddle_im.resize(stage.twiddle_re.size());
            for (int k = 1; k < r; ++k)
                for (int p = 0; p < stage.m; ++p) {
                    const size_t i = static_cast<size_t>(k - 1) * stage.m + p;
                    unit_root(static_cast<long long>(p) * k, length, m_sign, stage.twiddle_re[i], stage.twiddle_im[i]);
                }
            stage.root_re.resize(static_cast<size_t>(r));
            stage.root_im.resize(static_cast<size_t>(r));
            for (int q = 0; q < r; ++q)
                unit_root(q, r, m_sign, stage.root_re[static_cast<size_t>(q)], stage.root_im[static_cast<size_t>(q)]);
            m_stages.push_back(std::move(stage));
            length /= r;
            stride *= r;
        }
    }

    void run_mixed_radix(Batch data, Batch scratch, int width) const
    {
        Batch x = data, y = scratch;
        for (const Stage& stage : m_stages) {
            run_stage(stage, m_sign, x, y, width);
            std::swap(x, y);
        }
        if (x.re != data.re) {
            const size_t n = static_cast<size_t>(m_n) * width;
            std::copy(x.re, x.re + n, data.re);
            std::copy(x.im, x.im + n, data.im);
        }
    }

    // X_k = c_k sum_j (x_j c_j) conj(c_{k-j}) with the chirp c_j = e^{sign pi i j^2 / n}
    // (from jk = (j^2 + k^2 - (k-j)^2) / 2): a cyclic convolution of length L >= 2n - 1.
    // The phase j^2 is reduced modulo 2n in integers, so the chirp is exact for any n.
    void plan_bluestein()
    {
        const int n = m_n;
        const int l = smooth_length_at_least(2 * n - 1);
        m_convolution = std::make_unique<BatchTransform>(l, -1);
        m_inverse_convolution = std::make_unique<BatchTransform>(l, +1);
        m_chirp_re.resize(static_cast<size_t>(n));
        m_chirp_im.resize(static_cast<size_t>(n));
        for (int j = 0; j < n; ++j) {
            const long long j2 = static_cast<long long>(j) * j;
            unit_root(j2, 2LL * n, m_sign, m_chirp_re[static_cast<size_t>(j)], m_chirp_im[static_cast<size_t>(j)]);
        }
        // The kernel conj(c_j) at j and L - j, transformed once, 1/L of the inverse folded in.
        std::vector<float> kr(static_cast<size_t>(l), 0.0f), ki(static_cast<size_t>(l), 0.0f);
        for (int j = 0; j < n; ++j) {
            kr[static_cast<size_t>(j)] = m_chirp_re[static_cast<size_t>(j)];
            ki[static_cast<size_t>(j)] = -m_chirp_im[static_cast<size_t>(j)];
            if (j > 0) {
                kr[static_cast<size_t>(l - j)] = kr[static_cast<size_t>(j)];
                ki[static_cast<size_t>(l - j)] = ki[static_cast<size_t>(j)];
            }
        }
        std::vector<float> sr(m_convolution->scratch_floats(1)), si(sr.size());
        m_convolution->run({ kr.data(), ki.data() }, { sr.data(), si.data() }, 1);
        const float inverse_l = 1.0f / static_cast<float>(l);
        for (float& v : kr)
            v *= inverse_l;
        for (float& v : ki)
            v *= inverse_l;
        m_kernel_re = std::move(kr);
        m_kernel_im = std::move(ki);
    }

    void run_bluestein(Batch data, Batch scratch, int width) const
    {
        const int n = m_n;
        const int l = m_convolution->length();
        const size_t w = static_cast<size_t>(width);
        Batch a { scratch.re, scratch.im };
        Batch inner { scratch.re + static_cast<size_t>(l) * w, scratch.im + static_cast<size_t>(l) * w };
        for (int j = 0; j < n; ++j)
            store_rotated(data.re + j * w, data.im + j * w, m_chirp_re[static_cast<size_t>(j)],
                m_chirp_im[static_cast<size_t>(j)], a.re + j * w, a.im + j * w, width);
        std::fill(a.re + n * w, a.re + l * w, 0.0f);
        std::fill(a.im + n * w, a.im + l * w, 0.0f);
        m_convolution->run(a, inner, width);
        for (int k = 0; k < l; ++k)
            store_rotated(a.re + k * w, a.im + k * w, m_kernel_re[static_cast<size_t>(k)],
                m_kernel_im[static_cast<size_t>(k)], a.re + k * w, a.im + k * w, width);
        m_inverse_convolution->run(a, inner, width);
        for (int k = 0; k < n; ++k)
            store_rotated(a.re + k * w, a.im + k * w, m_chirp_re[static_cast<size_t>(k)],
                m_chirp_im[static_cast<size_t>(k)], data.re + k * w, data.im + k * w, width);
    }

    int m_n;
    int m_sign;
    std::vector<Stage> m_stages;
    std::unique_ptr<BatchTransform> m_convolution, m_inverse_convolution;
    std::vector<float> m_chirp_re, m_chirp_im, m_kernel_re, m_kernel_im;
};

// Per-thread buffers, kept between calls so that large blocks are not mapped and faulted
// in again for every batch.
struct WorkBuffers {
    std::vector<float> data_re, data_im, scratch_re, scratch_im;

    void reserve(size_t data_floats, size_t scratch_floats)
    {
        for (auto* v : { &data_re, &data_im })
            if (v->size() < data_floats)
                v->resize(data_floats);
        for (auto* v : { &scratch_re, &scratch_im })
            if (v->size() < scratch_floats)
                v->resize(scratch_floats);
    }
};

WorkBuffers& thread_buffers()
{
    thread_local WorkBuffers buffers;
    return buffers;
}

// (-1)^(x + y): the factor e^{-2 pi i m (-1/2)} e^{-2 pi i n (-1/2)} that centres the spectrum.
inline float checkerboard(long long x, long long y)
{
    return ((x + y) & 1) ? -1.0f : 1.0f;
}

} // namespace

ComplexImage fft_2d(const ComplexImage& input, DiscreteFourier2D::Direction direction)
{
    if (input.width < 0 || input.height < 0
        || input.values.size() != static_cast<size_t>(input.width) * static_cast<size_t>(input.height))
        throw std::invalid_argument("fft_2d: input of " + std::to_string(input.width) + "x"
            + std::to_string(input.height) + " holds " + std::to_string(input.values.size()) + " numbers");
    const int width = input.width;
    const int height = input.height;
    ComplexImage output(width, height);
    if (input.empty())
        return output;
    // Bluestein's padded length 2n - 1 and the plan's index arithmetic stay in int below this.
    if (width > max_length || height > max_length)
        throw std::invalid_argument("fft_2d: size " + std::to_string(width) + "x" + std::to_string(height)
            + " exceeds the limit of 2^28 per side");

    // Forward (1) = unitary DFT of the input times (-1)^(x+y); inverse (2) = (-1)^(x+y)
    // times the unitary inverse DFT. The factor 1/sqrt(MN) is applied once, at the end.
    const bool forward = direction == DiscreteFourier2D::FORWARD;
    const int sign = forward ? -1 : +1;
    const BatchTransform along_x(width, sign);
    const BatchTransform along_y(height, sign);
    const float scale = static_cast<float>(1.0 / std::sqrt(static_cast<double>(width) * height));
    const size_t row_length = static_cast<size_t>(width);

    // Rows: a block of rows, transposed so that x is the transform index.
    const int row_blocks = (height + batch_signals - 1) / batch_signals;
    parallel_for(0, row_blocks, [&](int block) {
        const int y0 = block * batch_signals;
        const int count = std::min(batch_signals, height - y0);
        WorkBuffers& work = thread_buffers();
        work.reserve(row_length * count, along_x.scratch_floats(count));
        for (int b = 0; b < count; ++b) {
            const std::complex<float>* row = &input.values[(static_cast<size_t>(y0) + b) * row_length];
            for (int x = 0; x < width; ++x) {
                const float f = forward ? checkerboard(x, y0 + b) : 1.0f;
                work.data_re[static_cast<size_t>(x) * count + b] = f * row[x].real();
                work.data_im[static_cast<size_t>(x) * count + b] = f * row[x].imag();
            }
        }
        along_x.run(
            { work.data_re.data(), work.data_im.data() }, { work.scratch_re.data(), work.scratch_im.data() }, count);
        for (int b = 0; b < count; ++b) {
            std::complex<float>* row = &output.values[(static_cast<size_t>(y0) + b) * row_length];
            for (int x = 0; x < width; ++x)
                row[x] = { work.data_re[static_cast<size_t>(x) * count + b],
                    work.data_im[static_cast<size_t>(x) * count + b] };
        }
    });

    // Columns: a block of neighbouring columns is already a batch (y is the index).
    const int column_blocks = (width + batch_signals - 1) / batch_signals;
    parallel_for(0, column_blocks, [&](int block) {
        const int x0 = block * batch_signals;
        const int count = std::min(batch_signals, width - x0);
        WorkBuffers& work = thread_buffers();
        work.reserve(static_cast<size_t>(height) * count, along_y.scratch_floats(count));
        for (int y = 0; y < height; ++y) {
            const std::complex<float>* row = &output.values[static_cast<size_t>(y) * row_length + x0];
            for (int b = 0; b < count; ++b) {
                work.data_re[static_cast<size_t>(y) * count + b] = row[b].real();
                work.data_im[static_cast<size_t>(y) * count + b] = row[b].imag();
            }
        }
        along_y.run(
            { work.data_re.data(), work.data_im.data() }, { work.scratch_re.data(), work.scratch_im.data() }, count);
        for (int y = 0; y < height; ++y) {
            std::complex<float>* row = &output.values[static_cast<size_t>(y) * row_length + x0];
            for (int b = 0; b < count; ++b) {
                const float f = scale * (forward ? 1.0f : checkerboard(x0 + b, y));
                row[b] = { f * work.data_re[static_cast<size_t>(y) * count + b],
                    f * work.data_im[static_cast<size_t>(y) * count + b] };
            }
        }
    });
    return output;
}

} // namespace cglib
