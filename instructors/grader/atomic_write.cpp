#include "atomic_write.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace grade {

void write_atomically(const std::filesystem::path& file, const std::string& text)
{
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    std::ostringstream unique;
    unique << "." << host << "." << getpid() << "." << std::this_thread::get_id() << ".tmp";
    const std::filesystem::path temporary = file.string() + unique.str();
    std::error_code error;
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::filesystem::remove(temporary, error);
            throw std::runtime_error(file.string() + ": cannot write");
        }
    }
    std::filesystem::rename(temporary, file, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error(file.string() + ": cannot write: " + error.message());
    }
}

} // namespace grade
