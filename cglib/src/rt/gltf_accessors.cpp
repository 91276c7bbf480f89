// The glTF loader's accessors decoded: tinygltf checks little of what they say about their
// buffers, so each offset, stride and count is checked against its buffer before a byte is
// read, in 64-bit arithmetic that cannot overflow.
#include "gltf_loader.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace cglib::gltf {

// =========================================================================================
// Accessors
// =========================================================================================

namespace {

std::size_t component_size(int component_type)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
        return 8;
    default:
        return 0;
    }
}

bool is_unsigned_index_type(int component_type)
{
    return component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
        || component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
        || component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

/// One component at `p`, converted to double; normalised integers map to [0, 1] or [-1, 1]
/// as glTF defines.
double read_component(const unsigned char* p, int component_type, bool normalized)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        std::uint8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
        std::int32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? std::max(v / 2147483647.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? v / 4294967295.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    default: {
        double v;
        std::memcpy(&v, p, 8);
        return v;
    }
    }
}

/// Where `count` elements of `element_size` bytes, `stride` bytes apart, lie in a buffer
/// view, after checking that all of them lie inside the view and the view inside its buffer.
struct ElementSpan {
    const unsigned char* first = nullptr;
    std::size_t stride = 0;
};

ElementSpan checked_span(const tinygltf::Model& model, long long view_index, unsigned long long byte_offset,
    std::size_t count, std::size_t element_size, bool use_view_stride, const std::string& what)
{
    if (view_index < 0 || static_cast<unsigned long long>(view_index) >= model.bufferViews.size())
        fail(what + ": buffer view " + std::to_string(view_index) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
    const std::string view_name = "buffer view " + std::to_string(view_index);
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        fail(view_name + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail(view_name + " (bytes " + std::to_string(view.byteOffset) + " to "
            + std::to_string(static_cast<unsigned long long>(view.byteOffset) + view.byteLength)
            + ") does not fit in buffer " + std::to_string(view.buffer) + " of " + std::to_string(data.size())
            + " bytes");
    std::size_t stride = element_size;
    if (use_view_stride && view.byteStride != 0) {
        if (view.byteStride < element_size)
            fail(what + ": byteStride " + std::to_string(view.byteStride) + " of " + view_name
                + " is smaller than an element (" + std::to_string(element_size) + " bytes)");
        stride = view.byteStride;
    }
    const unsigned long long offset = byte_offset;
    if (count > 0) {
        // The last element ends at offset + (count-1) * stride + element_size, which must
        // not pass the view's end; the divisions keep the arithmetic from overflowing.
        const unsigned long long length = view.byteLength;
        const bool fits = offset <= length && element_size <= length - offset
            && (count - 1) <= (length - offset - element_size) / stride;
        if (!fits)
            fail(what + ": " + std::to_string(count) + " elements of " + std::to_string(element_size)
                + " bytes (stride " + std::to_string(stride) + ") from byte " + std::to_string(offset)
                + " do not fit in " + view_name + " of " + std::to_string(length) + " bytes");
    }
    return { data.data() + view.byteOffset + offset, stride };
}

/// The most elements an accessor without a buffer view (all zeros, perhaps with sparse
/// values) may have: such a count costs no bytes in the file, so it is bounded here.
constexpr std::size_t max_elements_without_data = std::size_t(1) << 22;

/// All `count` x `components` values of an accessor as doubles, sparse substitution
/// applied. `what` names the accessor in error messages.
std::vector<double> read_accessor(const tinygltf::Model& model, int accessor_index, const std::string& what,
    DecodeBudget& budget, bool apply_normalized = true)
{
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model.accessors.size())
        fail(what + ": accessor " + std::to_string(accessor_index) + " does not exist");
    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
    const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
    const int components_signed = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    const std::size_t size = component_size(accessor.componentType);
    if (components_signed <= 0 || size == 0)
        fail(name + ": unknown type or component type");
    const auto components = static_cast<std::size_t>(components_signed);
    // Matrix columns are padded to 4 bytes in glTF; no mesh attribute used here is a matrix.
    if (accessor.type == TINYGLTF_TYPE_MAT2 || accessor.type == TINYGLTF_TYPE_MAT3
        || accessor.type == TINYGLTF_TYPE_MAT4)
        fail(name + ": matrix accessors are not vertex data");
    const std::size_t element_size = components * size;
    const std::size_t count = accessor.count;
    const bool normalized = apply_normalized && accessor.normalized; // indices are never normalised

    // Without a buffer view the values are zeros (to be replaced by sparse values); the
    // count is then not backed by data, so bound it before allocating.
    if (accessor.bufferView < 0 && count > max_elements_without_data)
        fail(name + ": " + std::to_string(count) + " elements without a buffer view is more than cglib accepts");
    if (count > budget.elements_left)
        fail(name + ": the file's accessors hold more than " + std::to_string(max_decoded_elements)
            + " elements in all, more than cglib accepts");
    budget.elements_left -= count;
    std::vector<double> values;
    if (accessor.bufferView < 0) {
        values.assign(count * components, 0.0);
    } else {
        const ElementSpan span
            = checked_span(model, accessor.bufferView, accessor.byteOffset, count, element_size, true, name);
        values.resize(count * components);
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* element = span.first + i * span.stride;
            for (std::size_t c = 0; c < components; ++c)
                values[i * components + c] = read_component(element + c * size, accessor.componentType, normalized);
        }
    }

    if (accessor.sparse.isSparse) {
        const auto& sparse = accessor.sparse;
        if (sparse.count < 0 || sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
            fail(name + ": negative sparse count or byteOffset");
        const auto sparse_count = static_cast<std::size_t>(sparse.count);
        if (!is_unsigned_index_type(sparse.indices.componentType))
            fail(name + ": sparse indices must be unsigned byte, short or int");
        const std::size_t index_size = component_size(sparse.indices.componentType);
        const ElementSpan indices
            = checked_span(model, sparse.indices.bufferView, static_cast<unsigned long long>(sparse.indices.byteOffset),
                sparse_count, index_size, false, name + " sparse indices");
        const ElementSpan substitutes
            = checked_span(model, sparse.values.bufferView, static_cast<unsigned long long>(sparse.values.byteOffset),
                sparse_count, element_size, false, name + " sparse values");
        for (std::size_t s = 0; s < sparse_count; ++s) {
            const double target
                = read_component(indices.first + s * indices.stride, sparse.indices.componentType, false);
            if (target >= static_cast<double>(count))
                fail(name + ": sparse index " + std::to_string(static_cast<unsigned long long>(target))
                    + " is beyond its " + std::to_string(count) + " elements");
            const auto i = static_cast<std::size_t>(target);
            for (std::size_t c = 0; c < components; ++c)
                values[i * components + c] = read_component(
                    substitutes.first + s * substitutes.stride + c * size, accessor.componentType, normalized);
        }
    }
    return values;
}

} // namespace

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index, const std::string& what)
{
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
        fail(what + ": accessor " + std::to_string(index) + " does not exist");
    return model.accessors[static_cast<std::size_t>(index)];
}

