// The inputs of the sheet's tests and the readers of their golden values (sheet_support.h):
// the data files, the kernels and the test image of task 1, the transforms' inputs of the
// bonus, and the meshes of task 2 with their stored trees.
#include "sheet_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sheet {

// =========================================================================================
// Data files
// =========================================================================================

std::string data_dir()
{
    return CGLIB_SHEET_DATA_DIR;
}

std::vector<std::vector<float>> read_rows(const std::string& dir, const std::string& name)
{
    const std::string path = dir + "/" + name;
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": cannot open the data file");
    std::vector<std::vector<float>> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream words(line);
        std::string word;
        std::vector<float> row;
        while (words >> word) {
            char* end = nullptr;
            const float value = std::strtof(word.c_str(), &end);
            if (end == word.c_str() || *end != '\0')
                throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + word + "' is not a number");
            row.push_back(value);
        }
        rows.push_back(row);
    }
    return rows;
}

std::vector<float> read_values(const std::string& dir, const std::string& name)
{
    std::vector<float> values;
    for (const std::vector<float>& row : read_rows(dir, name))
        values.insert(values.end(), row.begin(), row.end());
    return values;
}

// =========================================================================================
// Task 1: kernels and images
// =========================================================================================

const std::vector<KernelCase>& kernel_cases()
{
    static const std::vector<KernelCase> cases = {
        { 3, 1.0f },
        { 1, 1.0f },
        { 7, 0.0f },
        { 7, 1e-30f },
        { 5, 1e30f },
        { 9, 0.5f },
        { 5, 1.0f },
        { 9, 2.0f },
        { 17, 4.0f },
    };
    return cases;
}

std::string kernel_file(const KernelCase& c, int dimensions)
{
    char sigma[32];
    std::snprintf(sigma, sizeof sigma, "%g", double(c.sigma));
    return "kernels/kernel_" + std::to_string(dimensions) + "d_" + std::to_string(c.size) + "_" + sigma + ".txt";
}

std::vector<float> stored_kernel(const std::string& dir, const KernelCase& c, int dimensions)
{
    const std::vector<float> kernel = read_values(dir, kernel_file(c, dimensions));
    const size_t expected = dimensions == 1 ? size_t(c.size) : size_t(c.size) * size_t(c.size);
    if (kernel.size() != expected)
        throw std::runtime_error(dir + "/" + kernel_file(c, dimensions) + ": " + std::to_string(kernel.size())
            + " weights instead of " + std::to_string(expected));
    return kernel;
}

Image test_image()
{
    Image image(7, 5);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 4; ++c)
                image.pixel(x, y)[c] = float((x * 7 + y * 13 + c * 5 + x * y * 3 + x * x) * 37 % 64) / 64.0f;
    return image;
}

namespace {

const KernelCase gauss5 = { 5, 1.0f }, gauss17 = { 17, 4.0f };

} // namespace

std::vector<FilterKernel> filter_kernels_2d(const std::string& dir)
{
    FilterKernel asymmetric3 { "asymmetric3", 3, { 0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f, 0.07f, 0.08f, 0.64f } };
    FilterKernel asymmetric9 { "asymmetric9", 9, {} };
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i)
            asymmetric9.weights.push_back(float(1 + i + 9 * j) / 4096.0f);
    return { asymmetric3, asymmetric9, { "gauss5", gauss5.size, stored_kernel(dir, gauss5, 2) },
        { "gauss17", gauss17.size, stored_kernel(dir, gauss17, 2) } };
}

std::vector<FilterKernel> filter_kernels_1d(const std::string& dir)
{
    FilterKernel asymmetric3 { "asymmetric3", 3, { 0.125f, 0.25f, 0.625f } };
    FilterKernel asymmetric9 { "asymmetric9", 9, {} };
    for (int i = 0; i < 9; ++i)
        asymmetric9.weights.push_back(float(1 + i) / 64.0f);
    return { asymmetric3, asymmetric9, { "gauss5", gauss5.size, stored_kernel(dir, gauss5, 1) },
        { "gauss17", gauss17.size, stored_kernel(dir, gauss17, 1) } };
}

