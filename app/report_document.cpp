// `rstation report`, the documents: the report's Markdown (index.md) from what its sections
// computed, and the minimal Markdown → HTML (index.html) for what the report writes.
#include "app/report_detail.hpp"

#include "app/report_command.hpp"
#include "app/text_format.hpp"
#include "engine/solve/dynamics.hpp"

#include <sstream>

namespace rs::app::report {

std::string reportMarkdown(const ReportOptions& o, const Scene& scene, const Motion& motion, const ReportParts& parts) {
  const std::string& motion_name = parts.motion_name;
  const std::vector<Picture>& pictures = parts.pictures;
  const std::string& pictures_error = parts.pictures_error;
  const std::vector<LevelRun>& runs = parts.runs;
  const std::vector<Picture>& plots = parts.plots;
  const CouplingComparison& coupling = parts.coupling;
  const std::string& workspace = parts.workspace;
  const std::string& interference = parts.interference;
  const std::string& sizing = parts.sizing;
  const std::string& vibration = parts.vibration;
  const std::vector<Diagnostic>& warnings = parts.warnings;
  std::ostringstream md;
  md << "# Analysis report: " << scene.top.name << "\n\n";
  md << "Scene `" << o.scene << "`, motion `" << motion_name << "` ("
     << number(motion.duration(), 4) << " s, " << o.samples << " samples). Computed by `rstation report` on "
     << cpuModel() << ".\n\n";
  md << "## The robot\n\n";
  if (!pictures_error.empty()) md << pictures_error << "\n\n";
  for (const Picture& p : pictures) md << "![" << p.caption << "](" << p.file << ")\n\n";
  md << "## Structure per level\n\n| levels | bodies | coordinates | constraint rows |\n|---|---|---|---|\n";
  for (const LevelRun& r : runs)
    if (r.error.empty()) md << "| " << r.set.name << " | " << r.nlinks - 1 << " | " << r.nq << " | " << r.nc << " |\n";
  md << "\n## Joint torques along the motion\n\n";
  md << "Inverse dynamics (recursive Newton–Euler in Lie-group form, closed chains by d'Alembert "
        "projection) on the main joints at each level; at the low level the main-joint torque is the one "
        "of equal power to the motor torques through the transmission.\n\n";
  for (const LevelRun& r : runs)
    if (!r.error.empty()) md << "Not computed for " << r.set.name << ": " << r.error << "\n\n";
  // One row per main joint, a column per level set: peak / RMS.
  const LevelRun* first_run = nullptr;
  for (const LevelRun& r : runs)
    if (r.run && !first_run) first_run = &r;
  if (first_run) {
    md << "Peak / RMS per main joint and level:\n\n| joint | quantity |";
    for (const LevelRun& r : runs)
      if (r.run) md << " " << r.set.name << " |";
    md << "\n|---|---|";
    for (const LevelRun& r : runs)
      if (r.run) md << "---|";
    md << "\n";
    for (size_t j = 0; j < first_run->run->main_joints.size(); ++j) {
      const CoordinateUnits& u = first_run->main_units[j];
      md << "| " << first_run->run->main_joints[j] << " | " << u.effort_name << " [" << u.effort << "] |";
      for (const LevelRun& r : runs) {
        if (!r.run) continue;
        if (j >= r.run->main_joints.size()) {
          md << " – |";
          continue;
        }
        const PeakRms s = peakAndRms(r.run->tau, j);
        md << " " << number(s.peak, 5) << " / " << number(s.rms, 5) << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  // Limits: every sample against the joints' limits and the drives' catalogue motors.
  md << "Limits (joint position, speed and effort; motor speed and torque of the drives' catalogue motors):\n\n";
  for (const LevelRun& r : runs) {
    if (!r.run) continue;
    if (r.violations.empty()) md << "- " << r.set.name << ": within every limit\n";
    for (const std::string& v : r.violations) md << "- **" << r.set.name << ": exceeded** " << v << "\n";
  }
  md << "\n";
  for (const Picture& p : plots) md << "![" << p.caption << "](" << p.file << ")\n\n";
  md << "## Kinematics through the gear coupling\n\n" << coupling.text << "\n";
  if (coupling.plot) md << "![" << coupling.plot->caption << "](" << coupling.plot->file << ")\n\n";
  md << "## Workspace\n\n" << workspace << "\n";
  md << "## Interference along the motion\n\n" << interference << "\n";
  md << "## Sizing\n\n" << sizing << "\n";
  md << "## Vibration\n\n" << vibration << "\n";
  md << "## Computation time per level\n\n";
  md << "Inverse dynamics of a 1,000-sample motion, single thread, measured now"
     << (paperCaseStudy(scene) ? " (the paper's Tables I and II)" : "") << ".\n\n";
  md << "| levels | µs per sample | ms per 1,000-sample motion |\n|---|---|---|\n";
  for (const LevelRun& r : runs)
    if (r.run) md << "| " << r.set.name << " | " << number(r.us_per_sample, 3) << " | " << number(r.ms_per_motion, 3) << " |\n";
  md << "\n## Data\n\n";
  for (const LevelRun& r : runs)
    if (!r.csv.empty()) md << "- [" << r.csv << "](" << r.csv << ")\n";
  if (!coupling.csv.empty()) md << "- [" << coupling.csv << "](" << coupling.csv << ")\n";
  if (!warnings.empty()) {
    md << "\n## Warnings\n\n";
    for (const Diagnostic& d : warnings) md << "`" << d.str() << "`\n\n";
  }
  return md.str();
}

/// Minimal Markdown → HTML for what the report writes: headings, paragraphs, tables, images.
std::string toHtml(const std::string& md, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << title
    << "</title>\n<style>body{font-family:sans-serif;max-width:980px;margin:2em auto;line-height:1.4}"
       "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:3px 8px}img{max-width:100%}"
       "figcaption{color:#444;font-size:90%;margin-bottom:1.5em}</style></head><body>\n";
  std::istringstream in(md);
  std::string line;
  bool in_table = false, header_row = false;
  auto inline_md = [](std::string s) {
    // `code` → <code>code</code>
    std::string out;
    bool code = false;
    for (char c : s) {
      if (c == '`') {
        out += code ? "</code>" : "<code>";
        code = !code;
      } else if (c == '<') {
        out += "&lt;";
      } else if (c == '&') {
        out += "&amp;";
      } else {
        out += c;
      }
    }
    return out;
  };
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) == 0) {
      if (line.find("---") != std::string::npos) continue;
      if (!in_table) {
        h << "<table>\n";
        in_table = true;
        header_row = true;
      }
      h << "<tr>";
      std::string cell;
      std::istringstream cells(line.substr(1));
      while (std::getline(cells, cell, '|')) h << (header_row ? "<th>" : "<td>") << inline_md(cell) << (header_row ? "</th>" : "</td>");
      h << "</tr>\n";
      header_row = false;
      continue;
    }
    if (in_table) {
      h << "</table>\n";
      in_table = false;
    }
    if (line.rfind("### ", 0) == 0) h << "<h3>" << inline_md(line.substr(4)) << "</h3>\n";
    else if (line.rfind("## ", 0) == 0) h << "<h2>" << inline_md(line.substr(3)) << "</h2>\n";
    else if (line.rfind("# ", 0) == 0) h << "<h1>" << inline_md(line.substr(2)) << "</h1>\n";
    else if (line.rfind("![", 0) == 0) {
      const auto close = line.find("](");
      const std::string alt = line.substr(2, close - 2);
      const std::string src = line.substr(close + 2, line.size() - close - 3);
      h << "<figure><img src=\"" << src << "\" alt=\"" << inline_md(alt) << "\"><figcaption>" << inline_md(alt)
        << "</figcaption></figure>\n";
    } else if (line.rfind("- [", 0) == 0) {
      const auto close = line.find("](");
      h << "<li><a href=\"" << line.substr(close + 2, line.size() - close - 3) << "\">" << line.substr(3, close - 3)
        << "</a></li>\n";
    } else if (!line.empty()) {
      h << "<p>" << inline_md(line) << "</p>\n";
    }
  }
  if (in_table) h << "</table>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace rs::app::report
