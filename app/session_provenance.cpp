#include "app/session_provenance.h"

#include <unistd.h>

#include <fstream>
#include <iterator>

#include "app/version.h"

namespace balance::app {

std::string commandLine() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  while (!raw.empty() && raw.back() == '\0') raw.pop_back();
  for (char& c : raw) {
    if (c == '\0') c = ' ';
  }
  return raw;
}

protocols::SessionInfo cliSessionInfo() {
  protocols::SessionInfo s;
  s.app_version = kVersion;
  s.git_revision = kGitRevision;
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) == 0) s.host = host;
  s.mode = "headless";
  return s;
}

}  // namespace balance::app
