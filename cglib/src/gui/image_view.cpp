#include <cglib/gui/image_view.h>

#include "gl.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace cglib::gui {
namespace {

// Below 1 only unit fractions, above only whole numbers: every level maps image pixels to
// framebuffer pixels without a fractional phase that would change from pixel to pixel.
constexpr std::array<float, 14> zoom_levels
    = { 1.f / 16, 1.f / 8, 1.f / 4, 1.f / 2, 1.f, 2.f, 3.f, 4.f, 6.f, 8.f, 12.f, 16.f, 24.f, 32.f };
constexpr int unit_zoom_level = 4;

// A triangle that covers the viewport; the fragment shader decides per framebuffer pixel
// which image pixel it shows (texelFetch: no filtering, no rounding of texture coordinates).
const char* const vertex_shader = R"(#version 330 core
void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* const fragment_shader = R"(#version 330 core
uniform sampler2D image;
uniform vec2 area_origin;        // the area's top-left corner, framebuffer pixels, y down
uniform vec2 offset;             // the image's top-left corner in the area
uniform float zoom;              // framebuffer pixels per image pixel
uniform ivec2 image_size;
uniform float framebuffer_height;
out vec4 colour;
void main()
{
    vec2 position = vec2(gl_FragCoord.x, framebuffer_height - gl_FragCoord.y) - area_origin - offset;
    ivec2 texel = ivec2(floor(position / zoom));
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, image_size))) {
        colour = vec4(0.12, 0.12, 0.13, 1.0);
        return;
    }
    colour = vec4(texelFetch(image, texel, 0).rgb, 1.0);
}
)";

unsigned compile(GLenum kind, const char* source)
{
    const GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error(std::string("image view shader does not compile: ") + log);
    }
    return shader;
}

} // namespace

ImageView::ImageView()
{
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_shader);
    const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_shader);
    m_program = glCreateProgram();
    glAttachShader(m_program, vertex);
    glAttachShader(m_program, fragment);
    glLinkProgram(m_program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(m_program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glDeleteProgram(m_program);
        throw std::runtime_error("image view shader does not link");
    }
    m_uniform_image = glGetUniformLocation(m_program, "image");
    m_uniform_area = glGetUniformLocation(m_program, "area_origin");
    m_uniform_offset = glGetUniformLocation(m_program, "offset");
    m_uniform_zoom = glGetUniformLocation(m_program, "zoom");
    m_uniform_size = glGetUniformLocation(m_program, "image_size");
    m_uniform_framebuffer_height = glGetUniformLocation(m_program, "framebuffer_height");

    glGenVertexArrays(1, &m_vertex_array); // core profile draws need one, even without attributes
    glGenTextures(1, &m_texture);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
}

ImageView::~ImageView()
{
    glDeleteTextures(1, &m_texture);
    glDeleteVertexArrays(1, &m_vertex_array);
    glDeleteProgram(m_program);
}

void ImageView::show(const Image* image, std::uint64_t version, const std::optional<PictureChange>& change)
{
    if (image == m_image && version == m_version)
        return;
    const bool resized = !image || !m_image || image->width() != m_texture_width || image->height() != m_texture_height;
    // The texture holds version m_version of this very image: only the changed rows go.
    const bool rows_only = !resized && image == m_image && change && change->since_version == m_version;
    m_image = image;
    m_version = version;
    if (!image || image->empty()) {
        m_texture_width = m_texture_height = 0;
        return;
    }
    const int first_row = rows_only ? std::clamp(change->first_row, 0, image->height()) : 0;
    const int end_row = rows_only ? std::clamp(change->end_row, first_row, image->height()) : image->height();
    to_srgb8_rows(*image, first_row, end_row, m_bytes);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    // Rows are 4 * width bytes; alignment 1 keeps any width from being read with a skew.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (resized)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image->width(), image->height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
            m_bytes.rgba.data());
    else if (end_row > first_row)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, first_row, image->width(), end_row - first_row, GL_RGBA, GL_UNSIGNED_BYTE,
            m_bytes.rgba.data() + std::size_t(first_row) * std::size_t(image->width()) * 4);
    if (resized) {
        m_texture_width = image->width();
        m_texture_height = image->height();
        if (!m_user_moved)
            m_placed = false;
    }
}

void ImageView::draw(const PixelRect& area, int framebuffer_height)
{
    const bool area_changed = area.width != m_area.width || area.height != m_area.height;
    m_area = area;
    if (area.width <= 0 || area.height <= 0)
        return;
    if (!m_placed || (area_changed && !m_user_moved))
        place(true);
    glViewport(area.x, framebuffer_height - area.y - area.height, area.width, area.height);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glUseProgram(m_program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glUniform1i(m_uniform_image, 0);
    glUniform2f(m_uniform_area, float(area.x), float(area.y));
    glUniform2f(m_uniform_offset, m_offset.x, m_offset.y);
    glUniform1f(m_uniform_zoom, zoom());
    glUniform2i(m_uniform_size, m_texture_width, m_texture_height);
    glUniform1f(m_uniform_framebuffer_height, float(framebuffer_height));
    glBindVertexArray(m_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

void ImageView::place(bool fit)
{
    m_zoom_level = unit_zoom_level;
    if (fit)
        while (m_zoom_level > 0
            && (m_texture_width * zoom_levels[size_t(m_zoom_level)] > m_area.width
                || m_texture_height * zoom_levels[size_t(m_zoom_level)] > m_area.height))
            --m_zoom_level;
    const float z = zoom();
    m_offset = glm::vec2(std::floor((m_area.width - m_texture_width * z) / 2.0f),
        std::floor((m_area.height - m_texture_height * z) / 2.0f));
    m_placed = true;
}

void ImageView::zoom_by(int steps, glm::vec2 around)
{
    const int level = std::clamp(m_zoom_level + steps, 0, int(zoom_levels.size()) - 1);
    if (level == m_zoom_level)
        return;
    const glm::vec2 image_point = (around - m_offset) / zoom();
    m_zoom_level = level;
    m_offset = glm::floor(around - image_point * zoom() + 0.5f);
    m_user_moved = true;
}

void ImageView::pan(glm::vec2 delta)
{
    m_offset = glm::floor(m_offset + delta + 0.5f);
    m_user_moved = true;
}

void ImageView::reset()
{
    m_user_moved = false;
    place(true);
}

void ImageView::actual_size()
{
    place(false);
    m_user_moved = true;
}

float ImageView::zoom() const
{
    return zoom_levels[size_t(m_zoom_level)];
}

std::optional<glm::ivec2> ImageView::pixel_at(glm::vec2 area_position) const
{
    if (!m_image || m_texture_width == 0 || area_position.x < 0 || area_position.y < 0
        || area_position.x >= m_area.width || area_position.y >= m_area.height)
        return std::nullopt;
    const glm::vec2 p = glm::floor((area_position - m_offset) / zoom());
    if (p.x < 0 || p.y < 0 || p.x >= m_texture_width || p.y >= m_texture_height)
        return std::nullopt;
    return glm::ivec2(p);
}

} // namespace cglib::gui
