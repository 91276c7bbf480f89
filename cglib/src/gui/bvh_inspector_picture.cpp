// The BVH scene's picture (see bvh_inspector.h): the scene's render with the overlay of the
// inspector's trace and the explorer's boxes laid over it, composed again only where it changed.
#include <cglib/gui/bvh_inspector.h>

#include "bvh_inspector_support.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

namespace cglib::gui {

bool BvhInspector::OverlayKey::operator==(const OverlayKey& o) const
{
    return bvh == o.bvh && camera == o.camera && width == o.width && height == o.height && trace == o.trace
        && step == o.step && show == o.show && depth == o.depth && colour_by == o.colour_by && selected == o.selected
        && counts == o.counts;
}

// =========================================================================================
// The picture
// =========================================================================================

BvhInspector::OverlayKey BvhInspector::overlay_key() const
{
    OverlayKey key;
    if (const std::optional<ViewKey> view = view_key()) {
        key.bvh = view->bvh;
        key.camera = view->camera;
        key.width = view->width;
        key.height = view->height;
    }
    key.trace = m_trace ? m_trace_generation : 0;
    key.step = m_trace ? m_step : -1;
    key.show = m_show;
    key.depth = m_show == 1 ? m_depth : 0;
    key.colour_by = m_show != 0 ? m_colour_by : 0;
    key.selected = m_selected;
    key.counts = m_colour_by == 2 ? m_counts_generation : 0;
    return key;
}

void BvhInspector::redraw_overlay()
{
    const OverlayKey key = overlay_key();
    if (m_overlay_key && *m_overlay_key == key)
        return;
    m_overlay_key = key;
    const bool resized = m_overlay.width() != key.width || m_overlay.height() != key.height;
    std::swap(m_overlay, m_previous_overlay);
    if (resized) {
        m_overlay = Overlay(std::max(0, key.width), std::max(0, key.height));
        m_previous_overlay = Overlay(m_overlay.width(), m_overlay.height());
        m_explorer_layer = Overlay(m_overlay.width(), m_overlay.height());
        m_explorer_key.reset();
    }
    const auto start = Clock::now(); // the time a change takes, without making room for it
    // The explorer's part of the key: everything but the trace.
    OverlayKey explorer = key;
    explorer.trace = 0;
    explorer.step = 0;
    if (!(m_explorer_key && *m_explorer_key == explorer)) {
        m_explorer_key = explorer;
        draw_explorer(key);
    }
    m_overlay.copy_from(m_explorer_layer);
    if (key.bvh && m_trace)
        draw_trace(m_overlay, Camera(key.camera, key.width, key.height), *m_bvh, *m_trace, m_step);

    // The rows that differ from the overlay drawn before: a step adds a box or two, and
    // converting and uploading only their rows keeps stepping fast on a large picture.
    const Overlay& before = m_previous_overlay;
    int first = m_overlay.first_row(), end = m_overlay.end_row();
    if (resized) {
        first = 0;
        end = std::numeric_limits<int>::max();
    } else if (before.end_row() > before.first_row()) {
        first = end > first ? std::min(first, before.first_row()) : before.first_row();
        end = std::max(end, before.end_row());
        const auto same_row = [&](int y) {
            const glm::vec4* a = &before.layer().pixel(0, y);
            const glm::vec4* b = &m_overlay.layer().pixel(0, y);
            return std::equal(a, a + m_overlay.width(), b);
        };
        while (first < end && same_row(first))
            ++first;
        while (end > first && same_row(end - 1))
            --end;
    }
    if (end > first) {
        m_dirty_first = m_overlay_dirty ? std::min(m_dirty_first, first) : first;
        m_dirty_end = m_overlay_dirty ? std::max(m_dirty_end, end) : end;
        m_overlay_dirty = true;
    }
    m_compose_milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void BvhInspector::compose()
{
    const Image* base = m_scene->picture();
    const std::uint64_t base_version = m_scene->picture_version();
    const std::optional<PictureChange> base_change = m_scene->picture_change();
    const bool base_changed = base != m_base || base_version != m_base_version;
    const bool has_overlay = m_overlay.end_row() > m_overlay.first_row();
    auto start = Clock::now();

    if (!has_overlay) {
        // Nothing drawn: the scene's picture as it is (with its row changes passed on).
        if (m_show_composed || base_changed) {
            const bool rows_only
                = !m_show_composed && base_change && base == m_base && base_change->since_version == m_base_version;
            ++m_version;
            m_change = rows_only ? std::optional<PictureChange>(
                           PictureChange { m_version - 1, base_change->first_row, base_change->end_row })
                                 : std::nullopt;
        }
        m_show_composed = false;
        m_overlay_dirty = false;
        m_base = base;
        m_base_version = base_version;
        return;
    }

    const int width = base ? base->width() : m_overlay.width();
    const int height = base ? base->height() : m_overlay.height();
    const bool fits = m_composed && m_composed->width() == width && m_composed->height() == height;
    const bool rows_from_base
        = base_changed && base_change && base == m_base && base_change->since_version == m_base_version;
    int first = 0, end = 0;
    if (!m_show_composed || !fits || (base_changed && !rows_from_base)) {
        if (!fits) {
            m_composed = std::make_shared<Image>(width, height);
            start = Clock::now();
        }
        first = 0;
        end = height;
    } else {
        if (rows_from_base) {
            first = base_change->first_row;
            end = base_change->end_row;
        }
        if (m_overlay_dirty) {
            first = end > first ? std::min(first, m_dirty_first) : m_dirty_first;
            end = std::max(end, m_dirty_end);
        }
    }
    first = std::clamp(first, 0, height);
    end = std::clamp(end, first, height);
    if (end > first || !m_show_composed) {
        const std::size_t w = static_cast<std::size_t>(width);
        auto out = m_composed->pixels().begin();
        if (base) {
            const auto in = base->pixels().begin();
            std::copy(in + std::ptrdiff_t(std::size_t(first) * w), in + std::ptrdiff_t(std::size_t(end) * w),
                out + std::ptrdiff_t(std::size_t(first) * w));
        } else {
            // No picture (the render failed or has not begun): the drawing on dark grey.
            std::fill(out + std::ptrdiff_t(std::size_t(first) * w), out + std::ptrdiff_t(std::size_t(end) * w),
                glm::vec4(0.02f, 0.02f, 0.02f, 1.0f));
        }
        composite(m_overlay, *m_composed, first, end);
        const bool rows_only = m_show_composed && fits;
        ++m_version;
        m_change = rows_only ? std::optional<PictureChange>(PictureChange { m_version - 1, first, end }) : std::nullopt;
        m_compose_milliseconds += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
    m_show_composed = true;
    m_overlay_dirty = false;
    m_base = base;
    m_base_version = base_version;
}

const Image* BvhInspector::picture() const
{
    return m_show_composed ? m_composed.get() : m_scene->picture();
}

bool BvhInspector::picture_complete() const
{
    if (!m_scene->picture_complete() || m_overlay_dirty)
        return false;
    const std::optional<ViewKey> key = view_key();
    // With a pixel to inspect, complete once its trace is drawn over this very picture.
    if (m_pixel && key && !(m_trace_key && *m_trace_key == *key))
        return false;
    if (m_colour_by == 2 && (m_show != 0 || m_selected >= 0)) {
        std::lock_guard<std::mutex> lock(m_counts_mutex);
        if (m_counting || (key && !(m_counts_key && *m_counts_key == *key)))
            return false;
    }
    return true;
}

} // namespace cglib::gui
