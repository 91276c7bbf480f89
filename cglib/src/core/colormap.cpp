#include <cglib/core/colormap.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace cglib {

glm::vec3 inferno_srgb(float t)
{
    // Coefficients c0..c6 of the polynomial per channel, lowest order first.
    static const glm::dvec3 c[7] = {
        { 0.0002189403691192265, 0.001651004631001012, -0.01948089843709184 },
        { 0.1065134194856116, 0.5639564367884091, 3.932712388889277 },
        { 11.60249308247187, -3.972853965665698, -15.9423941062914 },
        { -41.70399613139459, 17.43639888205313, 44.35414519872813 },
        { 77.162935699427, -33.40235894210092, -81.80730925738993 },
        { -71.31942824499214, 32.62606426397723, 73.20951985803202 },
        { 25.13112622477341, -12.24266895238567, -23.07032500287172 },
    };
    const double x = (t >= 0.0f) ? std::min(1.0, static_cast<double>(t)) : 0.0; // NaN fails t >= 0
    glm::dvec3 value = c[6];
    for (int i = 5; i >= 0; --i)
        value = c[i] + x * value;
    // The fit overshoots [0, 1] by a few thousandths at the ends.
    return glm::clamp(glm::vec3(value), glm::vec3(0.0f), glm::vec3(1.0f));
}

glm::vec3 inferno(float t)
{
    const glm::vec3 display = inferno_srgb(t);
    return { srgb_to_linear(display.r), srgb_to_linear(display.g), srgb_to_linear(display.b) };
}

} // namespace cglib
