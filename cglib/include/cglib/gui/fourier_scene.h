/// \file
/// The viewer's *Fourier* scene (sheet task 3, bonus): the secret image reconstructed from
/// its spectrum by the exercise's `DiscreteFourier2D::transform` (or another transform of
/// the registry, jobs/methods.h), and the spectrum's amplitude (log scale, adjustable) and phase (a
/// cyclic colour map). It never loads a mesh or filters an image.
#pragma once

#include <cglib/core/complex_image.h>
#include <cglib/core/image.h>
#include <cglib/gui/background_worker.h>
#include <cglib/gui/scene.h>
#include <cglib/jobs/fourier_job.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace cglib::gui {

/// The phase arg(X) of a spectrum in a cyclic colour map: equal phases, equal colours, and
/// -pi and +pi meet in the same colour, so the wrap-around of the phase leaves no seam.
/// Colour channel c (0, 1, 2) in display (sRGB) units is 0.5 + 0.5 cos(phase - 2 pi c / 3),
/// stored in linear light; a coefficient of 0, NaN or infinity has phase 0.
Image cyclic_phase_image(const ComplexImage& spectrum);

/// The Fourier scene. Loading and the transform run on a background thread when first
/// needed; the reconstructions of both methods and the last amplitude picture are kept.
class FourierScene final : public Scene
{
public:
    /// The ids of the *Image* selector: "reconstruction", "amplitude", "phase"
    /// (`cg --fourier` writes reconstruction.png and amplitude.png with the same pixels;
    /// its phase.png is the grey version of the phase).
    static std::vector<std::string> image_ids();

    /// Throws `std::invalid_argument` for decades that are not finite and > 0.
    FourierScene(const jobs::FourierOptions& options, const SceneContext& context);
    ~FourierScene() override;

    std::vector<ImageChoice> images() const override;
    int selected_image() const override { return m_selected; }
    void select_image(int index) override;
    void update() override;
    void draw_panel() override;
    const Image* picture() const override { return m_shown.get(); }
    std::uint64_t picture_version() const override { return m_shown_version; }
    bool picture_complete() const override { return m_complete; }
    SceneStatus status() const override;
    std::size_t memory_bytes() const override;

private:
    /// The background job: does what the UI wants now, re-reading it after every step.
    void pump(const std::atomic<bool>& cancelled);
    /// The wanted picture if it exists (under m_mutex), and whether work is left for it.
    std::shared_ptr<const Image> wanted_picture(bool& work_left) const;

    SceneContext m_context;
    std::string m_spectrum_path;
    int m_selected = 0;
    double m_decades;
    int m_method; // an index into jobs::fourier_methods()

    // Shared with the background thread, under m_mutex.
    mutable std::mutex m_mutex;
    int m_wanted_image = 0;
    double m_wanted_decades;
    int m_wanted_method = 0;
    std::shared_ptr<const ComplexImage> m_spectrum;
    std::string m_load_error;
    std::shared_ptr<const Image> m_phase;
    std::shared_ptr<const Image> m_amplitude;
    double m_amplitude_decades = 0.0; // of m_amplitude
    /// One method's reconstruction, and what it cost.
    struct Transformed {
        std::shared_ptr<const Image> picture;
        double seconds = 0.0;
        double imaginary_ratio = 0.0; // largest |imaginary| / largest |real|
        double largest_imaginary = 0.0; // largest |imaginary part| of the reconstruction
        std::string error;
    };
    std::vector<Transformed> m_transformed; // one per method, as m_method counts them
    bool m_pump_active = false;
    std::string m_activity;

    // The UI thread's own.
    std::shared_ptr<const Image> m_shown;
    std::uint64_t m_shown_version = 0;
    bool m_complete = false;

    BackgroundWorker m_worker; // last: destroyed (joined) first, while the rest still exists
};

} // namespace cglib::gui
