// make_sheet_data: the golden values of the sheet's tests (tests/sheet/data/) from the
// reference solution. Instructors only: the students get its output, not the tool.
//
//   make_sheet_data FOLDER
//
// Writes kernels/, filter/, dft/ and bvh/ into FOLDER: the reference's kernels for the
// (size, sigma) pairs of sheet::kernel_cases, its 2D and separable filters of the test image
// with every kernel of sheet::filter_kernels_2d/_1d in every wrap mode, its forward and
// inverse transforms of sheet::dft_input for sheet::dft_sizes, and its median trees of
// sheet::data_meshes. The inputs come from tests/sheet/sheet_support.h, which the tests read
// them with. Text, one value a line or a row a line, floats as %.9g (they read back
// exactly). The framework test SheetData.RegeneratingGivesTheCommittedBytes checks that the
// committed files are what this writes.
#include "sheet_support.h"

#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/rt/bvh.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

// The file `folder/name` with a comment line and then `rows`, each written by `write_row`.
class DataFile
{
public:
    DataFile(const std::string& folder, const std::string& name, const std::string& comment)
        : m_path(folder + "/" + name)
    {
        std::filesystem::create_directories(std::filesystem::path(m_path).parent_path());
        m_file = std::fopen(m_path.c_str(), "w");
        if (!m_file)
            throw std::runtime_error(m_path + ": cannot write");
        std::fprintf(m_file, "# %s\n", comment.c_str());
    }
    ~DataFile()
    {
        if (m_file)
            std::fclose(m_file);
    }
    DataFile(const DataFile&) = delete;
    DataFile& operator=(const DataFile&) = delete;

    void value(double v, bool first) { std::fprintf(m_file, first ? "%.9g" : " %.9g", v); }
    void integer(long long v, bool first) { std::fprintf(m_file, first ? "%lld" : " %lld", v); }
    void end_row() { std::fputc('\n', m_file); }

private:
    std::string m_path;
    std::FILE* m_file = nullptr;
};

std::string number(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}

void write_kernels(const std::string& folder)
{
    for (const sheet::KernelCase& c : sheet::kernel_cases()) {
        const std::string arguments = "(" + std::to_string(c.size) + ", " + number(c.sigma) + ")";
        {
            DataFile file(folder, sheet::kernel_file(c, 1),
                "Task 1a: Image::create_gaussian_kernel_1d" + arguments
                    + " of the reference solution, one weight a line");
            for (float w : Image::create_gaussian_kernel_1d(c.size, c.sigma)) {
                file.value(w, true);
                file.end_row();
            }
        }
        DataFile file(folder, sheet::kernel_file(c, 2),
            "Task 1a: Image::create_gaussian_kernel_2d" + arguments
                + " of the reference solution, one row of weights a line");
        const std::vector<float> k = Image::create_gaussian_kernel_2d(c.size, c.sigma);
        for (int j = 0; j < c.size; ++j) {
            for (int i = 0; i < c.size; ++i)
                file.value(k[size_t(j * c.size + i)], i == 0);
            file.end_row();
        }
    }
}

void write_image(const std::string& folder, const std::string& name, const std::string& comment, const Image& image)
{
    DataFile file(folder, name, comment);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 4; ++c)
                file.value(image.pixel(x, y)[c], x == 0 && c == 0);
        file.end_row();
    }
}

void write_filters(const std::string& folder)
{
    const Image image = sheet::test_image();
    const std::string layout = " of the test image (sheet::test_image) by the reference solution, one image row a "
                               "line, each pixel r g b a";
    for (const sheet::FilterKernel& kernel : sheet::filter_kernels_2d(folder))
        for (Image::WrapMode mode : sheet::all_wrap_modes)
            write_image(folder, sheet::filter_file("filter", kernel, mode),
                std::string("Task 1b: Image::filter with the ") + kernel.name + " kernel, " + sheet::wrap_name(mode)
                    + layout,
                image.filter(kernel.weights, kernel.size, mode));
    for (const sheet::FilterKernel& kernel : sheet::filter_kernels_1d(folder))
        for (Image::WrapMode mode : sheet::all_wrap_modes)
            write_image(folder, sheet::filter_file("separable", kernel, mode),
                std::string("Task 1c: Image::filter_separable with the ") + kernel.name + " kernel, "
                    + sheet::wrap_name(mode) + layout,
                image.filter_separable(kernel.weights, mode));
}

void write_transforms(const std::string& folder)
{
    for (const sheet::DftSize& size : sheet::dft_sizes())
        for (DiscreteFourier2D::Direction direction : { DiscreteFourier2D::FORWARD, DiscreteFourier2D::INVERSE }) {
            const ComplexImage result
                = DiscreteFourier2D::transform(sheet::dft_input(size.width, size.height), direction);
            DataFile file(folder, sheet::dft_file(size, direction),
                std::string("Bonus: DiscreteFourier2D::transform(")
                    + (direction == DiscreteFourier2D::FORWARD ? "FORWARD" : "INVERSE")
                    + ", DOUBLE) of sheet::dft_input(" + std::to_string(size.width) + ", " + std::to_string(size.height)
                    + ") by the reference solution, one row a line, each number re im");
            for (int y = 0; y < result.height; ++y) {
                for (int x = 0; x < result.width; ++x) {
                    file.value(result.at(x, y).real(), x == 0);
                    file.value(result.at(x, y).imag(), false);
                }
                file.end_row();
            }
        }
}

void write_trees(const std::string& folder)
{
    for (const sheet::NamedMesh& mesh : sheet::data_meshes()) {
        const BVH bvh(mesh.soup, [](BVH& b) { b.build_bvh(0, 0); });
        {
            DataFile file(folder, sheet::tree_nodes_file(mesh.name),
                "Task 2a: BVH::nodes of the reference solution's median build of the mesh '" + mesh.name
                    + "' (sheet::data_meshes), one node a line: aabb.min x y z, aabb.max x y z, left, right, "
                      "triangle_idx, num_triangles");
            for (const BVH::Node& node : bvh.nodes) {
                for (int a = 0; a < 3; ++a)
                    file.value(node.aabb.min[a], a == 0);
                for (int a = 0; a < 3; ++a)
                    file.value(node.aabb.max[a], false);
                file.integer(node.left, false);
                file.integer(node.right, false);
                file.integer(node.triangle_idx, false);
                file.integer(node.num_triangles, false);
                file.end_row();
            }
        }
        DataFile file(folder, sheet::tree_indices_file(mesh.name),
            "Task 2a: BVH::triangle_indices of the reference solution's median build of the mesh '" + mesh.name
                + "', one index a line");
        for (int index : bvh.triangle_indices) {
            file.integer(index, true);
            file.end_row();
        }
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::cerr << "usage: make_sheet_data FOLDER\n";
        return 2;
    }
    try {
        const std::string folder = argv[1];
        write_kernels(folder); // first: the filters read the Gaussians back from it
        write_filters(folder);
        write_transforms(folder);
        write_trees(folder);
    } catch (const std::exception& error) {
        std::cerr << "make_sheet_data: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
