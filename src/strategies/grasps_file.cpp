#include "strategies/grasps_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "strategies/builtin.hpp"
#include "strategies/grasp_json.hpp"

namespace oac::strategies {

namespace {

constexpr const char* kLineKeys = "scene, trial, cycle, grasps";

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// A whole non-negative number (JSON has one number type: 2.0 is 2).
bool read_index(const nlohmann::json& v, int& out) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  if (d < 0 || d > 1e9 || std::floor(d) != d) return false;
  out = static_cast<int>(d);
  return true;
}

// Reads one line's object into `e`; returns what is wrong (field, reason) or an empty field and reason.
std::pair<std::string, std::string> read_entry(const nlohmann::json& j, GraspFileEntry& e) {
  if (!j.is_object()) return {"", "a line must be one JSON object {\"trial\": ..., \"grasps\": [...]}"};
  for (const auto& [key, value] : j.items())
    if (key != "scene" && key != "trial" && key != "cycle" && key != "grasps")
      return {key, "a grasp file's line has no key '" + key + "' (keys: " + kLineKeys + ")"};
  if (j.contains("scene")) {
    if (!j["scene"].is_string() || j["scene"].get<std::string>().empty())
      return {"scene", "must be a scenario's name (a non-empty string); leave it out for every scene"};
    e.scene = j["scene"].get<std::string>();
  }
  if (!j.contains("trial")) return {"trial", "missing (the 0-based trial index)"};
  if (!read_index(j["trial"], e.trial)) return {"trial", "must be a whole number >= 0, got " + j["trial"].dump()};
  if (j.contains("cycle") && !read_index(j["cycle"], e.cycle))
    return {"cycle", "must be a whole number >= 0 (leave it out for every cycle), got " + j["cycle"].dump()};
  if (!j.contains("grasps")) return {"grasps", "missing (the ranked list of grasps, best first)"};
  if (!j["grasps"].is_array()) return {"grasps", "must be a list of grasps"};
  for (std::size_t k = 0; k < j["grasps"].size(); ++k) {
    ProposedGrasp g;
    const std::string where = "grasps[" + std::to_string(k) + "]";
    if (const std::string problem = grasp_from_json(j["grasps"][k], where, g); !problem.empty()) {
      // grasp_from_json says "<field>: <reason>"; split it for the InputError.
      const auto colon = problem.find(": ");
      return {problem.substr(0, colon), problem.substr(colon + 2)};
    }
    e.grasps.push_back(std::move(g));
  }
  return {"", ""};
}

std::string entry_key_text(const GraspFileEntry& e) {
  return (e.scene.empty() ? std::string("every scene") : "scene '" + e.scene + "'") + ", trial " +
         std::to_string(e.trial) + ", " + (e.cycle < 0 ? std::string("every cycle") : "cycle " + std::to_string(e.cycle));
}

}  // namespace

GraspFile read_grasp_file(const std::filesystem::path& path, std::vector<harness::InputError>& errors) {
  GraspFile out;
  out.path = path;
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path) || !in) {
    errors.push_back(harness::InputError(name, 0, "grasps_file", "cannot read the grasp file"));
    return out;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string content = buffer.str();
  out.content_hash = fnv1a64(content);

  std::istringstream lines(content);
  std::string line;
  int number = 0;
  std::map<std::tuple<std::string, int, int>, int> seen;  // (scene, trial, cycle) -> its line
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      errors.push_back(harness::InputError(name, number, "", std::string("not JSON (one object a line): ") + e.what()));
      continue;
    }
    GraspFileEntry entry;
    entry.line = number;
    if (const auto [field, reason] = read_entry(j, entry); !reason.empty()) {
      errors.push_back(harness::InputError(name, number, field, reason));
      continue;
    }
    const auto [at, fresh] = seen.emplace(std::make_tuple(entry.scene, entry.trial, entry.cycle), number);
    if (!fresh) {
      errors.push_back(harness::InputError(name, number, "trial",
                                           "a second entry for " + entry_key_text(entry) + " (the first is on line " +
                                               std::to_string(at->second) + ")"));
      continue;
    }
    out.entries.push_back(std::move(entry));
  }
  return out;
}

GraspFile read_grasp_file(const std::filesystem::path& path) {
  std::vector<harness::InputError> errors;
  GraspFile file = read_grasp_file(path, errors);
  if (!errors.empty()) throw harness::InputErrors(std::move(errors));
  return file;
}

std::filesystem::path grasp_file_path(const std::string& grasps_file, const StrategySetup& setup) {
  const std::filesystem::path p(grasps_file);
  return p.is_absolute() || setup.scenario_dir.empty() ? p : setup.scenario_dir / p;
}