const char* wrap_name(Image::WrapMode mode)
{
    return mode == Image::ZERO ? "ZERO" : mode == Image::CLAMP ? "CLAMP" : "REPEAT";
}

std::string filter_file(const std::string& function, const FilterKernel& kernel, Image::WrapMode mode)
{
    return "filter/" + function + "_" + kernel.name + "_" + wrap_name(mode) + ".txt";
}

Image stored_image(const std::string& dir, const std::string& name, int width, int height)
{
    const std::vector<std::vector<float>> rows = read_rows(dir, name);
    if (rows.size() != size_t(height))
        throw std::runtime_error(
            dir + "/" + name + ": " + std::to_string(rows.size()) + " rows instead of " + std::to_string(height));
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        if (rows[size_t(y)].size() != size_t(4 * width))
            throw std::runtime_error(dir + "/" + name + ": row " + std::to_string(y) + " does not hold "
                + std::to_string(width) + " pixels");
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                image.pixel(x, y)[c] = rows[size_t(y)][size_t(4 * x + c)];
    }
    return image;
}

// =========================================================================================
// Bonus: Fourier
// =========================================================================================

const std::vector<DftSize>& dft_sizes()
{
    static const std::vector<DftSize> sizes = { { 1, 5 }, { 5, 1 }, { 3, 2 }, { 7, 4 } };
    return sizes;
}

ComplexImage dft_input(int width, int height)
{
    ComplexImage input(width, height);
    for (int m = 0; m < height; ++m)
        for (int n = 0; n < width; ++n)
            input.at(n, m)
                = { float((3 * m + 5 * n + m * n) % 16 - 7) / 8.0f, float((2 * m + 7 * n) % 11 - 5) / 16.0f };
    return input;
}

std::string dft_file(const DftSize& size, DiscreteFourier2D::Direction direction)
{
    return std::string("dft/") + (direction == DiscreteFourier2D::FORWARD ? "forward_" : "inverse_")
        + std::to_string(size.width) + "x" + std::to_string(size.height) + ".txt";
}

ComplexImage stored_complex(const std::string& dir, const std::string& name, int width, int height)
{
    const std::vector<std::vector<float>> rows = read_rows(dir, name);
    if (rows.size() != size_t(height))
        throw std::runtime_error(
            dir + "/" + name + ": " + std::to_string(rows.size()) + " rows instead of " + std::to_string(height));
    ComplexImage image(width, height);
    for (int y = 0; y < height; ++y) {
        if (rows[size_t(y)].size() != size_t(2 * width))
            throw std::runtime_error(dir + "/" + name + ": row " + std::to_string(y) + " does not hold "
                + std::to_string(width) + " complex numbers");
        for (int x = 0; x < width; ++x)
            image.at(x, y) = { rows[size_t(y)][size_t(2 * x)], rows[size_t(y)][size_t(2 * x + 1)] };
    }
    return image;
}

// =========================================================================================
// Task 2: meshes
// =========================================================================================

