// cg's option table (see option_table.h).
#include "option_table.h"

#include <cctype>
#include <cstddef>

OptionTable::OptionTable()
{
    m_app.set_help_flag(); // --help is one of the table's flags
    m_app.allow_extras(); // reported by `parse`, in cg's words
}

void OptionTable::describe(const std::string& description, const std::string& usage)
{
    m_description = description;
    m_usage = usage;
}

void OptionTable::flag(const std::string& name, bool& given, const std::string& help)
{
    // Not CLI11's add_flag, which reads "--name=1" as "--name": this keeps the value, to refuse it.
    add(name, "", help, m_app.add_option(name)->expected(0, 0), &given, nullptr);
}

void OptionTable::option(const std::string& name, const std::string& value_name, const std::string& help, Reader read)
{
    add(name, value_name, help, m_app.add_option(name), nullptr, std::move(read));
}

void OptionTable::parse(int argc, char** argv)
{
    // CLI11 takes the argument after an option as its value whatever it is (so that
    // "--sigma -1" works), and refuses in its own words an option with none after it.
    if (argc > 1) {
        const std::string last = argv[argc - 1];
        const std::size_t equals = last.find('=');
        const Entry* entry = named_in(last);
        if (entry && entry->read && (equals == std::string::npos || equals + 1 == last.size()))
            throw UsageError(needs_value(*entry));
    }
    m_app.parse(argc, argv);
    // Before the arguments left over: an option taken as the value of the one before it
    // ("--threads --output-dir out") leaves that one's value over.
    for (const Entry& entry : m_entries)
        for (const std::string& text : entry.option->results())
            if (entry.read && (text.empty() || named_in(text)))
                throw UsageError(needs_value(entry));
    if (const std::vector<std::string> extras = m_app.remaining(); !extras.empty()) {
        const std::string& extra = extras.front();
        const std::size_t dashes = extra.find_first_not_of('-'); // "-x" and "--x" are options, "-5" is not
        throw UsageError((dashes == 1 || dashes == 2) && std::isalpha(static_cast<unsigned char>(extra[dashes]))
                ? "unknown option " + extra.substr(0, extra.find('='))
                : "'" + extra + "' is neither an option nor the value of one");
    }
    for (const Entry& entry : m_entries) {
        const std::vector<std::string>& texts = entry.option->results();
        if (texts.size() > 1)
            throw UsageError(entry.name + " was given "
                + (texts.size() == 2 ? std::string("twice") : std::to_string(texts.size()) + " times")
                + "; give it once");
        if (texts.size() == 1 && entry.flag && !texts[0].empty())
            throw UsageError(entry.name + " takes no value, got '" + entry.name + "=" + texts[0] + "'");
        if (texts.size() == 1 && entry.flag)
            *entry.flag = true;
    }
}

void OptionTable::read_values() const
{
    for (const Entry& entry : m_entries)
        if (entry.read && entry.option->count() == 1)
            entry.read(entry.name, entry.option->results()[0]);
}

std::string OptionTable::help() const
{
    constexpr std::size_t column = 34; // where the options' texts start
    std::string text = m_description + "\n" + m_usage + "\n";
    for (std::size_t i = 0; i < m_entries.size(); ++i) {
        const Entry& entry = m_entries[i];
        if (i == 0 || entry.heading != m_entries[i - 1].heading)
            text += "\n" + entry.heading + ":\n";
        std::string left = "  " + entry.name + (entry.value_name.empty() ? "" : " " + entry.value_name);
        left += left.size() < column ? std::string(column - left.size(), ' ') : "\n" + std::string(column, ' ');
        text += left + entry.help + "\n";
    }
    return text;
}

void OptionTable::add(const std::string& name, const std::string& value_name, const std::string& help,
    CLI::Option* option, bool* flag, Reader read)
{
    // Every text of every occurrence, so that `parse` sees an option given twice.
    option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    m_entries.push_back({ m_heading, name, value_name, help, option, flag, std::move(read) });
}

const OptionTable::Entry* OptionTable::named_in(const std::string& argument) const
{
    const std::string name = argument.substr(0, argument.find('='));
    for (const Entry& entry : m_entries)
        if (entry.name == name)
            return &entry;
    return nullptr;
}

std::string OptionTable::needs_value(const Entry& entry)
{
    return entry.name + " needs a value: " + entry.name + " " + entry.value_name;
}

std::vector<std::string> split(const std::string& text, char delimiter)
{
    std::vector<std::string> parts(1);
    for (const char c : text)
        if (c == delimiter)
            parts.emplace_back();
        else
            parts.back() += c;
    return parts;
}

// Two whole numbers with `delimiter` between them, as `form` (for the message) says.
glm::ivec2 two_numbers(const std::string& option, const std::string& text, char delimiter, const std::string& form)
{
    const std::vector<std::string> parts = split(text, delimiter);
    if (parts.size() != 2 || parts[0].empty() || parts[1].empty())
        throw UsageError(option + ": '" + text + "' is not " + form);
    return { number<int>(option, parts[0]), number<int>(option, parts[1]) };
}

OptionTable::Reader text_into(std::string& into)
{
    return [&into](const std::string&, const std::string& text) { into = text; };
}

std::string one_of(const std::vector<std::string>& names)
{
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return list;
}
