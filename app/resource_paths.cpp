#include "app/resource_paths.h"

#include <cstdlib>
#include <system_error>

namespace balance::app {

namespace fs = std::filesystem;

namespace {

// The folder of `r` under an installed data folder (PREFIX/share/balancelab).
fs::path installedName(Resource r) {
  return r == Resource::Protocols ? "protocols" : "scripts";
}

// The folder of `r` in the source tree.
fs::path sourceName(Resource r) {
  return r == Resource::Protocols ? fs::path("protocols") / "library"
                                  : fs::path("data") / "scripts";
}

bool isDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// Whether `p` lies inside the folder `tree` (both made absolute, symbolic links resolved).
bool inside(const fs::path& p, const fs::path& tree) {
  if (p.empty() || tree.empty()) return false;
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(p, ec);
  if (ec) return false;
  const fs::path b = fs::weakly_canonical(tree, ec);
  if (ec) return false;
  const fs::path rel = a.lexically_relative(b);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

ResourceSearch thisProcessSearch() {
  ResourceSearch s;
  if (const char* v = std::getenv(kDataDirVariable)) s.data_dir_variable = v;
  std::error_code ec;
  s.exe = fs::read_symlink("/proc/self/exe", ec);
#if defined(BALANCE_BUILD_TREE) && defined(BALANCE_SOURCE_TREE)
  // Compiled-in paths of the build machine: used by rule 3 only, inside that build tree.
  s.build_tree = BALANCE_BUILD_TREE;
  s.source_tree = BALANCE_SOURCE_TREE;
#endif
  return s;
}

ResourceDir findResourceDir(Resource r, const ResourceSearch& s) {
  if (!s.data_dir_variable.empty()) {
    const fs::path dir = fs::path(s.data_dir_variable) / installedName(r);
    if (isDir(dir)) return {dir, std::string(kDataDirVariable) + "=" + s.data_dir_variable};
    return {{},
            "not found: " + dir.string() + " is not a folder (" + kDataDirVariable + "=" +
                s.data_dir_variable + "; unset it, or point it at PREFIX/share/balancelab)"};
  }
  const fs::path beside =
      s.exe.parent_path().parent_path() / "share" / "balancelab" / installedName(r);
  if (!s.exe.empty() && isDir(beside)) return {beside, "beside the executable " + s.exe.string()};
  if (inside(s.exe, s.build_tree)) {
    const fs::path dir = s.source_tree / sourceName(r);
    if (isDir(dir)) return {dir, "the source tree: the executable is in its build tree"};
  }
  return {{},
          "not found: no folder " + beside.string() + " beside the executable (install with " +
              "`cmake --install`, or set " + kDataDirVariable + " to PREFIX/share/balancelab)"};
}

}  // namespace balance::app
