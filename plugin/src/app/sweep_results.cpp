#include "castor/app/sweep_results.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/io/csv_writer.hpp"
#include "castor/io/run_folder.hpp"

namespace castor::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool readJson(const fs::path& p, json& out) {
  std::ifstream in(p);
  if (!in) return false;
  try {
    out = json::parse(in);
  } catch (const json::exception&) {
    return false;
  }
  return out.is_object();
}

// Metrics: column name and its JSON pointer in summary.json.
struct Metric {
  const char* column;
  const char* pointer;
};

constexpr Metric kMetrics[] = {
    {"ref_roll_pp_deg", "/reference/amplitude_deg/roll"},
    {"ref_pitch_pp_deg", "/reference/amplitude_deg/pitch"},
    {"ref_yaw_pp_deg", "/reference/amplitude_deg/yaw"},
    {"ref_roll_peak_deg", "/reference/peak_deg/roll"},
    {"ref_pitch_peak_deg", "/reference/peak_deg/pitch"},
    {"ref_yaw_peak_deg", "/reference/peak_deg/yaw"},
    {"ref_mean_pitch_deg", "/reference/mean_deg/pitch"},
    {"ref_mean_speed_mps", "/reference/mean_speed_mps"},
    {"ref_mean_vertical_speed_mps", "/reference/mean_vertical_speed_mps"},
    {"ref_max_tracking_error_rad", "/reference/max_tracking_error_rad"},
    {"theory_roll_pp_deg", "/theory/amplitude_deg/roll"},
    {"theory_pitch_pp_deg", "/theory/amplitude_deg/pitch"},
    {"theory_yaw_pp_deg", "/theory/amplitude_deg/yaw"},
    {"theory_roll_peak_deg", "/theory/peak_deg/roll"},
    {"theory_pitch_peak_deg", "/theory/peak_deg/pitch"},
    {"theory_yaw_peak_deg", "/theory/peak_deg/yaw"},
    {"theory_mean_pitch_deg", "/theory/mean_deg/pitch"},
    {"theory_mean_speed_mps", "/theory/mean_speed_mps"},
    {"theory_mean_vertical_speed_mps", "/theory/mean_vertical_speed_mps"},
    {"err_max_roll_deg", "/comparison/max_abs_error_deg/roll"},
    {"err_max_pitch_deg", "/comparison/max_abs_error_deg/pitch"},
    {"err_max_yaw_deg", "/comparison/max_abs_error_deg/yaw"},
    {"err_rms_roll_deg", "/comparison/rms_error_deg/roll"},
    {"err_rms_pitch_deg", "/comparison/rms_error_deg/pitch"},
    {"err_rms_yaw_deg", "/comparison/rms_error_deg/yaw"},
};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  if (!j.contains(p) || !j.at(p).is_number()) return "";
  return tomlNumber(j.at(p).get<double>());
}

// A parameter's value as a table cell: strings without their TOML quotes.
std::string cell(const std::string& toml_value) {
  if (toml_value.size() >= 2 && toml_value.front() == '"' && toml_value.back() == '"')
    return toml_value.substr(1, toml_value.size() - 2);
  return toml_value;
}

}  // namespace

std::string runDir(const std::string& out_dir, const std::string& id) { return (fs::path(out_dir) / "runs" / id).string(); }
std::string runDir(const std::string& out_dir, const SweepRun& run) { return runDir(out_dir, run.id); }

std::string runFolderStatus(const std::string& dir) {
  json j;
  if (readJson(fs::path(dir) / "summary.json", j) && j.contains("status") && j["status"].is_string()) {
    const std::string s = j["status"];
    if (s == "completed" || s == "diverged" || s == "interrupted") return s;
  }
  if (readJson(fs::path(dir) / "failed.json", j)) return "failed";
  return "";
}

RunFolderVerdict inspectRunFolder(const std::string& dir) {
  RunFolderVerdict v;
  v.status = runFolderStatus(dir);
  if (!isFinished(v.status)) return v;
  const io::RunFolderCheck c = io::checkRunFolder(dir);
  if (c.verdict == io::RunFolderCheck::Verdict::consistent) {
    v.done = true;
    return v;
  }
  v.problem = !c.mismatches.empty()   ? c.mismatches.front()
              : !c.incomplete.empty() ? c.incomplete.front()
                                      : c.not_run_folder_reason;
  return v;
}

