#pragma once
// Protocol files (TOML) -> a validated Protocol (protocols/protocol.h). Every key is
// documented in protocols/README.md.
//
// Validation reports every problem it finds, each with its line and column: unknown keys
// (with the nearest accepted key), wrong types, values out of range, names the plant does not
// have (parameters, state variables, gains under the condition's actuation), staircases on
// parameters that do not exist, missing required keys. A TOML syntax error stops the TOML
// parser, so it is reported alone.
//
// Merging: a condition starts from [defaults], then its block's [blocks.defaults], and
// overrides them key by key; entries of the
// named tables (params, initial, initial_jitter, success.within, model.thresholds) are
// overridden one by one, except model.gains, which a condition replaces as a whole (a gain
// set is designed together, and a condition that changes the actuation needs a new one).
// A condition that sets success.mode replaces the whole success criterion.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/diagnostics.h"
#include "protocols/protocol.h"

namespace balance::protocols {

struct ProtocolLoad {
  std::optional<Protocol> protocol;  // set when there are no diagnostics
  std::vector<Diagnostic> diagnostics;
  std::string text;  // the file's text as read
};

// `path` is only used in messages. Never throws for any input text.
ProtocolLoad parseProtocol(std::string_view text, const std::string& path);

// The largest protocol file read (its text is stored with every session; the bundled ones
// are under 20 KB).
inline constexpr std::size_t kMaxProtocolBytes = std::size_t{1} << 20;

// Reads the file and parses it. An unreadable file, a folder, a device or pipe and a file over
// kMaxProtocolBytes are a diagnostic without position.
ProtocolLoad loadProtocolFile(const std::string& path);

// Like loadProtocolFile, but throws InputError with every diagnostic.
Protocol loadProtocolOrThrow(const std::string& path, std::string* text = nullptr);

}  // namespace balance::protocols