const GraspFileEntry* find_entry(const GraspFile& file, const std::string& scene, int trial, int cycle) {
  // Most specific first: (this scene, this cycle), (this scene, every cycle),
  // (every scene, this cycle), (every scene, every cycle).
  const GraspFileEntry* best = nullptr;
  int best_rank = 4;
  for (const auto& e : file.entries) {
    if (e.trial != trial) continue;
    if (!e.scene.empty() && e.scene != scene) continue;
    if (e.cycle >= 0 && e.cycle != cycle) continue;
    const int rank = (e.scene.empty() ? 2 : 0) + (e.cycle < 0 ? 1 : 0);
    if (rank < best_rank) best = &e, best_rank = rank;
  }
  return best;
}

namespace {

// A file whose every entry names other scenes is almost surely the wrong
// file or a misspelt scene: bad input, not a run of empty trials.
void check_file_for_scene(const GraspFile& file, const std::string& scene, std::vector<harness::InputError>& errors) {
  std::vector<std::string> scenes;
  for (const auto& e : file.entries) {
    if (e.scene.empty() || e.scene == scene) return;
    if (std::find(scenes.begin(), scenes.end(), e.scene) == scenes.end()) scenes.push_back(e.scene);
  }
  if (scenes.empty()) return;  // an empty file: every trial proposes nothing, as asked
  std::string names;
  for (const auto& s : scenes) names += (names.empty() ? "" : ", ") + s;
  errors.push_back(harness::InputError(file.path.string(), 0, "scene",
                                       "no entry is for scene '" + scene + "' (the scenario's name); the file's scenes: " + names));
}

GraspFile read_checked(const std::string& grasps_file, const StrategySetup& setup,
                       std::vector<harness::InputError>& errors) {
  GraspFile file = read_grasp_file(grasp_file_path(grasps_file, setup), errors);
  if (errors.empty()) check_file_for_scene(file, setup.scenario_name, errors);
  return file;
}

}  // namespace

GraspsFileStrategy::GraspsFileStrategy(GraspFile file, std::string scene)
    : file_(std::move(file)), scene_(std::move(scene)) {}

StrategyInfo GraspsFileStrategy::info() const {
  StrategyInfo i;
  i.name = "grasps_file";
  i.version = "1";
  i.needs.images = false;  // it replays; it looks at nothing
  return i;
}

void GraspsFileStrategy::begin_trial(const TrialStart& start) {
  trial_ = start.trial;
  cycles_with_grasps_ = cycles_without_ = 0;
}

Proposal GraspsFileStrategy::propose(const Observation& obs) {
  Proposal out;
  // The entry is the whole list of the cycle; asked again (batch > 0), the
  // file has nothing more.
  if (obs.batch > 0) return out;
  if (const GraspFileEntry* e = find_entry(file_, scene_, trial_, obs.cycle)) out.grasps = e->grasps;
  ++(out.grasps.empty() ? cycles_without_ : cycles_with_grasps_);
  return out;
}

StrategyReport GraspsFileStrategy::end_trial() {
  StrategyReport r;
  r.details = {{"grasps_file", file_.path.filename().string()},
               {"grasps_file_fnv1a64", hex(file_.content_hash)},
               {"cycles_with_grasps", cycles_with_grasps_},
               {"cycles_without_grasps", cycles_without_}};
  return r;
}

StrategyEntry grasps_file_strategy_entry() {
  StrategyEntry e = entry_with_params<GraspsFileParams>(
      "grasps_file",
      "Saved grasps per scene, trial and cycle (a JSON-lines file from another tool or a dataset), executed and "
      "scored from physics; needs no images.",
      "ours (as GraspNet's API evaluates saved grasps)",
      [](const GraspsFileParams& p, const StrategySetup& setup) -> std::unique_ptr<Strategy> {
        std::vector<harness::InputError> errors;
        GraspFile file = read_checked(p.grasps_file, setup, errors);
        if (!errors.empty()) throw harness::InputErrors(std::move(errors));
        return std::make_unique<GraspsFileStrategy>(std::move(file), setup.scenario_name);
      });
  // The file is read and checked before any trial (bad input exits 2 then);
  // a missing file is the scenario's fault, at its `strategy:` line.
  e.check_setup = [](const StrategySetup& setup, const std::string& scenario_file, int strategy_line,
                     std::vector<harness::InputError>& errors) {
    const auto p = harness::read_params<GraspsFileParams>(setup.params);
    if (p.grasps_file.empty()) return;
    const std::filesystem::path path = grasp_file_path(p.grasps_file, setup);
    if (!std::filesystem::is_regular_file(path)) {
      errors.push_back(harness::InputError(scenario_file, strategy_line, "strategy.grasps_file",
                                           "no grasp file " + path.string()));
      return;
    }
    read_checked(p.grasps_file, setup, errors);
  };
  // Read once per worker, not per trial (a dataset's file may be large);
  // begin_trial starts each trial afresh.
  e.keep_across_trials = true;
  return e;
}

}  // namespace oac::strategies
