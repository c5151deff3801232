// A fresh, empty temporary folder for one test (or one suite), removed with
// everything in it when the TempDir goes out of scope.
#pragma once

#include <filesystem>
#include <string>

namespace eslam::test {

class TempDir {
 public:
  // Creates <system temp>/eslam_test_<tag>_<pid>_<n>, n counting the TempDirs
  // made by this process, so two folders never share a name. A leftover
  // folder of that name (from an earlier process with the same id) is
  // emptied first.
  explicit TempDir(const std::string& tag);
  ~TempDir();

  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the folder (the file is not created).
  std::string file(const std::string& name) const;
  // Writes `bytes` (as they are: binary) to the file `name` inside the
  // folder, replacing it, and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path path_;
};

}  // namespace eslam::test
