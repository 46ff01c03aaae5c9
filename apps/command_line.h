/// @file
/// What the subcommands share: option parsing that reports bad values as InputError, and a
/// progress line on stderr for work that runs over a second.
#pragma once

#include <boost/program_options.hpp>
#include <chrono>
#include <string>
#include <vector>

namespace cdf::app {

namespace po = boost::program_options;

/// Parses `args` against `options`; --help prints usage and returns false.
/// @throw InputError for unknown options, missing values or missing required options
bool parse(const std::vector<std::string>& args, const po::options_description& options,
           po::variables_map& vm, const std::string& usage);

/// The value of a string option, or `fallback`.
std::string get(const po::variables_map& vm, const char* name, const std::string& fallback = "");

/// A finite real option. @throw InputError naming the option
double get_real(const po::variables_map& vm, const char* name, double fallback);

/// A whole-number option in [lo, hi]. @throw InputError naming the option
long get_whole(const po::variables_map& vm, const char* name, long fallback, long lo, long hi);

/// 2 or 3 from --dim. @throw InputError otherwise
int get_dim(const po::variables_map& vm);

/// Prints "cdfmesh: WHAT, N leaves, T s" on stderr, at most a few times a second, once the work
/// has run over a second; finish() ends the line, and so does an error that cuts the work
/// short, so that its message starts a line of its own.
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();
  void operator()(std::size_t leaves);
  void finish(std::size_t leaves);

 private:
  double elapsed() const;
  std::string what_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_ = 0;
  bool shown_ = false;  ///< a line is open
};

}  // namespace cdf::app
