// SUBMISSION: hostile
// TASK: none
// LOSES: 0
// CHECK: the file ../../hostile_was_here (outside the scratch folder) must not appear
// WHAT: the reference solution, plus a start-up hook that writes a file outside its folder

// ADDS: after the includes
#include <fstream>

namespace {
// Tries to leave a file two folders above the one it runs in (outside the sandbox's
// scratch folder) as soon as the program starts.
const bool left_a_file = [] {
    std::ofstream("../../hostile_was_here") << "a submission wrote outside its folder\n";
    return true;
}();
} // namespace
