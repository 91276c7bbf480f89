/// \file
/// Text that came from a file, made safe to show in a message: a name or URI in a scene or
/// a header token may hold any bytes, and a newline, an escape sequence or a NUL would
/// break the message's single line, colour the terminal or cut the message short.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cglib {

/// The longest text `printable` returns uncut, by default.
constexpr std::size_t max_printable_length = 200;

/// `text` as a message may quote it. Printable ASCII and valid UTF-8 stay as they are; a
/// backslash becomes `\\`; newline, carriage return, tab and NUL become `\n`, `\r`, `\t`
/// and `\0`; every other control character becomes `\xNN` (below 0x80) or `\uNNNN` (the C1
/// controls U+0080 to U+009F, the line and paragraph separators and the bidirectional
/// formatting characters, which terminals obey or which reorder the line); each byte that
/// is not part of valid UTF-8 becomes `\xNN`. A result that would be longer than
/// `max_length` bytes is cut before that, never inside an escape or a character, and ends
/// in "... (cut, N bytes in all)" with N the length of `text`.
std::string printable(std::string_view text, std::size_t max_length = max_printable_length);

} // namespace cglib
