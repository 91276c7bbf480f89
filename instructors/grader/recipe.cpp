#include "recipe.h"

#include <fstream>
#include <stdexcept>

namespace grade {

Recipe read_recipe(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": cannot read the grader's recipe (is the build configured?)");
    Recipe recipe;
    std::string line;
    while (std::getline(in, line)) {
        const size_t space = line.find(' ');
        if (line.empty() || space == std::string::npos)
            continue;
        const std::string key = line.substr(0, space), value = line.substr(space + 1);
        if (value.empty())
            continue;
        if (key == "compiler")
            recipe.compiler = value;
        else if (key == "compile_flag")
            recipe.compile_flags.push_back(value);
        else if (key == "object")
            recipe.objects.push_back(value);
        else if (key == "link")
            recipe.link_items.push_back(value);
        else if (key == "hidden")
            recipe.hidden.push_back(value);
        else if (key == "readable")
            recipe.readable.push_back(value);
        else if (key == "skeleton")
            recipe.skeleton = value;
    }
    if (recipe.compiler.empty() || recipe.objects.empty())
        throw std::runtime_error(path + ": the grader's recipe names no compiler or no test objects");
    return recipe;
}

} // namespace grade
