#pragma once
// Reading a whole input file (a protocol, an input script) the way a lab's mistakes need:
// a folder, a device (/dev/zero reads forever) or a pipe (blocks until a writer comes) is
// refused with what it is, and a file larger than the kind of file can be is refused before
// it is read into memory.

#include <cstddef>
#include <string>
#include <string_view>

namespace balance::protocols {

struct TextFile {
  std::string text;
  std::string problem;  // empty when the text was read; else one line (without the path)
};

// `kind` names the file in the problem ("protocol file", "input script").
TextFile readTextFile(const std::string& path, std::size_t max_bytes, const std::string& kind);

// Without a UTF-8 byte-order mark at the start (spreadsheets and some editors write one).
std::string_view withoutByteOrderMark(std::string_view text);

}  // namespace balance::protocols