namespace {

// A number in [0, 1) from the top 10 bits of one raw std::mt19937 output, exact in float.
float tenth_bits(std::mt19937& rng)
{
    return float(rng() >> 22) / 1024.0f;
}

glm::vec3 draw_unit(std::mt19937& rng)
{
    // One draw a statement: the order is fixed, whatever the compiler.
    const float x = tenth_bits(rng);
    const float y = tenth_bits(rng);
    const float z = tenth_bits(rng);
    return glm::vec3(x, y, z);
}

void add_quad(TriangleSoup& soup, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d)
{
    cglib_test::add_triangle(soup, a, b, c);
    cglib_test::add_triangle(soup, a, c, d);
}

TriangleSoup random800()
{
    std::mt19937 rng(800);
    TriangleSoup soup;
    for (int i = 0; i < 800; ++i) {
        const glm::vec3 centre = draw_unit(rng);
        const float size = std::ldexp(1.0f, -3 - static_cast<int>(rng() % 7)); // 1/8 to 1/512
        glm::vec3 v[3];
        for (glm::vec3& vertex : v)
            vertex = centre + size * (draw_unit(rng) - 0.5f);
        cglib_test::add_triangle(soup, v[0], v[1], v[2]);
    }
    return soup;
}

TriangleSoup box_surface()
{
    const int nx = 12, ny = 8, nz = 6;
    TriangleSoup soup;
    for (int a = 0; a < ny; ++a)
        for (int b = 0; b < nz; ++b)
            for (float x : { 0.0f, float(nx) }) {
                const float y = float(a), z = float(b);
                add_quad(soup, { x, y, z }, { x, y + 1, z }, { x, y + 1, z + 1 }, { x, y, z + 1 });
            }
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < nz; ++b)
            for (float y : { 0.0f, float(ny) }) {
                const float x = float(a), z = float(b);
                add_quad(soup, { x, y, z }, { x + 1, y, z }, { x + 1, y, z + 1 }, { x, y, z + 1 });
            }
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b)
            for (float z : { 0.0f, float(nz) }) {
                const float x = float(a), y = float(b);
                add_quad(soup, { x, y, z }, { x + 1, y, z }, { x + 1, y + 1, z }, { x, y + 1, z });
            }
    return soup;
}

TriangleSoup layers()
{
    TriangleSoup soup;
    for (int layer = 0; layer < 4; ++layer)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                const float z = float(layer), fx = float(x), fy = float(y);
                add_quad(soup, { fx, fy, z }, { fx + 1, fy, z }, { fx + 1, fy + 1, z }, { fx, fy + 1, z });
            }
    return soup;
}

TriangleSoup same_centre300()
{
    std::mt19937 rng(300);
    TriangleSoup soup;
    for (int i = 0; i < 300; ++i) {
        // Vertices p, -p and q inside the box of those two: the box centre is exactly 0.
        const glm::vec3 p = 2.0f * draw_unit(rng) - 1.0f;
        const glm::vec3 q = glm::abs(p) * (2.0f * draw_unit(rng) - 1.0f);
        cglib_test::add_triangle(soup, p, -p, q);
    }
    return soup;
}

} // namespace

namespace {

TriangleSoup with_non_finite_vertices(TriangleSoup soup, unsigned seed)
{
    std::mt19937 rng(seed);
    const float bad[] = { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity() };
    for (size_t v = 0; v < soup.vertices.size(); ++v)
        if (rng() % 10 == 0)
            soup.vertices[v][static_cast<int>(rng() % 3)] = bad[rng() % 3];
    return soup;
}

} // namespace

const std::vector<NamedMesh>& build_meshes()
{
    using namespace cglib_test;
    static const std::vector<NamedMesh> all = [] {
        auto shared = [](TriangleSoup soup) { return std::make_shared<const TriangleSoup>(std::move(soup)); };
        std::vector<NamedMesh> m = {
            { "empty", shared(TriangleSoup {}) },
            { "one triangle", shared(random_triangles(1, 1)) },
            { "eight triangles", shared(random_triangles(8, 2)) },
            { "nine triangles", shared(random_triangles(9, 3)) },
            { "random 20000", shared(random_triangles(20000, 4)) },
            { "sphere 64x128", shared(sphere(64, 128)) },
            { "grid 64x64", shared(grid(64)) },
            { "same centre 10000", shared(same_centre(10000, 5)) },
            { "degenerate 5000", shared(degenerate(5000, 6)) },
            { "random 3000 scaled 1e30", shared(transformed(random_triangles(3000, 7), 1e30f, glm::vec3(0.0f))) },
            { "random 3000 scaled 1e-30", shared(transformed(random_triangles(3000, 8), 1e-30f, glm::vec3(0.0f))) },
            { "random 3000 moved by 1e6",
                shared(transformed(random_triangles(3000, 9), 1.0f, glm::vec3(1e6f, -1e6f, 1e6f))) },
            { "random 3000 with NaN and inf", shared(with_non_finite_vertices(random_triangles(3000, 10), 11)) },
        };
        TriangleSoup extreme;
        const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
        for (int i = 0; i < 50; ++i) {
            const float s = float(i + 1) / 50.0f;
            add_triangle(extreme, glm::vec3(-big * s, 0.0f, 0.0f), glm::vec3(big * s, tiny * float(i), 0.0f),
                glm::vec3(0.0f, big, -big));
        }
        m.push_back({ "near FLT_MAX and subnormal", shared(extreme) });
        for (const NamedMesh& mesh : data_meshes())
            m.push_back(mesh);
        return m;
    }();
    return all;
}

