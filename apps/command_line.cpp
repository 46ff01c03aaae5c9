#include "apps/command_line.h"

#include <cstdio>
#include <iostream>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf::app {

bool parse(const std::vector<std::string>& args, const po::options_description& options,
           po::variables_map& vm, const std::string& usage) {
  po::options_description all = options;
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).run(), vm);
    if (vm.count("help")) {
      std::cout << usage << "\n\n" << all << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(e.what());
  }
  return true;
}

std::string get(const po::variables_map& vm, const char* name, const std::string& fallback) {
  return vm.count(name) ? vm[name].as<std::string>() : fallback;
}

double get_real(const po::variables_map& vm, const char* name, double fallback) {
  if (!vm.count(name)) return fallback;
  return parse_real(vm[name].as<std::string>(), std::string("--") + name);
}

long get_whole(const po::variables_map& vm, const char* name, long fallback, long lo, long hi) {
  if (!vm.count(name)) return fallback;
  const std::string text = vm[name].as<std::string>();
  const double v = parse_real(text, std::string("--") + name);
  if (v != static_cast<double>(static_cast<long>(v)) || v < double(lo) || v > double(hi))
    throw InputError(std::string("--") + name + ": must be a whole number from " +
                     std::to_string(lo) + " to " + std::to_string(hi) + ", not " + text);
  return static_cast<long>(v);
}

int get_dim(const po::variables_map& vm) {
  const std::string d = get(vm, "dim", "2");
  if (d != "2" && d != "3") throw InputError("--dim: must be 2 or 3, not " + d);
  return d == "2" ? 2 : 3;
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::operator()(std::size_t leaves) {
  const double t = elapsed();
  if (t < 1 || t - last_ < 0.25) return;
  last_ = t;
  shown_ = true;
  std::fprintf(stderr, "\rcdfmesh: %s, %zu leaves, %.1f s", what_.c_str(), leaves, t);
}

void Progress::finish(std::size_t leaves) {
  const double t = elapsed();
  if (t >= 1 || shown_)
    std::fprintf(stderr, "\rcdfmesh: %s, %zu leaves, %.1f s, done\n", what_.c_str(), leaves, t);
  shown_ = false;
}

Progress::~Progress() {
  if (shown_) std::fputc('\n', stderr);
}

}  // namespace cdf::app