std::vector<glm::vec3> read_vec3s(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget)
{
    if (accessor_at(model, accessor_index, what).type != TINYGLTF_TYPE_VEC3)
        fail(what + " (accessor " + std::to_string(accessor_index) + ") is not of type VEC3");
    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
    if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.sparse.isSparse
        && accessor.bufferView >= 0) {
        // The common case, read directly: plain floats, checked like any other accessor.
        const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
        if (accessor.count > budget.elements_left)
            fail(name + ": the file's accessors hold more than " + std::to_string(max_decoded_elements)
                + " elements in all, more than cglib accepts");
        budget.elements_left -= accessor.count;
        const ElementSpan span = checked_span(
            model, accessor.bufferView, accessor.byteOffset, accessor.count, sizeof(float) * 3, true, name);
        std::vector<glm::vec3> vectors(accessor.count);
        for (std::size_t i = 0; i < accessor.count; ++i) {
            float xyz[3];
            std::memcpy(xyz, span.first + i * span.stride, sizeof xyz);
            vectors[i] = glm::vec3(xyz[0], xyz[1], xyz[2]);
        }
        return vectors;
    }
    const std::vector<double> values = read_accessor(model, accessor_index, what, budget);
    std::vector<glm::vec3> vectors(values.size() / 3);
    for (std::size_t i = 0; i < vectors.size(); ++i)
        vectors[i] = to_float(glm::dvec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]));
    return vectors;
}

std::vector<std::uint32_t> read_indices(
    const tinygltf::Model& model, int accessor_index, const std::string& what, DecodeBudget& budget)
{
    const tinygltf::Accessor& accessor = accessor_at(model, accessor_index, what);
    if (accessor.type != TINYGLTF_TYPE_SCALAR)
        fail(what + " (accessor " + std::to_string(accessor_index) + ") is not of type SCALAR");
    if (!is_unsigned_index_type(accessor.componentType))
        fail(what + " (accessor " + std::to_string(accessor_index)
            + ") must be unsigned byte, unsigned short or unsigned int");
    const std::vector<double> values = read_accessor(model, accessor_index, what, budget, false);
    std::vector<std::uint32_t> indices(values.size());
    std::transform(
        values.begin(), values.end(), indices.begin(), [](double v) { return static_cast<std::uint32_t>(v); });
    return indices;
}

} // namespace cglib::gltf
