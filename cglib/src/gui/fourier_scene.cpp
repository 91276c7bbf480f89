#include <cglib/gui/fourier_scene.h>

#include <cglib/core/spectrum_images.h>
#include <cglib/core/srgb8.h>
#include <cglib/jobs/methods.h>

#include <glm/vec3.hpp>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace cglib::gui {
namespace {

constexpr int reconstruction_image = 0, amplitude_image_index = 1, phase_image_index = 2;
// The position of the method `name` in the registry.
int method_index(const std::string& name)
{
    const std::vector<jobs::FourierTransformMethod>& methods = jobs::fourier_methods();
    for (std::size_t i = 0; i < methods.size(); ++i)
        if (methods[i].name == name)
            return int(i);
    return 0;
}
constexpr double pi = 3.14159265358979323846;

double display_to_linear(double v)
{
    return cglib::srgb_to_linear(std::clamp(v, 0.0, 1.0));
}

// The colour map of cyclic_phase_image, in display units.
glm::dvec3 phase_colour(double phase)
{
    return { 0.5 + 0.5 * std::cos(phase), 0.5 + 0.5 * std::cos(phase - 2.0 * pi / 3.0),
        0.5 + 0.5 * std::cos(phase - 4.0 * pi / 3.0) };
}

std::size_t image_bytes(const Image* image)
{
    return image ? image->pixels().size() * sizeof(glm::vec4) : 0;
}

} // namespace

Image cyclic_phase_image(const ComplexImage& spectrum)
{
    if (spectrum.width < 0 || spectrum.height < 0
        || spectrum.values.size() != size_t(spectrum.width) * size_t(spectrum.height))
        throw std::invalid_argument("cyclic_phase_image: " + std::to_string(spectrum.values.size())
            + " values do not fill " + std::to_string(spectrum.width) + "x" + std::to_string(spectrum.height));
    Image image(spectrum.width, spectrum.height);
    for (size_t i = 0; i < spectrum.values.size(); ++i) {
        const double phase = std::arg(std::complex<double>(spectrum.values[i]));
        const glm::dvec3 c = phase_colour(std::isfinite(phase) ? phase : 0.0);
        image.pixels()[i] = glm::vec4(
            float(display_to_linear(c.r)), float(display_to_linear(c.g)), float(display_to_linear(c.b)), 1.0f);
    }
    return image;
}

std::vector<std::string> FourierScene::image_ids()
{
    return { "reconstruction", "amplitude", "phase" };
}

FourierScene::FourierScene(const jobs::FourierOptions& options, const SceneContext& context)
    : m_context(context)
    , m_spectrum_path(jobs::spectrum_file(options))
    , m_decades(options.amplitude_decades)
    , m_method(method_index(options.method))
    , m_wanted_decades(options.amplitude_decades)
    , m_transformed(jobs::fourier_methods().size())
    , m_worker(context.wake)
{
    jobs::check_fourier_options(options);
}

FourierScene::~FourierScene() = default;

std::vector<ImageChoice> FourierScene::images() const
{
    return { { "reconstruction", "reconstruction (the secret image)" }, { "amplitude", "amplitude |X|, log scale" },
        { "phase", "phase arg X, cyclic colours" } };
}

void FourierScene::select_image(int index)
{
    if (index >= 0 && index < 3)
        m_selected = index;
}

std::shared_ptr<const Image> FourierScene::wanted_picture(bool& work_left) const
{
    work_left = false;
    if (!m_spectrum) {
        work_left = m_load_error.empty();
        return nullptr;
    }
    switch (m_wanted_image) {
    case amplitude_image_index:
        work_left = !m_amplitude || m_amplitude_decades != m_wanted_decades;
        return work_left ? nullptr : m_amplitude;
    case phase_image_index:
        return m_phase;
    default:
        const Transformed& t = m_transformed[std::size_t(m_wanted_method)];
        work_left = !t.picture && t.error.empty();
        return t.picture;
    }
}

void FourierScene::update()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_wanted_image = m_selected;
    m_wanted_decades = m_decades;
    m_wanted_method = m_method;
    bool work_left = false;
    const std::shared_ptr<const Image> wanted = wanted_picture(work_left);
    if (work_left && !m_pump_active) {
        m_pump_active = true;
        m_worker.submit([this](const std::atomic<bool>& cancelled) { pump(cancelled); });
    }
    // While the wanted picture is computed, the previous one stays on screen.
    if (wanted && wanted != m_shown) {
        m_shown = wanted;
        ++m_shown_version;
    }
    m_complete = wanted && wanted == m_shown && !work_left;
}

