// Runs the tebvs program from tests: exit code, stdout and stderr.
#ifndef TEBVS_TEST_APPS_PROGRAM_RUN_H_
#define TEBVS_TEST_APPS_PROGRAM_RUN_H_

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tebvs_test {

struct ProgramRun {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool Exists(const std::string& path) {
  return std::ifstream(path).good();
}

// Runs `tebvs ARGS` in the source directory, capturing stdout and stderr.
inline ProgramRun Tebvs(const std::string& args) {
  // One pair of files per test: ctest runs tests in parallel.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : tag) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::string base = ::testing::TempDir() + "/tebvs_cli_" + tag;
  const std::string out = base + ".out", err = base + ".err";
  const std::string cmd = std::string("cd ") + TEBVS_SOURCE_DIR + " && " +
                          TEBVS_BINARY + " " + args + " > " + out + " 2> " +
                          err + " < /dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(out), Slurp(err)};
}

}  // namespace tebvs_test

#endif  // TEBVS_TEST_APPS_PROGRAM_RUN_H_
