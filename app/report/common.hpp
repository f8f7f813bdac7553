#pragma once
// What the report kinds share (app/report.cpp dispatches to them): reading the outputs, number
// formats, the HTML page with its answer box, grouped tables and pictures, and provenance.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/seconds_since.hpp"

namespace ft::app::report {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// The JSON in a file, or null if it is missing or not JSON.
json read_json_file(const fs::path& p);
// A CSV with a header line: its numeric columns by name (non-numbers become NaN).
std::map<std::string, std::vector<double>> read_csv(const fs::path& p);
// j[k] if j has it, else null (a const json's operator[] on a missing key is undefined).
json at(const json& j, const char* k);
// j[k] as a number, or NaN.
double number(const json& j, const char* k);
std::vector<double> numbers(const json& a);

std::string html(const std::string& s);         // escaped for HTML text and attributes
std::string value_text(const json& v);          // a JSON value as text (6 significant digits; null: "-")
std::string sig(double v, int digits = 4);      // significant digits; NaN: "-"
std::string fixed(double v, int decimals = 2);  // decimals; NaN: "-"
std::string duration(double seconds);           // "12.3 s", "4 min 05 s", "2 h 31 min"
std::string yes_no(const json& v);

// The answer at the top of a page: a headline in large type and a few lines saying how it was
// decided. tone: "ok" (an answer), "warn" (no answer yet, or not a trim), "bad" (failed).
struct Answer {
  std::string tone = "ok";
  std::string label;     // small caps above the headline, e.g. "Trim angle of attack"
  std::string headline;  // e.g. "20.41° ± 0.04°"
  std::vector<std::string> lines;
};

// Tables of labelled values, grouped ("Flow", "Motion", ...): label, value and unit.
struct Row {
  std::string label, value, unit;
};
struct Section {
  std::string title;
  std::vector<Row> rows;
  std::string note;  // a line under the table
};

class Page {
 public:
  explicit Page(fs::path dir) : dir_(std::move(dir)) {}
  const fs::path& dir() const { return dir_; }

  void heading(const std::string& h) { body_ << "<h2>" << html(h) << "</h2>\n"; }
  void subheading(const std::string& h) { body_ << "<h3>" << html(h) << "</h3>\n"; }
  void paragraph(const std::string& p, const std::string& cls = "") {
    body_ << "<p" << (cls.empty() ? "" : " class=\"" + cls + "\"") << ">" << html(p) << "</p>\n";
  }
  void answer(const Answer& a);
  void sections(const std::vector<Section>& s);
  // A table; the cells of status_column are coloured (passed/complete green, others red).
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             int status_column = -1);
  // Layout: <div class="cls"> ... </div> around what is written in between.
  void open(const std::string& cls) { body_ << "<div class=\"" << cls << "\">\n"; }
  void close() { body_ << "</div>\n"; }
  // Text the report itself composes as HTML (never text read from the outputs).
  void raw(const std::string& trusted_html) { body_ << trusted_html; }

  // Draws a picture with render(path) and shows it; what fails is said in its place. Prints
  // and records the time it took. Returns whether it was drawn.
  template <class F>
  bool picture(const std::string& file, const std::string& caption, F&& render) {
    return made(file, caption, false, [&](const std::string& path) { render(path); });
  }
  // The same for a video (an MP4 the page plays, looping, muted).
  template <class F>
  bool video(const std::string& file, const std::string& caption, F&& render) {
    return made(file, caption, true, [&](const std::string& path) { render(path); });
  }
  // A picture drawn elsewhere (a study's own report), shown by its relative path.
  void figure(const std::string& file, const std::string& caption);
  void link(const std::string& href, const std::string& text) {
    body_ << "<p><a href=\"" << html(href) << "\">" << html(text) << "</a></p>\n";
  }
  // Writes index.html; returns the index path and the pictures with their times.
  json write(const std::string& title, const std::string& subtitle, const std::vector<Row>& provenance);

 private:
  template <class F>
  bool made(const std::string& file, const std::string& caption, bool is_video, F&& render) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      render((dir_ / file).string());
      const double s = base::seconds_since(t0);
      shown(file, caption, is_video);
      pictures_.push_back({{"file", file}, {"seconds", s}});
      picture_seconds_ += s;
      std::cout << "  " << file << " (" << sig(s, 3) << " s)\n";
      return true;
    } catch (const std::exception& e) {
      std::error_code ignored;
      fs::remove(dir_ / file, ignored);  // not a stale picture of an earlier report in its place
      const char* what = is_video ? "not made" : "not drawn";
      body_ << "<p class=\"bad notdrawn\">" << html(caption) << ": " << what << " (" << html(e.what()) << ")</p>\n";
      std::cout << "  " << file << ": " << what << " (" << e.what() << ")\n";
      return false;
    }
  }
  void shown(const std::string& file, const std::string& caption, bool is_video);

  fs::path dir_;
  std::ostringstream body_;
  json pictures_ = json::array();
  double picture_seconds_ = 0;
};

// The note's trim angles (capsule.md), drawn as reference lines.
constexpr double kNoteComputed = 20.40, kNoteForce = 21.70, kNoteFree = 18.75;

// The angle-of-attack history of one or more runs (label, history_motion.csv), with the
// run's or study's trim and the note's figures as dashed reference lines.
void alpha_chart(const std::vector<std::pair<std::string, fs::path>>& runs, double trim, const std::string& trim_label,
                 const std::string& png);

// Where and from what a report was written: the folder, the binary's build (commit, local
// changes, build type), the machine, the date, the case file's fingerprint.
std::vector<Row> provenance(const fs::path& dir);

// The table of a variants study with one free run per variant (trim_from "free": an ablation):
// its columns and one row per variant (how its run ended, its trim and change, its cost).
std::vector<std::string> free_variant_columns();
std::vector<std::vector<std::string>> free_variant_rows(const json& study);

json report_run(const fs::path& dir, const json& summary);
json report_study(const fs::path& dir, const json& study);
json report_sweep(const fs::path& dir, const json& sweep);
json report_verify(const fs::path& dir);

}  // namespace ft::app::report
