// cg's option table: the options, their help, and the readers of their values. CLI11 only
// splits the arguments: each option's text comes back as typed and is read here, so that
// every mistake gets one plain line of cg's own, and the help shows an option, the name of
// its value and its text, nothing else.
#pragma once

#include <CLI/CLI.hpp>

#include <glm/vec2.hpp>

#include <charconv>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

/// A command line cg cannot run: one line naming the option, without the leading "cg: ".
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class OptionTable
{
public:
    /// Reads the text given to `option` into the command line; throws `UsageError` naming
    /// the option for a text it cannot take.
    using Reader = std::function<void(const std::string& option, const std::string& text)>;

    OptionTable();

    /// The first lines of the help: what the program is, and its usage line.
    void describe(const std::string& description, const std::string& usage);
    /// The heading, in the help, of the options added after it.
    void group(const std::string& heading) { m_heading = heading; }
    /// A flag: `given` becomes true when the command line has it.
    void flag(const std::string& name, bool& given, const std::string& help);
    /// An option that takes one value, `value_name` in the help.
    void option(const std::string& name, const std::string& value_name, const std::string& help, Reader read);

    /// Splits `argv` and checks how each option is written: known, given at most once, a
    /// flag without a value and an option with one. Sets the flags; the values are read by
    /// `read_values`, so that --help shows the help whatever they are.
    void parse(int argc, char** argv);
    /// Reads the value of every option given, in the order of the table.
    void read_values() const;
    /// The description, the usage line, and every option under its heading.
    std::string help() const;

private:
    struct Entry {
        std::string heading, name, value_name, help;
        CLI::Option* option;
        bool* flag; // a flag's
        Reader read; // an option's
    };

    void add(const std::string& name, const std::string& value_name, const std::string& help, CLI::Option* option,
        bool* flag, Reader read);
    // The option `argument` names, as "--name" or "--name=value"; none for another.
    const Entry* named_in(const std::string& argument) const;
    static std::string needs_value(const Entry& entry);

    CLI::App m_app;
    std::string m_description, m_usage, m_heading = "Options";
    std::vector<Entry> m_entries;
};

// ---- Readers of values: each throws UsageError naming the option for a text it cannot take.

/// The whole of `text` as a T, an integer or floating-point type, of at least `low`.
template <class T>
T number(const std::string& option, const std::string& text, T low = std::numeric_limits<T>::lowest())
{
    T value {};
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (stop != end || error == std::errc::invalid_argument || (error == std::errc() && value < low))
        throw UsageError(option + ": '" + text + "' is not " + (std::is_integral_v<T> ? "a whole number" : "a number")
            + (low == std::numeric_limits<T>::lowest() ? "" : " >= " + std::to_string(low)));
    if (error != std::errc())
        throw UsageError(option + ": '" + text + "' is out of range");
    return value;
}

/// `text` cut at every `delimiter`, empty parts kept: "1,,2" gives "1", "", "2".
std::vector<std::string> split(const std::string& text, char delimiter);

/// Two whole numbers with `delimiter` between them, as `form` (for the message) says.
glm::ivec2 two_numbers(const std::string& option, const std::string& text, char delimiter, const std::string& form);

OptionTable::Reader text_into(std::string& into);

/// A number of type N of at least `low`, into an N or an std::optional<N>.
template <class N, class T> OptionTable::Reader number_into(T& into, N low = std::numeric_limits<N>::lowest())
{
    return [&into, low](const std::string& option, const std::string& text) { into = number<N>(option, text, low); };
}

/// "a, b or c".
std::string one_of(const std::vector<std::string>& names);

/// One of `names`, stored as what it stands for.
template <class T> OptionTable::Reader choice_into(T& into, std::vector<std::pair<std::string, T>> names)
{
    return [&into, names = std::move(names)](const std::string& option, const std::string& text) {
        std::vector<std::string> list;
        for (const auto& [name, value] : names) {
            if (name == text) {
                into = value;
                return;
            }
            list.push_back(name);
        }
        throw UsageError(option + ": '" + text + "' is not " + one_of(list));
    };
}
