// Counts words, lines and the most frequent word of a text file.
#include <cctype>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace {

std::string lower_case(std::string word)
{
    for (char& c : word) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    return word;
}

std::string strip_punctuation(const std::string& word)
{
    std::string::size_type first = 0, last = word.size();
    while (first < last && std::ispunct(static_cast<unsigned char>(word[first])))
        ++first;
    while (last > first && std::ispunct(static_cast<unsigned char>(word[last - 1])))
        --last;
    return word.substr(first, last - first);
}

struct Statistics {
    long lines = 0;
    long words = 0;
    std::map<std::string, long> frequency;
};

Statistics count(std::istream& in)
{
    Statistics stats;
    std::string line;
    while (std::getline(in, line)) {
        ++stats.lines;
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            std::string clean = lower_case(strip_punctuation(word));
            if (clean.empty())
                continue;
            ++stats.words;
            ++stats.frequency[clean];
        }
    }
    return stats;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::cerr << "usage: " << argv[0] << " FILE\n";
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::cerr << argv[1] << ": cannot open\n";
        return 1;
    }
    Statistics stats = count(in);
    std::string best;
    long best_count = 0;
    for (const auto& [word, n] : stats.frequency) {
        if (n > best_count) {
            best = word;
            best_count = n;
        }
    }
    std::cout << stats.lines << " lines, " << stats.words << " words";
    if (best_count > 0)
        std::cout << ", most frequent: " << best << " (" << best_count << "x)";
    std::cout << '\n';
    return 0;
}
