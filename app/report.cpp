#include "report.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "base/seconds_since.hpp"
#include "report/common.hpp"

namespace ft::app {

nlohmann::ordered_json write_report(const std::string& dir_name) {
  namespace fs = std::filesystem;
  using json_t = nlohmann::ordered_json;
  using report::read_json_file;
  const fs::path dir(dir_name);
  if (!fs::is_directory(dir)) throw std::runtime_error("report: " + dir_name + " is not a folder");
  std::cout << "report of " << dir_name << ":\n";
  const auto t0 = std::chrono::steady_clock::now();
  json_t out;
  if (const json_t st = read_json_file(dir / "study.json"); st.is_object())
    out = report::report_study(dir, st);
  else if (const json_t sw = read_json_file(dir / "sweep_summary.json"); sw.is_object())
    out = report::report_sweep(dir, sw);
  else if (const json_t s = read_json_file(dir / "summary.json");
           s.is_object() && s.contains("status") && !s.contains("checks"))
    out = report::report_run(dir, s);
  else {
    bool logs = false;
    for (const auto& e : fs::directory_iterator(dir)) logs = logs || e.path().extension() == ".log";
    if (!logs) throw std::runtime_error("report: " + dir_name + " holds no run, sweep, study or verification output");
    out = report::report_verify(dir);
  }
  out["seconds"] = base::seconds_since(t0);
  std::cout << "  wrote " << out["index"].get<std::string>() << " (" << report::sig(out["seconds"].get<double>(), 3)
            << " s)\n";
  return out;
}

}  // namespace ft::app
