/// \file
/// The viewer's *Gauss* scene (sheet task 1): the original image and its Gaussian-filtered
/// versions, 2D (`Image::filter`) and separable (`Image::filter_separable`), for the
/// sheet's two settings and one the user picks. It never loads a mesh.
#pragma once

#include <cglib/core/image.h>
#include <cglib/gui/background_worker.h>
#include <cglib/gui/scene.h>
#include <cglib/jobs/gauss_job.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

namespace cglib::gui {

/// The Gauss scene. The image is loaded and filtered on a background thread when first
/// needed; every result (both methods, their times and their largest difference) is
/// cached per sigma, kernel size and wrap mode, so choosing it again is instant.
class GaussScene final : public Scene
{
public:
    /// The ids of the *Image* selector, as `--image` takes them: "original", then
    /// "sigma5_9x9_2d", "sigma5_9x9_separable", "sigma10_49x49_2d",
    /// "sigma10_49x49_separable" (the names of `cg --gauss`'s files), "custom_2d",
    /// "custom_separable".
    static std::vector<std::string> image_ids();

    /// The options' sigma and kernel size start the custom entry (sigma 2 with the
    /// automatic size if none). Throws `std::invalid_argument` as `jobs::check_gauss_options`.
    GaussScene(const jobs::GaussOptions& options, const SceneContext& context);
    ~GaussScene() override;

    std::vector<ImageChoice> images() const override;
    int selected_image() const override { return m_selected; }
    void select_image(int index) override;
    void update() override;
    void draw_panel() override;
    const Image* picture() const override { return m_shown.get(); }
    std::uint64_t picture_version() const override { return m_shown_version; }
    bool picture_complete() const override;
    SceneStatus status() const override;
    std::size_t memory_bytes() const override;

private:
    /// A filter setting: sigma, kernel size, wrap mode.
    struct Key {
        float sigma;
        int kernel_size;
        Image::WrapMode wrap;
        bool operator<(const Key& other) const
        {
            return std::tie(sigma, kernel_size, wrap) < std::tie(other.sigma, other.kernel_size, other.wrap);
        }
    };
    /// What the background computed for one key; `method` 0 is 2D, 1 separable.
    struct Result {
        std::shared_ptr<const Image> filtered[2];
        double seconds[2] = { 0.0, 0.0 };
        float max_difference = -1.0f; // < 0 until both exist
        int last_method = -1; // the method filtered last (its time is the panel's first line)
        std::string error;
        std::uint64_t last_used = 0;
    };

    int setting_of(int image) const; // -1 original, 0 and 1 the sheet's, 2 custom
    int method_of(int image) const; // 0 2D, 1 separable
    Key key_of(int setting) const;
    int custom_kernel_size() const;
    // The background job: computes what the UI wants now, re-reading it after every step,
    // so a sigma dragged through many values costs one filter run per step, not per value.
    void pump(const std::atomic<bool>& cancelled);
    void evict_old_results();

    SceneContext m_context;
    std::string m_image_path;
    float m_custom_sigma;
    int m_custom_kernel_size; // 0: automatic
    Image::WrapMode m_wrap;
    int m_selected = 0;

    // Shared with the background thread, under m_mutex.
    mutable std::mutex m_mutex;
    std::shared_ptr<const Image> m_original;
    std::string m_load_error;
    std::map<Key, Result> m_results;
    int m_wanted_setting = -1; // what the UI shows, see setting_of
    Key m_wanted_key { 0.0f, 1, Image::CLAMP };
    int m_wanted_method = 0;
    bool m_pump_active = false;
    std::string m_activity;
    std::uint64_t m_use_counter = 0;

    // The UI thread's own.
    std::shared_ptr<const Image> m_shown;
    std::uint64_t m_shown_version = 0;
    bool m_complete = false;

    BackgroundWorker m_worker; // last: destroyed (joined) first, while the rest still exists
};

} // namespace cglib::gui