const std::vector<NamedMesh>& data_meshes()
{
    static const std::vector<NamedMesh> meshes = [] {
        auto shared = [](TriangleSoup soup) { return std::make_shared<const TriangleSoup>(std::move(soup)); };
        return std::vector<NamedMesh> {
            { "random800", shared(random800()) },
            { "box", shared(box_surface()) },
            { "grid16", shared(cglib_test::grid(16)) },
            { "layers", shared(layers()) },
            { "same_centre300", shared(same_centre300()) },
        };
    }();
    return meshes;
}

std::string tree_nodes_file(const std::string& mesh)
{
    return "bvh/" + mesh + "_nodes.txt";
}

std::string tree_indices_file(const std::string& mesh)
{
    return "bvh/" + mesh + "_indices.txt";
}

StoredTree read_tree(const std::string& dir, const std::string& mesh)
{
    StoredTree tree;
    const std::string nodes_file = tree_nodes_file(mesh);
    for (const std::vector<float>& row : read_rows(dir, nodes_file)) {
        if (row.size() != 10)
            throw std::runtime_error(dir + "/" + nodes_file + ": a node line holds 10 numbers");
        BVH::Node node;
        node.aabb.min = glm::vec3(row[0], row[1], row[2]);
        node.aabb.max = glm::vec3(row[3], row[4], row[5]);
        node.left = int(row[6]);
        node.right = int(row[7]);
        node.triangle_idx = int(row[8]);
        node.num_triangles = int(row[9]);
        tree.nodes.push_back(node);
    }
    for (float index : read_values(dir, tree_indices_file(mesh)))
        tree.triangle_indices.push_back(int(index));
    return tree;
}

BVH::Builder copy_tree(StoredTree tree)
{
    return [tree = std::move(tree)](BVH& bvh) {
        bvh.nodes = tree.nodes;
        bvh.triangle_indices = tree.triangle_indices;
    };
}

std::shared_ptr<const BVH> stored_bvh(const NamedMesh& mesh, cglib::TriangleIntersector intersector)
{
    auto bvh = std::make_shared<const BVH>(mesh.soup, copy_tree(read_tree(data_dir(), mesh.name)), intersector);
    for (size_t n = 0; n < bvh->nodes.size(); ++n) {
        const BVH::Node& node = bvh->nodes[n];
        AABB box;
        for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
            box.extend(bvh->triangle_aabb(bvh->triangle_indices[size_t(i)]));
        if (box.min != node.aabb.min || box.max != node.aabb.max)
            throw std::runtime_error(data_dir() + "/" + tree_nodes_file(mesh.name) + ": the box of node "
                + std::to_string(n) + " is not that of its triangles: the data does not belong to " + "the mesh '"
                + mesh.name + "' as sheet_support.cpp makes it");
    }
    return bvh;
}

BuildResult try_build(std::shared_ptr<const TriangleSoup> soup, const BVH::Builder& builder)
{
    BuildResult result;
    try {
        result.bvh = std::make_shared<const BVH>(std::move(soup), builder);
    } catch (const std::exception& error) {
        result.error = error.what();
    }
    return result;
}

} // namespace sheet
