#pragma once
// The one exception type of data/: a database that cannot be used (not a balancelab
// database, a newer schema, read-only, full, corrupt, in use). The message is one line and
// names the file, what is wrong and what to do; the CLI prints it and exits with code 3
// (app/cli_util.h: kExitData).

#include <stdexcept>

namespace balance::data {

class DatabaseError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

}  // namespace balance::data