void writeIdentity(const std::string& dir, const std::string& record) {
  io::writeFileAtomically((fs::path(dir) / "identity.json").string(), record + "\n", "the run's identity");
}

std::string identityChange(const std::string& old_text, const std::string& new_text) {
  json a, b;
  try {
    a = json::parse(old_text);
    b = json::parse(new_text);
  } catch (const json::exception&) {
    return "its identity.json is unreadable";
  }
  if (!a.is_object() || !b.is_object()) return "its identity.json is unreadable";
  std::vector<std::string> what;
  auto text = [](const json& j, const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "?"; };
  for (const char* k : {"castor_version", "simulators", "keep"})
    if (text(a, k) != text(b, k))
      what.push_back((std::string(k) == "castor_version" ? std::string("castor's version") : std::string(k)) + " (" + text(a, k) +
                     " -> " + text(b, k) + ")");
  const json none = json::object();
  const json& fa = a.contains("files") && a["files"].is_object() ? a["files"] : none;
  const json& fb = b.contains("files") && b["files"].is_object() ? b["files"] : none;
  for (const auto& [name, d] : fb.items())
    if (!fa.contains(name))
      what.push_back(name + " (now read)");
    else if (fa[name] != d)
      what.push_back(name);
  for (const auto& [name, d] : fa.items())
    if (!fb.contains(name)) what.push_back(name + " (no longer read)");
  if (what.empty() && text(a, "scene_sha256") != text(b, "scene_sha256")) what.push_back("the scene after extends and overrides");
  std::string out;
  for (std::size_t i = 0; i < what.size(); ++i) out += (i ? ", " : "") + what[i];
  return out;
}

void writeFailed(const std::string& dir, const std::string& message) {
  io::writeFileAtomically((fs::path(dir) / "failed.json").string(),
                          json{{"status", "failed"}, {"message", message}}.dump(2) + "\n");
}

std::vector<std::string> resultColumns(const SweepSpec& spec) {
  std::vector<std::string> c = {"id"};
  for (const auto& n : parameterNames(spec)) c.push_back(n);
  c.push_back("status");
  c.push_back("message");
  for (const Metric& m : kMetrics) c.push_back(m.column);
  c.push_back("wall_time_s");
  c.push_back("run_dir");
  return c;
}

ResultsTable writeResults(const SweepRunList& runs, const std::string& out_dir, const std::string& path) {
  std::ostringstream out;
  const std::vector<std::string> cols = resultColumns(runs.plan->spec());
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << csvField(cols[i]);
  out << "\n";
  ResultsTable t;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const SweepRun r = runs.at(k);
    const std::string dir = runDir(out_dir, r);
    const std::string status = runFolderStatus(dir);
    if (status.empty()) {
      ++t.missing;
      continue;
    }
    json j;
    std::string message;
    if (status == "failed") {
      readJson(fs::path(dir) / "failed.json", j);
      message = j.value("message", "");
      j = json::object();
    } else {
      readJson(fs::path(dir) / "summary.json", j);
      message = j.value("message", "");
    }
    out << r.id;
    for (const auto& v : r.parameter_values) out << "," << csvField(cell(v));
    out << "," << status << "," << csvField(message);
    for (const Metric& m : kMetrics) out << "," << number(j, m.pointer);
    // The simulators' own time (reference and theory), not the process's start-up.
    double wall = 0.0;
    bool any = false;
    for (const char* p : {"/reference/wall_time_s", "/theory/wall_time_s"}) {
      const json::json_pointer jp(p);
      if (j.contains(jp) && j.at(jp).is_number()) wall += j.at(jp).get<double>(), any = true;
    }
    out << "," << (any ? tomlNumber(wall) : "") << "," << csvField(dir) << "\n";
    ++t.rows;
  }
  io::writeFileAtomically(path, out.str());
  return t;
}

}  // namespace castor::app
