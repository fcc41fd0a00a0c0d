// app/resource_paths.h: the three rules, in their order, on folders made for each case; and this
// test program itself, which lies in its build tree, finding the source tree's protocols.

#include "app/resource_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace balance::app {
namespace {
namespace BALANCE_UNITY_ID {

namespace fs = std::filesystem;

// A fresh folder for one case, removed at the end.
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("resource_paths_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() { fs::remove_all(path_); }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;
  const fs::path& path() const { return path_; }
  // Creates `rel` as a folder (and its parents) under this one, returns its path.
  fs::path dir(const fs::path& rel) const {
    fs::create_directories(path_ / rel);
    return path_ / rel;
  }
  // Creates the (empty) file `rel`, returns its path.
  fs::path file(const fs::path& rel) const {
    fs::create_directories((path_ / rel).parent_path());
    std::ofstream(path_ / rel).put('\n');
    return path_ / rel;
  }

 private:
  fs::path path_;
};

TEST(ResourcePaths, AnInstalledProgramFindsShareBesideItsBinFolder) {
  Folder t("installed");
  ResourceSearch s;
  s.exe = t.file("usr/bin/balancelab");
  const fs::path protocols = t.dir("usr/share/balancelab/protocols");
  const fs::path scripts = t.dir("usr/share/balancelab/scripts");
  EXPECT_EQ(findResourceDir(Resource::Protocols, s).path, protocols);
  EXPECT_EQ(findResourceDir(Resource::Scripts, s).path, scripts);
  EXPECT_NE(findResourceDir(Resource::Protocols, s).origin.find("beside the executable"),
            std::string::npos);
}

TEST(ResourcePaths, ACopyMovedToAnotherPrefixFindsItsOwnShare) {
  Folder t("moved");
  ResourceSearch s;
  t.dir("usr/share/balancelab/protocols");
  s.exe = t.file("opt/lab/bin/balancelab");  // the copy: no share/ of its own yet
  EXPECT_FALSE(findResourceDir(Resource::Protocols, s).found());
  const fs::path own = t.dir("opt/lab/share/balancelab/protocols");
  EXPECT_EQ(findResourceDir(Resource::Protocols, s).path, own);
}

TEST(ResourcePaths, TheVariableWinsAndIsTheOnlyPlaceLookedAtWhenSet) {
  Folder t("variable");
  ResourceSearch s;
  s.exe = t.file("usr/bin/balancelab");
  t.dir("usr/share/balancelab/protocols");
  const fs::path mine = t.dir("mine/protocols");
  s.data_dir_variable = (t.path() / "mine").string();
  const ResourceDir found = findResourceDir(Resource::Protocols, s);
  EXPECT_EQ(found.path, mine);
  EXPECT_NE(found.origin.find(kDataDirVariable), std::string::npos);
  // mine/ has no scripts/: reported, not replaced by the folder beside the executable.
  const ResourceDir missing = findResourceDir(Resource::Scripts, s);
  EXPECT_FALSE(missing.found());
  EXPECT_NE(missing.origin.find((t.path() / "mine" / "scripts").string()), std::string::npos);
  EXPECT_NE(missing.origin.find(kDataDirVariable), std::string::npos);
}

TEST(ResourcePaths, TheSourceTreeOnlyForAProgramInsideItsBuildTree) {
  Folder t("trees");
  ResourceSearch s;
  s.source_tree = t.path() / "src";
  s.build_tree = t.path() / "src" / "build" / "release";
  const fs::path protocols = t.dir("src/protocols/library");
  const fs::path scripts = t.dir("src/data/scripts");
  s.exe = t.file("src/build/release/app/balancelab");
  EXPECT_EQ(findResourceDir(Resource::Protocols, s).path, protocols);
  EXPECT_EQ(findResourceDir(Resource::Scripts, s).path, scripts);
  // The same binary installed outside the build tree: never the build machine's source tree.
  s.exe = t.file("prefix/bin/balancelab");
  const ResourceDir outside = findResourceDir(Resource::Protocols, s);
  EXPECT_FALSE(outside.found());
  EXPECT_NE(outside.origin.find((t.path() / "prefix/share/balancelab/protocols").string()),
            std::string::npos);
  // A folder that only starts like the build tree's name is not inside it.
  s.exe = t.file("src/build/release-old/app/balancelab");
  EXPECT_FALSE(findResourceDir(Resource::Protocols, s).found());
  // Installed into a prefix inside the build tree: its own share/ comes first.
  s.exe = t.file("src/build/release/stage/bin/balancelab");
  const fs::path staged = t.dir("src/build/release/stage/share/balancelab/protocols");
  EXPECT_EQ(findResourceDir(Resource::Protocols, s).path, staged);
}

TEST(ResourcePaths, ThisTestProgramFindsTheSourceTreesProtocols) {
  const ResourceSearch s = thisProcessSearch();
  EXPECT_EQ(s.exe, fs::canonical("/proc/self/exe"));
  ResourceSearch unset = s;
  unset.data_dir_variable.clear();  // whatever the environment says
  const ResourceDir found = findResourceDir(Resource::Protocols, unset);
  ASSERT_TRUE(found.found()) << found.origin;
  EXPECT_EQ(fs::canonical(found.path),
            fs::canonical(fs::path(BALANCE_SOURCE_DIR) / "protocols/library"));
  EXPECT_TRUE(fs::exists(found.path / "quickstart.toml"));
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::app