void FourierScene::pump(const std::atomic<bool>& cancelled)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!cancelled) {
        bool work_left = false;
        wanted_picture(work_left);
        if (!work_left)
            break;
        if (!m_spectrum) {
            m_activity = "loading " + m_spectrum_path;
            lock.unlock();
            std::shared_ptr<const ComplexImage> spectrum;
            std::shared_ptr<const Image> phase;
            std::string error;
            try {
                spectrum = std::make_shared<const ComplexImage>(jobs::load_spectrum(m_spectrum_path));
                phase = std::make_shared<const Image>(cyclic_phase_image(*spectrum));
            } catch (const std::exception& e) {
                error = e.what();
            }
            lock.lock();
            m_spectrum = spectrum;
            m_phase = phase;
            m_load_error = error;
        } else if (m_wanted_image == amplitude_image_index) {
            const double decades = m_wanted_decades;
            const std::shared_ptr<const ComplexImage> spectrum = m_spectrum;
            m_activity = "amplitude picture";
            lock.unlock();
            std::shared_ptr<const Image> amplitude;
            std::string error;
            try {
                amplitude = std::make_shared<const Image>(cglib::amplitude_image(*spectrum, decades));
            } catch (const std::exception& e) {
                error = e.what();
            }
            lock.lock();
            m_amplitude = amplitude;
            m_amplitude_decades = decades;
            if (!error.empty()) {
                m_load_error = error;
                break;
            }
        } else {
            const int method = m_wanted_method;
            const std::shared_ptr<const ComplexImage> spectrum = m_spectrum;
            const jobs::FourierTransformMethod& transform = jobs::fourier_methods()[std::size_t(method)];
            m_activity = "inverse transform, " + transform.name;
            lock.unlock();
            std::shared_ptr<const Image> reconstruction;
            double seconds = 0.0;
            double ratio = 0.0, largest_imaginary = 0.0;
            std::string error;
            try {
                const auto start = std::chrono::steady_clock::now();
                const ComplexImage result = jobs::reconstruct(*spectrum, transform.name);
                seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                ratio = jobs::imaginary_ratio(result);
                for (const std::complex<float>& z : result.values)
                    largest_imaginary = std::max(largest_imaginary, double(std::abs(z.imag())));
                reconstruction = std::make_shared<const Image>(Image::complex_to_image(result, Image::GREY));
            } catch (const std::exception& e) {
                error = std::string("inverse transform failed: ") + e.what();
            }
            lock.lock();
            m_transformed[std::size_t(method)] = { reconstruction, seconds, ratio, largest_imaginary, error };
        }
        m_context.wake();
    }
    m_activity.clear();
    m_pump_active = false;
}

SceneStatus FourierScene::status() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    SceneStatus status;
    status.busy = m_pump_active;
    status.activity = m_activity;
    status.error = m_load_error;
    if (status.error.empty() && m_wanted_image == reconstruction_image)
        status.error = m_transformed[std::size_t(m_wanted_method)].error;
    return status;
}

std::size_t FourierScene::memory_bytes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    std::size_t bytes = m_spectrum ? m_spectrum->values.size() * sizeof(std::complex<float>) : 0;
    bytes += image_bytes(m_phase.get()) + image_bytes(m_amplitude.get());
    for (const Transformed& t : m_transformed)
        bytes += image_bytes(t.picture.get());
    return bytes;
}

void FourierScene::draw_panel()
{
    if (m_selected == reconstruction_image) {
        ImGui::TextUnformatted("Inverse transform");
        const std::vector<jobs::FourierTransformMethod>& methods = jobs::fourier_methods();
        for (std::size_t i = 0; i < methods.size(); ++i)
            ImGui::RadioButton(methods[i].description.c_str(), &m_method, int(i));
    } else if (m_selected == amplitude_image_index) {
        float decades = float(m_decades);
        if (ImGui::SliderFloat("decades", &decades, 1.0f, 12.0f, "%.1f"))
            m_decades = std::clamp(double(decades), 1.0, 12.0);
        ImGui::TextWrapped("white: the largest |X|; black: %.1f decades below it or less", m_decades);
    } else {
        // The colour map's legend, from -pi to +pi.
        ImDrawList* draw = ImGui::GetWindowDrawList();
        const ImVec2 corner = ImGui::GetCursorScreenPos();
        const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetTextLineHeight();
        constexpr int steps = 64;
        for (int i = 0; i < steps; ++i) {
            const glm::dvec3 c = phase_colour(-pi + 2.0 * pi * (i + 0.5) / steps);
            draw->AddRectFilled(ImVec2(corner.x + width * i / steps, corner.y),
                ImVec2(corner.x + width * (i + 1) / steps, corner.y + height),
                ImGui::GetColorU32(ImVec4(float(c.r), float(c.g), float(c.b), 1.0f)));
        }
        ImGui::Dummy(ImVec2(width, height));
        ImGui::TextUnformatted("-pi");
        ImGui::SameLine(width * 0.5f - ImGui::CalcTextSize("0").x * 0.5f);
        ImGui::TextUnformatted("0");
        ImGui::SameLine(width - ImGui::CalcTextSize("+pi").x);
        ImGui::TextUnformatted("+pi");
    }

    ImGui::Separator();
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_spectrum)
        ImGui::Text("%s\n%d x %d coefficients", m_spectrum_path.c_str(), m_spectrum->width, m_spectrum->height);
    // The trade of each method: its time, and the largest imaginary part it leaves (the
    // image is real, so that is rounding error; compare it with the other method's).
    for (std::size_t m = 0; m < m_transformed.size(); ++m) {
        const Transformed& t = m_transformed[m];
        if (t.picture)
            ImGui::TextWrapped("%s: %.2f ms; largest |imaginary part| %.3g, %.3g of the largest |real part|",
                jobs::fourier_methods()[m].name.c_str(), t.seconds * 1e3, t.largest_imaginary, t.imaginary_ratio);
    }
}

} // namespace cglib::gui
