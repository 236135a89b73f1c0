// Helpers shared by the test suites: where the shared meshes are, and running the tool.
#ifndef QUAD_DOMAINS_TEST_SUPPORT_H
#define QUAD_DOMAINS_TEST_SUPPORT_H

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace quad_domains_test {

inline bool in_ci()
{
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

// The folder of shared quad meshes, or "" when absent. Absent data skips a test,
// except in CI where it fails it (CONVENTIONS.md, Data).
inline std::string shared_quad_dir()
{
  std::filesystem::path dir = std::filesystem::path(QUAD_DOMAINS_DATA_DIR) / "quad";
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

// The files of a folder, in name order (so that runs print in the same order).
inline std::vector<std::filesystem::path> sorted_files(const std::string& dir)
{
  std::vector<std::filesystem::path> files;
  for(const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

#define QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir)                                              \
  const std::string dir = ::quad_domains_test::shared_quad_dir();                          \
  if(dir.empty()) {                                                                        \
    if(::quad_domains_test::in_ci())                                                       \
      FAIL() << "shared data folder " << QUAD_DOMAINS_DATA_DIR << "/quad is missing (CI)"; \
    GTEST_SKIP() << "shared data folder " << QUAD_DOMAINS_DATA_DIR << "/quad is absent";   \
  }

struct Tool_result
{
  int exit_code = -1;
  std::string out; // stdout
  std::string err; // stderr
};

inline std::string slurp(const std::filesystem::path& p)
{
  std::string s;
  if(FILE* f = std::fopen(p.string().c_str(), "rb")) {
    char buf[4096];
    std::size_t n;
    while((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

// Runs the command-line tool with `args` (already shell-quoted), capturing both streams.
inline Tool_result run_tool(const std::string& args)
{
  static int counter = 0;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
      ("quad_domains_tool_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = tmp.string() + ".out", err = tmp.string() + ".err";
  const std::string cmd = std::string("'") + QUAD_DOMAINS_TOOL + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  Tool_result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// A fresh empty folder under the system temporary folder.
inline std::filesystem::path fresh_dir(const std::string& name)
{
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
      ("quad_domains_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

} // namespace quad_domains_test

#endif
